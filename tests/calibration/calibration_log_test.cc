// What biofid calibrate keeps besides the parameter set: the log (nothing before the fit is under
// way), the checkpoint (a usable parameter set at the best point so far), the file names, and
// the Ctrl-C request.
#include <signal.h>

#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "calibration/calibration_log.h"
#include "calibration/checkpoint.h"
#include "calibration/interrupt.h"
#include "core/atomic_file.h"
#include "core/diagnostics.h"
#include "tests/calibration/fixture.h"
#include "tests/test_dir.h"

namespace biofid::calibration {
namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

fs::path FreshDir(const std::string& name) {
  const auto dir = biofid::testing::FreshTestPath("biofid_calibration_log_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

const validation::Catalog& Catalog() {
  static const validation::Catalog c = testing::LoadRealCatalog();
  return c;
}

const Problem& FrontalHub() {
  static const Problem p =
      LoadProblem(SourceDir() / "calibration/problems/thorax_frontal_hub.yaml", Catalog());
  return p;
}

FitProgress ProgressAt(const std::vector<double>& x, int iteration) {
  return {.iteration = iteration,
          .evaluations = static_cast<double>(iteration),
          .cost = 2.0,
          .best_cost = 1.0,
          .best_x = x,
          .elapsed = 0.1 * iteration};
}

TEST_CASE("the log is written only once the fit is under way") {
  const fs::path dir = FreshDir("log");
  CalibrationLog log(dir / "out.log", std::chrono::hours(1));
  log.Begin(FrontalHub(), "abc123");
  log.Add("something before the start point was evaluated");
  log.Flush();
  CHECK_FALSE(fs::exists(dir / "out.log"));  // bad input found now leaves nothing
  log.Record(ProgressAt(FrontalHub().InitialX(), 0));
  CHECK(log.started());
  const std::string first = ReadFile(dir / "out.log");
  CHECK_THAT(first, Contains("thorax_frontal_hub.yaml at commit abc123"));
  CHECK_THAT(first, Contains("iteration cost best_cost"));
  log.Record(ProgressAt(FrontalHub().InitialX(), 1));
  CHECK(ReadFile(dir / "out.log") == first);  // within the interval: kept in memory
  log.Flush();
  CHECK_THAT(ReadFile(dir / "out.log"), Contains("\n1 2 1 1.0 0.100 "));
}

TEST_CASE("the calibration's files: named after OUT, each writable, no two the same") {
  const fs::path dir = FreshDir("files");
  const CalibrationFiles f = MakeCalibrationFiles(dir / "am50-thorax.yaml");
  CHECK(f.log == dir / "am50-thorax.log");
  CHECK(f.report == dir / "am50-thorax.fit.json");
  CHECK(f.checkpoint == dir / "am50-thorax.checkpoint.yaml");
  CheckWritable(f);
  CHECK(fs::is_empty(dir));
  CHECK_THROWS_WITH(CheckWritable(MakeCalibrationFiles(dir / "a.yaml", dir / "a.yaml")),
                    Contains("--log") && Contains("is also the --out file"));
  std::ofstream(dir / "plain") << "x";
  CHECK_THROWS_WITH(CheckWritable(MakeCalibrationFiles(dir / "a.yaml", {}, dir / "plain" / "r")),
                    Contains("Not a directory"));
}

TEST_CASE(
    "a checkpoint is a parameter set at the best point so far, written at most once an "
    "interval") {
  const fs::path dir = FreshDir("checkpoint");
  const Problem& problem = FrontalHub();
  std::vector<double> x = problem.InitialX();
  x[1] *= 1.25;
  Checkpoint checkpoint(dir / "out.checkpoint.yaml", problem, "abc123", std::chrono::hours(1));
  checkpoint.Update(ProgressAt(x, 3));
  REQUIRE(checkpoint.written());
  const std::string text = ReadFile(checkpoint.path());
  CHECK_THAT(text, Contains("CHECKPOINT") && Contains("iteration 3"));
  // as `biofid run --params` reads it: the free parameters at x, the rest as they started
  const auto& table = problem.body_model->parameters;
  const solver::ParameterSet set = solver::LoadParameterSet(checkpoint.path(), table);
  std::vector<double> p = problem.start;
  solver::ApplyParameterSet(table, set, checkpoint.path().string(), &p);
  const std::vector<double> expected = problem.FullParametersAt(x);
  for (size_t i = 0; i < p.size(); ++i) CHECK(p[i] == Approx(expected[i]).epsilon(1e-11));
  // a better point within the interval waits for the next one
  x[0] *= 1.1;
  checkpoint.Update(ProgressAt(x, 4));
  CHECK(ReadFile(checkpoint.path()) == text);
  Checkpoint eager(dir / "eager.yaml", problem, "abc123", std::chrono::milliseconds(0));
  eager.Update(ProgressAt(problem.InitialX(), 1));
  const std::string before = ReadFile(eager.path());
  eager.Update(ProgressAt(x, 2));
  CHECK(ReadFile(eager.path()) != before);
  checkpoint.Remove();
  CHECK_FALSE(fs::exists(checkpoint.path()));
}

extern "C" void CountSignal(int) {}

TEST_CASE("Ctrl-C is a request to stop, the previous handler is back afterwards") {
  struct sigaction mine {};
  mine.sa_handler = CountSignal;
  sigemptyset(&mine.sa_mask);
  struct sigaction saved {};
  sigaction(SIGINT, &mine, &saved);
  {
    const InterruptRequest interrupt;
    CHECK_FALSE(interrupt.requested());
    raise(SIGINT);  // the process goes on
    CHECK(interrupt.requested());
    CHECK(interrupt.flag()->load());
  }
  struct sigaction now {};
  sigaction(SIGINT, nullptr, &now);
  CHECK(now.sa_handler == CountSignal);
  {
    const InterruptRequest again;  // a fresh request starts unset
    CHECK_FALSE(again.requested());
  }
  sigaction(SIGINT, &saved, nullptr);
}

}  // namespace
}  // namespace biofid::calibration
