#include "core/yaml_archive.h"

#include <catch2/catch.hpp>

#include "core/schema_archive.h"

namespace biofid {
namespace {

using Catch::Matchers::Contains;

struct Impactor {
  double mass = 0;      // kg
  double diameter = 0;  // m
  std::string face = "rigid";
  template <class A>
  void Serialize(A* a) {
    a->Visit("mass", &mass, {.doc = "impactor mass", .unit = Dimension::Mass(), .gt = 0.0});
    a->Visit(
        "diameter", &diameter, {.doc = "face diameter", .unit = Dimension::Length(), .gt = 0.0});
    a->Visit("face", &face, {.doc = "face type", .optional = true, .one_of = {"rigid", "padded"}});
  }
};

struct Setup {
  std::string id;
  Impactor impactor;
  std::optional<double> speed;  // m/s
  std::vector<std::string> tags;
  int repeats = 1;
  template <class A>
  void Serialize(A* a) {
    a->Visit("id", &id, {.doc = "identifier", .pattern = "[a-z0-9_.]+"});
    a->Visit("impactor", &impactor, {.doc = "the impactor"});
    a->Visit("speed", &speed, {.doc = "impact speed", .unit = Dimension::Velocity(), .gt = 0.0});
    a->Visit("tags", &tags, {.optional = true});
    a->Visit("repeats", &repeats, {.optional = true, .ge = 1});
  }
};

Setup Read(const std::string& text, Diagnostics* diag) {
  return ReadYaml<Setup>(LoadYamlString(text, "case.yaml", diag), "case.yaml", diag);
}

TEST_CASE("a valid document is read into SI values") {
  Diagnostics diag;
  const Setup s =
      Read("id: hub_4.3\nimpactor: {mass: 23.4 kg, diameter: 6 in}\nspeed: 16 mph\n", &diag);
  INFO(diag.Format());
  REQUIRE(diag.empty());
  CHECK(s.impactor.mass == Approx(23.4));
  CHECK(s.impactor.diameter == Approx(0.1524));
  CHECK(s.impactor.face == "rigid");
  CHECK(*s.speed == Approx(7.15264));
  CHECK(s.repeats == 1);
}

TEST_CASE("every problem in a file is reported at once with line and column") {
  Diagnostics diag;
  Read(
      "id: Hub\n"
      "impactor:\n"
      "  mass: -23.4 kg\n"
      "  diameter: 152 furlongs\n"
      "  face: rigd\n"
      "sped: 4.3 m/s\n"
      "repeats: 0\n",
      &diag);
  const std::string all = diag.Format();
  INFO(all);
  CHECK_THAT(all, Contains("case.yaml:1:5: id = \"Hub\": must match the pattern"));
  CHECK_THAT(all, Contains("case.yaml:3:9: impactor.mass = \"-23.4 kg\": must be > 0 kg"));
  CHECK_THAT(all, Contains("case.yaml:4:13: impactor.diameter = \"152 furlongs\": unknown unit"));
  CHECK_THAT(
      all,
      Contains("impactor.face = \"rigd\": must be one of: rigid, padded (did you mean 'rigid'?)"));
  CHECK_THAT(all, Contains("case.yaml:6:1: sped: unknown key (did you mean 'speed'?)"));
  CHECK_THAT(all, Contains("repeats = \"0\": must be >= 1"));
  CHECK(diag.size() == 6);
}

TEST_CASE("missing required keys, wrong shapes and duplicates are errors") {
  Diagnostics diag;
  Read("id: a\nimpactor: 5\nid: b\ntags: x\n", &diag);
  const std::string all = diag.Format();
  INFO(all);
  CHECK_THAT(all, Contains("impactor = \"5\": must be a mapping"));
  CHECK_THAT(all, Contains("id: is given twice"));
  CHECK_THAT(all, Contains("tags = \"x\": must be a list"));

  Diagnostics missing;
  Read("id: a\nimpactor: {diameter: 1 m}\n", &missing);
  CHECK_THAT(missing.Format(), Contains("case.yaml:2:11: impactor.mass: is required but missing"));
}

TEST_CASE("malformed YAML reports the parser's position") {
  Diagnostics diag;
  Read("id: a\nimpactor: {mass: 1 kg\n", &diag);
  REQUIRE(diag.size() == 1);
  CHECK_THAT(diag.Format(), Contains("case.yaml:"));
  CHECK_THAT(diag.Format(), Contains("malformed YAML"));
}

TEST_CASE("a quantity needs its unit, and NaN is not a number") {
  Diagnostics diag;
  Read("id: a\nimpactor: {mass: 23.4, diameter: .nan m}\nspeed: .inf m/s\n", &diag);
  const std::string all = diag.Format();
  INFO(all);
  CHECK_THAT(all, Contains("impactor.mass = \"23.4\": missing unit"));
  CHECK_THAT(all, Contains("impactor.diameter"));
  CHECK_THAT(all, Contains("speed"));
  CHECK(diag.size() == 3);
}

TEST_CASE("the JSON schema comes from the same declaration") {
  const nlohmann::json s = MakeJsonSchema<Setup>("setup", "urn:test");
  CHECK(s["additionalProperties"] == false);
  CHECK(s["required"] == nlohmann::json::array({"id", "impactor"}));
  CHECK(s["properties"]["impactor"]["required"] == nlohmann::json::array({"mass", "diameter"}));
  CHECK(s["properties"]["impactor"]["properties"]["face"]["enum"] ==
        nlohmann::json::array({"rigid", "padded"}));
  CHECK(s["properties"]["speed"]["type"] == nlohmann::json::array({"number", "string"}));
  CHECK(s["properties"]["repeats"]["minimum"] == 1);
  CHECK(s["properties"]["tags"]["type"] == "array");
}

}  // namespace
}  // namespace biofid
