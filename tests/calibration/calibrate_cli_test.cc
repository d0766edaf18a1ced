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
#include "tests/test_dir.h"

namespace biofid {
namespace {

using Catch::Matchers::Contains;
using testing::CommandRun;
using testing::RunBiofid;
namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  const auto dir = biofid::testing::FreshTestPath("biofid_calibrate_cli_" + name);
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
    "biofid calibrate writes the set, its log and report, the same problem gives the same set") {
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
  CHECK_FALSE(fs::exists(dir / "a.checkpoint.yaml"));  // the set holds the best point now
  CHECK_THAT(ReadFile(dir / "a.fit.json"), Contains("\"converged\": true"));
  const solver::BodyModel am50 = solver::LoadBodyModel(SourceDir() / "solver/models/am50.yaml");
  const solver::ParameterSet set = solver::LoadParameterSet(dir / "a.yaml", am50.parameters);
  CHECK(set.values.size() == 4);
  const CommandRun b = RunBiofid(args + (dir / "b.yaml").string());
  REQUIRE(b.exit_code == 0);
  CHECK(ReadFile(dir / "a.yaml") == ReadFile(dir / "b.yaml"));
}

// Starts `biofid calibrate` on a global search with a budget far beyond any test's patience,
// writing dir/out.yaml; stdout and stderr go to dir/stdout.txt and dir/stderr.txt.
pid_t StartLongCalibration(const fs::path& dir) {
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
  return child;
}

// Waits up to a minute for `file` to appear.
void WaitFor(const fs::path& file) {
  const auto start = std::chrono::steady_clock::now();
  while (!fs::exists(file) && std::chrono::steady_clock::now() - start < std::chrono::seconds(60)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

TEST_CASE("biofid calibrate: Ctrl-C writes the best point so far and exits 1") {
  const fs::path dir = FreshDir("interrupt");
  const pid_t child = StartLongCalibration(dir);
  WaitFor(dir / "out.log");  // the fit is under way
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

TEST_CASE("biofid calibrate: killed outright, it leaves a usable checkpoint parameter set") {
  // issue 13.8: only a scaled vector in the log survived a kill -9
  const fs::path dir = FreshDir("kill");
  const pid_t child = StartLongCalibration(dir);
  WaitFor(dir / "out.checkpoint.yaml");
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  REQUIRE(fs::exists(dir / "out.checkpoint.yaml"));
  CHECK_FALSE(fs::exists(dir / "out.yaml"));
  const solver::BodyModel am50 = solver::LoadBodyModel(SourceDir() / "solver/models/am50.yaml");
  const solver::ParameterSet set =
      solver::LoadParameterSet(dir / "out.checkpoint.yaml", am50.parameters);
  CHECK(set.values.size() == 4);
  CHECK_THAT(set.origin, Contains("CHECKPOINT"));
  // `biofid run` takes it as it is
  const CommandRun run =
      RunBiofid("run --quiet --only 'lebarbe2012_hub_4.3ms' --params " +
                (dir / "out.checkpoint.yaml").string() + " --out " + (dir / "run").string());
  INFO(run.output);
  CHECK(run.exit_code == 0);
}

TEST_CASE(
    "biofid calibrate: an output it cannot write is bad input before the fit, nothing "
    "written") {
  // the fit ran to its end, then the report could not be written: exit 3, with the set and the
  // log left behind
  const fs::path dir = FreshDir("unwritable");
  std::ofstream(dir / "plain") << "a file";
  const CommandRun r =
      RunBiofid("calibrate calibration/problems/thorax_frontal_hub.yaml --quiet --out " +
                (dir / "out.yaml").string() + " --report " + (dir / "plain" / "fit.json").string());
  INFO(r.output);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Contains((dir / "plain").string()) && Contains("Not a directory"));
  CHECK_FALSE(fs::exists(dir / "out.yaml"));
  CHECK_FALSE(fs::exists(dir / "out.log"));
  CHECK_FALSE(fs::exists(dir / "out.checkpoint.yaml"));
}

}  // namespace
}  // namespace biofid
