// Bad input to score, simulate and history, each first reproduced as reported (issue 13 items 1
// and 5): exit 2 with a message naming the file, line or option and the rule, nothing written —
// never a crash, a misleading message, a value silently ignored, or a numerical failure.
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <catch2/catch.hpp>

#include "core/atomic_file.h"
#include "core/source_tree.h"
#include "tests/biofid_command.h"
#include "tests/test_dir.h"

namespace biofid {
namespace {

using Catch::Matchers::Contains;
using testing::CommandRun;
using testing::RunBiofid;
namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  const auto dir = biofid::testing::FreshTestPath("biofid_hardening_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string Q(const fs::path& p) { return "'" + p.string() + "'"; }

const char* kModel = "solver/models/examples/sled_occupant.yaml";

TEST_CASE("score: a data row wider than the header is bad input at its line") {
  // issue 13.1: the header's cells were indexed up to the widest data row (SIGSEGV)
  const fs::path dir = FreshDir("score_wide");
  WriteFileAtomically(dir / "ref.csv", "time,value\n0,1\n1,2,7\n2,3\n");
  std::string cand = "time,value\n", trailing = cand;
  for (int i = 0; i < 20; ++i) {
    cand += fmt::format("{},{}\n", i, i * i);
    trailing += fmt::format("{},{},\n", i, i * i + 1);
  }
  WriteFileAtomically(dir / "cand.csv", cand);
  for (const auto& [first, second] : {std::pair{"ref.csv", "cand.csv"}, {"cand.csv", "ref.csv"}}) {
    const CommandRun r = RunBiofid("score " + Q(dir / first) + " " + Q(dir / second));
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Contains("ref.csv:3:3") && Contains("header names 2 columns"));
  }
  // a trailing separator is no value
  WriteFileAtomically(dir / "trailing.csv", trailing);
  CHECK(RunBiofid("score " + Q(dir / "trailing.csv") + " " + Q(dir / "cand.csv")).exit_code == 0);
  WriteFileAtomically(dir / "one.csv", "time,value\n0,1\n");
  const CommandRun one = RunBiofid("score " + Q(dir / "one.csv") + " " + Q(dir / "cand.csv"));
  CHECK(one.exit_code == 2);
  CHECK_THAT(one.output, Contains("at least 2"));
}

TEST_CASE("simulate: a bad time grid is bad input, nothing written") {
  // issue 13.5: --step -1 and --duration nan were ignored, a step that does not divide the
  // output interval was reported as a numerical failure (exit 1, files written)
  const fs::path dir = FreshDir("simulate_grid");
  const fs::path out = dir / "out";
  const std::pair<const char*, const char*> cases[] = {
      {"--step -1", "--step = \"-1\": must be > 0 s"},
      {"--step 0", "--step = \"0\": must be > 0 s"},
      {"--duration nan", "--duration = \"nan\""},
      {"--duration inf", "--duration = \"inf\""},
      {"--step '3 apples'", "--step = \"3 apples\""},
      {"--step 3e-5 --output-interval 1e-4", "--step = \"3e-05 s\": does not divide"},
      {"--step 1e-4 --output-interval 1e-5", "--output-interval = \"1e-05 s\": is shorter than"},
      {"--output-interval 1 --duration 0.01", "is longer than the duration"},
      {"--step 1e-14", "more than the budget"},
      {"--precision 0", "--precision"},
      {"--precision 40", "--precision"},
  };
  for (const auto& [args, message] : cases) {
    const CommandRun r =
        RunBiofid(std::string("simulate ") + kModel + " " + args + " --out " + Q(out));
    INFO(args << ": " << r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Contains(message));
    CHECK_FALSE(fs::exists(out));
  }
  // times with their units, and a grid that fits
  const CommandRun ok = RunBiofid(std::string("simulate ") + kModel +
                                  " --duration 0.001 --step '10 us' --output-interval '0.1 ms' "
                                  "--out " +
                                  Q(out));
  INFO(ok.output);
  CHECK(ok.exit_code == 0);
}

TEST_CASE("simulate: full precision, energies in J, an unknown --set names a command that exists") {
  const fs::path dir = FreshDir("simulate_output");
  const CommandRun r =
      RunBiofid(std::string("simulate ") + kModel + " --duration 0.001 --out " + Q(dir / "a"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const std::string csv = ReadFile(dir / "a" / "channels.csv");
  // 17 significant digits: some value has more than the old 10
  bool long_number = false;
  for (size_t i = 0, j; i < csv.size(); i = j + 1) {
    j = csv.find_first_of(",\n", i);
    if (j == std::string::npos) break;
    const std::string cell = csv.substr(i, j - i);
    if (cell.find_first_not_of("0123456789.-e") == std::string::npos && cell.size() > 14)
      long_number = true;
  }
  CHECK(long_number);
  if (csv.find("energy_error") != std::string::npos) CHECK_THAT(csv, Contains("energy_error [J]"));
  CHECK_THAT(ReadFile(dir / "a" / "summary.json"), !Contains("kg*m^2/s^2"));
  const CommandRun few = RunBiofid(std::string("simulate ") + kModel +
                                   " --duration 0.001 --precision 4 --out " + Q(dir / "b"));
  REQUIRE(few.exit_code == 0);
  CHECK(ReadFile(dir / "b" / "channels.csv").size() < csv.size());

  const CommandRun unknown = RunBiofid(std::string("simulate ") + kModel +
                                       " --set nothing/like/this=1kg --out " + Q(dir / "c"));
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.output,
             Contains(std::string("biofid simulate ") + kModel + " --list-parameters"));
  CHECK(RunBiofid(std::string("simulate ") + kModel + " --list-parameters").exit_code == 0);
  CHECK_FALSE(fs::exists(dir / "c"));
}

TEST_CASE("history: a negative limit is bad input") {
  const fs::path dir = FreshDir("history_limit");
  const CommandRun r = RunBiofid("history --db " + Q(dir / "h.sqlite") + " --limit -1");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Contains("--limit"));
  CHECK_FALSE(fs::exists(dir / "h.sqlite"));
}

}  // namespace
}  // namespace biofid
