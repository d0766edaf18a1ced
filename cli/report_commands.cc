// biofid report and gate: made from a results file alone (plus, for trends and baselines, the
// run history).
#include <algorithm>
#include <filesystem>
#include <optional>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "cli/command.h"
#include "core/diagnostics.h"
#include "reports/gate.h"
#include "reports/history.h"
#include "reports/model_comparison.h"
#include "reports/report_files.h"
#include "reports/report_text.h"
#include "reports/results_json.h"

namespace biofid::cli {
namespace {

struct ReportArgs {
  std::vector<std::string> results;
  std::string out;
  std::string history;
  std::string junit;
  int trend_runs = 30;
  bool latest_per_model = false;
};

// The newest finished run of each model in the history, other than those given: from its
// results file where that is still there (the curves too), else the scores the history keeps.
void AddLatestPerModel(const reports::History& h, std::vector<reports::ComparedRun>* runs) {
  for (const int64_t id : h.LatestRunPerModel()) {
    const reports::HistoryRun info = h.GetRun(id);
    const bool given = std::any_of(runs->begin(), runs->end(), [&](const auto& r) {
      return !info.uid.empty() && r.run.run_id == info.uid;
    });
    if (given) continue;
    std::error_code ec;
    if (!info.results_file.empty() && std::filesystem::exists(info.results_file, ec)) {
      try {
        reports::RunResult run = reports::ReadResults(info.results_file);
        if (run.run_id == info.uid) {
          runs->push_back({.run = std::move(run), .curves = true, .origin = info.results_file});
          continue;
        }
      } catch (const InputError&) {
        // rewritten or damaged since: the history's scores stand in for it
      }
    }
    runs->push_back({.run = h.LoadRun(id),
                     .curves = false,
                     .origin = fmt::format("{} run {}", h.path().string(), id)});
  }
}

struct GateArgs {
  std::string results;
  std::string baseline;
  std::string history;
  int64_t baseline_run = 0;
  double max_drop = 0.02;
  bool allow_new_tests = false;
};

}  // namespace

void AddReportCommand(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand(
      "report",
      "Write the quality report from a results file: OUT/index.html (self-contained), "
      "OUT/report.md (+ OUT/plots/), OUT/junit.xml.\nWith several --results (or "
      "--latest-per-model), one page with the models side by side.");
  auto a = std::make_shared<ReportArgs>();
  sub->add_option("--results",
                  a->results,
                  "results.json of a run; repeat it to show several models side by side (the "
                  "first is the reference)");
  sub->add_option("--out", a->out, "output folder")->required();
  auto* history =
      sub->add_option("--history", a->history, "run history (SQLite) for each test's score trend");
  sub->add_flag("--latest-per-model",
                a->latest_per_model,
                "with --history: add the newest finished run of every model the history holds "
                "(its curves where its results file is still there)")
      ->needs(history);
  sub->add_option("--trend-runs", a->trend_runs, "finished runs of the history shown in the trends")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  sub->add_option("--junit", a->junit, "write the JUnit XML here instead of OUT/junit.xml");
  sub->callback([a, exit_code] {
    *exit_code = RunGuarded([&] {
      if (a->results.empty() && !a->latest_per_model) {
        ThrowInputError({.key = "--results",
                         .rule = "names no results file",
                         .fix = "give --results FILE (repeatable), or --history DB "
                                "--latest-per-model"});
      }
      if (a->results.size() > 1 || a->latest_per_model) {
        std::vector<reports::ComparedRun> runs;
        for (const std::string& f : a->results)
          runs.push_back({.run = reports::ReadResults(f), .curves = true, .origin = f});
        if (a->latest_per_model) {
          AddLatestPerModel(
              reports::History(
                  a->history, reports::History::kRead, reports::HistoryOptionsFromEnvironment()),
              &runs);
        }
        if (runs.empty()) {
          ThrowInputError({.file = a->history,
                           .rule = "holds no finished run",
                           .fix = "record runs with `biofid run --history` or `biofid rate "
                                  "--history`"});
        }
        const auto files = reports::WriteComparisonReport(runs, a->out, a->junit);
        fmt::print("wrote {} ({} models side by side, {:.0f} kB), {} ({} plots), {}\n",
                   files.html.string(),
                   runs.size(),
                   static_cast<double>(files.html_bytes) / 1024,
                   files.markdown.string(),
                   files.plots,
                   files.junit.string());
        return kExitOk;
      }
      const auto run = reports::ReadResults(a->results.front());
      std::optional<reports::Trends> trends;
      if (!a->history.empty()) {
        // the trend of this run's model: another model's runs are not its past
        trends = reports::History(
                     a->history, reports::History::kRead, reports::HistoryOptionsFromEnvironment())
                     .LoadTrends(a->trend_runs, run.model.name);
      }
      const auto files =
          reports::WriteReport(run,
                               a->out,
                               {.trends = trends ? &*trends : nullptr, .history_file = a->history},
                               a->junit);
      fmt::print("wrote {} ({} tests, {:.0f} kB), {} ({} plots), {}\n",
                 files.html.string(),
                 run.tests.size(),
                 static_cast<double>(files.html_bytes) / 1024,
                 files.markdown.string(),
                 files.plots,
                 files.junit.string());
      return kExitOk;
    });
  });
}

void AddGateCommand(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand(
      "gate",
      "Check a run against the catalog's gate thresholds and, with a baseline, against score "
      "drops.\n"
      "Fails when a gated test is below its threshold, a test errored, or (with --baseline or "
      "--history)\n"
      "any score dropped by more than --max-drop. Prints what moved and why. See docs/gate.md.\n"
      "Exit: 0 pass, 1 fail, 2 bad input (unreadable files, a baseline that lacks a test).");
  auto a = std::make_shared<GateArgs>();
  sub->add_option("--results", a->results, "results.json of a run")->required();
  auto* baseline = sub->add_option("--baseline", a->baseline, "results.json to compare with");
  auto* history = sub->add_option(
      "--history",
      a->history,
      "compare with a run of this history: the newest finished one other than this run");
  baseline->excludes(history);
  sub->add_option(
         "--baseline-run", a->baseline_run, "with --history: compare with this run number instead")
      ->needs(history)
      ->check(CLI::Range(int64_t{1}, int64_t{1000000000}));
  sub->add_option("--max-drop", a->max_drop, "allowed drop of any score against the baseline")
      ->capture_default_str();
  sub->add_flag("--allow-new-tests",
                a->allow_new_tests,
                "tests the baseline lacks are gated on their thresholds only (default: bad input)");
  sub->callback([a, exit_code] {
    *exit_code = RunGuarded([&] {
      const auto run = reports::ReadResults(a->results);
      reports::GateOptions options{.max_drop = a->max_drop, .allow_new_tests = a->allow_new_tests};
      std::optional<reports::RunResult> base;
      if (!a->baseline.empty()) {
        base = reports::ReadResults(a->baseline);
        options.baseline_name = a->baseline;
      } else if (!a->history.empty()) {
        const reports::History h(
            a->history, reports::History::kRead, reports::HistoryOptionsFromEnvironment());
        int64_t id = a->baseline_run;
        if (id == 0) {
          // the baseline is the same model's: a model is gated against its own last run
          const auto latest = h.LatestFinishedRun(run.run_id, run.model.name);
          if (!latest) {
            ThrowInputError(
                {.file = a->history,
                 .rule = fmt::format("holds no finished run of the model '{}' to compare with "
                                     "(other than this one)",
                                     run.model.name),
                 .fix = "record one with `biofid run --history FILE` (`biofid rate` for another "
                        "model's responses), or gate without a baseline"});
          }
          id = *latest;
        }
        const reports::HistoryRun info = h.GetRun(id);
        if (!info.complete()) {
          ThrowInputError(
              {.file = a->history,
               .key = "--baseline-run",
               .value = std::to_string(id),
               .rule = fmt::format("run {} was interrupted: it holds {} tests, not a whole run",
                                   id,
                                   info.recorded_tests),
               .fix = "pick a finished run (see `biofid history`)"});
        }
        base = h.LoadRun(id);
        options.baseline_name = fmt::format("{} run {} ({}, {}, commit {})",
                                            a->history,
                                            id,
                                            reports::ModelText(info.model),
                                            info.created,
                                            info.commit.substr(0, 12));
      }
      if (base) options.baseline = &*base;
      const auto verdict = reports::EvaluateGate(run, options);
      fmt::print("{}", reports::FormatGateTable(verdict));
      return verdict.passed ? kExitOk : kExitFailed;
    });
  });
}

}  // namespace biofid::cli
