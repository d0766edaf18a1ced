// End-to-end: biofid run --history, report, gate against a baseline or the history, history,
// as a user (or CI) runs them; and bad input that must exit 2 with nothing half-written.
#include <sqlite3.h>

#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "core/atomic_file.h"
#include "core/source_tree.h"
#include "reports/history.h"
#include "reports/results_json.h"
#include "tests/biofid_command.h"
#include "tests/test_dir.h"

namespace biofid {
namespace {

using Catch::Matchers::Contains;
using testing::CommandRun;
using testing::RunBiofid;
namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  const auto dir = biofid::testing::FreshTestPath("biofid_report_cli_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string Q(const fs::path& p) { return "'" + p.string() + "'"; }

TEST_CASE("run records the history, report shows trends, gate compares with the history") {
  const fs::path dir = FreshDir("history");
  const fs::path db = dir / "h.sqlite";
  const CommandRun first = RunBiofid("run --quiet --history " + Q(db) + " --out " + Q(dir / "a"));
  INFO(first.output);
  REQUIRE(first.exit_code == 0);
  CHECK_THAT(first.output, Contains("recorded as run 1 in"));
  REQUIRE(RunBiofid("run --quiet --history " + Q(db) + " --out " + Q(dir / "b")).exit_code == 0);

  const CommandRun list = RunBiofid("history --db " + Q(db));
  CHECK(list.exit_code == 0);
  CHECK_THAT(list.output, Contains("2 runs shown"));
  CHECK(std::count(list.output.begin(), list.output.end(), '\n') == 4);
  CHECK_THAT(list.output, Contains("finished"));
  const CommandRun trend = RunBiofid("history --db " + Q(db) + " --test lebarbe2012_hub_4.3ms");
  CHECK(trend.exit_code == 0);
  CHECK_THAT(trend.output, Contains("lebarbe2012_hub_4.3ms: 2 runs"));

  const CommandRun report = RunBiofid("report --results " + Q(dir / "b" / "results.json") +
                                      " --history " + Q(db) + " --out " + Q(dir / "report"));
  INFO(report.output);
  REQUIRE(report.exit_code == 0);
  const std::string html = ReadFile(dir / "report" / "index.html");
  CHECK_THAT(html, Contains("data-kind=\"trend\""));
  CHECK_THAT(html, Contains("2 runs · last: 1 "));
  CHECK(fs::exists(dir / "report" / "report.md"));
  CHECK_THAT(ReadFile(dir / "report" / "junit.xml"), Contains("<testsuite name=\"biofid.thorax\""));

  // the same model twice: nothing moved, the gate passes against the previous run
  const CommandRun gate =
      RunBiofid("gate --results " + Q(dir / "b" / "results.json") + " --history " + Q(db));
  INFO(gate.output);
  CHECK(gate.exit_code == 0);
  CHECK_THAT(gate.output, Contains(" run 1 ("));
  CHECK_THAT(gate.output, Contains("gate: PASS"));
}

TEST_CASE("the gate fails a drop against a baseline file and says what moved") {
  const fs::path dir = FreshDir("drop");
  // a stiffer damper (5.5 lb*s/in) makes Kroell drop by ~0.1, still above its threshold
  REQUIRE(RunBiofid("run --quiet --only 'kroell*' --out " + Q(dir / "base")).exit_code == 0);
  REQUIRE(RunBiofid("run --quiet --only 'kroell*' --set 'thorax/damping=5.5 lb*s/in' --out " +
                    Q(dir / "now"))
              .exit_code == 0);
  const auto base = reports::ReadResults(dir / "base" / "results.json");
  const auto now = reports::ReadResults(dir / "now" / "results.json");
  REQUIRE(*base.tests[0].score > *now.tests[0].score + 0.02);  // the premise of this test

  const std::string args = "gate --results " + Q(dir / "now" / "results.json") + " --baseline " +
                           Q(dir / "base" / "results.json");
  const CommandRun fail = RunBiofid(args);
  INFO(fail.output);
  CHECK(fail.exit_code == 1);
  CHECK_THAT(fail.output, Contains("kroell1971_hub_16mph"));
  CHECK_THAT(fail.output, Contains("dropped"));
  CHECK_THAT(fail.output, Contains("gate: FAIL"));
  CHECK(RunBiofid(args + " --max-drop 0.5").exit_code == 0);
  CHECK(RunBiofid(args + " --max-drop 7").exit_code == 2);
  CHECK(RunBiofid(args + " --history " + Q(dir / "h.sqlite")).exit_code ==
        2);  // one baseline at a time
}

TEST_CASE("a baseline that lacks a test is bad input unless new tests are allowed") {
  const fs::path dir = FreshDir("lacks");
  REQUIRE(RunBiofid("run --quiet --only 'lebarbe*' --out " + Q(dir / "base")).exit_code == 0);
  REQUIRE(RunBiofid("run --quiet --only 'kroell*' --out " + Q(dir / "now")).exit_code == 0);
  const std::string args = "gate --results " + Q(dir / "now" / "results.json") + " --baseline " +
                           Q(dir / "base" / "results.json");
  const CommandRun lacks = RunBiofid(args);
  CHECK(lacks.exit_code == 2);
  CHECK_THAT(
      lacks.output,
      Contains("tests = \"kroell1971_hub_16mph\": the baseline has no result for this test"));
  const CommandRun allowed = RunBiofid(args + " --allow-new-tests");
  CHECK(allowed.exit_code == 0);
  CHECK_THAT(allowed.output, Contains("new: not in the baseline"));
}

TEST_CASE("a locked or corrupt history stops the run before anything is written") {
  const fs::path dir = FreshDir("bad_history");
  SECTION("locked by another writer") {
    const fs::path db = dir / "h.sqlite";
    REQUIRE(
        RunBiofid("run --quiet --only 'lebarbe*' --history " + Q(db) + " --out " + Q(dir / "first"))
            .exit_code == 0);
    sqlite3* other = nullptr;
    REQUIRE(sqlite3_open(db.c_str(), &other) == SQLITE_OK);
    REQUIRE(sqlite3_exec(other, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr) == SQLITE_OK);
    const CommandRun run = RunBiofid("run --quiet --history " + Q(db) + " --out " + Q(dir / "out"),
                                     {},
                                     "BIOFID_HISTORY_TIMEOUT_MS=200");
    sqlite3_exec(other, "ROLLBACK", nullptr, nullptr, nullptr);
    sqlite3_close(other);
    INFO(run.output);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.output,
               Contains(db.string() + ": the history database is locked by another process"));
    CHECK_FALSE(fs::exists(dir / "out"));
    // the history still has exactly its one finished run
    const auto runs = reports::History(db, reports::History::kRead).ListRuns(0);
    REQUIRE(runs.size() == 1);
    CHECK(runs[0].complete());
  }
  SECTION("corrupt") {
    const fs::path db = dir / "garbage.sqlite";
    std::ofstream(db) << std::string(5000, 'x');
    const CommandRun run = RunBiofid("run --quiet --history " + Q(db) + " --out " + Q(dir / "out"));
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.output, Contains("corrupt or not an SQLite file"));
    CHECK_FALSE(fs::exists(dir / "out"));
    CHECK(ReadFile(db) == std::string(5000, 'x'));  // untouched
  }
  SECTION("report and gate with a history that is not there") {
    REQUIRE(RunBiofid("run --quiet --only 'lebarbe*' --out " + Q(dir / "a")).exit_code == 0);
    const CommandRun report =
        RunBiofid("report --results " + Q(dir / "a" / "results.json") + " --history " +
                  Q(dir / "none.sqlite") + " --out " + Q(dir / "r"));
    CHECK(report.exit_code == 2);
    CHECK_THAT(report.output, Contains("no such history file"));
    CHECK_FALSE(fs::exists(dir / "r"));
    CHECK_FALSE(fs::exists(dir / "none.sqlite"));
  }
}

TEST_CASE("the gate needs a finished run in the history other than this one") {
  const fs::path dir = FreshDir("only_run");
  const fs::path db = dir / "h.sqlite";
  REQUIRE(RunBiofid("run --quiet --only 'lebarbe*' --history " + Q(db) + " --out " + Q(dir / "a"))
              .exit_code == 0);
  const CommandRun gate =
      RunBiofid("gate --results " + Q(dir / "a" / "results.json") + " --history " + Q(db));
  CHECK(gate.exit_code == 2);
  CHECK_THAT(gate.output, Contains("holds no finished run of the model 'biofid' to compare with"));
  CHECK(RunBiofid("gate --results " + Q(dir / "a" / "results.json") + " --history " + Q(db) +
                  " --baseline-run 1")
            .exit_code == 0);
}

TEST_CASE("history --record imports a results file, a truncated one changes nothing") {
  const fs::path dir = FreshDir("record");
  const fs::path db = dir / "h.sqlite";
  REQUIRE(RunBiofid("run --quiet --only 'lebarbe*' --out " + Q(dir / "a")).exit_code == 0);
  const CommandRun record =
      RunBiofid("history --db " + Q(db) + " --record " + Q(dir / "a" / "results.json"));
  CHECK(record.exit_code == 0);
  CHECK_THAT(record.output, Contains("as run 1"));
  // again: the same run, replaced, not doubled
  REQUIRE(
      RunBiofid("history --db " + Q(db) + " --record " + Q(dir / "a" / "results.json")).exit_code ==
      0);
  CHECK(reports::History(db, reports::History::kRead).ListRuns(0).size() == 1);

  const std::string text = ReadFile(dir / "a" / "results.json");
  WriteFileAtomically(dir / "cut.json", text.substr(0, text.size() / 3));
  const fs::path other = dir / "other.sqlite";
  const CommandRun cut = RunBiofid("history --db " + Q(other) + " --record " + Q(dir / "cut.json"));
  CHECK(cut.exit_code == 2);
  CHECK_THAT(cut.output, Contains("truncated or malformed"));
  CHECK_FALSE(fs::exists(other));
}

TEST_CASE("progress: plain lines when not a terminal, a rewritten line when asked for") {
  const fs::path dir = FreshDir("progress");
  const std::string only = "run --only '*hub_16mph' --threads 1 ";
  const CommandRun plain = RunBiofid(only + "--out " + Q(dir / "a"));
  CHECK(plain.exit_code == 0);
  CHECK_THAT(plain.output, Contains("[1/1] kroell1971_hub_16mph: passed"));
  CHECK(plain.output.find('\r') == std::string::npos);
  const CommandRun line = RunBiofid(only + "--progress line --out " + Q(dir / "b"));
  CHECK(line.exit_code == 0);
  CHECK_THAT(line.output, Contains("\r\x1b[K[1/1] 1 done · 0 running · 0 failed"));
  const CommandRun quiet = RunBiofid(only + "--quiet --out " + Q(dir / "c"));
  CHECK(quiet.output.find("[1/1]") == std::string::npos);
  CHECK(RunBiofid("run --progress sometimes --out " + Q(dir / "d")).exit_code == 2);
  CHECK(RunBiofid("history --help").exit_code == 0);
}

}  // namespace
}  // namespace biofid
