// An ISO/TS 13499 (ISO-MME) test folder written from time histories: the inverse of the ISO-MME
// reader (validation/readers/isomme_reader.h), so that what biofid writes reads back as the
// same channels, units and samples.
//
//   IsoMmeTest test{.number = "lebarbe2012_hub_4_3ms", .title = "Frontal thorax hub impact",
//                   .comment = "biofid 0.1.0 built-in solver"};
//   test.channels.push_back({.name = "impactor_force", .unit = "kN", .signal = force});
//   WriteIsoMmeTest("out/lebarbe2012_hub_4_3ms", test);
//
// Layout (ISO/TS 13499, RED A 1.6, as the reader reads it): `<number>.mme` (the test file),
// `Channel/<number>.chn` (the channel list) and `Channel/<number>.001`, `.002`, ... (one
// channel each: header lines `<name padded to 28> :<value>`, then one sample per line).
// Samples are in the channel's `unit` (converted from SI) and written in the shortest form
// that reads back to the same double. Time is implicit (first sample and interval) when the
// samples are uniform to 1e-9 of the interval, else an explicit time channel (`<number>.001`,
// listed first) holds the times in s.
//
// Channel codes: ISO-MME's 16-character codes name the dummy or body region, the transducer
// and the direction by the ISO/TS 13499 RED B tables; biofid's channels (an impactor force, a
// chest deflection) have no such code, so the writer gives each a placeholder code
// `BIOFID0000000NNN` and the channel's name in "Name of the channel": read the channels by
// name. Preconditions: every signal is finite, has at least two samples and strictly
// increasing time; the unit is of the signal's dimension.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/signal.h"

namespace biofid::validation {

struct IsoMmeChannel {
  std::string name;  // "Name of the channel", e.g. "impactor_force"
  std::string unit;  // the samples' unit, e.g. "kN"
  Signal signal;     // SI
};

struct IsoMmeTest {
  std::string number;   // "Test number" and the files' stem; letters, digits, '_' and '-'
  std::string title;    // "Title"
  std::string comment;  // "Comments"
  std::vector<IsoMmeChannel> channels;
};

// Writes the test folder `dir` (created; existing files of the same names are replaced).
void WriteIsoMmeTest(const std::filesystem::path& dir, const IsoMmeTest& test);

// A test id as an ISO-MME test number: characters other than letters, digits, '_' and '-'
// become '_' ("lebarbe2012_hub_4.3ms" -> "lebarbe2012_hub_4_3ms").
std::string IsoMmeTestNumber(const std::string& id);

}  // namespace biofid::validation
