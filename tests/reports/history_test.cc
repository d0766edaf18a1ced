// The run history: created on first use, read back whole, never half-written — also when the
// writer is killed mid-run — and clear about locked, corrupt and foreign files.
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include <catch2/catch.hpp>

#include "core/diagnostics.h"
#include "reports/history.h"
#include "reports/history_recorder.h"
#include "tests/reports/sample_run.h"
#include "tests/test_dir.h"

namespace biofid::reports {
namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

fs::path FreshFile(const std::string& name) {
  const fs::path dir = biofid::testing::FreshTestPath("biofid_history_test");
  fs::create_directories(dir);
  const fs::path p = dir / name;
  fs::remove(p);
  fs::remove(p.string() + "-journal");
  return p;
}

RunResult Run(const std::string& uid, double shift) {
  RunResult run = testing::MakeSampleRun();
  run.run_id = uid;
  for (auto& t : run.tests) {
    if (t.score) t.score = *t.score + shift;
  }
  return run;
}

// A raw connection, as another process (or sqlite3) would hold it.
struct RawConnection {
  sqlite3* db = nullptr;
  explicit RawConnection(const fs::path& p) { REQUIRE(sqlite3_open(p.c_str(), &db) == SQLITE_OK); }
  ~RawConnection() { sqlite3_close(db); }
  int Exec(const std::string& sql) {
    return sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr);
  }
};

std::string InputErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST_CASE("the history is created on first use and reads back what was recorded") {
  const fs::path path = FreshFile("roundtrip.sqlite");
  {
    History h(path, History::kWrite);
    CHECK(h.RecordRun(Run("a", 0.0)) == 1);
    CHECK(h.RecordRun(Run("b", 0.01)) == 2);
  }
  const History h(path, History::kRead);
  const auto runs = h.ListRuns(0);
  REQUIRE(runs.size() == 2);
  CHECK(runs[0].uid == "b");  // newest first
  CHECK(runs[0].complete());
  CHECK(runs[0].tests == 6);
  CHECK(runs[0].recorded_tests == 6);
  CHECK(runs[0].passed == 3);
  CHECK(runs[0].failed == 1);
  CHECK(runs[0].not_rated == 1);
  CHECK(runs[0].errored == 1);
  CHECK(runs[0].commit == "0123456789abcdef0123456789abcdef01234567");
  CHECK(runs[0].parameter_hash == "8f674b549e150256");
  CHECK(runs[0].rating_hash == RatingHash(Run("b", 0.01)));
  REQUIRE(runs[0].score.has_value());
  CHECK(*runs[0].score == Approx(*OverallScore(Run("b", 0.01))));

  const Trends trends = h.LoadTrends(10, "");
  const auto& trend = trends.at("sample_time_band_000");
  REQUIRE(trend.size() == 2);
  CHECK(trend[0].run == 1);
  CHECK(*trend[0].score == Approx(0.86));
  CHECK(*trend[1].score == Approx(0.87));
  CHECK_FALSE(trends.at("sample_errored_000")[0].score.has_value());
  CHECK(trends.at("sample_errored_000")[0].status == "errored");
  CHECK(h.LoadTrends(1, "").at("sample_time_band_000").size() == 1);

  const RunResult back = h.LoadRun(1);
  CHECK(back.run_id == "a");
  REQUIRE(back.tests.size() == 6);
  const auto& t = back.tests[0];
  CHECK(t.id == "sample_time_band_000");
  CHECK(t.status == validation::CaseStatus::kPassed);
  REQUIRE(t.ratings.size() == 1);
  REQUIRE(t.ratings[0].result.has_value());
  CHECK(t.ratings[0].result->score == Approx(0.86));
  REQUIRE(t.ratings[0].result->subscores.size() == 6);
  CHECK(t.ratings[0].result->subscores[1].name == "EP");  // order kept
  CHECK(back.tests[2].gate.enabled == false);
  CHECK(back.tests[4].error == Run("a", 0).tests[4].error);
  CHECK_FALSE(back.tests[3].ratings[0].result.has_value());
  CHECK(back.tests[3].ratings[0].not_rated == "no corridor data");
}

TEST_CASE("recording a run again replaces it instead of adding a second copy") {
  const fs::path path = FreshFile("replace.sqlite");
  History h(path, History::kWrite);
  h.RecordRun(Run("same", 0.0));
  h.RecordRun(Run("same", 0.05));
  const auto runs = h.ListRuns(0);
  REQUIRE(runs.size() == 1);
  CHECK(runs[0].recorded_tests == 6);
  CHECK(*h.LoadTrends(5, "").at("sample_time_band_000").back().score == Approx(0.91));
}

TEST_CASE("a run recorded test by test shows as interrupted until it is finished") {
  const fs::path path = FreshFile("stepwise.sqlite");
  History h(path, History::kWrite);
  h.RecordRun(Run("earlier", 0.0));
  const RunResult run = Run("now", 0.02);
  const int64_t id = h.BeginRun(run);
  h.RecordTests(id, {&run.tests[0], &run.tests[1]});
  {
    const auto runs = h.ListRuns(0);
    CHECK_FALSE(runs[0].complete());
    CHECK(runs[0].recorded_tests == 2);
    // trends and baselines use finished runs only
    CHECK(h.LoadTrends(10, "").at("sample_time_band_000").size() == 1);
    CHECK(h.LatestFinishedRun("", "") == 1);
  }
  h.FinishRun(id, run);
  const auto runs = h.ListRuns(0);
  CHECK(runs[0].complete());
  CHECK(runs[0].recorded_tests == 6);
  CHECK(h.LatestFinishedRun("", "") == id);
  CHECK(h.LatestFinishedRun("now", "") == 1);
  CHECK(h.LoadTrends(10, "").at("sample_time_band_000").size() == 2);
}

TEST_CASE("the recorder writes tests from other threads and finishes the run") {
  const fs::path path = FreshFile("recorder.sqlite");
  History h(path, History::kWrite);
  const RunResult run = Run("threads", 0.0);
  HistoryRecorder recorder(&h, run);
  std::vector<std::thread> workers;
  for (const auto& t : run.tests) workers.emplace_back([&recorder, &t] { recorder.Add(t); });
  for (auto& w : workers) w.join();
  recorder.Finish(run);
  const auto runs = h.ListRuns(0);
  REQUIRE(runs.size() == 1);
  CHECK(runs[0].complete());
  CHECK(runs[0].recorded_tests == 6);
}

TEST_CASE("a writer killed at any moment leaves a readable history without half-written runs") {
  const fs::path path = FreshFile("killed.sqlite");
  { History h(path, History::kWrite); }
  std::mt19937 random(12345);
  size_t ratings_per_run = 0;
  for (const auto& t : testing::MakeSampleRun({.copies = 10, .samples = 10}).tests)
    ratings_per_run += t.ratings.size();
  int interrupted_seen = 0, finished_seen = 0;
  for (int round = 0; round < 5; ++round) {
    const pid_t child = fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      // the writer: runs of 60 tests, one after another, until killed
      try {
        History h(path, History::kWrite, {.busy_timeout_ms = 10000});
        RunResult run = testing::MakeSampleRun({.copies = 10, .samples = 10});
        for (int n = 0;; ++n) {
          run.run_id = fmt::format("round{}-run{}", round, n);
          HistoryRecorder recorder(&h, run);
          for (const auto& t : run.tests) {
            recorder.Add(t);
            std::this_thread::sleep_for(std::chrono::microseconds(300));
          }
          recorder.Finish(run);
        }
      } catch (...) {
        _exit(3);
      }
    }
    std::this_thread::sleep_for(
        std::chrono::milliseconds(std::uniform_int_distribution<int>(40, 400)(random)));
    REQUIRE(kill(child, SIGKILL) == 0);
    int status = 0;
    REQUIRE(waitpid(child, &status, 0) == child);
    REQUIRE(WIFSIGNALED(status));  // it was still writing, not failed by itself

    History h(path, History::kWrite);  // opening for writing runs SQLite's quick_check
    RawConnection raw(path);
    for (const auto& r : h.ListRuns(0)) {
      if (r.uid.rfind("round", 0) != 0) continue;  // the parent's own runs after each kill
      if (r.complete()) {
        ++finished_seen;
        CHECK(r.recorded_tests == 60);
        CHECK(r.tests == 60);
        // every test's ratings are there with it
        sqlite3_stmt* s = nullptr;
        sqlite3_prepare_v2(
            raw.db, "SELECT COUNT(*) FROM rating_results WHERE run_id = ?", -1, &s, nullptr);
        sqlite3_bind_int64(s, 1, r.id);
        REQUIRE(sqlite3_step(s) == SQLITE_ROW);
        CHECK(static_cast<size_t>(sqlite3_column_int(s, 0)) == ratings_per_run);
        sqlite3_finalize(s);
      } else {
        ++interrupted_seen;
        CHECK(r.recorded_tests <= 60);
      }
    }
    h.RecordRun(Run(fmt::format("after-kill-{}", round), 0.0));  // and it takes new runs
  }
  CHECK(finished_seen > 0);
  CHECK(interrupted_seen > 0);
}

TEST_CASE("a locked history is bad input naming the file, after the busy timeout") {
  const fs::path path = FreshFile("locked.sqlite");
  { History h(path, History::kWrite); }
  RawConnection other(path);
  SECTION("another writer holds the write lock: beginning a run fails") {
    REQUIRE(other.Exec("BEGIN IMMEDIATE") == SQLITE_OK);
    History h(path, History::kWrite, {.busy_timeout_ms = 100});
    const std::string message = InputErrorOf([&] { h.BeginRun(Run("x", 0)); });
    CHECK_THAT(message, Contains(path.string()));
    CHECK_THAT(message, Contains("locked by another process (waited 100 ms"));
    other.Exec("ROLLBACK");
    CHECK(h.BeginRun(Run("x", 0)) == 1);  // free again
  }
  SECTION("another process holds an exclusive lock: even opening to read fails") {
    REQUIRE(other.Exec("BEGIN EXCLUSIVE") == SQLITE_OK);
    const std::string message =
        InputErrorOf([&] { History(path, History::kRead, {.busy_timeout_ms = 100}); });
    CHECK_THAT(message, Contains("locked by another process"));
    other.Exec("ROLLBACK");
  }
}

TEST_CASE("corrupt, foreign and other-version files are refused with the reason") {
  SECTION("not an SQLite file") {
    const fs::path path = FreshFile("garbage.sqlite");
    std::ofstream(path)
        << "this is not a database, it is a text file that happens to be long enough\n";
    const std::string message = InputErrorOf([&] { History(path, History::kWrite); });
    CHECK_THAT(message, Contains("corrupt or not an SQLite file"));
    CHECK_THAT(message, Contains(path.string()));
  }
  SECTION("a truncated history") {
    const fs::path path = FreshFile("truncated.sqlite");
    {
      History h(path, History::kWrite);
      for (int i = 0; i < 20; ++i) h.RecordRun(Run(fmt::format("r{}", i), 0.0));
    }
    const auto size = fs::file_size(path);
    REQUIRE(size > 8192);
    fs::resize_file(path, size / 2);
    const std::string message = InputErrorOf([&] {
      History h(path, History::kWrite);
      h.ListRuns(0);
    });
    CHECK_THAT(message, Contains("corrupt"));
  }
  SECTION("an SQLite database of something else") {
    const fs::path path = FreshFile("foreign.sqlite");
    { RawConnection(path).Exec("CREATE TABLE songs(title TEXT)"); }
    CHECK_THAT(InputErrorOf([&] { History(path, History::kWrite); }),
               Contains("not a biofid history"));
  }
  SECTION("a history of another schema version") {
    const fs::path path = FreshFile("v99.sqlite");
    { History h(path, History::kWrite); }
    { RawConnection(path).Exec("UPDATE meta SET value = '99' WHERE key = 'schema_version'"); }
    const std::string message = InputErrorOf([&] { History(path, History::kRead); });
    CHECK_THAT(message, Contains("meta.schema_version = \"99\""));
    CHECK_THAT(message, Contains("reads history schema versions 1 and 2"));
  }
  SECTION("reading a history that does not exist creates nothing") {
    const fs::path path = FreshFile("missing.sqlite");
    CHECK_THAT(InputErrorOf([&] { History(path, History::kRead); }),
               Contains("no such history file"));
    CHECK_FALSE(fs::exists(path));
  }
  SECTION("a run number that is not there") {
    const fs::path path = FreshFile("norun.sqlite");
    History h(path, History::kWrite);
    CHECK_THAT(InputErrorOf([&] { h.LoadRun(7); }),
               Contains("run = \"7\": no run with this number"));
  }
}

}  // namespace
}  // namespace biofid::reports
