// Helpers of the reader tests: a unique temporary folder per test, numbers printed the way
// Fortran prints them, writers of small files in the formats' real layouts, and the invariants
// every ChannelTable must keep.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "tests/test_dir.h"
#include "validation/readers/channel_table.h"

namespace biofid::readers::testing {

// A fresh folder per test (tests/test_dir.h), removed with the object.
class TempFolder : public biofid::testing::TestDir {
 public:
  TempFolder() : TestDir("readers") {}
};

// Fortran Ew.d: "-1.23457E-03"; with a three-digit exponent the 'E' is dropped
// ("1.00000-100"), as Fortran does.
std::string FortranE(double v, int width = 12, int digits = 5);

// LS-DYNA banner (title and version lines) and a legend of id -> title.
std::string LsDynaBanner(const std::vector<std::pair<long long, std::string>>& legend = {});

// One nodout translational block (12 values per node) at `time`.
struct NodeRow {
  long long id;
  std::vector<double> values;  // 12 (translational) or 9 (rotational)
};
std::string NodoutBlock(int step, double time, const std::vector<NodeRow>& rows, bool rotational);

// Checks sizes, finiteness and strictly increasing time of every channel (Catch2 CHECKs).
void CheckInvariants(const ChannelTable& table);

}  // namespace biofid::readers::testing
