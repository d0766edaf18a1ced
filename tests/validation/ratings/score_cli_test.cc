// End-to-end: `biofid score` on the frozen reference vectors (exit codes, text and JSON output).
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "tests/biofid_command.h"
#include "tests/test_dir.h"

namespace {

using biofid::testing::CommandRun;
using biofid::testing::RunBiofid;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

const std::string kVectors = std::string(BIOFID_TEST_DATA_DIR) + "/rating-vectors/";

std::string Pair(const std::string& id) {
  return kVectors + id + "_ref.csv " + kVectors + id + "_cand.csv";
}

TEST_CASE("biofid score --json prints Z, EP, EM, ES, R and the parameter hash") {
  const CommandRun r =
      RunBiofid("score --method iso18571 " + Pair("08_noise_shift_scale") + " --json");
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.output);
  CHECK_THAT(j["Z"].get<double>(), WithinAbs(0.9731719230246871, 1e-6));
  CHECK_THAT(j["EP"].get<double>(), WithinAbs(0.955044955044955, 1e-6));
  CHECK_THAT(j["EM"].get<double>(), WithinAbs(0.9509780760713674, 1e-6));
  CHECK_THAT(j["ES"].get<double>(), WithinAbs(0.5509433439577591, 1e-6));
  CHECK_THAT(j["R"].get<double>(), WithinAbs(0.8806620442246913, 1e-6));
  CHECK(j["parameters_hash"].get<std::string>().size() == 16);
  CHECK(j["grade"] == "good");
}

// The (time, value) rows of a reference vector.
std::vector<std::pair<std::string, double>> Rows(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::pair<std::string, double>> rows;
  while (std::getline(in, line)) {
    const size_t comma = line.find(',');
    rows.emplace_back(line.substr(0, comma), std::stod(line.substr(comma + 1)));
  }
  return rows;
}

nlohmann::json ScoreJson(const std::string& args) {
  const CommandRun r = RunBiofid("score --method iso18571 " + args + " --json");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  return nlohmann::json::parse(r.output);
}

TEST_CASE("iso18571 against a specimen set is the standard against the set's mean curve") {
  // three specimens whose mean is the reference vector: 0.5 x, 1 x and 1.5 x (exact in binary)
  const biofid::testing::TestDir dir("score_set_vs_mean");
  const std::string id = "08_noise_shift_scale";
  const auto rows = Rows(kVectors + id + "_ref.csv");
  std::ostringstream set, band, midline;
  set << "time,a,b,c\n";
  band << "time,lower,upper,mean\n";
  midline << "time,lower,upper\n";
  for (const auto& [t, v] : rows) {
    set << t << "," << fmt::format("{:.17g},{:.17g},{:.17g}", 0.5 * v, v, 1.5 * v) << "\n";
    // a band much wider than the standard's inner corridor: the standard ignores its width
    band << t << "," << fmt::format("{:.17g},{:.17g},{:.17g}", v - 40, v + 40, v) << "\n";
    midline << t << "," << fmt::format("{:.17g},{:.17g}", v - 40, v + 60) << "\n";
  }
  const std::string set_csv = dir.Write("set.csv", set.str()).string();
  const std::string band_csv = dir.Write("band.csv", band.str()).string();
  const std::string midline_csv = dir.Write("midline.csv", midline.str()).string();
  const std::string cand = kVectors + id + "_cand.csv";
  const nlohmann::json mean = ScoreJson(kVectors + id + "_ref.csv " + cand);
  const nlohmann::json of_set = ScoreJson("'" + set_csv + "' " + cand);
  const nlohmann::json of_band = ScoreJson("'" + band_csv + "' " + cand);
  for (const char* k : {"Z", "EP", "EM", "ES", "R"}) {
    INFO(k);
    CHECK_THAT(of_set[k].get<double>(), WithinAbs(mean[k].get<double>(), 1e-12));
    CHECK_THAT(of_band[k].get<double>(), WithinAbs(mean[k].get<double>(), 1e-12));
  }
  CHECK_THAT(mean["R"].get<double>(), WithinAbs(0.8806620442246913, 1e-6));  // the standard's
  // a band without a mean: refused, or rated against its midline only when asked, and named so
  const CommandRun refused = RunBiofid("score --method iso18571 '" + midline_csv + "' " + cand);
  CHECK(refused.exit_code == 2);
  CHECK_THAT(refused.output, Contains("no mean curve") && Contains("iso18571_band"));
  const nlohmann::json mid =
      ScoreJson("'" + midline_csv + "' " + cand + " --option reference=midline");
  CHECK_THAT(mid["parameters"].get<std::string>(), Contains("not a published mean"));
  CHECK(mid["R"].get<double>() != mean["R"].get<double>());
}

TEST_CASE("biofid score --resample rates a non-uniform or float-rounded reference as uniform") {
  // the same piecewise-linear reference, sampled two other ways: with extra samples at the
  // midpoints of some intervals (non-uniform; the midpoints lie on the line, so resampling
  // onto the 0.1 ms grid gives the original samples back), and with times in single precision
  // (float-rounded, as a logger writing float32 does: steps differ by up to 1e-4 of an interval)
  const biofid::testing::TestDir dir("score_resample");
  const std::string id = "08_noise_shift_scale";
  const auto rows = Rows(kVectors + id + "_ref.csv");
  std::ostringstream uneven, rounded;
  uneven << "time,value\n";
  rounded << "time,value\n";
  for (size_t i = 0; i < rows.size(); ++i) {
    const double t = std::stod(rows[i].first), v = rows[i].second;
    uneven << fmt::format("{:.17g},{:.17g}\n", t, v);
    if (i % 7 == 3 && i + 1 < rows.size()) {
      const double t1 = std::stod(rows[i + 1].first), v1 = rows[i + 1].second;
      uneven << fmt::format("{:.17g},{:.17g}\n", 0.5 * (t + t1), 0.5 * (v + v1));
    }
    rounded << fmt::format("{:.9g},{:.17g}\n", static_cast<float>(t), v);
  }
  const std::string cand = kVectors + id + "_cand.csv";
  const nlohmann::json uniform = ScoreJson(kVectors + id + "_ref.csv " + cand);
  struct Variant {
    std::string name, text;
    double tolerance;  // the midpoints change nothing; float32 times move samples by ~1e-8 s
  };
  for (const auto& [name, text, tolerance] :
       {Variant{"uneven.csv", uneven.str(), 1e-9}, Variant{"rounded.csv", rounded.str(), 1e-6}}) {
    INFO(name);
    const std::string ref = "'" + dir.Write(name, text).string() + "' ";
    // without --resample: refused, naming the option that fixes it
    const CommandRun refused = RunBiofid("score --method iso18571 " + ref + cand);
    CHECK(refused.exit_code == 2);
    CHECK_THAT(refused.output, Contains("uniformly sampled") && Contains("--resample"));
    const nlohmann::json resampled = ScoreJson(ref + cand + " --resample 0.1ms");
    for (const char* k : {"Z", "EP", "EM", "ES", "R"}) {
      INFO(k);
      CHECK_THAT(resampled[k].get<double>(), WithinAbs(uniform[k].get<double>(), tolerance));
    }
  }
}

TEST_CASE("biofid score rates a catalog response as the catalog does, on the same path") {
  // the catalog's run of a test with a specimen set made a band, a time band and an x-y band
  const biofid::testing::TestDir dir("score_both_ways");
  const std::string id = "viano1989_lateral_thorax_4.4ms";
  const CommandRun run =
      RunBiofid("run --quiet --only '" + id + "' --out '" + (dir / "run").string() + "'");
  INFO(run.output);
  REQUIRE(run.exit_code == 0);
  std::ifstream in(dir / "run" / "results.json");
  const nlohmann::json results = nlohmann::json::parse(in);
  const nlohmann::json& test = results["tests"][0];
  REQUIRE(test["id"] == id);
  // the processed response the ratings saw, written as a user would (SI, units in the header)
  const nlohmann::json* force = nullptr;
  const nlohmann::json* deflection = nullptr;
  for (const auto& c : test["channels"]) {
    if (c["name"] == "impactor_force") force = &c;
    if (c["name"] == "deflection") deflection = &c;
  }
  REQUIRE((force != nullptr && deflection != nullptr));
  std::ostringstream time_csv, xy_csv;
  time_csv << "time [s],force [N]\n";
  xy_csv << "time [s],deflection [m],force [N]\n";
  for (size_t i = 0; i < (*force)["time"].size(); ++i) {
    const double t = (*force)["time"][i], f = (*force)["value"][i], d = (*deflection)["value"][i];
    time_csv << fmt::format("{:.17g},{:.17g}\n", t, f);
    xy_csv << fmt::format("{:.17g},{:.17g},{:.17g}\n", t, d, f);
  }
  const std::string cand = "'" + dir.Write("force.csv", time_csv.str()).string() + "'";
  const std::string cand_xy = "'" + dir.Write("xy.csv", xy_csv.str()).string() + "'";
  auto file_of = [&](const std::string& corridor) {
    for (const auto& c : test["corridors"]) {
      if (c["id"] == corridor) return "'" + c["data_file"].get<std::string>() + "'";
    }
    FAIL("no corridor " << corridor);
    return std::string();
  };
  auto catalog_score = [&](const std::string& method, const std::string& corridor) {
    for (const auto& r : test["ratings"]) {
      if (r["method"] == method && r["corridor"] == corridor) return r["score"].get<double>();
    }
    FAIL("no rating " << method << " of " << corridor);
    return 0.0;
  };
  struct Case {
    std::string method, corridor, args;
  };
  const std::vector<Case> cases = {
      {"iso18571",
       "pmhs_force_time",
       file_of("pmhs_force_time") + " " + cand +
           " --specimens 17,36,40,41 --construct meansd --construct-option step=0.1ms"},
      {"peak",
       "pmhs_force_time",
       file_of("pmhs_force_time") + " " + cand +
           " --specimens 17,36,40,41 --construct meansd --construct-option step=0.1ms"},
      {"containment",
       "published_force_time",
       file_of("published_force_time") + " " + cand +
           " --lower LS_force_time_lower --upper LS_force_time_upper"},
      {"containment",
       "published_force_deflection",
       "--xy " + file_of("published_force_deflection") + " " + cand_xy +
           " --lower LS_force_deflection_lower --upper LS_force_deflection_upper"}};
  for (const Case& c : cases) {
    INFO(c.method << " of " << c.corridor);
    const CommandRun r = RunBiofid("score --method " + c.method + " " + c.args + " --json");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    const double score = nlohmann::json::parse(r.output)["score"].get<double>();
    CHECK_THAT(score, WithinAbs(catalog_score(c.method, c.corridor), 1e-12));
  }
}

TEST_CASE("biofid score prints the sub-scores as text, every method runs") {
  const CommandRun iso = RunBiofid("score " + Pair("04_shift_plus_2ms"));
  CHECK(iso.exit_code == 0);
  CHECK_THAT(iso.output, Contains("EP"));
  CHECK_THAT(iso.output, Contains("parameters hash"));
  for (const char* m : {"cora", "peak"}) {
    CHECK(
        RunBiofid(std::string("score --method ") + m + " " + Pair("04_shift_plus_2ms")).exit_code ==
        0);
  }
}

TEST_CASE("biofid score: bad input exits 2 with the rule broken") {
  const CommandRun unknown = RunBiofid("score " + Pair("01_identical_halfsine") + " --option kz=2");
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.output, Contains("did you mean 'k_z'?"));
  const CommandRun missing =
      RunBiofid("score /nonexistent.csv " + kVectors + "01_identical_halfsine_cand.csv");
  CHECK(missing.exit_code == 2);
  const CommandRun biorank = RunBiofid("score --method biorank " + Pair("01_identical_halfsine"));
  CHECK(biorank.exit_code == 2);
  CHECK_THAT(biorank.output, Contains("no SD"));
  const CommandRun method = RunBiofid("score --method nope " + Pair("01_identical_halfsine"));
  CHECK(method.exit_code == 2);
  // a time column that stops increasing is named by file, line and column
  const std::string bad = std::string(BIOFID_BINARY_DIR) + "/score_cli_test_bad.csv";
  FILE* f = fopen(bad.c_str(), "w");
  REQUIRE(f != nullptr);
  fputs("time,value\n0,1\n0.001,2\n0.001,3\n", f);
  fclose(f);
  const CommandRun order = RunBiofid("score " + bad + " " + bad);
  CHECK(order.exit_code == 2);
  CHECK_THAT(order.output, Contains("score_cli_test_bad.csv:4"));
  CHECK_THAT(order.output, Contains("does not increase"));
}

TEST_CASE("biofid score on an all-zero reference: a defined score with a warning, no NaN") {
  const CommandRun r = RunBiofid("score " + Pair("18_zero_reference") + " --json");
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.output);
  CHECK(j["R"].is_number());
  CHECK_FALSE(j["warnings"].empty());
}

}  // namespace
