// results.json: the fields the report added to schema version 1 survive a round trip, and
// files written before them still read.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "core/diagnostics.h"
#include "reports/results_json.h"
#include "tests/reports/sample_run.h"

namespace biofid::reports {
namespace {

TEST_CASE("injury criteria, sweeps and the run id survive a round trip") {
  const RunResult run = testing::MakeSampleRun();
  const RunResult back = ParseResults(ResultsToJson(run), "mem.json");
  REQUIRE(back.tests.size() == run.tests.size());
  CHECK(back.run_id == "sample-run-0001");
  const auto& a = run.tests[0].injury_criteria;
  const auto& b = back.tests[0].injury_criteria;
  REQUIRE(b.size() == 2);
  CHECK(b[0].name == "VCmax");
  CHECK(b[0].value == Approx(a[0].value));
  CHECK(b[0].unit == "m/s");
  CHECK(b[0].limit == Approx(1.0));
  CHECK(b[0].risk == Approx(0.12));
  CHECK(b[0].risk_of == "AIS3+ thorax");
  CHECK_FALSE(b[1].risk.has_value());
  const auto& sweeps = back.tests[2].sweeps;
  REQUIRE(sweeps.size() == 1);
  CHECK(sweeps[0].x_dimension == Dimension::Velocity());
  CHECK(sweeps[0].y_unit == "kN");
  REQUIRE(sweeps[0].points.size() == 4);
  CHECK(sweeps[0].points[3].target_high == Approx(1300 * 6.5));
  CHECK(back.tests[4].error == run.tests[4].error);
}

TEST_CASE("a band built from specimen curves keeps them and how it was built") {
  RunResult run = testing::MakeSampleRun();
  auto& band = run.tests[0].corridors[0];
  corridors::SpecimenSet set;
  set.curves.push_back(
      testing::CurveOf("S1", Dimension::Time(), Dimension::Force(), {0, 0.01, 0.02}, {0, 4000, 0}));
  band.specimens = set;
  band.construction = "ARCGen: characteristic average, 1 SD ellipse envelope";
  const RunResult back = ParseResults(ResultsToJson(run), "mem.json");
  const auto& b = back.tests[0].corridors[0];
  CHECK(b.construction == band.construction);
  REQUIRE(b.specimens.has_value());
  REQUIRE(b.specimens->curves.size() == 1);
  CHECK(b.specimens->curves[0].name == "S1");
  CHECK(b.specimens->curves[0].y[1] == Approx(4000));
  CHECK_FALSE(back.tests[1].corridors[0].specimens.has_value());
}

TEST_CASE("a version-1 file without the added fields still reads") {
  nlohmann::json j = nlohmann::json::parse(ResultsToJson(testing::MakeSampleRun()));
  j.erase("run_id");
  for (auto& t : j["tests"]) {
    t.erase("injury_criteria");
    t.erase("sweeps");
    for (auto& c : t["corridors"]) {
      c.erase("construction");
      c.erase("built_from");
    }
  }
  const RunResult back = ParseResults(j.dump(), "old.json");
  CHECK(back.run_id.empty());
  CHECK(back.tests[0].injury_criteria.empty());
  CHECK(back.tests[2].sweeps.empty());
}

TEST_CASE("a non-finite injury value is refused when writing, not written as null") {
  RunResult run = testing::MakeSampleRun();
  run.tests[0].injury_criteria[0].value = std::nan("");
  CHECK_THROWS_WITH(ResultsToJson(run), Catch::Contains("non-finite injury criterion"));
}

}  // namespace
}  // namespace biofid::reports
