// The sled setup kinds on the shipped body model: what each feeds the part (pulse, braking, T1
// motion, state/active), the axis conventions, derivatives, and the setups they refuse.

#include <cmath>
#include <string>

#include <fmt/format.h>
#include <catch2/catch.hpp>

#include "tests/validation/components/fixture.h"

namespace biofid::validation {
namespace {

using Catch::Matchers::Contains;
using testing::Channel;
using testing::Make;
using testing::MakeTest;
using testing::Refusal;
using testing::Run;

TestCase WithState(TestCase t, const std::string& state) {
  t.model.state = state;
  return t;
}

// The NBDL input as the shipped entries give it, in the axes given.
std::string NbdlSetup(const std::string& z, const std::string& rotation) {
  const std::string dir = "corridors/data/sled_volunteer_pmhs/nbdl_15g_frontal/";
  return "  t1_motion:\n"
         "    x_acceleration: {file: " +
         dir +
         "T1_XAccel.csv, curve: pointwise_mean}\n"
         "    z_displacement: {file: " +
         dir +
         "T1_ZDisp.csv, curve: pointwise_mean}\n"
         "    rotation: {file: " +
         dir +
         "T1_YrotDisp.csv, curve: pointwise_mean}\n"
         "    axes: {z: " +
         z + ", rotation: " + rotation +
         "}\n"
         "    duration: 200 ms\n"
         "    description: NBDL 15 g";
}

TestCase Nbdl(const std::string& z = "up", const std::string& rotation = "flexion") {
  return MakeTest("head_neck", NbdlSetup(z, rotation));
}

// A short frontal sled run: a square 10 g pulse, optional extra setup lines.
TestCase Frontal(const std::string& extra = "",
                 const std::string& part = "occupant_frontal",
                 const std::string& belt = "{pretension: 50 N}") {
  return MakeTest(
      part,
      "  frontal_sled:\n"
      "    pulse:\n"
      "      table: {unit_x: ms, unit_y: g, points: [[0, 0], [5, -10], [40, -10], [45, 0]]}\n"
      "      source: test pulse\n"
      "    speed: 15 km/h\n"
      "    belt: " +
          belt +
          "\n"
          "    duration: 60 ms\n"
          "    description: test sled\n" +
          extra);
}

TEST_CASE("t1_motion: T1 follows the measured rotation and vertical displacement") {
  const auto e = Make(WithState(Nbdl(), "passive"));
  const auto t = Run(*e);
  // the NBDL T1 rotation is flexion positive; the axes turn the part's (extension positive)
  // output back, so t1_rotation is the record itself: 8.4 deg at 100 ms (pointwise mean)
  const double rot = testing::At(t.time, Channel(t, "t1_rotation"), 0.1);
  CHECK(rot * 180 / M_PI == Approx(8.4).margin(0.1));
  CHECK(testing::At(t.time, Channel(t, "t1_z"), 0.1) == Approx(4.2e-3).margin(1e-4));
}

TEST_CASE("t1_motion: the axes read the data in their convention and write the outputs in it") {
  // the same T1 rise, once in data that count z up and once in data that count z down
  auto with_z = [](const std::string& z, double sign) {
    std::string setup = NbdlSetup(z, "flexion");
    const std::string file_z =
        "{file: corridors/data/sled_volunteer_pmhs/nbdl_15g_frontal/"
        "T1_ZDisp.csv, curve: pointwise_mean}";
    const std::string table_z = fmt::format(
        "{{table: {{unit_x: ms, unit_y: mm, points: [[0, 0], [100, {}], [200, {}]]}}, "
        "source: test}}",
        20 * sign,
        40 * sign);
    setup.replace(setup.find(file_z), file_z.size(), table_z);
    return WithState(MakeTest("head_neck", setup), "passive");
  };
  const auto up = Run(*Make(with_z("up", 1)));
  const auto down = Run(*Make(with_z("down", -1)));
  const auto& zu = Channel(up, "head_cg_z");
  const auto& zd = Channel(down, "head_cg_z");
  REQUIRE(zu.size() == zd.size());
  for (size_t k = 0; k < zu.size(); k += 50) {
    CHECK(zd[k] == Approx(-zu[k]).margin(1e-12));
    CHECK(Channel(down, "head_cg_x")[k] == Approx(Channel(up, "head_cg_x")[k]).margin(1e-12));
    CHECK(Channel(down, "t1_z")[k] == Approx(-Channel(up, "t1_z")[k]).margin(1e-12));
  }
  CHECK(testing::At(up.time, Channel(up, "t1_z"), 0.1) == Approx(0.02).margin(1e-6));
  CHECK(testing::Max(Channel(up, "head_rotation")) > 0.5);  // flexion positive: the head flexes
}

TEST_CASE("t1_motion: model.state switches the neck controller (active: muscles activate)") {
  const auto passive = Run(*Make(WithState(Nbdl(), "passive")));
  const auto active = Run(*Make(WithState(Nbdl(), "active")));
  const double a_passive = testing::Max(Channel(passive, "neck_extensor_activation"));
  const double a_active = testing::Max(Channel(active, "neck_extensor_activation"));
  CHECK(a_active > a_passive + 0.05);
  // the active neck holds the head back: less peak flexion
  CHECK(testing::Max(Channel(active, "head_rotation")) <
        testing::Max(Channel(passive, "head_rotation")));
}

TEST_CASE("frontal_sled: the occupant moves forward into the belt, which loads") {
  const auto t = Run(*Make(Frontal()));
  CHECK(t.time.front() == Approx(0.0).margin(1e-12));
  CHECK(testing::Max(Channel(t, "t1_x")) > 0.02);
  CHECK(testing::Max(Channel(t, "shoulder_belt_force")) > 500);
  CHECK(testing::Max(Channel(t, "head_acceleration")) > 0);
}

TEST_CASE("frontal_sled: braking comes before the crash, at negative times, and moves T1 forward") {
  const auto plain = Run(*Make(Frontal()));
  const auto braked =
      Run(*Make(Frontal("    braking: {deceleration: 8 m/s^2, duration: 200 ms}\n")));
  CHECK(braked.time.front() == Approx(-0.2).margin(1e-9));
  CHECK(braked.time.back() == Approx(plain.time.back()).margin(1e-9));
  // at the crash onset the braked occupant has already moved forward
  const double at_onset = testing::At(braked.time, Channel(braked, "t1_x"), 0.0);
  CHECK(at_onset > 1e-3);
  CHECK(testing::At(plain.time, Channel(plain, "t1_x"), 0.0) == Approx(0.0).margin(1e-6));
}

TEST_CASE("frontal_sled: a load limiter caps the shoulder belt force") {
  const auto free = Run(*Make(Frontal()));
  const auto limited =
      Run(*Make(Frontal("", "occupant_frontal", "{pretension: 50 N, shoulder_load_limit: 1 kN}")));
  CHECK(testing::Max(Channel(free, "shoulder_belt_force")) > 1500);
  CHECK(testing::Max(Channel(limited, "shoulder_belt_force")) < 1100);
  CHECK(testing::Max(Channel(limited, "shoulder_belt_payout")) > 0);
}

TEST_CASE("frontal_sled: derivative of the belt force by the thorax belt stiffness (Jet)") {
  const auto e = Make(Frontal());
  testing::CheckDerivative(*e, "thorax/belt_stiffness", "shoulder_belt_force", 350);
}

TEST_CASE("lateral_sled: a faster wall loads the plates harder") {
  auto make = [](const std::string& speed) {
    return MakeTest(
        "occupant_lateral",
        "  lateral_sled: {wall_speed: " + speed + ", duration: 40 ms, description: test wall}");
  };
  const auto slow = Run(*Make(make("3 m/s")));
  const auto fast = Run(*Make(make("8 m/s")));
  CHECK(testing::Max(Channel(fast, "thorax_plate_force")) >
        1.5 * testing::Max(Channel(slow, "thorax_plate_force")));
  CHECK(testing::Max(Channel(slow, "wall_force")) > 0);
}

TEST_CASE("the sled setups refuse parts and inputs they cannot drive") {
  CHECK_THAT(Refusal(MakeTest("occupant_frontal", NbdlSetup("up", "flexion"))),
             Contains("has no input") && Contains("use the head_neck part"));
  CHECK_THAT(Refusal(Frontal("", "head_neck")), Contains("setup"));
  CHECK_THAT(Refusal(Frontal("    excitations: {soleus: 20 %}\n")),
             Contains("no muscle group 'soleus'") && Contains("only braced_driver"));
  CHECK_THAT(Refusal(MakeTest("thorax_frontal",
                              "  lateral_sled: {wall_speed: 3 m/s, duration: 40 ms, "
                              "description: x}")),
             Contains("setup/wall_speed"));
}

TEST_CASE("a time history table needs its source, increasing times and a start at the onset") {
  auto pulse = [](const std::string& spec) {
    return MakeTest("occupant_frontal",
                    "  frontal_sled:\n    pulse: " + spec +
                        "\n    speed: 15 km/h\n    belt: {pretension: 50 N}\n"
                        "    duration: 60 ms\n    description: test sled\n");
  };
  CHECK_THAT(Refusal(pulse("{table: {unit_x: ms, unit_y: g, points: [[0, 0], [5, -10]]}}")),
             Contains("setup.frontal_sled.pulse.source") && Contains("needs the `source`"));
  CHECK_THAT(Refusal(pulse("{table: {unit_x: ms, unit_y: g, points: [[0, 0], [0, -10]]}, "
                           "source: x}")),
             Contains("pulse.table.points[1]") && Contains("increase strictly"));
  CHECK_THAT(Refusal(pulse("{table: {unit_x: ms, unit_y: g, points: [[-5, 0], [5, -10]]}, "
                           "source: x}")),
             Contains("times must be >= 0"));
  CHECK_THAT(Refusal(pulse("{table: {unit_x: ms, unit_y: kN, points: [[0, 0], [5, -10]]}, "
                           "source: x}")),
             Contains("pulse.table.unit_y"));
  CHECK_THAT(Refusal(pulse("{file: corridors/data/sled_volunteer_pmhs/nbdl_15g_frontal/"
                           "T1_XAccel.csv, curve: pointwise_maen}")),
             Contains("pointwise_mean"));
}

}  // namespace
}  // namespace biofid::validation
