// biofid calibrate as a user runs it: bad input is exit 2 with file:line, a fit writes the
// parameter set, log and report, the same problem gives the same file, Ctrl-C writes the best
// point so far.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <catch2/catch.hpp>

#include "core/atomic_file.h"
#include "core/source_tree.h"
#include "solver/body_model.h"
#include "tests/biofid_command.h"

namespace biofid {
namespace {

using Catch::Matchers::Contains;
using testing::CommandRun;
using testing::RunBiofid;
namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("biofid_calibrate_cli_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST_CASE("biofid calibrate: bad input is exit 2 with file:line and nothing is written") {
  const fs::path dir = FreshDir("bad");
  std::ofstream(dir / "bad.yaml") << "name: bad\nparameters:\n  - {path: thorax/stifness}\ntests:\n"
                                     "  - {test: lebarbe2012_hub_4.3ms}\nmystery: 1\n";
  const CommandRun r = RunBiofid("calibrate " + (dir / "bad.yaml").string() + " --out " +
                                 (dir / "out.yaml").string());
  INFO(r.output);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Contains("bad.yaml:6:1: mystery: unknown key"));
  const CommandRun r2 = [&] {
    std::ofstream(dir / "bad.yaml")
        << "name: bad\nparameters:\n  - {path: thorax/stifness}\ntests:\n"
           "  - {test: lebarbe2012_hub_4.3ms}\n";
    return RunBiofid("calibrate " + (dir / "bad.yaml").string() + " --out " +
                     (dir / "out.yaml").string());
  }();
  CHECK(r2.exit_code == 2);
  CHECK_THAT(r2.output, Contains("bad.yaml:3:") && Contains("did you mean 'thorax/stiffness'"));
  CHECK_FALSE(fs::exists(dir / "out.yaml"));
}

TEST_CASE(
    "biofid calibrate writes the set, its log and report; the same problem gives the same set") {
  const fs::path dir = FreshDir("fit");
  const std::string args = "calibrate calibration/problems/thorax_frontal_hub.yaml --quiet --out ";
  const CommandRun a = RunBiofid(args + (dir / "a.yaml").string());
  INFO(a.output);
  REQUIRE(a.exit_code == 0);
  CHECK_THAT(
      a.output,
      Contains("lebarbe2012_hub_6.7ms") && Contains("held out") && Contains("thorax/spine_mass"));
  CHECK(fs::exists(dir / "a.log"));
  CHECK(fs::exists(dir / "a.fit.json"));
  CHECK_THAT(ReadFile(dir / "a.fit.json"), Contains("\"converged\": true"));
  const solver::BodyModel am50 = solver::LoadBodyModel(SourceDir() / "solver/models/am50.yaml");
  const solver::ParameterSet set = solver::LoadParameterSet(dir / "a.yaml", am50.parameters);
  CHECK(set.values.size() == 4);
  const CommandRun b = RunBiofid(args + (dir / "b.yaml").string());
  REQUIRE(b.exit_code == 0);
  CHECK(ReadFile(dir / "a.yaml") == ReadFile(dir / "b.yaml"));
}

TEST_CASE("biofid calibrate: Ctrl-C writes the best point so far and exits 1") {
  const fs::path dir = FreshDir("interrupt");
  // a global search with a budget far beyond the test's patience
  std::string text = ReadFile(SourceDir() / "calibration/problems/thorax_frontal_hub.yaml");
  text = text.substr(0, text.find("optimizer:")) +
         "optimizer: {backend: nlopt, nlopt: {algorithm: crs2, max_evaluations: 100000000}}\nseed: "
         "5\n";
  WriteFileAtomically(dir / "long.yaml", text);
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    if (chdir(SourceDir().c_str()) != 0) _exit(99);
    const std::string out = (dir / "out.yaml").string(), problem = (dir / "long.yaml").string();
    freopen((dir / "stdout.txt").c_str(), "w", stdout);
    freopen((dir / "stderr.txt").c_str(), "w", stderr);
    execl(BIOFID_EXE,
          BIOFID_EXE,
          "calibrate",
          problem.c_str(),
          "--out",
          out.c_str(),
          static_cast<char*>(nullptr));
    _exit(98);
  }
  // wait until the fit is under way (the log appears after the first second)
  const auto start = std::chrono::steady_clock::now();
  while (!fs::exists(dir / "out.log") &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(60)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(child, SIGINT);
  int status = 0;
  bool ended = false;
  for (int i = 0; i < 600 && !ended; ++i) {
    ended = waitpid(child, &status, WNOHANG) == child;
    if (!ended) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (!ended) {
    kill(child, SIGKILL);
    waitpid(child, &status, 0);
    FAIL("biofid calibrate did not stop within 30 s of SIGINT");
  }
  INFO(ReadFile(dir / "stderr.txt"));
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
  REQUIRE(fs::exists(dir / "out.yaml"));
  CHECK_THAT(ReadFile(dir / "out.yaml"), Contains("INTERRUPTED: best point so far"));
  CHECK_THAT(ReadFile(dir / "stderr.txt"), Contains("interrupted"));
}

}  // namespace
}  // namespace biofid
