// End-to-end: `biofid simulate` as a user runs it.

#include <filesystem>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

#include "core/source_tree.h"
#include "tests/biofid_command.h"
#include "tests/test_dir.h"

namespace biofid {
namespace {

using Catch::Matchers::Contains;
using testing::CommandRun;
using testing::RunBiofid;
namespace fs = std::filesystem;

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_CASE("biofid simulate writes every channel as CSV with units and a summary") {
  const fs::path out = biofid::testing::FreshTestPath("biofid_simulate_cli");
  fs::remove_all(out);
  const CommandRun r = RunBiofid(
      "simulate solver/models/examples/sled_occupant.yaml --duration 0.02 --set "
      "bodies/torso/mass=32kg --out '" +
      out.string() + "'");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, Contains("ok: "));
  const std::string head = Read(out / "head_ax.csv");
  CHECK(head.rfind("time [s],head_ax [m/s^2]\n0,", 0) == 0);
  CHECK_THAT(Read(out / "channels.csv"), Contains("shoulder_belt_force [N]"));
  const std::string summary = Read(out / "summary.json");
  CHECK_THAT(summary, Contains("\"status\": \"ok\""));
  CHECK_THAT(summary, Contains("\"steps\": 12000"));  // 100 ms settling + 20 ms at 10 us
  CHECK_THAT(summary, Contains("energy_balance"));
}

TEST_CASE("biofid simulate reports bad input with exit code 2 and a numerical failure with 1") {
  const CommandRun bad = RunBiofid(
      "simulate solver/models/examples/sled_occupant.yaml --set bodies/torso/mas=3kg --out /tmp/x");
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.output, Contains("did you mean 'bodies/torso/mass'"));
  const fs::path model = biofid::testing::FreshTestPath("biofid_unstable.yaml");
  std::ofstream(model)
      << "name: unstable\nbodies:\n"
         "  - {name: a, parent: world, joint: prismatic, mass: 1 kg, inertia: 1 kg*m^2, initial: "
         "[1 m]}\n"
         "joint_elements:\n  - {name: s, joint: a, stiffness: 1e12 N/m, reference: 0 m}\n"
         "simulation: {duration: 1 s, step: 1 ms, output_interval: 1 ms}\n";
  const fs::path out = biofid::testing::FreshTestPath("biofid_unstable_out");
  const CommandRun blown =
      RunBiofid("simulate '" + model.string() + "' --out '" + out.string() + "'");
  INFO(blown.output);
  CHECK(blown.exit_code == 1);
  CHECK_THAT(blown.output, Contains("simulation failed at t = "));
  CHECK_THAT(Read(out / "summary.json"), Contains("\"status\": \"failed\""));
  const CommandRun list =
      RunBiofid("simulate solver/models/examples/sled_occupant.yaml --list-parameters");
  CHECK(list.exit_code == 0);
  CHECK_THAT(list.output, Contains("muscles/neck_extensor/max_stress  = 539366 Pa"));
}

}  // namespace
}  // namespace biofid
