// ISO/TS 18571 against the frozen reference vectors (data/rating-vectors, see its README).
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "core/csv.h"
#include "validation/ratings/iso18571.h"

namespace biofid::validation {
namespace {

// The vectors' agreed tolerance (README of the shared vectors).
constexpr double kVectorTol = 1e-6;

const std::string kDir = std::string(BIOFID_TEST_DATA_DIR) + "/rating-vectors/";

Signal LoadSignal(const std::string& file) {
  const CsvTable t = ReadCsv(kDir + file);
  Diagnostics diag;
  Signal s{.name = file,
           .dimension = Dimension::Force(),
           .time = NumericColumn(t, 0, &diag),
           .value = NumericColumn(t, 1, &diag)};
  diag.ThrowIfAny();
  return s;
}

// The vectors were written by Python's json module, which emits bare Infinity/NaN for
// non-finite numbers (not JSON); they are read as strings here, the files stay untouched.
nlohmann::json LoadJson(const std::string& file) {
  std::ifstream in(kDir + file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const std::string token : {"-Infinity", "Infinity", "NaN"}) {
    for (size_t at = 0; (at = text.find(": " + token, at)) != std::string::npos;) {
      text.replace(at, token.size() + 2, ": \"" + token + "\"");
      at += token.size() + 4;
    }
  }
  return nlohmann::json::parse(text);
}

double Sub(const RatingResult& r, const std::string& name) {
  for (const SubScore& s : r.subscores) {
    if (s.name == name) return s.value;
  }
  FAIL("no subscore " << name);
  return 0;
}

bool HasSub(const RatingResult& r, const std::string& name) {
  for (const SubScore& s : r.subscores) {
    if (s.name == name) return true;
  }
  return false;
}

TEST_CASE("every reference vector with an agreed answer is reproduced to 1e-6") {
  const nlohmann::json index = LoadJson("index.json");
  REQUIRE(index.size() == 25);
  int compared = 0;
  for (const auto& entry : index) {
    const std::string id = entry["id"];
    const nlohmann::json v = LoadJson(entry["json"]);
    if (!v["expected"]["R"].is_number()) continue;  // 18, 19: no agreed answer
    INFO("vector " << id);
    const Signal ref = LoadSignal(v["reference_csv"]);
    const Signal cand = LoadSignal(v["candidate_csv"]);
    const RatingResult r = RateIso18571(ref, cand, {});
    for (const char* key : {"Z", "EP", "EM", "ES", "R"}) {
      INFO(key);
      CHECK_THAT(Sub(r, key),
                 Catch::Matchers::WithinAbs(v["expected"][key].get<double>(), kVectorTol));
    }
    CHECK(r.score == Sub(r, "R"));
    const nlohmann::json& tu = v["results"]["tugraz"];
    CHECK(Sub(r, "shift_samples") == tu["n_eps"].get<double>());
    CHECK(Sub(r, "samples") == v["input"]["n"].get<double>());
    CHECK(Sub(r, "dtw_path_length") == tu["dtw_path_length"].get<double>());
    if (tu["e_mag"].is_number()) {
      CHECK_THAT(Sub(r, "magnitude_error"),
                 Catch::Matchers::WithinAbs(tu["e_mag"].get<double>(), kVectorTol));
    }
    if (tu["e_slope"].is_number()) {
      CHECK_THAT(Sub(r, "slope_error"),
                 Catch::Matchers::WithinAbs(tu["e_slope"].get<double>(), kVectorTol));
    }
    CHECK(std::isfinite(r.score));
    ++compared;
  }
  CHECK(compared == 23);
}

TEST_CASE("a reference that is zero everywhere gets the documented answer with a warning") {
  // vector 18: the reference code gives Z = R = NaN; biofid: Z = fraction of exact agreement
  const nlohmann::json v = LoadJson("18_zero_reference.json");
  const Signal ref = LoadSignal(v["reference_csv"]);
  const Signal cand = LoadSignal(v["candidate_csv"]);
  const RatingResult r = RateIso18571(ref, cand, {});
  size_t equal = 0;
  for (size_t i = 0; i < ref.size(); ++i) equal += cand.value[i] == 0.0 ? 1 : 0;
  const double z = static_cast<double>(equal) / static_cast<double>(ref.size());
  CHECK_THAT(Sub(r, "Z"), Catch::Matchers::WithinAbs(z, 1e-15));
  CHECK(Sub(r, "EP") == 1.0);  // agreed with the reference
  CHECK(Sub(r, "EM") == 0.0);  // agreed
  CHECK(Sub(r, "ES") == 0.0);  // agreed
  CHECK_THAT(r.score, Catch::Matchers::WithinAbs(0.4 * z + 0.2, 1e-15));
  CHECK_FALSE(HasSub(r, "magnitude_error"));  // infinite in the reference: not reported
  REQUIRE_FALSE(r.warnings.empty());
  CHECK_THAT(r.warnings.front(), Catch::Matchers::Contains("zero everywhere"));
}

TEST_CASE("two signals that are both zero everywhere are identical: every score is 1") {
  const nlohmann::json v = LoadJson("19_both_zero.json");
  const RatingResult r =
      RateIso18571(LoadSignal(v["reference_csv"]), LoadSignal(v["candidate_csv"]), {});
  for (const char* key : {"Z", "EP", "EM", "ES", "R"}) CHECK(Sub(r, key) == 1.0);
  CHECK_FALSE(r.warnings.empty());
}

TEST_CASE("the DTW tie order matters on quantised data (vector 22)") {
  // algorithm.md: diagonal-first back-tracking gives E_M 0.969 instead of 0.982; this pins the
  // vertical, horizontal, diagonal order.
  const nlohmann::json v = LoadJson("22_quantized_ties.json");
  const RatingResult r =
      RateIso18571(LoadSignal(v["reference_csv"]), LoadSignal(v["candidate_csv"]), {});
  CHECK_THAT(Sub(r, "EM"), Catch::Matchers::WithinAbs(0.9818315287208662, kVectorTol));
}

}  // namespace
}  // namespace biofid::validation
