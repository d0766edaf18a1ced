// The report's overview: per body region and per subject type (PMHS / volunteer), how many
// tests are excellent / good / fair / poor / not rated / errored, and the mean score of each
// group. The overall biofidelity score of a run is the mean score of its rated tests
// (reports/run_result.h: OverallScore); grades are the ISO/TS 18571 bands of
// validation::GradeOf, used for every rating method.
//
//   Overview o = MakeOverview(run);
//   for (const OverviewRow& row : o.rows) fmt::print("{} {}: {} excellent\n",
//                                                     row.body_region, row.subject_type,
//                                                     row.counts.excellent);
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "reports/run_result.h"

namespace biofid::reports {

// What a test counts as in the overview.
// kNotRun: the responses' source does not cover the test (a response set without its outputs).
enum class GradeClass { kExcellent, kGood, kFair, kPoor, kNotRated, kErrored, kNotRun };
// Every class in the order the overview tables list them, best first.
inline constexpr GradeClass kGradeClasses[] = {GradeClass::kExcellent,
                                               GradeClass::kGood,
                                               GradeClass::kFair,
                                               GradeClass::kPoor,
                                               GradeClass::kNotRated,
                                               GradeClass::kErrored,
                                               GradeClass::kNotRun};
GradeClass ClassOf(const validation::CaseResult& test);
const char* GradeClassName(GradeClass g);  // "excellent", ..., "errored", "not run"
const char* GradeClassCss(GradeClass g);   // CSS class: "g-excellent", ..., "g-notrun"

// Whether a sub-score is a score in [0, 1] that has a grade, rather than a diagnostic value
// (sample counts, shifts in seconds, SI peak values, deviations, flags). Sub-scores say which
// they are by name (validation/rating.h): units and counts are suffixes such as "_s", "_si",
// "_samples"; deviations and errors say so.
bool IsGradedSubscore(const validation::SubScore& s);

struct GradeCounts {
  int excellent = 0, good = 0, fair = 0, poor = 0, not_rated = 0, errored = 0, not_run = 0;
  int below_threshold = 0;      // gated tests whose score misses the threshold
  std::optional<double> score;  // mean score of the rated tests
  int total() const { return excellent + good + fair + poor + not_rated + errored + not_run; }
  int rated() const { return excellent + good + fair + poor; }
  int Of(GradeClass g) const;
};

struct OverviewRow {
  std::string body_region;   // empty: every region
  std::string subject_type;  // empty: every subject type
  GradeCounts counts;
};

struct Overview {
  std::vector<OverviewRow> rows;        // each region x subject type present, sorted
  std::vector<OverviewRow> by_region;   // each region, all subject types
  std::vector<OverviewRow> by_subject;  // each subject type, all regions
  OverviewRow all;
};

Overview MakeOverview(const RunResult& run);

}  // namespace biofid::reports
