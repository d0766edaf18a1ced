#include "reports/run_result.h"

#include <ctime>
#include <random>

#include <fmt/format.h>

#include "core/hash.h"
#include "core/source_tree.h"

namespace biofid::reports {

#ifndef BIOFID_VERSION
#define BIOFID_VERSION "unknown"
#endif

StatusCounts CountStatuses(const std::vector<validation::CaseResult>& tests) {
  StatusCounts n;
  for (const auto& t : tests) {
    switch (t.status) {
      case validation::CaseStatus::kPassed:
        ++n.passed;
        break;
      case validation::CaseStatus::kFailed:
        ++n.failed;
        break;
      case validation::CaseStatus::kNotRated:
        ++n.not_rated;
        break;
      case validation::CaseStatus::kErrored:
        ++n.errored;
        break;
      case validation::CaseStatus::kNotRun:
        ++n.not_run;
        break;
    }
  }
  return n;
}

std::string NowUtc() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

std::string MakeRunId() {
  std::random_device device;
  std::string id;
  for (int i = 0; i < 4; ++i) id += fmt::format("{:08x}", static_cast<uint32_t>(device()));
  return id;
}

std::optional<double> MeanScore(const std::vector<const validation::CaseResult*>& tests) {
  double sum = 0;
  int n = 0;
  for (const auto* t : tests) {
    if (t->score) {
      sum += *t->score;
      ++n;
    }
  }
  if (n == 0) return std::nullopt;
  return sum / n;
}

std::optional<double> OverallScore(const RunResult& run) {
  std::vector<const validation::CaseResult*> all;
  for (const auto& t : run.tests) all.push_back(&t);
  return MeanScore(all);
}

std::string RatingHash(const validation::CaseResult& test) {
  std::string canonical;
  for (const auto& r : test.ratings) {
    canonical += fmt::format("{}|{}|{}|", r.spec.method, r.spec.corridor, r.spec.weight);
    if (r.result) {
      canonical += r.result->parameters;
    } else {
      for (const auto& [k, v] : r.spec.options) canonical += k + "=" + v + "\n";
    }
    canonical += "\n";
  }
  return HashHex(canonical);
}

std::string RatingHash(const RunResult& run) {
  std::string canonical;
  for (const auto& t : run.tests) {
    if (!t.ratings.empty()) canonical += t.id + ":" + RatingHash(t) + "\n";  // errored: none ran
  }
  return HashHex(canonical);
}

RunResult MakeRunHeader(const std::string& run_id,
                        const std::string& catalog_dir,
                        const std::string& parameter_set,
                        const std::string& parameter_set_file) {
  RunResult run;
  run.run_id = run_id;
  run.biofid_version = BIOFID_VERSION;
  run.commit = SourceCommit();
  run.created = NowUtc();
  run.catalog = catalog_dir;
  run.parameter_set = parameter_set;
  run.parameter_set_file = parameter_set_file;
  return run;
}

RunResult MakeRunResult(validation::RunOutcome outcome,
                        const validation::Catalog& catalog,
                        const std::string& catalog_dir,
                        const std::string& parameter_set_file) {
  RunResult run =
      MakeRunHeader(MakeRunId(), catalog_dir, outcome.parameter_set, parameter_set_file);
  run.model = std::move(outcome.model);
  run.parameter_hash = outcome.parameter_hash;
  for (const auto& [model, values] : outcome.parameters) {
    const auto& table = catalog.body_models.at(model)->parameters;
    for (int i = 0; i < table.size(); ++i) {
      run.parameters[model].push_back(
          {table.spec(i).path, values[static_cast<size_t>(i)], table.spec(i).dimension.SiUnit()});
    }
  }
  run.wall_time = outcome.wall_time;
  run.tests = std::move(outcome.cases);
  return run;
}

}  // namespace biofid::reports
