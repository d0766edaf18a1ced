// The sled tests' data: the sorted reading of digitised time histories (`time_order: sorted`,
// corridors/data_file.h) and the Miller 2013 files' mixed time units, declared per curve.

#include <algorithm>
#include <string>

#include <catch2/catch.hpp>

#include "core/diagnostics.h"
#include "core/source_tree.h"
#include "corridors/data_file.h"
#include "tests/test_dir.h"

namespace biofid::corridors {
namespace {

using Catch::Matchers::Contains;

// A two-column file (time ms, value N) whose third point steps back in time, and a fourth
// that repeats the third's time.
std::filesystem::path WriteJitteryFile(const testing::TestDir& dir, const std::string& order) {
  dir.Write("jitter.csv", "0, 0\n10, 5\n9.5, 6\n9.5, 8\n20, 0\n");
  dir.Write("jitter.csv.provenance.yaml",
            "original: test fixture, not data\n"
            "source: {by: the test, digitised: {tool: typed by the test, figure: none (fixture)}}\n"
            "licence: none (fixture)\n"
            "copied_from: nowhere (fixture)\n"
            "format:\n"
            "  delimiter: \",\"\n"
            "  header_rows: 0\n"
            "  layout: explicit\n"
            "  x_unit: ms\n"
            "  y_unit: N\n"
            "  curves:\n"
            "    - {name: c, x: column1, y: column2" +
                order + "}\n");
  return dir / "jitter.csv";
}

TEST_CASE("a digitised time history that steps back in time is refused as stored") {
  const testing::TestDir dir("sled_data");
  const DataFile f = LoadDataFile(WriteJitteryFile(dir, ""));
  try {
    f.ReadCurve("c", Dimension::Time(), Dimension::Force());
    FAIL("read a time history whose time steps back");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("jitter.csv:3") && Contains("time does not increase"));
  }
}

TEST_CASE("time_order: sorted reads it ordered by time, equal times merged to their mean") {
  const testing::TestDir dir("sled_data");
  const DataFile f = LoadDataFile(WriteJitteryFile(dir, ", time_order: sorted"));
  const Curve c = f.ReadCurve("c", Dimension::Time(), Dimension::Force());
  REQUIRE(c.x.size() == 4);
  CHECK(c.x[1] == Approx(9.5e-3));
  CHECK(c.y[1] == Approx(7.0));  // (6 + 8) / 2
  CHECK(c.x[2] == Approx(10e-3));
  CHECK(c.y[2] == Approx(5.0));
  // as stored, the points are untouched
  CHECK(f.ReadCurveAsStored("c").x.size() == 5);
}

TEST_CASE("time_order takes as_stored or sorted only") {
  const testing::TestDir dir("sled_data");
  try {
    LoadDataFile(WriteJitteryFile(dir, ", time_order: sort"));
    FAIL("accepted time_order: sort");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("time_order") && Contains("sorted"));
  }
}

TEST_CASE("Miller 2013: the 3 m/s force corridors in ms and the means in s cover the same time") {
  for (const std::string speed : {"3", "8"}) {
    INFO(speed << " m/s");
    const DataFile f = LoadDataFile(DataDir() / "corridors/data/lateral_sled_miller2013" /
                                    ("miller2013_nearside_" + speed + "ms_corridors.csv"));
    for (const std::string ch : {"TX", "AB", "PLGT", "PLIW", "PLComb", "FM", "TX_def", "AB_def"}) {
      INFO(ch);
      const Dimension y =
          ch.find("_def") != std::string::npos ? Dimension::Length() : Dimension::Force();
      const Curve mean = f.ReadCurve(ch + "_mean", Dimension::Time(), y);
      const Curve upper = f.ReadCurve(ch + "_upper", Dimension::Time(), y);
      const Curve lower = f.ReadCurve(ch + "_lower", Dimension::Time(), y);
      // every curve lies within 0 to 0.1 s from contact and spans more than 30 ms: a unit read
      // wrongly is off by 1000
      for (const Curve* c : {&mean, &upper, &lower}) {
        CHECK(c->x.front() > -0.02);
        CHECK(c->x.back() < 0.12);
        CHECK(c->x.back() > 0.03);
      }
      // the mean lies inside the corridor at its peak
      const size_t k =
          static_cast<size_t>(std::max_element(mean.y.begin(), mean.y.end()) - mean.y.begin());
      CHECK(mean.y[k] <= 1.05 * *std::max_element(upper.y.begin(), upper.y.end()));
    }
  }
}

}  // namespace
}  // namespace biofid::corridors
