// Calibrate end to end in the library: before/after scores from the runner, the written
// parameter set reproduces the fit, an interrupted fit keeps its best point, failed points are
// rejected without a crash, and the shipped default is what its problem file produces.
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <ceres/jet.h>
#include <catch2/catch.hpp>

#include "calibration/calibrate.h"
#include "calibration/ceres_fit.h"
#include "calibration/nlopt_fit.h"
#include "calibration/parameter_set_writer.h"
#include "core/atomic_file.h"
#include "solver/scalar_math.h"
#include "tests/calibration/fixture.h"
#include "tests/test_dir.h"
#include "validation/runner/runner.h"

namespace biofid::calibration {
namespace {

using Catch::Matchers::Contains;
namespace fs = std::filesystem;

const validation::Catalog& Catalog() {
  static const validation::Catalog c = testing::LoadRealCatalog();
  return c;
}

Problem FrontalHub() {
  return LoadProblem(SourceDir() / "calibration/problems/thorax_frontal_hub.yaml", Catalog());
}

TEST_CASE("the before/after table is what the runner scores, and the written set reproduces it") {
  const Problem problem = FrontalHub();
  const CalibrationResult r = Calibrate(problem, Catalog());
  REQUIRE(r.fit.usable);
  REQUIRE(r.scores.size() == 3);
  CHECK_FALSE(r.scores[0].held_out);
  CHECK(r.scores[2].held_out);
  CHECK(r.scores[2].id == "kroell1971_hub_16mph");
  const validation::Runner runner(Catalog());
  for (const ScoreRow& row : r.scores) {
    const auto& test = testing::FindTest(const_cast<validation::Catalog*>(&Catalog()), row.id);
    const auto before = runner.RunCase(test, problem.FullParametersAt(problem.InitialX()));
    const auto after = runner.RunCase(test, r.parameters);
    REQUIRE(row.before);
    REQUIRE(row.after);
    CHECK(*row.before == *before.score);
    CHECK(*row.after == *after.score);
  }
  // the parameter set file: loadable as `biofid run --params` loads it, same values, same scores
  const fs::path file = biofid::testing::FreshTestPath("biofid_calibrated_set.yaml");
  WriteFileAtomically(file, CalibratedParameterSetText(r));
  const auto& table = problem.body_model->parameters;
  const solver::ParameterSet set = solver::LoadParameterSet(file, table);
  CHECK(set.name == "thorax_frontal_hub");
  CHECK_THAT(set.origin,
             Contains("thorax_frontal_hub.yaml") && Contains(r.commit) &&
                 Contains("held out: kroell1971_hub_16mph"));
  std::vector<double> p = table.MakeDefaults();
  solver::ApplyParameterSet(table, set, file.string(), &p);
  for (size_t i = 0; i < p.size(); ++i) CHECK(p[i] == Approx(r.parameters[i]).epsilon(1e-11));
  for (const ScoreRow& row : r.scores) {
    const auto& test = testing::FindTest(const_cast<validation::Catalog*>(&Catalog()), row.id);
    CHECK(*runner.RunCase(test, p).score == Approx(*row.after).margin(1e-9));
  }
  REQUIRE(r.fit.covariance);
  CHECK_THAT(ReadFile(file), Contains("# sd "));
}

TEST_CASE("an interrupted fit stops at once and keeps the best point so far") {
  const Problem problem = FrontalHub();
  std::atomic<bool> stop{false};
  FitProgress last;
  FitControl control{.progress =
                         [&](const FitProgress& p) {
                           last = p;
                           if (p.iteration == 2) stop = true;
                         },
                     .stop = &stop};
  const CalibrationResult r = Calibrate(problem, Catalog(), control);
  CHECK(r.fit.interrupted);
  CHECK(r.fit.usable);
  CHECK(r.fit.iterations == 2);
  CHECK(r.fit.x == last.best_x);
  CHECK(r.fit.final_cost == Approx(last.best_cost));
  CHECK(r.fit.final_cost < r.fit.initial_cost);
  CHECK_THAT(CalibratedParameterSetText(r), Contains("INTERRUPTED"));
  SECTION("NLopt too") {
    Problem nlopt = FrontalHub();
    nlopt.backend = "nlopt";
    nlopt.nlopt.algorithm = "sbplx";
    std::atomic<bool> halt{false};
    double best = HUGE_VAL;
    std::vector<double> best_x;
    FitControl c{.progress =
                     [&](const FitProgress& p) {
                       best = p.best_cost;
                       best_x = p.best_x;
                       if (p.iteration == 25) halt = true;
                     },
                 .stop = &halt};
    const CalibrationResult n = Calibrate(nlopt, Catalog(), c);
    CHECK(n.fit.interrupted);
    CHECK(n.fit.iterations == 25);
    CHECK(n.fit.final_cost == best);
    CHECK(n.fit.x == best_x);
  }
}

// y = a exp(b t) observed; evaluations with b > 0.8 "diverge" (fail), as a simulation may.
class FailsAboveB final : public FitProblem {
 public:
  FailsAboveB() {
    parameters_ = {
        {.name = "a", .si_unit = "1", .lower = 0.1, .upper = 10, .initial = 1, .scale = 1},
        {.name = "b", .si_unit = "1", .lower = -2, .upper = 2, .initial = 0.7, .scale = 1}};
  }
  const std::vector<FitParameter>& parameters() const override { return parameters_; }
  bool least_squares() const override { return true; }
  int num_blocks() const override { return 1; }
  int block_size(int) const override { return 5; }

 protected:
  template <class T>
  bool Eval(const T* x, T* r, std::string* why) const {
    if (solver::ToDouble(x[1]) > 0.8) {
      *why = "simulation failed at t = 3 ms in element 'test': state is not finite";
      return false;
    }
    using std::exp;
    for (int k = 0; k < 5; ++k) r[k] = x[0] * exp(x[1] * double(k)) - 2.0 * std::exp(-0.5 * k);
    return true;
  }
  bool DoResiduals(int, const double* x, double* r, std::string* why) const override {
    return Eval(x, r, why);
  }
  bool DoResiduals(int, const solver::Jet* x, solver::Jet* r, std::string* why) const override {
    return Eval(x, r, why);
  }

 private:
  std::vector<FitParameter> parameters_;
};

TEST_CASE("a point whose simulation fails is rejected, not a crash") {
  const FailsAboveB problem;
  SECTION("ceres") {
    CeresFile options;
    options.covariance = false;
    const FitResult fit = FitWithCeres(problem, options);
    CHECK(fit.usable);
    CHECK(fit.values[0] == Approx(2.0).epsilon(1e-8));
    CHECK(fit.values[1] == Approx(-0.5).epsilon(1e-8));
  }
  SECTION("nlopt") {
    NloptFile options;
    options.algorithm = "bobyqa";
    options.initial_step = 0.2;  // the first probes reach b > 0.8
    const FitResult fit = FitWithNlopt(problem, options, 1);
    CHECK(fit.failed_evaluations > 0);
    CHECK_THAT(fit.warnings.back(),
               Contains("failed and were penalised") && Contains("state is not finite"));
    CHECK(fit.values[0] == Approx(2.0).epsilon(1e-4));
    CHECK(fit.values[1] == Approx(-0.5).epsilon(1e-4));
  }
}

TEST_CASE(
    "the shipped am50-calibrated.yaml is what calibration/problems/am50_default.yaml produces") {
  const Problem problem =
      LoadProblem(SourceDir() / "calibration/problems/am50_default.yaml", Catalog());
  const CalibrationResult r = Calibrate(problem, Catalog());
  REQUIRE(r.fit.usable);
  REQUIRE(r.fit.converged);
  const auto& table = problem.body_model->parameters;
  const solver::ParameterSet shipped =
      solver::LoadParameterSet(SourceDir() / "solver/models/am50-calibrated.yaml", table);
  INFO(
      "if the model, the catalog or the problem changed, recalibrate: biofid calibrate "
      "calibration/problems/am50_default.yaml --out solver/models/am50-calibrated.yaml");
  REQUIRE(shipped.values.size() == problem.parameters.size());
  for (size_t i = 0; i < problem.parameters.size(); ++i) {
    const std::string& path = problem.parameters[i].paths.front();
    REQUIRE(shipped.values.count(path));
    CHECK(shipped.values.at(path) == Approx(r.fit.values[i]).epsilon(1e-6));
  }
}

}  // namespace
}  // namespace biofid::calibration
