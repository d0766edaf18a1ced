#include "reports/overview.h"

#include <array>
#include <map>
#include <string_view>

namespace biofid::reports {
namespace {

using validation::CaseResult;

bool EndsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

GradeCounts Count(const std::vector<const CaseResult*>& tests) {
  GradeCounts c;
  for (const CaseResult* t : tests) {
    switch (ClassOf(*t)) {
      case GradeClass::kExcellent:
        ++c.excellent;
        break;
      case GradeClass::kGood:
        ++c.good;
        break;
      case GradeClass::kFair:
        ++c.fair;
        break;
      case GradeClass::kPoor:
        ++c.poor;
        break;
      case GradeClass::kNotRated:
        ++c.not_rated;
        break;
      case GradeClass::kErrored:
        ++c.errored;
        break;
      case GradeClass::kNotRun:
        ++c.not_run;
        break;
    }
    if (t->status == validation::CaseStatus::kFailed) ++c.below_threshold;
  }
  c.score = MeanScore(tests);
  return c;
}

}  // namespace

GradeClass ClassOf(const CaseResult& t) {
  if (t.status == validation::CaseStatus::kErrored) return GradeClass::kErrored;
  if (t.status == validation::CaseStatus::kNotRun) return GradeClass::kNotRun;
  if (!t.score) return GradeClass::kNotRated;
  const std::string_view g = validation::GradeOf(*t.score);
  if (g == "excellent") return GradeClass::kExcellent;
  if (g == "good") return GradeClass::kGood;
  if (g == "fair") return GradeClass::kFair;
  return GradeClass::kPoor;
}

const char* GradeClassName(GradeClass g) {
  switch (g) {
    case GradeClass::kExcellent:
      return "excellent";
    case GradeClass::kGood:
      return "good";
    case GradeClass::kFair:
      return "fair";
    case GradeClass::kPoor:
      return "poor";
    case GradeClass::kNotRated:
      return "not rated";
    case GradeClass::kErrored:
      return "errored";
    case GradeClass::kNotRun:
      return "not run";
  }
  return "";
}

const char* GradeClassCss(GradeClass g) {
  switch (g) {
    case GradeClass::kExcellent:
      return "g-excellent";
    case GradeClass::kGood:
      return "g-good";
    case GradeClass::kFair:
      return "g-fair";
    case GradeClass::kPoor:
      return "g-poor";
    case GradeClass::kNotRated:
      return "g-notrated";
    case GradeClass::kErrored:
      return "g-errored";
    case GradeClass::kNotRun:
      return "g-notrun";
  }
  return "";
}

bool IsGradedSubscore(const validation::SubScore& s) {
  if (!(s.value >= 0 && s.value <= 1)) return false;
  for (std::string_view suffix :
       {"_s", "_ms", "_si", "_si2", "_samples", "_length", "_rank", "_count"}) {
    if (EndsWith(s.name, suffix)) return false;
  }
  for (std::string_view word : {"deviation", "error", "correlation", "samples", "within_"}) {
    if (s.name.find(word) != std::string::npos) return false;
  }
  return true;
}

int GradeCounts::Of(GradeClass g) const {
  switch (g) {
    case GradeClass::kExcellent:
      return excellent;
    case GradeClass::kGood:
      return good;
    case GradeClass::kFair:
      return fair;
    case GradeClass::kPoor:
      return poor;
    case GradeClass::kNotRated:
      return not_rated;
    case GradeClass::kErrored:
      return errored;
    case GradeClass::kNotRun:
      return not_run;
  }
  return 0;
}

Overview MakeOverview(const RunResult& run) {
  std::map<std::pair<std::string, std::string>, std::vector<const CaseResult*>> cells;
  std::map<std::string, std::vector<const CaseResult*>> regions, subjects;
  std::vector<const CaseResult*> all;
  for (const auto& t : run.tests) {
    cells[{t.body_region, t.subject_type}].push_back(&t);
    regions[t.body_region].push_back(&t);
    subjects[t.subject_type].push_back(&t);
    all.push_back(&t);
  }
  Overview o;
  for (const auto& [key, tests] : cells) o.rows.push_back({key.first, key.second, Count(tests)});
  for (const auto& [region, tests] : regions) o.by_region.push_back({region, "", Count(tests)});
  for (const auto& [subject, tests] : subjects) o.by_subject.push_back({"", subject, Count(tests)});
  o.all = {"", "", Count(all)};
  return o;
}

}  // namespace biofid::reports
