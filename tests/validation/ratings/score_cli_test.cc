// End-to-end: `biofid score` on the frozen reference vectors (exit codes, text and JSON output).
#include <array>
#include <cstdio>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

const std::string kBiofid = std::string(BIOFID_BINARY_DIR) + "/cli/biofid";
const std::string kVectors = std::string(BIOFID_TEST_DATA_DIR) + "/rating-vectors/";

struct Run {
  int exit_code = 0;
  std::string out;  // stdout and stderr
};

Run Biofid(const std::string& args) {
  Run r;
  FILE* p = popen((kBiofid + " " + args + " 2>&1").c_str(), "r");
  REQUIRE(p != nullptr);
  std::array<char, 4096> buf;
  while (fgets(buf.data(), buf.size(), p) != nullptr) r.out += buf.data();
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string Pair(const std::string& id) {
  return kVectors + id + "_ref.csv " + kVectors + id + "_cand.csv";
}

TEST_CASE("biofid score --json prints Z, EP, EM, ES, R and the parameter hash") {
  const Run r = Biofid("score --method iso18571 " + Pair("08_noise_shift_scale") + " --json");
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK_THAT(j["Z"].get<double>(), WithinAbs(0.9731719230246871, 1e-6));
  CHECK_THAT(j["EP"].get<double>(), WithinAbs(0.955044955044955, 1e-6));
  CHECK_THAT(j["EM"].get<double>(), WithinAbs(0.9509780760713674, 1e-6));
  CHECK_THAT(j["ES"].get<double>(), WithinAbs(0.5509433439577591, 1e-6));
  CHECK_THAT(j["R"].get<double>(), WithinAbs(0.8806620442246913, 1e-6));
  CHECK(j["parameters_hash"].get<std::string>().size() == 16);
  CHECK(j["grade"] == "good");
}

TEST_CASE("biofid score prints the sub-scores as text; every method runs") {
  const Run iso = Biofid("score " + Pair("04_shift_plus_2ms"));
  CHECK(iso.exit_code == 0);
  CHECK_THAT(iso.out, Contains("EP"));
  CHECK_THAT(iso.out, Contains("parameters hash"));
  for (const char* m : {"cora", "peak"}) {
    CHECK(Biofid(std::string("score --method ") + m + " " + Pair("04_shift_plus_2ms")).exit_code ==
          0);
  }
}

TEST_CASE("biofid score: bad input exits 2 with the rule broken") {
  const Run unknown = Biofid("score " + Pair("01_identical_halfsine") + " --option kz=2");
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.out, Contains("did you mean 'k_z'?"));
  const Run missing =
      Biofid("score /nonexistent.csv " + kVectors + "01_identical_halfsine_cand.csv");
  CHECK(missing.exit_code == 2);
  const Run biorank = Biofid("score --method biorank " + Pair("01_identical_halfsine"));
  CHECK(biorank.exit_code == 2);
  CHECK_THAT(biorank.out, Contains("no SD"));
  const Run method = Biofid("score --method nope " + Pair("01_identical_halfsine"));
  CHECK(method.exit_code == 2);
  // a time column that stops increasing is named by file, line and column
  const std::string bad = std::string(BIOFID_BINARY_DIR) + "/score_cli_test_bad.csv";
  FILE* f = fopen(bad.c_str(), "w");
  REQUIRE(f != nullptr);
  fputs("time,value\n0,1\n0.001,2\n0.001,3\n", f);
  fclose(f);
  const Run order = Biofid("score " + bad + " " + bad);
  CHECK(order.exit_code == 2);
  CHECK_THAT(order.out, Contains("score_cli_test_bad.csv:4:1"));
  CHECK_THAT(order.out, Contains("must increase"));
}

TEST_CASE("biofid score on an all-zero reference: a defined score with a warning, no NaN") {
  const Run r = Biofid("score " + Pair("18_zero_reference") + " --json");
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["R"].is_number());
  CHECK_FALSE(j["warnings"].empty());
}

}  // namespace
