#include "reports/run_session.h"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <stop_token>
#include <thread>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/diagnostics.h"
#include "reports/history_recorder.h"
#include "reports/progress_line.h"
#include "reports/results_json.h"

namespace biofid::reports {

std::string ProgressMode(const std::string& requested, bool quiet, bool terminal) {
  if (quiet) return "none";
  if (requested == "auto") return terminal ? "line" : "plain";
  return requested;
}

struct RunSession::State {
  RunSessionOptions options;
  std::optional<History> history;
  std::optional<HistoryRecorder> recorder;
  std::optional<ProgressLine> progress;
  // the elapsed time moves on between events; a stop wakes the ticker at once
  std::mutex tick_mutex;
  std::condition_variable_any tick;
  std::optional<std::jthread> ticker;

  void StopTicker() {
    ticker.reset();
    if (progress) progress->Finish();
    progress.reset();
  }
};

RunSession::RunSession(RunSessionOptions options) : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.options = std::move(options);
  // the output first: a results file that cannot be written is found before hours of work,
  // and before the history holds a run that would never be completed
  CheckWritable(s.options.results);
  if (!s.options.history.empty()) {
    s.history.emplace(s.options.history, History::kWrite, s.options.history_options);
    s.recorder.emplace(&*s.history, s.options.header);
  }
  const std::string& mode = s.options.progress;
  if (mode == "line" || mode == "plain") {
    s.progress.emplace(s.options.progress_out, mode == "line", s.options.width);
  }
  if (mode == "line") {
    s.ticker.emplace([&s](std::stop_token stop) {
      std::unique_lock lock(s.tick_mutex);
      while (!stop.stop_requested()) {
        s.tick.wait_for(lock, stop, std::chrono::milliseconds(250), [] { return false; });
        if (!stop.stop_requested()) s.progress->Tick();
      }
    });
  }
}

RunSession::~RunSession() { state_->StopTicker(); }

std::function<void(const validation::ProgressEvent&)> RunSession::observer() {
  State* s = state_.get();
  return [s](const validation::ProgressEvent& e) {
    if (s->progress) s->progress->Update(e);
    if (s->recorder && e.result) s->recorder->Add(*e.result);
  };
}

FinishedRun RunSession::Finish(RunResult run) {
  State& s = *state_;
  s.StopTicker();
  FinishedRun done{.results = s.options.results};
  std::optional<InputError> write_error;
  try {
    WriteFileAtomically(s.options.results, ResultsToJson(run));
  } catch (const InputError& e) {
    write_error = e;  // every test finished: complete the history run first, then report it
  }
  if (s.recorder) {
    try {
      s.recorder->Finish(run);
      done.history_run = s.recorder->run();
      // where the run's curves are, for a report of several models from the history
      if (!write_error) {
        s.history->SetResultsFile(done.history_run,
                                  std::filesystem::absolute(s.options.results).string());
      }
    } catch (const InputError& e) {
      std::vector<Diagnostic> d = e.diagnostics();
      if (write_error) {
        for (const auto& w : write_error->diagnostics()) d.push_back(w);
        d.push_back({.rule = "every test finished, but neither the results file nor the history "
                             "could be written: the run is lost"});
      } else {
        d.push_back({.file = s.options.results.string(),
                     .rule = "the results were written, the run is not complete in the history",
                     .fix = fmt::format("record it later: biofid history --db '{}' --record '{}'",
                                        s.options.history,
                                        s.options.results.string())});
      }
      throw InputError(std::move(d));
    }
  }
  if (write_error) {
    std::vector<Diagnostic> d = write_error->diagnostics();
    if (done.history_run > 0) {
      d.push_back({.file = s.options.history,
                   .rule = fmt::format("every test finished and is recorded as run {} (scores, "
                                       "no curves)",
                                       done.history_run)});
    }
    throw InputError(std::move(d));
  }
  return done;
}

}  // namespace biofid::reports
