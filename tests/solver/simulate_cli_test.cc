// End-to-end: `biofid simulate` as a user runs it.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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

// Rows of a channels.csv: the header, then numbers.
std::vector<std::vector<double>> Numbers(const std::string& csv, std::string* header) {
  std::istringstream in(csv);
  std::getline(in, *header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(std::move(row));
  }
  return rows;
}

TEST_CASE("the adaptive integrator that reuses its last stage computes the same solution") {
  // the fixture: the same run before the stage was reused (tests/solver/data/README.md)
  const testing::TestDir dir("simulate_fsal");
  const CommandRun r = RunBiofid(
      "simulate solver/models/examples/sled_occupant.yaml --integrator adaptive --duration '60 "
      "ms' --output-interval '1 ms' --out '" +
      (dir / "out").string() + "'");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  std::string header, before_header;
  const auto now = Numbers(Read(dir / "out/channels.csv"), &header);
  const auto before = Numbers(
      Read(fs::path(BIOFID_TEST_DATA_DIR) / "sled_occupant_adaptive_cd58516.csv"), &before_header);
  CHECK(header == before_header);
  REQUIRE(now.size() == before.size());
  REQUIRE(now.size() == 61);
  for (size_t c = 0; c < before.front().size(); ++c) {
    double scale = 1e-300, worst = 0;
    for (size_t i = 0; i < before.size(); ++i) {
      scale = std::max(scale, std::abs(before[i][c]));
      worst = std::max(worst, std::abs(now[i][c] - before[i][c]));
    }
    INFO("column " << c + 1 << ": largest difference " << worst << " of " << scale);
    // rounding: the last stage is evaluated at the step's end time, the next step's first
    // evaluation was at the output time, which can differ in the last bit
    CHECK(worst <= 1e-10 * scale);
  }
  // 978 steps and 521 rejected took 9975 evaluations before; each attempt now costs 6, not 7
  const std::string summary = Read(dir / "out/summary.json");
  CHECK_THAT(summary, Contains("\"steps\": 978"));
  CHECK_THAT(summary, Contains("\"rejected_steps\": 521"));
}

}  // namespace
}  // namespace biofid
