// The fast JSON parser reads what nlohmann reads, the same way, and refuses what it refuses —
// in particular every truncation of a document.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "reports/fast_json.h"
#include "reports/results_json.h"
#include "tests/reports/sample_run.h"

namespace biofid::reports {
namespace {

using nlohmann::json;

TEST_CASE("the fast parser builds the same value as nlohmann") {
  const std::vector<std::string> documents = {
      R"({"a": [1, -2, 3.5, -0.0, 1e-3, 2E+10, 18446744073709551615, -9223372036854775808, 1e400000000000000]})",
      R"({"s": "quote \" backslash \\ slash \/ \b\f\n\r\t \u00e9 \u20ac \ud83d\ude00 plain ü"})",
      R"([true, false, null, {}, [], [[[]]], {"k": {"k": {"k": 0}}}, ""])",
      "  \n\t {\"dup\": 1, \"dup\": 2}  \r\n",
      "12",
      "-0",
      "0.5e-7",
      "\"text\"",
      "4.9e-324",
      "1e-400",
  };
  for (const auto& d : documents) {
    INFO(d);
    if (d.find("1e400000000000000") != std::string::npos) {
      CHECK_THROWS_AS(ParseJsonFast(d), JsonSyntaxError);  // out of range: nlohmann refuses it too
      CHECK_THROWS(json::parse(d));
      continue;
    }
    CHECK(ParseJsonFast(d) == json::parse(d));
    CHECK(ParseJsonFast(d).dump() == json::parse(d).dump());  // same types (integer vs float) too
  }
}

TEST_CASE("a results file reads the same through both parsers") {
  const std::string text = ResultsToJson(testing::MakeSampleRun({.copies = 2, .samples = 301}));
  CHECK(ParseJsonFast(text) == json::parse(text));
}

TEST_CASE("every truncation of a document and malformed JSON are refused") {
  const std::string text =
      R"({"tests": [{"id": "a\u00e9", "x": [1.5, -2e3, 0], "ok": true, "n": null}], "v": 1})";
  for (size_t n = 0; n < text.size(); ++n) {
    INFO(text.substr(0, n));
    CHECK_THROWS_AS(ParseJsonFast(text.substr(0, n)), JsonSyntaxError);
  }
  for (const char* bad : {"01",
                          "+1",
                          ".5",
                          "1.",
                          "1e",
                          "-",
                          "[1,]",
                          "{\"a\":1,}",
                          "{a:1}",
                          "[1 2]",
                          "nul",
                          "tru",
                          "\"tab\there\"",
                          "\"\\x\"",
                          "\"\\ud800\"",
                          "\"\\udc00x\"",
                          "NaN",
                          "[1] [2]",
                          "'s'"}) {
    INFO(bad);
    CHECK_THROWS_AS(ParseJsonFast(bad), JsonSyntaxError);
    CHECK_THROWS(json::parse(bad));
  }
  try {
    ParseJsonFast("{\"a\": [1, 2");
    FAIL("no error");
  } catch (const JsonSyntaxError& e) {
    CHECK(e.offset() == 11);
    CHECK_THAT(e.what(), Catch::Contains("truncated?"));
  }
}

TEST_CASE("nesting is bounded") {
  CHECK_THROWS_WITH(ParseJsonFast(std::string(1000, '[') + std::string(1000, ']')),
                    Catch::Contains("nested too deeply"));
}

}  // namespace
}  // namespace biofid::reports
