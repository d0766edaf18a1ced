// biofid run: the catalog on the built-in solver, scored, written to results.json and, with
// --history, recorded in the run history as it goes.
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <optional>
#include <stop_token>
#include <thread>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "cli/command.h"
#include "core/atomic_file.h"
#include "core/diagnostics.h"
#include "core/source_tree.h"
#include "core/yaml_archive.h"
#include "reports/history.h"
#include "reports/history_recorder.h"
#include "reports/progress_line.h"
#include "reports/results_json.h"
#include "validation/runner/runner.h"

namespace biofid::cli {
namespace {

struct RunArgs {
  std::string catalog = "validation/catalog";
  std::string models = "solver/models";
  std::string only;
  std::string params;
  std::vector<std::string> assignments;
  std::string out;
  std::string history;
  std::string progress = "auto";
  int threads = 0;
  bool quiet = false;
};

// The history's error, with what was saved and how to record it later.
[[noreturn]] void RethrowWithRecovery(const InputError& e,
                                      const std::string& results,
                                      const std::string& history) {
  std::vector<Diagnostic> d = e.diagnostics();
  d.push_back({.file = results,
               .rule = "the results were written, the run is not complete in the history",
               .fix = fmt::format(
                   "record it later: biofid history --db '{}' --record '{}'", history, results)});
  throw InputError(std::move(d));
}

// The calibrated set shipped with the (single) body model of the catalog, or "" for defaults.
std::string DefaultParameterSet(const validation::Catalog& catalog, const std::string& models_dir) {
  if (catalog.body_models.size() != 1) return "";
  const auto path = ResolveDataPath(std::filesystem::path(models_dir) /
                                    (catalog.body_models.begin()->first + "-calibrated.yaml"));
  std::error_code ec;
  return std::filesystem::exists(path, ec) ? path.string() : "";
}

// The body model a parameter-set file is for, among the catalog's.
const solver::BodyModel& BodyModelOfSet(const validation::Catalog& catalog,
                                        const std::string& file) {
  Diagnostics diag;
  const YAML::Node root = LoadYamlFile(file, &diag);
  diag.ThrowIfAny();
  const std::string name = root.IsMap() && root["body_model"] ? root["body_model"].Scalar() : "";
  const auto it = catalog.body_models.find(name);
  if (it == catalog.body_models.end()) {
    ThrowInputError({.file = file,
                     .key = "body_model",
                     .value = name,
                     .rule = "no test of the catalog uses this body model"});
  }
  return *it->second;
}

}  // namespace

void AddRunCommand(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand(
      "run",
      "Run the catalog with the built-in solver and write OUT/results.json.\n"
      "Exit: 0 every case ran, 1 some case errored, 2 bad input (nothing written).");
  auto a = std::make_shared<RunArgs>();
  sub->add_option("--catalog", a->catalog, "catalog folder")->capture_default_str();
  sub->add_option("--models", a->models, "body-model folder")->capture_default_str();
  sub->add_option("--only", a->only, "run only tests whose id matches this glob, e.g. 'lebarbe*'");
  sub->add_option(
      "--params",
      a->params,
      "parameter-set YAML file (values for named parameters); default: the body model's "
      "calibrated set (solver/models/<model>-calibrated.yaml) where one exists; 'none': the "
      "literature defaults of the body model");
  sub->add_option("--set", a->assignments, "override one parameter: path=value unit (repeatable)");
  sub->add_option("--threads", a->threads, "worker threads (default: all cores)");
  sub->add_option("--history",
                  a->history,
                  "record the run in this history file (SQLite, created on first use), test by "
                  "test as they finish");
  sub->add_option(
         "--progress",
         a->progress,
         "auto: a status line on a terminal, one line per test otherwise; line; plain; none")
      ->check(CLI::IsMember({"auto", "line", "plain", "none"}))
      ->capture_default_str();
  sub->add_flag("--quiet", a->quiet, "no progress (same as --progress none)");
  sub->add_option("--out", a->out, "output folder")->required();
  sub->callback([a, exit_code] {
    *exit_code = RunGuarded([&] {
      const auto catalog =
          validation::LoadCatalog({.catalog_dir = a->catalog, .models_dir = a->models});
      validation::RunOptions options;
      options.only = a->only;
      options.assignments = a->assignments;
      options.threads = a->threads;
      const std::string params =
          a->params.empty() ? DefaultParameterSet(catalog, a->models) : a->params;
      if (!params.empty() && params != "none") {
        const auto& model = BodyModelOfSet(catalog, params);
        options.parameter_set = solver::LoadParameterSet(params, model.parameters);
        options.parameter_set_file = params;
      }
      const validation::Runner runner(catalog);
      runner.ResolveParameters(options);  // bad sets and assignments fail before anything runs
      const bool any = std::any_of(catalog.tests.begin(), catalog.tests.end(), [&](const auto& t) {
        return a->only.empty() || validation::GlobMatch(a->only, t.spec.id);
      });
      if (!any)
        ThrowInputError({.key = "--only", .value = a->only, .rule = "no test case matches"});

      // The history is opened and the run begun before anything runs: a locked or corrupt file
      // stops here, with nothing written.
      const std::string run_id = reports::MakeRunId();
      std::optional<reports::History> history;
      std::optional<reports::HistoryRecorder> recorder;
      if (!a->history.empty()) {
        history.emplace(
            a->history, reports::History::kWrite, reports::HistoryOptionsFromEnvironment());
        const std::string set_name =
            options.parameter_set ? options.parameter_set->name : "defaults";
        recorder.emplace(
            &*history,
            reports::MakeRunHeader(run_id, a->catalog, set_name, options.parameter_set_file));
      }

      std::string mode = a->quiet ? "none" : a->progress;
      if (mode == "auto") mode = isatty(STDERR_FILENO) ? "line" : "plain";
      std::optional<reports::ProgressLine> progress;
      if (mode != "none")
        progress.emplace(stderr, mode == "line", reports::TerminalWidth(STDERR_FILENO));
      options.progress = [&](const validation::ProgressEvent& e) {
        if (progress) progress->Update(e);
        if (recorder && e.result) recorder->Add(*e.result);
      };
      // the elapsed time moves on between events; a stop wakes the ticker at once
      std::mutex tick_mutex;
      std::condition_variable_any tick;
      std::optional<std::jthread> ticker;
      if (mode == "line") {
        ticker.emplace([&](std::stop_token stop) {
          std::unique_lock lock(tick_mutex);
          while (!stop.stop_requested()) {
            tick.wait_for(lock, stop, std::chrono::milliseconds(250), [] { return false; });
            if (!stop.stop_requested()) progress->Tick();
          }
        });
      }
      auto outcome = runner.Run(options);
      ticker.reset();
      if (progress) progress->Finish();

      auto run = reports::MakeRunResult(
          std::move(outcome), catalog, a->catalog, options.parameter_set_file);
      run.run_id = run_id;
      const auto path = std::filesystem::path(a->out) / "results.json";
      WriteFileAtomically(path, reports::ResultsToJson(run));
      std::string recorded;
      if (recorder) {
        try {
          recorder->Finish(run);
        } catch (const InputError& e) {
          RethrowWithRecovery(e, path.string(), a->history);
        }
        recorded = fmt::format("; recorded as run {} in {}", recorder->run(), a->history);
      }
      const auto counts = reports::CountStatuses(run.tests);
      fmt::print(
          "{} tests: {} passed, {} failed, {} not rated, {} errored ({:.2f} s); wrote {}{}\n",
          counts.total(),
          counts.passed,
          counts.failed,
          counts.not_rated,
          counts.errored,
          run.wall_time,
          path.string(),
          recorded);
      return counts.errored > 0 ? kExitFailed : kExitOk;
    });
  });
}

}  // namespace biofid::cli
