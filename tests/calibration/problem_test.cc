// The calibration problem file: strict reading and binding, one diagnostic per broken rule,
// each with file:line, key, value and rule.
#include <string>

#include <catch2/catch.hpp>

#include "calibration/problem.h"
#include "core/diagnostics.h"
#include "tests/calibration/fixture.h"

namespace biofid::calibration {
namespace {

using Catch::Matchers::Contains;

const char* kValid = R"(name: thorax
body_model: am50
parameters:
  - {path: thorax/stiffness, lower: 50 lb/in, upper: 1000 lb/in}
  - name: maxwell
    paths: [thorax/maxwell_stiffness]
    prior: {mean: 75 lb/in, sd: 40 lb/in}
tests:
  - {test: lebarbe2012_hub_4.3ms, weight: 2, corridors: [{id: force_deflection}]}
  - {test: lebarbe2012_hub_6.7ms}
held_out: [kroell1971_hub_16mph]
)";

const validation::Catalog& Catalog() {
  static const validation::Catalog c = testing::LoadRealCatalog();
  return c;
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("fixture text not found: " + from);
  return text.replace(at, from.size(), to);
}

// The InputError's text when binding `text` fails (the test fails if it binds).
std::string ErrorOf(const std::string& text) {
  try {
    LoadProblemFromString(text, "problem.yaml", Catalog());
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("the problem was accepted");
  return "";
}

TEST_CASE("a valid problem binds with SI values, scales and the tests' rated corridors") {
  const Problem p = LoadProblemFromString(kValid, "problem.yaml", Catalog());
  REQUIRE(p.parameters.size() == 2);
  const FreeParameter& k = p.parameters[0];
  CHECK(k.name == "thorax/stiffness");
  CHECK(k.lower == Approx(50 * 4.4482216152605 / 0.0254));
  CHECK(k.upper == Approx(1000 * 4.4482216152605 / 0.0254));
  CHECK(k.initial == Approx(150 * 4.4482216152605 / 0.0254));  // the body model's default
  CHECK(k.scale == Approx(k.initial));
  CHECK(p.parameters[1].name == "maxwell");
  CHECK(*p.parameters[1].prior_sd == Approx(40 * 4.4482216152605 / 0.0254));
  REQUIRE(p.tests.size() == 2);
  CHECK(p.tests[0].weight == 2);
  REQUIRE(p.tests[1].corridors.size() == 1);  // default: the corridors its ratings use
  CHECK(p.tests[1].corridors[0].id == "force_deflection");
  REQUIRE(p.held_out.size() == 1);
  CHECK(p.held_out[0]->spec.id == "kroell1971_hub_16mph");
  CHECK(p.backend == "ceres");
  CHECK(p.ceres.derivatives == "autodiff");
  const auto full = p.FullParametersAt({2.0, 1.0});
  CHECK(full[static_cast<size_t>(k.indices[0])] == Approx(2 * k.initial));
}

TEST_CASE("tied paths share one value") {
  const Problem p =
      LoadProblemFromString(Replace(kValid,
                                    "paths: [thorax/maxwell_stiffness]",
                                    "paths: [thorax/maxwell_stiffness, thorax/skin_stiffness]"),
                            "problem.yaml",
                            Catalog());
  REQUIRE(p.parameters[1].indices.size() == 2);
  const auto full = p.FullParametersAt({1.0, 3.0});
  CHECK(full[static_cast<size_t>(p.parameters[1].indices[0])] ==
        full[static_cast<size_t>(p.parameters[1].indices[1])]);
}

TEST_CASE("bad problems are refused with file:line, key, value and rule") {
  SECTION("an unknown key, with a suggestion") {
    const std::string e = ErrorOf(Replace(kValid, "held_out:", "held_in:"));
    CHECK_THAT(
        e,
        Contains("problem.yaml:11:1") && Contains("held_in: unknown key") && Contains("held_out"));
  }
  SECTION("an unknown parameter path") {
    const std::string e = ErrorOf(Replace(kValid, "thorax/stiffness,", "thorax/stifness,"));
    CHECK_THAT(e,
               Contains("problem.yaml:4:") &&
                   Contains("parameters[0].path = \"thorax/stifness\"") &&
                   Contains("no such parameter") && Contains("did you mean 'thorax/stiffness'"));
  }
  SECTION("bounds outside the declared bounds") {
    const std::string e = ErrorOf(Replace(kValid, "upper: 1000 lb/in", "upper: 3000 lb/in"));
    CHECK_THAT(e,
               Contains("problem.yaml:4:") && Contains("parameters[0].upper = \"3000 lb/in\"") &&
                   Contains("outside the declared bounds") &&
                   Contains("narrow the declared bounds"));
  }
  SECTION("a bound of the wrong dimension") {
    const std::string e = ErrorOf(Replace(kValid, "lower: 50 lb/in", "lower: 50 kg"));
    CHECK_THAT(e, Contains("parameters[0].lower = \"50 kg\""));
  }
  SECTION("lower above upper") {
    const std::string e =
        ErrorOf(Replace(kValid, "lower: 50 lb/in", "lower: 1000 lb/in, initial: 1000 lb/in"));
    CHECK_THAT(e, Contains("must be below the upper bound"));
  }
  SECTION("an initial value outside the bounds") {
    const std::string e = ErrorOf(Replace(kValid, "lower: 50 lb/in", "lower: 200 lb/in"));
    CHECK_THAT(
        e, Contains("parameters[0].initial") && Contains("start value lies outside the bounds"));
  }
  SECTION("one path moved twice") {
    const std::string e =
        ErrorOf(Replace(kValid, "paths: [thorax/maxwell_stiffness]", "paths: [thorax/stiffness]"));
    CHECK_THAT(e, Contains("is already moved by free parameter 'thorax/stiffness'"));
  }
  SECTION("tied paths of different dimensions") {
    const std::string e = ErrorOf(Replace(kValid,
                                          "paths: [thorax/maxwell_stiffness]",
                                          "paths: [thorax/maxwell_stiffness, thorax/spine_mass]"));
    CHECK_THAT(e, Contains("is a mass, but 'thorax/maxwell_stiffness' is a stiffness"));
  }
  SECTION("an unknown test") {
    const std::string e =
        ErrorOf(Replace(kValid, "test: lebarbe2012_hub_6.7ms", "test: lebarbe2012_hub_6.8ms"));
    CHECK_THAT(e,
               Contains("problem.yaml:10:") &&
                   Contains("tests[1].test = \"lebarbe2012_hub_6.8ms\"") &&
                   Contains("no such test in the catalog") &&
                   Contains("did you mean 'lebarbe2012_hub_6.7ms'"));
  }
  SECTION("an unknown corridor") {
    const std::string e =
        ErrorOf(Replace(kValid, "{id: force_deflection}", "{id: force_deflexion}"));
    CHECK_THAT(e,
               Contains("problem.yaml:9:") && Contains("has no such corridor") &&
                   Contains("did you mean 'force_deflection'"));
    CHECK_THAT(e, !Contains("no corridor of this test enters"));  // no follow-up noise
  }
  SECTION("an unknown channel") {
    const std::string e =
        ErrorOf(Replace(kValid,
                        "{test: lebarbe2012_hub_6.7ms}",
                        "{test: lebarbe2012_hub_6.7ms, channels: [impactor_forc]}"));
    CHECK_THAT(
        e, Contains("tests[1].channels[0] = \"impactor_forc\"") && Contains("has no such channel"));
  }
  SECTION("a fitted test held out by name") {
    const std::string e = ErrorOf(
        Replace(kValid, "held_out: [kroell1971_hub_16mph]", "held_out: [lebarbe2012_hub_4.3ms]"));
    CHECK_THAT(e, Contains("is both fitted (tests:) and held out"));
  }
  SECTION("a held-out pattern that matches nothing") {
    const std::string e =
        ErrorOf(Replace(kValid, "held_out: [kroell1971_hub_16mph]", "held_out: [no_such_test*]"));
    CHECK_THAT(e, Contains("held_out[0] = \"no_such_test*\"") && Contains("matches no test"));
  }
  SECTION("a score objective for Ceres") {
    const std::string e = ErrorOf(std::string(kValid) + "objective: {kind: score}\n");
    CHECK_THAT(e,
               Contains("objective.kind = \"score\"") && Contains("not smooth") &&
                   Contains("backend: nlopt"));
  }
  SECTION("an unknown optimiser") {
    const std::string e =
        ErrorOf(std::string(kValid) + "optimizer: {backend: nlopt, nlopt: {algorithm: lbfgs}}\n");
    CHECK_THAT(e, Contains("optimizer.nlopt.algorithm = \"lbfgs\"") && Contains("must be one of"));
  }
  SECTION("options for the other back end") {
    const std::string e = ErrorOf(std::string(kValid) +
                                  "optimizer: {backend: nlopt, ceres: {derivatives: numeric}}\n");
    CHECK_THAT(e, Contains("optimizer.ceres") && Contains("the back end is nlopt"));
  }
  SECTION("constraints for an algorithm that cannot take them") {
    const std::string e =
        ErrorOf(std::string(kValid) + "constraints: [{lhs: maxwell, rhs: thorax/stiffness}]\n");
    CHECK_THAT(e, Contains("cannot take constraints") && Contains("cobyla"));
  }
  SECTION("a corridor least squares cannot use") {
    validation::Catalog catalog = testing::LoadRealCatalog();
    testing::AddCorridor(&testing::FindTest(&catalog, "lebarbe2012_hub_6.7ms"),
                         "loose_specimens",
                         "specimens",
                         "chest_deflection",
                         "impactor_force",
                         {.id = "",
                          .x_dimension = Dimension::Length(),
                          .y_dimension = Dimension::Force(),
                          .shape = corridors::SpecimenSet{}});
    try {
      LoadProblemFromString(
          Replace(kValid,
                  "{test: lebarbe2012_hub_6.7ms}",
                  "{test: lebarbe2012_hub_6.7ms, corridors: [{id: loose_specimens}]}"),
          "problem.yaml",
          catalog);
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK_THAT(std::string(e.what()),
                 Contains("problem.yaml:10:") && Contains("loose_specimens") &&
                     Contains("specimen set has no band"));
    }
  }
  SECTION("per-corridor residuals with a score objective") {
    const std::string e = ErrorOf(
        Replace(std::string(kValid) + "objective: {kind: score}\noptimizer: {backend: nlopt}\n",
                "corridors: [{id: force_deflection}]",
                "corridors: [{id: force_deflection, residuals: peak}]"));
    CHECK_THAT(e,
               Contains("problem.yaml:9:") &&
                   Contains("corridors.force_deflection.residuals = \"peak\"") &&
                   Contains("least-squares objectives"));
  }
  SECTION("every problem at once") {
    const std::string e = ErrorOf(Replace(Replace(kValid, "thorax/stiffness,", "thorax/stifness,"),
                                          "test: lebarbe2012_hub_6.7ms",
                                          "test: nope"));
    CHECK_THAT(e, Contains("stifness") && Contains("nope"));
  }
}

TEST_CASE("residuals: peak makes one corridor a peak term in a least-squares problem") {
  const Problem p = LoadProblemFromString(
      Replace(Replace(kValid,
                      "corridors: [{id: force_deflection}]",
                      "corridors: [{id: force_deflection, residuals: peak}]"),
              "  - {test: lebarbe2012_hub_6.7ms}\n",
              "  - {test: lebarbe2012_hub_6.7ms}\n"
              "  - {test: ivarsson2009_femur_bending, corridors: [{id: impactor_force, residuals: "
              "peak}]}\n"),
      "problem.yaml",
      Catalog());
  REQUIRE(p.tests.size() == 3);
  CHECK(p.objective == ObjectiveKind::kLeastSquares);
  CHECK(p.tests[0].corridors[0].kind == TermKind::kPeak);
  CHECK(p.tests[1].corridors[0].kind == TermKind::kCorridor);  // the objective's default
  CHECK(p.tests[2].corridors[0].kind == TermKind::kPeak);      // a specimen set's peaks
}

TEST_CASE("a held-out pattern holds out every other test") {
  const Problem p =
      LoadProblemFromString(Replace(kValid, "held_out: [kroell1971_hub_16mph]", "held_out: ['*']"),
                            "problem.yaml",
                            Catalog());
  for (const auto* t : p.held_out) {
    CHECK(t->spec.id != "lebarbe2012_hub_4.3ms");
    CHECK(t->spec.id != "lebarbe2012_hub_6.7ms");
  }
  size_t am50 = 0;
  for (const auto& t : Catalog().tests) am50 += t.spec.model.body_model == "am50" ? 1 : 0;
  CHECK(p.held_out.size() == am50 - 2);
}

}  // namespace
}  // namespace biofid::calibration
