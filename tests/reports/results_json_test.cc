// results.json: the fields the report added to schema version 1 survive a round trip, files
// written before them still read, and a file that is wrong anywhere is bad input naming where,
// never a crash or a silently wrong run.
#include <csignal>
#include <functional>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "core/diagnostics.h"
#include "reports/results_json.h"
#include "tests/reports/sample_run.h"
#include "tests/run_in_child.h"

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

TEST_CASE("a non-finite injury value aborts the writer (a bug), never written as null") {
  RunResult run = testing::MakeSampleRun();
  run.tests[0].injury_criteria[0].value = std::nan("");
  const auto out = ::biofid::testing::RunInChild([&] { ResultsToJson(run); });
  CHECK(out.signal == SIGABRT);
  CHECK_THAT(out.stderr_text, Catch::Contains("non-finite injury criterion"));
}

using Catch::Matchers::Contains;
using nlohmann::json;

json SampleJson(size_t samples = 801) {
  return json::parse(ResultsToJson(testing::MakeSampleRun({.samples = samples})));
}

// The message of the InputError that reading `j` throws, or "" when it reads.
std::string ReadError(const json& j) {
  try {
    ParseResults(j.dump(), "edited.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("a corridor with x_quantity but no y_quantity is bad input naming the key") {
  // issue 13.2: the reader used operator[] of a const json for a key it had not checked
  json j = SampleJson();
  json& corridor = j["tests"][0]["corridors"][0];
  REQUIRE(corridor.contains("x_quantity"));
  corridor.erase("y_quantity");
  const std::string error = ReadError(j);
  CHECK_THAT(error, Contains("edited.json") && Contains("tests[0].corridors[0]"));
  CHECK_THAT(error, Contains("y_quantity"));
}

TEST_CASE("a wrong-typed schema or schema_version is bad input") {
  for (const json& schema : {json(5), json(nullptr), json::array()}) {
    json j = SampleJson();
    j["schema"] = schema;
    CHECK_THAT(ReadError(j), Contains("schema"));
  }
  for (const json& version : {json("1"), json(1.5), json(nullptr), json::object()}) {
    json j = SampleJson();
    j["schema_version"] = version;
    CHECK_THAT(ReadError(j), Contains("schema_version"));
  }
  json j = SampleJson();
  j.erase("schema_version");
  CHECK_THAT(ReadError(j), Contains("schema_version"));
}

TEST_CASE("tests that is not an array is bad input, not a run of no tests") {
  // issue 13.6: `tests: {}` read as a 0-test run, and the report said all was well
  for (const json& tests : {json::object(), json(3), json("tests"), json(nullptr)}) {
    json j = SampleJson();
    j["tests"] = tests;
    CHECK_THAT(ReadError(j), Contains("tests") && Contains("must be an array"));
  }
  json j = SampleJson();
  j["tests"][1] = 7;
  CHECK_THAT(ReadError(j), Contains("tests[1]") && Contains("must be an object"));
}

TEST_CASE("numbers that JSON allows but a run cannot hold are refused") {
  json j = SampleJson(5);
  j["tests"][0]["channels"][0]["value"][2] = nullptr;  // how nlohmann writes an infinity
  CHECK_THAT(ReadError(j), Contains("tests[0].channels[0].value[2]"));
  std::string text = j.dump();
  text.replace(text.find("null"), 4, "1e999");  // beyond double: JSON allows it, a run cannot
  CHECK_THROWS_AS(ParseResults(text, "edited.json"), InputError);
  j = SampleJson(5);
  j["tests"][0]["channels"][0]["time"][1] = "0.1";
  CHECK_THAT(ReadError(j), Contains("tests[0].channels[0].time[1]") && Contains("number"));
  j = SampleJson(5);
  j["tests"][0]["status"] = "fine";
  CHECK_THAT(ReadError(j), Contains("tests[0].status") && Contains("fine"));
  j = SampleJson(5);
  j["tests"][0]["channels"][0]["quantity"] = "pressure-ish";
  CHECK_THAT(ReadError(j), Contains("tests[0].channels[0].quantity"));
}

// Every place of a small file, in turn: the key removed, or its value of another type. Reading
// must either succeed (an optional key) or throw InputError — never another exception, a crash
// or undefined behaviour (run the tests with BIOFID_SANITIZE=ON to see the last).
void ForEachEdit(const json& root, const std::function<void(const json&, const std::string&)>& f) {
  std::function<void(const json::json_pointer&, const json&)> walk =
      [&](const json::json_pointer& at, const json& node) {
        const auto others = [&](const json& v) {
          if (v.is_string()) return std::vector<json>{json(7), json::array()};
          if (v.is_number()) return std::vector<json>{json("x"), json(nullptr), json(true)};
          if (v.is_boolean()) return std::vector<json>{json("x"), json(1)};
          if (v.is_array()) return std::vector<json>{json::object(), json(1)};
          if (v.is_object()) return std::vector<json>{json::array(), json("x")};
          return std::vector<json>{json::array(), json("x")};
        };
        if (node.is_object()) {
          for (const auto& [key, value] : node.items()) {
            json removed = root;
            removed[at].erase(key);
            f(removed, (at / key).to_string() + " removed");
            for (const json& other : others(value)) {
              json changed = root;
              changed[at / key] = other;
              f(changed, (at / key).to_string() + " = " + other.dump());
            }
            walk(at / key, value);
          }
        } else if (node.is_array() && !node.empty()) {
          // every element of an array of objects (each kind of test, corridor, rating); the
          // first of an array of numbers stands for the rest
          const size_t n = node[0].is_object() ? node.size() : 1;
          for (size_t i = 0; i < n; ++i) {
            for (const json& other : others(node[i])) {
              json changed = root;
              changed[at / i] = other;
              f(changed, (at / i).to_string() + " = " + other.dump());
            }
            walk(at / i, node[i]);
          }
        }
      };
  walk(json::json_pointer(), root);
}

TEST_CASE("any key removed or of another type is refused or read and never crashes") {
  const json root = SampleJson(3);
  int edits = 0, refused = 0;
  ForEachEdit(root, [&](const json& edited, const std::string& what) {
    ++edits;
    INFO(what);
    try {
      ParseResults(edited.dump(), "edited.json");
    } catch (const InputError& e) {
      ++refused;
      CHECK_THAT(std::string(e.what()), Contains("edited.json"));
    } catch (const std::exception& e) {
      FAIL_CHECK("not InputError: " << e.what());
    }
  });
  INFO(refused << " of " << edits << " edits refused");
  CHECK(edits > 1500);  // every kind of test, corridor, rating, criterion and sweep
  CHECK(refused > edits / 2);
}

}  // namespace
}  // namespace biofid::reports
