// RunSession: outputs checked before anything runs, the history recorded as tests finish, and a
// run whose tests all finished completed in the history even when results.json cannot be
// written at the end.
#include "reports/run_session.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include <catch2/catch.hpp>

#include "core/diagnostics.h"
#include "reports/results_json.h"
#include "tests/reports/sample_run.h"
#include "tests/test_dir.h"

namespace biofid::reports {
namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

fs::path FreshDir(const std::string& name) {
  const auto dir = biofid::testing::FreshTestPath("biofid_run_session_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

RunSessionOptions Options(const fs::path& results, const fs::path& history) {
  return {.results = results,
          .history = history.string(),
          .history_options = {},
          .header = MakeRunHeader("session-run", "catalog", "defaults", ""),
          .progress = "none"};
}

// The sample run's tests as the runner reports them, then the finished run.
RunResult Feed(RunSession* session) {
  RunResult run = testing::MakeSampleRun();
  run.run_id = "session-run";
  const auto observe = session->observer();
  for (const auto& t : run.tests) {
    observe({.kind = validation::ProgressEvent::kStarted, .id = t.id});
    observe({.kind = validation::ProgressEvent::kFinished, .id = t.id, .result = &t});
  }
  return run;
}

TEST_CASE("a session writes results.json and completes the run in the history") {
  const fs::path dir = FreshDir("ok");
  RunSession session(Options(dir / "out" / "results.json", dir / "h.sqlite"));
  RunResult run = Feed(&session);
  const FinishedRun done = session.Finish(run);
  CHECK(done.history_run == 1);
  CHECK(ReadResults(done.results).tests.size() == run.tests.size());
  const auto runs = History(dir / "h.sqlite", History::kRead).ListRuns(0);
  REQUIRE(runs.size() == 1);
  CHECK(runs[0].complete());
  CHECK(runs[0].tests == static_cast<int>(run.tests.size()));
}

TEST_CASE("an unwritable results file stops the session before the history holds a run") {
  const fs::path dir = FreshDir("unwritable");
  std::ofstream(dir / "plain") << "a file";
  CHECK_THROWS_WITH(RunSession(Options(dir / "plain" / "results.json", dir / "h.sqlite")),
                    Contains((dir / "plain").string()) && Contains("Not a directory"));
  CHECK_FALSE(fs::exists(dir / "h.sqlite"));
}

TEST_CASE("when results.json fails at the end, the finished run is still complete in the history") {
  // issue 13.4: the history kept a run marked interrupted although every test had finished
  const fs::path dir = FreshDir("late");
  const fs::path out = dir / "out";
  RunSession session(Options(out / "results.json", dir / "h.sqlite"));
  const RunResult run = Feed(&session);
  // the output folder turns into a file while the run runs
  fs::remove_all(out);
  std::ofstream(out) << "in the way";
  try {
    session.Finish(run);
    FAIL("Finish wrote into a file");
  } catch (const InputError& e) {
    CHECK_THAT(std::string(e.what()), Contains(out.string()) && Contains("recorded as run 1"));
  }
  const auto runs = History(dir / "h.sqlite", History::kRead).ListRuns(0);
  REQUIRE(runs.size() == 1);
  CHECK(runs[0].complete());
}

TEST_CASE("a session ended without Finish leaves the run interrupted with its finished tests") {
  const fs::path dir = FreshDir("killed");
  {
    RunSession session(Options(dir / "results.json", dir / "h.sqlite"));
    Feed(&session);
  }
  const auto runs = History(dir / "h.sqlite", History::kRead).ListRuns(0);
  REQUIRE(runs.size() == 1);
  CHECK_FALSE(runs[0].complete());
  CHECK(runs[0].recorded_tests == static_cast<int>(testing::MakeSampleRun().tests.size()));
  CHECK_FALSE(fs::exists(dir / "results.json"));
}

TEST_CASE("the progress line ticks between events and is cleared at the end") {
  const fs::path dir = FreshDir("progress");
  std::FILE* out = std::tmpfile();
  RunSessionOptions options = Options(dir / "results.json", "");
  options.progress = "line";
  options.progress_out = out;
  {
    RunSession session(options);
    const auto observe = session.observer();
    observe(
        {.kind = validation::ProgressEvent::kStarted, .id = "slow_test", .running = 1, .total = 3});
    std::this_thread::sleep_for(std::chrono::milliseconds(600));  // two ticks at least
    session.Finish(testing::MakeSampleRun());
  }
  std::rewind(out);
  std::string text;
  for (int c; (c = std::fgetc(out)) != EOF;) text += static_cast<char>(c);
  std::fclose(out);
  CHECK(std::count(text.begin(), text.end(), '\r') >= 3);  // first draw and the ticks
  CHECK_THAT(text, Contains("running slow_test"));
  CHECK(ProgressMode("auto", false, true) == "line");
  CHECK(ProgressMode("auto", false, false) == "plain");
  CHECK(ProgressMode("line", true, true) == "none");
}

}  // namespace
}  // namespace biofid::reports
