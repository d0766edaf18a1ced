// End-to-end: `biofid rate` on response sets, as a user runs it. The property under test is the
// one the feature promises: the built-in solver's responses, written as a response set by
// `biofid run --export-responses` and rated by `biofid rate`, score exactly as `biofid run`
// scores them (to the rounding of the written numbers); tests the set does not cover are "not
// run"; a covered test whose file is broken errors alone, naming the test and the file.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <catch2/catch.hpp>

#include "core/source_tree.h"
#include "reports/results_json.h"
#include "tests/biofid_command.h"
#include "tests/test_dir.h"

namespace biofid {
namespace {

using Catch::Matchers::Contains;
using testing::CommandRun;
using testing::RunBiofid;
using testing::TestDir;
using validation::CaseResult;
using validation::CaseStatus;
namespace fs = std::filesystem;

std::string Quoted(const fs::path& p) { return "'" + p.string() + "'"; }

std::map<std::string, const CaseResult*> ById(const reports::RunResult& run) {
  std::map<std::string, const CaseResult*> out;
  for (const auto& t : run.tests) out[t.id] = &t;
  return out;
}

bool Near(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a)); }

// Every score of `rated` equals `run`'s: status, test score, each rating's score and subscores,
// each injury criterion's value.
void CheckSameScores(const CaseResult& run, const CaseResult& rated) {
  INFO(run.id);
  CHECK(rated.status == run.status);
  REQUIRE(rated.score.has_value() == run.score.has_value());
  if (run.score) CHECK(Near(*rated.score, *run.score));
  REQUIRE(rated.ratings.size() == run.ratings.size());
  for (size_t i = 0; i < run.ratings.size(); ++i) {
    const auto& a = run.ratings[i].result;
    const auto& b = rated.ratings[i].result;
    INFO("rating " << i << " " << run.ratings[i].spec.method);
    REQUIRE(a.has_value() == b.has_value());
    if (!a) continue;
    CHECK(Near(b->score, a->score));
    REQUIRE(b->subscores.size() == a->subscores.size());
    for (size_t k = 0; k < a->subscores.size(); ++k) {
      CHECK(Near(b->subscores[k].value, a->subscores[k].value));
    }
  }
  REQUIRE(rated.injury_criteria.size() == run.injury_criteria.size());
  for (size_t i = 0; i < run.injury_criteria.size(); ++i) {
    INFO(run.injury_criteria[i].name);
    CHECK(Near(rated.injury_criteria[i].value, run.injury_criteria[i].value));
  }
}

TEST_CASE("rate on the responses run exported scores what run scored, in every export format") {
  for (const std::string format : {"iso-mme", "csv"}) {
    INFO(format);
    const TestDir dir("rate_export");
    const CommandRun run =
        RunBiofid("run --quiet --out " + Quoted(dir / "run") + " --export-responses " +
                  Quoted(dir / "set") + " --format " + format);
    INFO(run.output);
    REQUIRE(run.exit_code == 0);
    const CommandRun rate = RunBiofid("rate --quiet --responses " + Quoted(dir / "set") +
                                      " --out " + Quoted(dir / "rate"));
    INFO(rate.output);
    REQUIRE(rate.exit_code == 0);
    const reports::RunResult ran = reports::ReadResults(dir / "run" / "results.json");
    const reports::RunResult rated = reports::ReadResults(dir / "rate" / "results.json");
    CHECK(rated.model.source == "responses");
    CHECK(rated.model.name == "biofid");
    CHECK_FALSE(rated.responses.empty());
    const auto by_id = ById(rated);
    REQUIRE(by_id.size() == ran.tests.size());
    int scored = 0;
    for (const auto& t : ran.tests) {
      REQUIRE(by_id.count(t.id) == 1);
      CheckSameScores(t, *by_id.at(t.id));
      if (t.score) ++scored;
    }
    CHECK(scored >= 10);  // the property is checked on real scores, not on empty tests
  }
}

TEST_CASE("the example response set rates to the scores run gives, the rest not run") {
  const fs::path example = SourceDir() / "examples" / "responses";
  const TestDir dir("rate_example");
  // the generating command of examples/README.md, but into a temporary folder
  const CommandRun run =
      RunBiofid("run --quiet --only 'lebarbe2012_hub*' --out " + Quoted(dir / "run") +
                " --export-responses " + Quoted(dir / "set"));
  INFO(run.output);
  REQUIRE(run.exit_code == 0);
  const CommandRun rate =
      RunBiofid("rate --quiet --responses " + Quoted(example) + " --out " + Quoted(dir / "rate"));
  INFO(rate.output);
  REQUIRE(rate.exit_code == 0);
  const reports::RunResult ran = reports::ReadResults(dir / "run" / "results.json");
  const reports::RunResult rated = reports::ReadResults(dir / "rate" / "results.json");
  REQUIRE(ran.tests.size() == 2);
  const auto by_id = ById(rated);
  for (const auto& t : ran.tests) {
    INFO(
        "if biofid's model or catalog changed on purpose, regenerate the example with the "
        "command in examples/README.md");
    REQUIRE(t.score.has_value());
    CheckSameScores(t, *by_id.at(t.id));
  }
  int not_run = 0;
  for (const auto& t : rated.tests) {
    if (t.id.rfind("lebarbe2012_hub", 0) == 0) continue;
    INFO(t.id);
    CHECK(t.status == CaseStatus::kNotRun);
    CHECK_FALSE(t.score.has_value());
    ++not_run;
  }
  CHECK(not_run == static_cast<int>(rated.tests.size()) - 2);
  CHECK(reports::CountStatuses(rated.tests).not_run == not_run);
  CHECK(reports::CountStatuses(rated.tests).passed + reports::CountStatuses(rated.tests).failed ==
        2);
  // lint reads every file of the example
  const CommandRun lint = RunBiofid("lint --responses " + Quoted(example));
  INFO(lint.output);
  CHECK(lint.exit_code == 0);
}

TEST_CASE("a covered test whose channel file is missing errors alone, naming test and file") {
  const TestDir dir("rate_missing");
  REQUIRE(RunBiofid("run --quiet --only 'lebarbe2012_hub*' --out " + Quoted(dir / "run") +
                    " --export-responses " + Quoted(dir / "set"))
              .exit_code == 0);
  const fs::path gone =
      dir / "set" / "lebarbe2012_hub_6_7ms" / "Channel" / "lebarbe2012_hub_6_7ms.002";
  REQUIRE(fs::remove(gone));
  const CommandRun rate = RunBiofid("rate --quiet --responses " + Quoted(dir / "set") + " --out " +
                                    Quoted(dir / "rate"));
  INFO(rate.output);
  CHECK(rate.exit_code == 1);  // an errored test is a negative verdict, not bad input
  const reports::RunResult rated = reports::ReadResults(dir / "rate" / "results.json");
  const auto by_id = ById(rated);
  const CaseResult& broken = *by_id.at("lebarbe2012_hub_6.7ms");
  CHECK(broken.status == CaseStatus::kErrored);
  CHECK_THAT(broken.error, Contains("lebarbe2012_hub_6_7ms.002"));
  const reports::RunResult ran = reports::ReadResults(dir / "run" / "results.json");
  for (const auto& t : ran.tests) {
    if (t.id == "lebarbe2012_hub_4.3ms") CheckSameScores(t, *by_id.at(t.id));
  }
  // lint names the test and the file too, and exits as for bad input
  const CommandRun lint = RunBiofid("lint --responses " + Quoted(dir / "set"));
  CHECK(lint.exit_code == 2);
  CHECK_THAT(lint.output, Contains("lebarbe2012_hub_6.7ms"));
  CHECK_THAT(lint.output, Contains("lebarbe2012_hub_6_7ms.002"));
}

// An ISO-MME channel file cut to its first `samples` samples, as a run that stopped writes it.
void CutChannelFile(const fs::path& file, size_t samples) {
  std::ifstream in(file);
  std::string text, line;
  size_t values = 0;
  bool header = true;
  while (std::getline(in, line) && values < samples) {
    if (line.rfind("Data source", 0) == 0) header = false;
    if (line.rfind("Number of samples", 0) == 0) {
      line = line.substr(0, line.find(':') + 1) + std::to_string(samples);
    } else if (!header && line.rfind("Data source", 0) != 0) {
      ++values;
    }
    text += line + "\n";
  }
  in.close();
  std::ofstream(file) << text;
}

TEST_CASE("a cross-plot response whose run stopped while loading errors, naming the corridor") {
  // the Lebarbé tests are rated on a force-deflection cross-plot: no time window to fall short
  // of, so a run that stopped at 5 ms would be rated on its first millimetres and could pass
  const TestDir dir("rate_cut_xy");
  REQUIRE(RunBiofid("run --quiet --only 'lebarbe2012_hub*' --out " + Quoted(dir / "run") +
                    " --export-responses " + Quoted(dir / "set"))
              .exit_code == 0);
  const fs::path channels = dir / "set" / "lebarbe2012_hub_6_7ms" / "Channel";
  for (const char* file : {"lebarbe2012_hub_6_7ms.001", "lebarbe2012_hub_6_7ms.002"}) {
    CutChannelFile(channels / file, 50);  // 5 ms of an 80 ms test
  }
  const CommandRun rate = RunBiofid("rate --quiet --responses " + Quoted(dir / "set") + " --out " +
                                    Quoted(dir / "rate"));
  INFO(rate.output);
  CHECK(rate.exit_code == 1);
  const auto rated = reports::ReadResults(dir / "rate" / "results.json");
  const auto by_id = ById(rated);
  const CaseResult& cut = *by_id.at("lebarbe2012_hub_6.7ms");
  CHECK(cut.status == CaseStatus::kErrored);
  CHECK_THAT(cut.error, Contains("force_deflection") && Contains("cut off"));
  CHECK(by_id.at("lebarbe2012_hub_4.3ms")->status != CaseStatus::kErrored);
}

TEST_CASE("a response set naming a test the catalog lacks is refused with a did-you-mean") {
  const TestDir dir("rate_unknown");
  dir.Write("set/responses.yaml",
            "model: {name: theirs, version: \"1\", description: a model}\n"
            "format: csv\n"
            "tests:\n"
            "  lebarbe2012_hub_4.3mps:\n"
            "    file: a.csv\n"
            "    channels:\n"
            "      impactor_force: {entity: force}\n");
  const CommandRun rate = RunBiofid("rate --quiet --responses " + Quoted(dir / "set") + " --out " +
                                    Quoted(dir / "rate"));
  INFO(rate.output);
  CHECK(rate.exit_code == 2);
  CHECK_THAT(rate.output, Contains("responses.yaml:5:5: tests.lebarbe2012_hub_4.3mps"));
  CHECK_THAT(rate.output, Contains("lebarbe2012_hub_4.3ms"));
  CHECK_FALSE(fs::exists(dir / "rate"));
}

}  // namespace
}  // namespace biofid
