// Strict validation of the model YAML: every problem, with file:line, key, value and rule.
#include "solver/model_loader.h"

#include <fstream>

#include <catch2/catch.hpp>

#include "core/diagnostics.h"
#include "core/source_tree.h"
#include "solver/body_model.h"
#include "solver/simulate.h"
#include "tests/test_dir.h"

namespace biofid::solver {
namespace {

using Catch::Matchers::Contains;

std::string Errors(const std::string& yaml) {
  try {
    LoadModelFromString(yaml, "m.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("the documented example loads, with a parameter for every value") {
  const Model m = LoadModel(SourceDir() / "solver/models/examples/sled_occupant.yaml");
  CHECK(m.bodies.size() == 5);
  CHECK(m.nq() == 7);  // free pelvis (3) + four revolute joints
  const auto& seat = m.parameters.spec(m.parameters.Index("seat/stiffness"));
  CHECK(seat.default_value == Approx(1e5));
  const auto& mass = m.parameters.spec(m.parameters.Index("bodies/torso/mass"));
  CHECK(mass.default_value == 30.0);
  CHECK_THAT(mass.source, Contains("sled_occupant.yaml:"));
  // PCSA x 5.5 kgf/cm^2 (Gans 1982 via 001)
  const auto& stress = m.parameters.spec(m.parameters.Index("muscles/neck_extensor/max_stress"));
  CHECK(stress.default_value == Approx(5.5 * 9.80665 / 1e-4));
  // Thelen / OpenSim defaults
  CHECK(m.parameters.spec(m.parameters.Index("muscles/neck_extensor/flen")).default_value == 1.8);
  // MADYMO neural delays by region
  CHECK(m.parameters.spec(m.parameters.Index("controllers/neck_control/neural_delay"))
            .default_value == Approx(0.040));
  CHECK(m.parameters.spec(m.parameters.Index("controllers/lumbar_control/neural_delay"))
            .default_value == Approx(0.070));
}

TEST_CASE("an unknown parent body is reported with its line and a suggestion") {
  const std::string all = Errors(R"(name: m
bodies:
  - {name: torso, parent: world, joint: revolute, mass: 1 kg, inertia: 1 kg*m^2}
  - {name: head, parent: torsoo, joint: revolute, mass: 1 kg, inertia: 1 kg*m^2}
)");
  INFO(all);
  CHECK_THAT(all, Contains("m.yaml:4:"));
  CHECK_THAT(all, Contains("bodies[1].parent = \"torsoo\": is not a known body"));
  CHECK_THAT(all, Contains("did you mean 'torso'"));
}

TEST_CASE("negative mass, a non-monotonic table and a wrong unit are all reported at once") {
  const std::string all = Errors(R"(name: m
bodies:
  - {name: a, parent: world, joint: revolute, mass: -2 kg, inertia: 1 kg*m^2}
joint_elements:
  - name: s
    joint: a
    loading: {unit_x: deg, unit_y: N*m, points: [[0, 0], [10, 5], [5, 9]]}
    damping: 3 N*s/m
)");
  INFO(all);
  CHECK_THAT(all, Contains("m.yaml:3:"));
  CHECK_THAT(all, Contains("bodies[0].mass = \"-2 kg\": must be > 0"));
  CHECK_THAT(all, Contains("m.yaml:7:"));
  CHECK_THAT(all, Contains("loading.points[2] = \"5\": abscissae must increase strictly"));
  CHECK_THAT(all, Contains("joint_elements[0].damping = \"3 N*s/m\""));
}

TEST_CASE("unknown keys, references and muscle properties get did-you-mean fixes") {
  const std::string all = Errors(R"(name: m
parameters:
  k: {unit: N/m, default: 10, lower: 0, upper: 100, source: assumed, description: d}
bodies:
  - {name: a, parent: world, joint: prismatic, mass: 1 kg, inertia: 1 kg*m^2, intertia: 2}
joint_elements:
  - {name: s, joint: a, stiffness: $kk}
muscles:
  - name: mu
    path: [{body: world, at: [0 m, 0 m]}, {body: a, at: [1 m, 0 m]}]
    properties: {pcsa: 1 cm^2, optimal_fiber_length: 0.1 m, tendon_slack_length: 0.1 m, flenn: 2}
outputs:
  - {name: f, kind: muscle_forse, muscle: mu}
)");
  INFO(all);
  CHECK_THAT(all, Contains("m.yaml:5:"));
  CHECK_THAT(all, Contains("bodies[0].intertia: unknown key (did you mean 'inertia'?)"));
  CHECK_THAT(all, Contains("did you mean '$k'?"));
  CHECK_THAT(all,
             Contains("properties.flenn = \"2\": is not a muscle property (did you mean 'flen'?)"));
  CHECK_THAT(all, Contains("did you mean 'muscle_force'?"));
}

TEST_CASE("a reference of the wrong dimension and a parent listed after its child are errors") {
  const std::string all = Errors(R"(name: m
parameters:
  mass: {unit: kg, default: 1, lower: 0.1, upper: 10, source: assumed, description: d}
bodies:
  - {name: b, parent: a, joint: revolute, mass: 1 kg, inertia: 1 kg*m^2}
  - {name: a, parent: world, joint: revolute, mass: 1 kg, inertia: 1 kg*m^2}
joint_elements:
  - {name: s, joint: a, stiffness: $mass}
)");
  INFO(all);
  CHECK_THAT(all, Contains("parents must be listed before their children"));
  CHECK_THAT(all, Contains("is a mass but a rotational_stiffness is expected"));
}

TEST_CASE("simulation options are read with units and checked") {
  const std::string all = Errors(R"(name: m
bodies:
  - {name: a, parent: world, joint: revolute, mass: 1 kg, inertia: 1 kg*m^2}
simulation: {duration: 1 s, step: 0.3 ms, output_interval: 1 ms, integrator: rk5}
)");
  INFO(all);
  CHECK_THAT(
      all,
      Contains(
          "simulation.integrator = \"rk5\": must be one of: rk4, semi_implicit_euler, adaptive"));
  const Model ok = LoadModelFromString(R"(name: m
bodies:
  - {name: a, parent: world, joint: revolute, mass: 1 kg, inertia: 1 kg*m^2}
simulation: {duration: 20 ms, step: 0.1 ms, output_interval: 1 ms, integrator: adaptive}
)",
                                       "ok.yaml");
  CHECK(ok.simulation.duration == Approx(0.02));
  CHECK(ok.simulation.integrator == Integrator::kAdaptive);
}

}  // namespace
}  // namespace biofid::solver

namespace biofid::solver {
namespace {

// Every complete model in docs/model-format.md (a ```yaml block starting with "name:") loads
// and runs: the documentation cannot drift from the loader.
TEST_CASE("the complete models in docs/model-format.md load and run") {
  std::ifstream in(SourceDir() / "docs/model-format.md");
  REQUIRE(in);
  std::string line, block;
  bool inside = false;
  int models = 0;
  while (std::getline(in, line)) {
    if (!inside && line == "```yaml") {
      inside = true;
      block.clear();
    } else if (inside && line == "```") {
      inside = false;
      const bool complete =
          block.rfind("name:", 0) == 0 || block.find("\nname:") != std::string::npos;
      if (complete) {
        INFO(block.substr(0, 200));
        const Model m = LoadModelFromString(block, "docs/model-format.md");
        SimulateOptions o = m.simulation;
        o.duration = 10 * o.output_interval;
        o.settling_time = 0;
        Trace<double> trace;
        CHECK(Simulate(m, m.parameters.MakeDefaults(), o, &trace).ok);
        ++models;
      }
    } else if (inside) {
      block += line + "\n";
    }
  }
  CHECK(models >= 2);
}

}  // namespace
}  // namespace biofid::solver

namespace biofid::solver {
namespace {

// A test model shares the AM50 body model's parameters: same paths, same indices, so a
// parameter set (or a calibration) for am50 moves the test too.
TEST_CASE("a model shares a body model's parameters by reference") {
  const BodyModel am50 = LoadBodyModel(SourceDir() / "solver/models/am50.yaml");
  const std::string yaml = R"(name: hub
gravity: [0 m/s^2, 0 m/s^2]
bodies:
  - {name: sternum, parent: world, joint: prismatic, mass: $thorax/sternum_mass, inertia: 1 kg*m^2,
     initial_rate: [1 m/s]}
joint_elements:
  - {name: ribs, joint: sternum, stiffness: $thorax/stiffness, damping: $thorax/damping}
)";
  const Model m = LoadModelFromString(yaml, "hub.yaml", {.base = &am50.parameters});
  for (int i = 0; i < am50.parameters.size(); ++i) {
    CHECK(m.parameters.spec(i).path == am50.parameters.spec(i).path);
  }
  CHECK(m.joint_elements[0].law.stiffness == am50.parameters.Index("thorax/stiffness"));
  // the body model's values carry over, the model's own parameters keep their defaults
  auto base = am50.parameters.MakeDefaults();
  base[static_cast<size_t>(am50.parameters.Index("thorax/stiffness"))] *= 2;
  const auto p = MakeModelParameters(m, base);
  CHECK(p[static_cast<size_t>(m.joint_elements[0].law.stiffness)] ==
        base[static_cast<size_t>(am50.parameters.Index("thorax/stiffness"))]);
  CHECK(p.size() == static_cast<size_t>(m.parameters.size()));
  // the same from the YAML side
  const auto dir = biofid::testing::FreshTestPath("biofid_shared_model");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "hub.yaml") << "body_model: solver/models/am50.yaml\n" << yaml;
  const Model from_file = LoadModel(dir / "hub.yaml");
  CHECK(from_file.parameters.Index("thorax/damping") == am50.parameters.Index("thorax/damping"));
  // without the body model the references dangle
  try {
    LoadModelFromString(yaml, "hub.yaml");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(std::string(e.what()),
               Contains("\"$thorax/stiffness\": refers to a parameter that is not declared"));
  }
}

}  // namespace
}  // namespace biofid::solver
