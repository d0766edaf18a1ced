// Analytic checks of the planar multibody dynamics and integrators.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <catch2/catch.hpp>

#include "solver/model_loader.h"
#include "solver/simulate.h"

namespace biofid::solver {
namespace {

constexpr double kG = 9.80665;

// Complete elliptic integral of the first kind K(k) by the arithmetic-geometric mean.
double EllipticK(double k) {
  double a = 1.0, b = std::sqrt(1.0 - k * k);
  for (int i = 0; i < 30; ++i) {
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return M_PI / (2.0 * a);
}

// Times of upward zero crossings of channel `c`, linearly interpolated between samples.
std::vector<double> UpCrossings(const Trace<double>& trace, const std::string& channel) {
  const auto& v = trace.channels[static_cast<size_t>(trace.Find(channel))].value;
  std::vector<double> out;
  for (size_t i = 1; i < v.size(); ++i) {
    if (v[i - 1] < 0 && v[i] >= 0) {
      const double s = -v[i - 1] / (v[i] - v[i - 1]);
      out.push_back(trace.time[i - 1] + s * (trace.time[i] - trace.time[i - 1]));
    }
  }
  return out;
}

const std::vector<double>& Channel(const Trace<double>& t, const std::string& name) {
  const int i = t.Find(name);
  REQUIRE(i >= 0);
  return t.channels[static_cast<size_t>(i)].value;
}

// A uniform rod of 1 kg, 1 m hinged at its end, hanging along -y at q = 0.
std::string Pendulum(double theta0) {
  return fmt::format(R"(
name: pendulum
bodies:
  - name: rod
    parent: world
    joint: revolute
    angle: -90 deg
    mass: 1 kg
    inertia: {} kg*m^2
    com: [0.5 m, 0 m]
    initial: [{} rad]
outputs:
  - {{name: angle, kind: joint_position, joint: rod}}
  - {{name: energy, kind: energy_error}}
  - {{name: kinetic, kind: kinetic_energy}}
)",
                     1.0 / 12.0,
                     theta0);
}

TEST_CASE("a rigid pendulum swings with the exact large-amplitude period") {
  const double theta0 = 1.0;  // rad
  const Model model = LoadModelFromString(Pendulum(theta0), "pendulum.yaml");
  SimulateOptions o{.duration = 4.0, .step = 1e-4, .output_interval = 1e-4};
  Trace<double> trace;
  REQUIRE(Simulate(model, model.parameters.MakeDefaults(), o, &trace).ok);
  const auto up = UpCrossings(trace, "angle");
  REQUIRE(up.size() >= 2);
  // T = 4 sqrt(I_O / (m g d)) K(sin(theta0 / 2)), I_O = m L^2 / 3, d = L / 2
  const double period = 4.0 * std::sqrt((1.0 / 3.0) / (kG * 0.5)) * EllipticK(std::sin(theta0 / 2));
  // crossing times from linear interpolation of 0.1 ms samples: error ~ (dt^2 q''' / q') << 1e-7
  CHECK(up[1] - up[0] == Approx(period).epsilon(1e-7));
}

TEST_CASE("an undamped chain conserves energy to 1e-6 over 1 s with RK4 at 0.1 ms") {
  std::string yaml = "name: chain\nbodies:\n";
  for (int i = 0; i < 5; ++i) {
    yaml += fmt::format(
        "  - {{name: l{}, parent: {}, joint: revolute, at: [{} m, 0 m], mass: 1 kg, "
        "inertia: 0.00833 kg*m^2, com: [0.15 m, 0 m], initial: [{} rad]}}\n",
        i,
        i == 0 ? "world" : fmt::format("l{}", i - 1),
        i == 0 ? 0.0 : 0.3,
        i == 0 ? -1.0 : 0.4);
  }
  yaml += "joint_elements:\n";
  for (int i = 1; i < 5; ++i)
    yaml += fmt::format("  - {{name: s{}, joint: l{}, stiffness: 20 N*m/rad}}\n", i, i);
  yaml +=
      "outputs:\n  - {name: energy, kind: energy_error}\n  - {name: kinetic, kind: "
      "kinetic_energy}\n";
  const Model model = LoadModelFromString(yaml, "chain.yaml");
  Trace<double> trace;
  SimulationSummary summary;
  REQUIRE(
      Simulate(
          model, model.parameters.MakeDefaults(), {.duration = 1.0, .step = 1e-4}, &trace, &summary)
          .ok);
  REQUIRE(summary.energy_defined);
  const auto& ke = Channel(trace, "kinetic");
  const double scale = *std::max_element(ke.begin(), ke.end());
  REQUIRE(scale > 1.0);
  // relative drift: largest |E(t) - E(0)| over the largest kinetic energy of the run
  CHECK(summary.max_energy_error / scale < 1e-6);
}

TEST_CASE("a damped mass-spring oscillator decays as the analytic solution") {
  const double m = 2.0, k = 800.0, c = 8.0, x0 = 0.01;
  const Model model = LoadModelFromString(fmt::format(R"(
name: oscillator
bodies:
  - {{name: mass, parent: world, joint: prismatic, mass: {} kg, inertia: 0.01 kg*m^2, initial: [{} m]}}
joint_elements:
  - {{name: spring, joint: mass, stiffness: {} N/m, damping: {} N*s/m, reference: 0 m}}
outputs:
  - {{name: x, kind: joint_position, joint: mass}}
  - {{name: energy, kind: energy_error}}
)",
                                                      m,
                                                      x0,
                                                      k,
                                                      c),
                                          "osc.yaml");
  Trace<double> trace;
  SimulationSummary summary;
  REQUIRE(
      Simulate(
          model, model.parameters.MakeDefaults(), {.duration = 1.0, .step = 1e-4}, &trace, &summary)
          .ok);
  const double w = std::sqrt(k / m), zeta = c / (2 * std::sqrt(k * m)),
               wd = w * std::sqrt(1 - zeta * zeta);
  const auto& x = Channel(trace, "x");
  double worst = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double t = trace.time[i];
    const double exact =
        std::exp(-zeta * w * t) * (x0 * std::cos(wd * t) + zeta * w * x0 / wd * std::sin(wd * t));
    worst = std::max(worst, std::abs(x[i] - exact));
  }
  // RK4 global error ~ t w^5 h^4 / 120 * x0 ~ 1e-12 m here; 1e-9 m leaves room for rounding
  CHECK(worst < 1e-9);
  // the damper's dissipation is in the balance: kinetic + elastic - work stays at E0
  CHECK(summary.max_energy_error < 1e-9 * 0.5 * k * x0 * x0);
}

TEST_CASE("a spring-mass on an accelerating sled responds as the analytic step response") {
  const double a = -98.0665, k = 1000.0, m = 1.0;  // 10 g deceleration
  const Model model = LoadModelFromString(fmt::format(R"(
name: sled
gravity: [0 m/s^2, 0 m/s^2]
base:
  initial_velocity: 10 m/s
  acceleration_x: {{unit_x: s, unit_y: m/s^2, points: [[0, {}], [1, {}]]}}
bodies:
  - {{name: occupant, parent: base, joint: prismatic, mass: {} kg, inertia: 0.01 kg*m^2}}
joint_elements:
  - {{name: belt, joint: occupant, stiffness: {} N/m}}
outputs:
  - {{name: x, kind: joint_position, joint: occupant}}
  - {{name: base_x, kind: point_x, point: {{body: base, at: [0 m, 0 m]}}}}
)",
                                                      a,
                                                      a,
                                                      m,
                                                      k),
                                          "sled.yaml");
  Trace<double> trace;
  REQUIRE(
      Simulate(model, model.parameters.MakeDefaults(), {.duration = 0.2, .step = 1e-4}, &trace).ok);
  const double w = std::sqrt(k / m);
  const auto& x = Channel(trace, "x");
  const auto& bx = Channel(trace, "base_x");
  for (size_t i = 0; i < x.size(); i += 97) {
    const double t = trace.time[i];
    // relative motion under a constant base acceleration a: x = -a / w^2 (1 - cos w t)
    CHECK(x[i] == Approx(-a / (w * w) * (1 - std::cos(w * t))).margin(1e-10));
    CHECK(bx[i] == Approx(10 * t + 0.5 * a * t * t).margin(1e-12));
  }
}

TEST_CASE("a free body flies a parabola and a prescribed joint reports its reaction") {
  const Model model = LoadModelFromString(R"(
name: free
bodies:
  - {name: ball, parent: world, joint: free, mass: 2 kg, inertia: 0.01 kg*m^2,
     initial: [0 m, 0 m, 0 rad], initial_rate: [3 m/s, 4 m/s, 2 rad/s]}
  - {name: slider, parent: world, joint: prismatic, angle: 90 deg, mass: 5 kg, inertia: 0.1 kg*m^2,
     prescribed: {rate: 0.5 m/s}}
outputs:
  - {name: x, kind: point_x, point: {body: ball, at: [0 m, 0 m]}}
  - {name: y, kind: point_y, point: {body: ball, at: [0 m, 0 m]}}
  - {name: angle, kind: body_angle, joint: ball}
  - {name: lift, kind: joint_reaction, joint: slider}
  - {name: height, kind: joint_position, joint: slider}
)",
                                          "free.yaml");
  Trace<double> trace;
  REQUIRE(Simulate(model,
                   model.parameters.MakeDefaults(),
                   {.duration = 0.5, .step = 1e-3, .output_interval = 1e-2},
                   &trace)
              .ok);
  const size_t end = trace.time.size() - 1;
  const double t = trace.time[end];
  CHECK(Channel(trace, "x")[end] == Approx(3 * t).margin(1e-12));
  CHECK(Channel(trace, "y")[end] == Approx(4 * t - 0.5 * kG * t * t).margin(1e-12));
  CHECK(Channel(trace, "angle")[end] == Approx(2 * t).margin(1e-12));
  // lifting at constant speed takes the weight
  CHECK(Channel(trace, "lift")[end] == Approx(5 * kG).epsilon(1e-12));
  CHECK(Channel(trace, "height")[end] == Approx(0.5 * t).margin(1e-12));
}

TEST_CASE("the adaptive integrator meets its tolerance and lands on the output times") {
  const Model model = LoadModelFromString(Pendulum(1.0), "pendulum.yaml");
  const auto p = model.parameters.MakeDefaults();
  Trace<double> reference, adaptive;
  REQUIRE(
      Simulate(model, p, {.duration = 1.0, .step = 1e-4, .output_interval = 1e-3}, &reference).ok);
  SimulationSummary summary;
  SimulateOptions o{.duration = 1.0,
                    .step = 1e-3,
                    .output_interval = 1e-3,
                    .integrator = Integrator::kAdaptive,
                    .relative_tolerance = 1e-8,
                    .absolute_tolerance = 1e-10};
  REQUIRE(Simulate(model, p, o, &adaptive, &summary).ok);
  REQUIRE(adaptive.time.size() == reference.time.size());
  const auto& a = Channel(adaptive, "angle");
  const auto& r = Channel(reference, "angle");
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - r[i]));
  // local tolerance 1e-8 accumulates over ~1000 steps to well below 1e-6 rad
  CHECK(worst < 1e-6);
  CHECK(adaptive.time.back() == Approx(1.0).margin(1e-12));
  CHECK(summary.steps > 0);
}

TEST_CASE("the adaptive integrator reuses its last stage: 6 evaluations per attempted step") {
  // Dormand-Prince's seventh stage is the derivative at the accepted step's end, which is the
  // next step's first stage (first same as last, Hairer, Norsett, Wanner, Solving ODEs I, II.5)
  const Model model = LoadModelFromString(Pendulum(1.0), "pendulum.yaml");
  for (const double tolerance : {1e-4, 1e-8}) {
    INFO("relative tolerance " << tolerance);
    SimulationSummary summary;
    Trace<double> trace;
    SimulateOptions o{.duration = 1.0,
                      .step = 1e-3,
                      .output_interval = 1e-2,
                      .integrator = Integrator::kAdaptive,
                      .relative_tolerance = tolerance,
                      .absolute_tolerance = 1e-3 * tolerance};
    REQUIRE(Simulate(model, model.parameters.MakeDefaults(), o, &trace, &summary).ok);
    REQUIRE(summary.steps > 100);
    // the initial energy and the first step's first stage, then six per attempt
    CHECK(summary.evaluations == 2 + 6 * (summary.steps + summary.rejected_steps));
  }
}

TEST_CASE("semi-implicit Euler keeps the pendulum energy bounded") {
  const Model model = LoadModelFromString(Pendulum(1.0), "pendulum.yaml");
  SimulationSummary summary;
  Trace<double> trace;
  SimulateOptions o{.duration = 5.0,
                    .step = 1e-4,
                    .output_interval = 1e-2,
                    .integrator = Integrator::kSemiImplicitEuler};
  REQUIRE(Simulate(model, model.parameters.MakeDefaults(), o, &trace, &summary).ok);
  // symplectic: the energy error oscillates at O(h) and does not grow (E0 scale ~ 2.3 J)
  CHECK(summary.max_energy_error < 2e-3);
  const auto up = UpCrossings(trace, "angle");
  const double period = 4.0 * std::sqrt((1.0 / 3.0) / (kG * 0.5)) * EllipticK(std::sin(0.5));
  CHECK(up[1] - up[0] == Approx(period).epsilon(1e-3));
}

}  // namespace
}  // namespace biofid::solver

namespace biofid::solver {
namespace {

// Numerical trouble is a status naming time, element and reason; never a crash or a hang.
TEST_CASE("runs end with a SimulationFailed status on NaN, blow-up, singular mass and budgets") {
  const Model model = LoadModelFromString(Pendulum(1.0), "pendulum.yaml");
  auto p = model.parameters.MakeDefaults();
  Trace<double> trace;
  SECTION("a NaN parameter") {
    p[static_cast<size_t>(model.parameters.Index("gravity/y"))] = std::nan("");
    const SimulationStatus s = Simulate(model, p, {.duration = 0.1, .step = 1e-4}, &trace);
    CHECK_FALSE(s.ok);
    CHECK(s.time < 1e-3);  // in the first step's stages
    CHECK(s.reason == "state is not finite");
    CHECK_THAT(s.element, Catch::Matchers::Contains("rod ("));
  }
  SECTION("a singular mass matrix") {
    p[static_cast<size_t>(model.parameters.Index("bodies/rod/com/x"))] = 0.0;
    p[static_cast<size_t>(model.parameters.Index("bodies/rod/inertia"))] = 0.0;
    const SimulationStatus s = Simulate(model, p, {.duration = 0.1, .step = 1e-4}, &trace);
    CHECK_FALSE(s.ok);
    CHECK(s.element == "mass matrix");
  }
  SECTION("an unstable step blows up") {
    const Model stiff = LoadModelFromString(R"(name: stiff
bodies: [{name: a, parent: world, joint: prismatic, mass: 1 kg, inertia: 1 kg*m^2, initial: [1 m]}]
joint_elements: [{name: s, joint: a, stiffness: 1e10 N/m, reference: 0 m}]
)",
                                            "stiff.yaml");
    const SimulationStatus s = Simulate(stiff,
                                        stiff.parameters.MakeDefaults(),
                                        {.duration = 1.0, .step = 1e-3, .output_interval = 1e-3},
                                        &trace);
    CHECK_FALSE(s.ok);
    CHECK_THAT(s.reason, Catch::Matchers::Contains("exceeds the blow-up limit"));
    CHECK(s.time < 0.01);
  }
  SECTION("the step budget") {
    const SimulationStatus s =
        Simulate(model, p, {.duration = 1.0, .step = 1e-4, .max_steps = 500}, &trace);
    CHECK_FALSE(s.ok);
    CHECK_THAT(s.reason, Catch::Matchers::Contains("step budget of 500 exceeded"));
  }
  SECTION("the wall-time budget") {
    const SimulationStatus s =
        Simulate(model, p, {.duration = 100.0, .step = 1e-6, .max_wall_time = 0.05}, &trace);
    CHECK_FALSE(s.ok);
    CHECK_THAT(s.reason, Catch::Matchers::Contains("wall-time budget"));
  }
  SECTION("an adaptive run that cannot meet its tolerance above the minimum step") {
    SimulateOptions o{.duration = 1.0,
                      .step = 1e-3,
                      .output_interval = 1e-2,
                      .integrator = Integrator::kAdaptive,
                      .relative_tolerance = 1e-16,
                      .absolute_tolerance = 1e-30,
                      .min_step = 1e-4};
    const SimulationStatus s = Simulate(model, p, o, &trace);
    CHECK_FALSE(s.ok);
    CHECK_THAT(s.reason, Catch::Matchers::Contains("below the minimum"));
  }
}

}  // namespace
}  // namespace biofid::solver
