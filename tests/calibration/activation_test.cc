// Activation estimation (literature 001, Eqs. 2-6): closed-form solutions on one joint, a leg
// whose answer follows from its geometry, and the pedal-push case of 001 with an optimality
// certificate.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include "calibration/activation/activation_problem.h"
#include "calibration/activation/static_optimization.h"
#include "core/diagnostics.h"
#include "core/source_tree.h"
#include "solver/model_loader.h"
#include "tests/test_dir.h"

namespace biofid::calibration {
namespace {

using Catch::Matchers::Contains;

// The solver balances to round-off of the moments (N m ~ 1e2): 1e-9 is far above it.
constexpr double kBalanceTol = 1e-9;

StaticOptimizationInput OneJoint(double moment) {
  StaticOptimizationInput in;
  in.muscles = {"flexor", "flexor2", "extensor"};
  in.max_force = {1000, 3000, 2000};
  in.joints = {"elbow"};
  in.moment_arms = Eigen::MatrixXd(1, 3);
  in.moment_arms << 0.04, 0.02, -0.03;
  in.joint_moments = {moment};
  in.fixed_activation = {std::nullopt, std::nullopt, std::nullopt};
  return in;
}

TEST_CASE("two muscles on one joint: a_i = tau r_i F_i / sum (r_j F_j)^2, the antagonist silent") {
  const StaticOptimizationResult r = SolveStaticOptimization(OneJoint(30.0));
  REQUIRE(r.feasible);
  // Lagrange: a_i = lambda r_i F_max,i, lambda = tau / sum (r_j F_max,j)^2 over the agonists
  const double s = 40.0 * 40.0 + 60.0 * 60.0;
  CHECK(r.activation[0] == Approx(30.0 * 40.0 / s).epsilon(1e-12));
  CHECK(r.activation[1] == Approx(30.0 * 60.0 / s).epsilon(1e-12));
  CHECK(r.activation[2] == 0.0);
  CHECK(r.force[0] == Approx(1000 * 30.0 * 40.0 / s).epsilon(1e-12));
  CHECK(std::abs(r.moment_residual[0]) < kBalanceTol);
  CHECK(r.objective ==
        Approx(std::pow(30.0 * 40.0 / s, 2) + std::pow(30.0 * 60.0 / s, 2)).epsilon(1e-10));
}

TEST_CASE("a saturated muscle stays at full activation and the other takes the rest") {
  // without bounds flexor2 would need 90 * 60 / 5200 = 1.04
  const StaticOptimizationResult r = SolveStaticOptimization(OneJoint(90.0));
  REQUIRE(r.feasible);
  CHECK(r.activation[1] == 1.0);
  CHECK(r.activation[0] == Approx((90.0 - 60.0) / 40.0).epsilon(1e-12));
  REQUIRE(r.saturated.size() == 1);
  CHECK(r.saturated[0] == "flexor2");
}

TEST_CASE("a measured activation is held and the others balance the rest") {
  StaticOptimizationInput in = OneJoint(30.0);
  in.fixed_activation[0] = 0.1;
  in.fixed_activation[2] = 0.05;  // co-contraction seen in the EMG
  const StaticOptimizationResult r = SolveStaticOptimization(in);
  REQUIRE(r.feasible);
  CHECK(r.activation[0] == 0.1);
  CHECK(r.activation[2] == 0.05);
  CHECK(r.activation[1] == Approx((30.0 - 4.0 + 0.03 * 100.0) / 60.0).epsilon(1e-12));
}

TEST_CASE("moments beyond the muscles' strength are reported, not hidden") {
  const StaticOptimizationResult r = SolveStaticOptimization(OneJoint(150.0));
  CHECK_FALSE(r.feasible);
  CHECK_THAT(r.message, Contains("cannot produce") && Contains("elbow"));
  CHECK(r.activation[0] == 1.0);
  CHECK(r.activation[1] == 1.0);
  StaticOptimizationInput bad = OneJoint(1.0);
  bad.fixed_activation[0] = 1.5;
  CHECK_THROWS_WITH(SolveStaticOptimization(bad), Contains("must lie in [0, 1]"));
}

// A leg with one straight monoarticular muscle per joint: its answer follows from the geometry.
const char* kLeg = R"(name: test_leg
bodies:
  - {name: thigh, parent: world, joint: revolute, mass: 8 kg, inertia: 0.1 kg*m^2, com: [0.2 m, 0 m], initial: [0 deg]}
  - {name: shank, parent: thigh, joint: revolute, at: [0.4 m, 0 m], mass: 3 kg, inertia: 0.05 kg*m^2, com: [0.2 m, 0 m], initial: [-90 deg]}
  - {name: foot, parent: shank, joint: revolute, at: [0.4 m, 0 m], mass: 1 kg, inertia: 0.005 kg*m^2, com: [0.05 m, 0 m], initial: [90 deg]}
muscles:
  - name: hip_flexor
    path: [{body: world, at: [0.05 m, 0.1 m]}, {body: thigh, at: [0.15 m, 0.03 m]}]
    properties: {pcsa: 60 cm^2, optimal_fiber_length: 0.1 m, tendon_slack_length: 0.05 m}
  - name: knee_extensor
    path: [{body: thigh, at: [0.46 m, 0.08 m]}, {body: shank, at: [0.05 m, 0.06 m]}]
    properties: {pcsa: 90 cm^2, optimal_fiber_length: 0.1 m, tendon_slack_length: 0.05 m}
  - name: dorsiflexor
    path: [{body: shank, at: [0.1 m, 0.04 m]}, {body: foot, at: [0.1 m, 0.03 m]}]
    properties: {pcsa: 10 cm^2, optimal_fiber_length: 0.1 m, tendon_slack_length: 0.1 m}
loads:
  - {name: pedal, point: {body: foot, at: [0.15 m, -0.05 m]}, direction: [-1, 0], frame: world, force: 500 N}
)";

double Cross(Eigen::Vector2d a, Eigen::Vector2d b) { return a.x() * b.y() - a.y() * b.x(); }

TEST_CASE("on a leg with one muscle per joint the activations follow from the geometry") {
  const solver::Model leg = solver::LoadModelFromString(kLeg, "test_leg.yaml");
  const std::vector<double> p = leg.parameters.MakeDefaults();
  const double deg = M_PI / 180;
  const std::vector<double> q = {0.0, -90 * deg, 90 * deg};
  const MusculoskeletalStatics s = CalcMusculoskeletalStatics(leg, p, q, 0.0);
  // world geometry at this posture: thigh along +x, shank down, foot forward
  const Eigen::Vector2d hip(0, 0), knee(0.4, 0), ankle(0.4, -0.4);
  auto thigh = [&](double x, double y) { return Eigen::Vector2d(x, y); };
  auto shank = [&](double x, double y) { return Eigen::Vector2d(knee.x() + y, knee.y() - x); };
  auto foot = [&](double x, double y) { return Eigen::Vector2d(ankle.x() + x, ankle.y() + y); };
  // straight muscle from A (proximal) to B (distal): r = ((B - J) x u)_z, u the unit pull at B
  auto arm = [&](Eigen::Vector2d a, Eigen::Vector2d b, Eigen::Vector2d j) {
    return Cross(b - j, (a - b).normalized());
  };
  const double r_hip = arm({0.05, 0.1}, thigh(0.15, 0.03), hip);
  const double r_knee = arm(thigh(0.46, 0.08), shank(0.05, 0.06), knee);
  const double r_ankle = arm(shank(0.1, 0.04), foot(0.1, 0.03), ankle);
  const Eigen::Matrix3d expected_arms{{r_hip, 0, 0}, {0, r_knee, 0}, {0, 0, r_ankle}};
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i)
      CHECK(s.moment_arms(j, i) == Approx(expected_arms(j, i)).margin(1e-12));
  }
  // loads: Q_j = ((P - J_j) x F)_z; gravity: sum over distal bodies of ((c - J_j) x m g)_z
  const Eigen::Vector2d pedal = foot(0.15, -0.05), f(-500, 0), g(0, -9.80665);
  const Eigen::Vector2d joints[] = {hip, knee, ankle};
  const Eigen::Vector2d coms[] = {thigh(0.2, 0), shank(0.2, 0), foot(0.05, 0)};
  const double masses[] = {8, 3, 1};
  std::vector<double> tau(3);
  for (int j = 0; j < 3; ++j) {
    const double load = Cross(pedal - joints[j], f);
    double gravity = 0;
    for (int b = j; b < 3; ++b) gravity += Cross(coms[b] - joints[j], masses[b] * g);
    CHECK(s.load_moments[static_cast<size_t>(j)] == Approx(load).margin(1e-10));
    CHECK(s.gravity_moments[static_cast<size_t>(j)] == Approx(gravity).margin(1e-10));
    tau[static_cast<size_t>(j)] = -(load + gravity);
  }
  // the balance: one muscle per joint, a_j = tau_j / (r_j F_max,j)
  StaticOptimizationInput in;
  in.muscles = s.muscles;
  in.max_force = s.max_force;
  in.joints = s.dofs;
  in.moment_arms = s.moment_arms;
  in.joint_moments = tau;
  in.fixed_activation.assign(3, std::nullopt);
  const StaticOptimizationResult r = SolveStaticOptimization(in);
  REQUIRE(r.feasible);
  for (int j = 0; j < 3; ++j) {
    const double expected =
        tau[static_cast<size_t>(j)] / (expected_arms(j, j) * s.max_force[static_cast<size_t>(j)]);
    REQUIRE(expected > 0);
    REQUIRE(expected < 1);
    CHECK(r.activation[static_cast<size_t>(j)] == Approx(expected).epsilon(1e-10));
  }
}

TEST_CASE("the pedal push of 001: balanced, optimal, and carried by the extensors") {
  const ActivationProblem problem =
      LoadActivationProblem(SourceDir() / "calibration/problems/pedal_push_001.yaml");
  const ActivationEstimate e = EstimateActivations(problem);
  const StaticOptimizationResult& r = e.result;
  INFO(ActivationTableText(problem, e));
  REQUIRE(r.feasible);
  double scale = 0;
  for (double t : e.input.joint_moments) scale = std::max(scale, std::abs(t));
  REQUIRE(scale > 50);  // a 750 N pedal force needs tens of N m at every joint
  for (double res : r.moment_residual) CHECK(std::abs(res) < kBalanceTol * scale);
  auto index = [&](const std::string& name) {
    return static_cast<size_t>(std::find(e.input.muscles.begin(), e.input.muscles.end(), name) -
                               e.input.muscles.begin());
  };
  CHECK(r.activation[index("tibialis_anterior")] == Approx(0.05));  // held at the EMG value
  for (double a : r.activation) {
    CHECK(a >= 0);
    CHECK(a <= 1);
  }
  // optimality (KKT): with lambda from the muscles strictly between their bounds,
  // a = clamp(A^T lambda, 0, 1) for every free muscle
  const long m = static_cast<long>(e.input.joints.size());
  std::vector<long> interior;
  for (size_t i = 0; i < r.activation.size(); ++i) {
    if (!e.input.fixed_activation[i] && r.activation[i] > 1e-9 && r.activation[i] < 1 - 1e-9)
      interior.push_back(static_cast<long>(i));
  }
  REQUIRE(static_cast<long>(interior.size()) >= m);
  Eigen::MatrixXd Ai(m, static_cast<long>(interior.size()));
  Eigen::VectorXd ai(static_cast<long>(interior.size()));
  for (size_t k = 0; k < interior.size(); ++k) {
    const long i = interior[k];
    Ai.col(static_cast<long>(k)) =
        e.input.moment_arms.col(i) * e.input.max_force[static_cast<size_t>(i)];
    ai(static_cast<long>(k)) = r.activation[static_cast<size_t>(i)];
  }
  const Eigen::VectorXd lambda = Ai.transpose().colPivHouseholderQr().solve(ai);
  for (size_t i = 0; i < r.activation.size(); ++i) {
    if (e.input.fixed_activation[i]) continue;
    const double z =
        (e.input.moment_arms.col(static_cast<long>(i)) * e.input.max_force[i]).dot(lambda);
    INFO(e.input.muscles[i]);
    CHECK(r.activation[i] == Approx(std::clamp(z, 0.0, 1.0)).margin(1e-9));
  }
  // 001: soleus (plantar flexion), vastus (knee extension) and gluteus maximus (hip extension)
  // carry the push; their antagonists are silent or nearly so
  CHECK(r.activation[index("soleus")] > 0.1);
  CHECK(r.activation[index("vasti")] > 0.1);
  CHECK(r.activation[index("gluteus_maximus")] > 0.1);
  CHECK(r.activation[index("iliopsoas")] < 0.01);
  CHECK(r.activation[index("hamstrings")] < r.activation[index("gluteus_maximus")]);
}

TEST_CASE("an activation problem with bad names is refused with file:line") {
  const std::filesystem::path dir = biofid::testing::FreshTestPath("biofid_activation_bad");
  std::filesystem::create_directories(dir);
  const auto file = dir / "bad.yaml";
  std::ofstream(file)
      << "kind: muscle_activation\nname: bad\nmodel: calibration/problems/pedal_push_001/leg.yaml\n"
         "balance: [thigh, shin]\nfixed_activations: {soleuss: 5 %, vasti: 150 %}\n";
  try {
    LoadActivationProblem(file);
    FAIL("accepted");
  } catch (const InputError& e) {
    const std::string what = e.what();
    CHECK_THAT(what,
               Contains("bad.yaml:4:") && Contains("shin") && Contains("did you mean 'shank'"));
    CHECK_THAT(what, Contains("fixed_activations.soleuss") && Contains("did you mean 'soleus'"));
    CHECK_THAT(what, Contains("fixed_activations.vasti") && Contains("must lie in [0, 1]"));
  }
}

}  // namespace
}  // namespace biofid::calibration
