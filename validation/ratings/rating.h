// Rating results: what every scoring method (containment, peak, ISO/TS 18571, CORA, BioRank)
// returns, so that results files, reports and the gate treat them alike.
//
// A score lies in [0, 1] and is always finite: a method that cannot rate its input says so
// with an exception (bad input) or a warning and a documented fallback, never with NaN.
// `parameters` is the canonical text of every setting that produced the score, and
// `parameters_hash` its hash, so a score can be reproduced and two runs compared fairly.
//
//   RatingResult r = RateContainmentXy(response, band, {});
//   fmt::print("{} {:.3f} ({})\n", r.method, r.score, GradeOf(r.score));
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace biofid::validation {

struct SubScore {
  std::string name;  // e.g. "Z", "EP", "peak_force"
  double value = 0;  // [0, 1] for scores; other values say so in the name (e.g. "shift_s")
};

struct RatingResult {
  std::string method;  // "containment", "peak", "iso18571", ...
  double score = 0;    // [0, 1]
  std::vector<SubScore> subscores;
  std::string parameters;             // canonical "key=value" lines of the settings used
  std::string parameters_hash;        // HashHex(parameters)
  std::string summary;                // one line on how the score came about
  std::vector<std::string> warnings;  // documented fallbacks taken, e.g. zero reference
  // x-y ratings: the response's points [first, last] that were rated (shown in the report's
  // plot); absent for time histories (their rated span is the rating window) and when none was
  std::optional<std::pair<size_t, size_t>> rated_points;
};

// Sub-scores that count something (samples, shifts in samples, points): integers in JSON.
bool IsCountSubScore(const std::string& name);

// A response that cannot be rated (not finite, no sample in the corridor's span): the runner
// records the case as errored with this reason and goes on. Bad input data (a corridor file,
// an option) is an InputError instead.
class RatingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Biofidelity grade of a score with the ISO/TS 18571 thresholds, used for every method so that
// a report can count grades across methods: excellent > 0.94, good > 0.80, fair > 0.58, poor.
const char* GradeOf(double score);

// Fills parameters_hash from parameters.
void SealParameters(RatingResult* r);

}  // namespace biofid::validation
