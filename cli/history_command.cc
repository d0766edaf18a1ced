// biofid history: the runs recorded in a history file, one test's score over them, or a
// results file recorded after the fact.
#include <algorithm>
#include <filesystem>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "cli/command.h"
#include "core/diagnostics.h"
#include "reports/history.h"
#include "reports/report_text.h"
#include "reports/results_json.h"

namespace biofid::cli {
namespace {

struct HistoryArgs {
  std::string db;
  int limit = 20;
  std::string test;
  std::string model;
  std::string record;
};

std::string Short(const std::string& s, size_t n) { return s.size() > n ? s.substr(0, n) : s; }

void PrintRuns(const reports::History& h, int limit) {
  const auto runs = h.ListRuns(limit);
  size_t model_width = 5;
  for (const auto& r : runs)
    model_width = std::max(model_width, reports::ModelText(r.model).size());
  fmt::print(
      "{:>4}  {:<{}}  {:<20}  {:<12}  {:<16}  {:<16}  {:>5}  {:>6}  {:>6}  {:>9}  {:>7}  {:>7}  "
      "{:>6}  {:>8}  {}\n",
      "run",
      "model",
      model_width,
      "created",
      "commit",
      "parameters",
      "rating settings",
      "tests",
      "passed",
      "failed",
      "not rated",
      "errored",
      "not run",
      "score",
      "time",
      "state");
  for (const auto& r : runs) {
    const std::string state =
        r.complete() ? "finished"
                     : fmt::format("interrupted ({} tests recorded)", r.recorded_tests);
    fmt::print(
        "{:>4}  {:<{}}  {:<20}  {:<12}  {:<16}  {:<16}  {:>5}  {:>6}  {:>6}  {:>9}  {:>7}  {:>7}  "
        "{:>6}  {:>7.2f}s  {}\n",
        r.id,
        reports::ModelText(r.model),
        model_width,
        r.created,
        Short(r.commit, 12),
        r.parameter_hash.empty() ? "-" : r.parameter_hash,
        r.rating_hash.empty() ? "-" : r.rating_hash,
        r.complete() ? r.tests : r.recorded_tests,
        r.passed,
        r.failed,
        r.not_rated,
        r.errored,
        r.not_run,
        reports::ScoreText(r.score),
        r.wall_time,
        state);
  }
  fmt::print("{} run{} shown (newest first) from {}\n",
             runs.size(),
             runs.size() == 1 ? "" : "s",
             h.path().string());
}

void PrintTrend(const reports::History& h,
                const std::string& test,
                const std::string& model,
                int limit) {
  const auto points = h.LoadTrend(test, limit, model);
  if (points.empty()) {
    ThrowInputError({.file = h.path().string(),
                     .key = "--test",
                     .value = test,
                     .rule = model.empty() ? "no finished run of the history holds this test"
                                           : fmt::format("no finished run of the model '{}' "
                                                         "holds this test",
                                                         model),
                     .fix = "see `biofid list` for test ids, `biofid history --db FILE` for the "
                            "models"});
  }
  fmt::print("{:>4}  {:<20}  {:<12}  {:<9}  {:>6}  {:>7}\n",
             "run",
             "created",
             "commit",
             "status",
             "score",
             "change");
  std::optional<double> previous;
  for (const auto& p : points) {
    const std::string change = p.score && previous ? reports::DeltaText(*p.score - *previous) : "-";
    fmt::print("{:>4}  {:<20}  {:<12}  {:<9}  {:>6}  {:>7}\n",
               p.run,
               p.created,
               Short(p.commit, 12),
               p.status,
               reports::ScoreText(p.score),
               change);
    if (p.score) previous = p.score;
  }
  fmt::print("{}: {} runs {}\n", test, points.size(), reports::Sparkline(points));
}

}  // namespace

void AddHistoryCommand(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand(
      "history",
      "List the runs of a history file (biofid run --history FILE), one test's scores over them\n"
      "(--test), or record a results file in it (--record). Exit: 0 ok, 2 bad input.");
  auto a = std::make_shared<HistoryArgs>();
  sub->add_option("--db,--history", a->db, "history file (SQLite)")->required();
  sub->add_option("--limit", a->limit, "runs shown (newest first); 0: all")
      ->check(CLI::Range(0, 1000000000))
      ->capture_default_str();
  sub->add_option("--test", a->test, "show this test's score in each finished run");
  sub->add_option("--model",
                  a->model,
                  "with --test: only the runs of this model (its name, as `biofid history` "
                  "lists it); default: every model")
      ->needs(sub->get_option("--test"));
  auto* record = sub->add_option(
      "--record", a->record, "record this results.json (replaces an earlier copy of it)");
  record->excludes(sub->get_option("--test"));
  sub->callback([a, exit_code] {
    *exit_code = RunGuarded([&] {
      const auto options = reports::HistoryOptionsFromEnvironment();
      if (!a->record.empty()) {
        const auto run =
            reports::ReadResults(a->record);  // a bad file fails before the history is touched
        reports::History h(a->db, reports::History::kWrite, options);
        const int64_t id = h.RecordRun(run);
        h.SetResultsFile(id, std::filesystem::absolute(a->record).string());
        fmt::print(
            "recorded {} ({} tests) as run {} in {}\n", a->record, run.tests.size(), id, a->db);
        return kExitOk;
      }
      const reports::History h(a->db, reports::History::kRead, options);
      if (!a->test.empty()) {
        PrintTrend(h, a->test, a->model, a->limit);
      } else {
        PrintRuns(h, a->limit);
      }
      return kExitOk;
    });
  });
}

}  // namespace biofid::cli
