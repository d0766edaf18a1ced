// The shipped neck-controller problems on the NBDL 15 g volunteers (calibration/problems/
// nbdl_neck_controller.yaml, derivative-free; nbdl_neck_gains.yaml, Ceres with Jets): they bind to
// the catalog, fit only the kinematics test, hold the accelerations out, never raise the cost,
// stay in their bounds, and report the covariance where derivatives exist. Budgets are cut here:
// the full fits are `biofid calibrate` runs (README, docs/calibration.md).
#include <catch2/catch.hpp>

#include "calibration/calibrate.h"
#include "core/source_tree.h"
#include "tests/calibration/fixture.h"

namespace biofid::calibration {
namespace {

const validation::Catalog& Catalog() {
  static const validation::Catalog c = testing::LoadRealCatalog();
  return c;
}

void CheckFit(const Problem& problem, const CalibrationResult& r) {
  REQUIRE(r.fit.usable);
  CHECK(r.fit.final_cost <= r.fit.initial_cost);
  REQUIRE(r.fit.values.size() == problem.parameters.size());
  for (size_t i = 0; i < problem.parameters.size(); ++i) {
    INFO(problem.parameters[i].name);
    CHECK(r.fit.values[i] >= problem.parameters[i].lower);
    CHECK(r.fit.values[i] <= problem.parameters[i].upper);
  }
  REQUIRE(r.scores.size() == 2);
  CHECK(r.scores[0].id == "ewing1972_nbdl_15g_head_kinematics");
  CHECK_FALSE(r.scores[0].held_out);
  CHECK(r.scores[1].id == "ewing1972_nbdl_15g_head_acceleration");
  CHECK(r.scores[1].held_out);
  REQUIRE(r.scores[0].after);
  REQUIRE(r.scores[1].after);
}

TEST_CASE("the NBDL reaction time and co-contraction fit derivative-free from 002's values") {
  Problem p =
      LoadProblem(SourceDir() / "calibration/problems/nbdl_neck_controller.yaml", Catalog());
  CHECK(p.backend == "nlopt");
  REQUIRE(p.parameters.size() == 2);
  CHECK(p.parameters[0].name == "control/reaction_time");
  CHECK(p.parameters[0].initial == Approx(0.025));  // literature 002's 25 ms, the default
  CHECK(p.parameters[1].initial == Approx(0.5));    // and its co-contraction 0.5
  p.nlopt.max_evaluations = 12;
  CheckFit(p, Calibrate(p, Catalog()));
}

TEST_CASE("the NBDL neck gains fit with derivatives, with a covariance") {
  Problem p = LoadProblem(SourceDir() / "calibration/problems/nbdl_neck_gains.yaml", Catalog());
  CHECK(p.backend == "ceres");
  p.ceres.max_iterations = 3;
  const CalibrationResult r = Calibrate(p, Catalog());
  CheckFit(p, r);
  CHECK(r.fit.jet_block_evaluations > 0);
  CHECK(r.fit.final_cost < r.fit.initial_cost);
  CHECK(r.fit.covariance.has_value());
}

}  // namespace
}  // namespace biofid::calibration
