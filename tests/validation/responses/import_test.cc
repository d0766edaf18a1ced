// `biofid import` end to end, on load-case folders the tests write in the layout of
// saferhbm/validation: data/experiment_data/<case>.csv ((x, y) column pairs, ';', one header
// row; an upper/lower pair is a band) and data/processed/<model>/<case>/Dynasaur_output.csv
// (four header rows: object, channel, quantity, pint unit), inside a git checkout's .git folder
// files. The numbers are made up for the test; they are no one's data.

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>
#include <catch2/catch.hpp>

#include "core/atomic_file.h"
#include "reports/results_json.h"
#include "tests/biofid_command.h"
#include "tests/test_dir.h"

namespace biofid {
namespace {

using Catch::Matchers::Contains;
using testing::CommandRun;
using testing::RunBiofid;
using testing::TestDir;
namespace fs = std::filesystem;

std::string Quoted(const fs::path& p) { return "'" + p.string() + "'"; }

constexpr const char* kCommit = "0123456789abcdef0123456789abcdef01234567";

// An experiment file: two specimens and a band, force (kN) over time (ms).
std::string ExperimentCsv() {
  std::string s = "s1_t;s1_f;s2_t;s2_f;Corr_up_t;Corr_up_f;Corr_low_t;Corr_low_f\n";
  for (int i = 0; i <= 30; ++i) {
    const double t = i;  // ms
    const double f = t < 15 ? t / 5 : (30 - t) / 5;
    s += fmt::format("{};{};{};{};{};{};{};{}\n",
                     t,
                     0.9 * f,
                     t,
                     1.1 * f,
                     t,
                     1.3 * f + 0.1,
                     t,
                     std::max(0.0, 0.7 * f - 0.1));
  }
  return s;
}

// A Dynasaur output: impactor force in pint units (kg*mm/ms^2 = kN), a node displacement and
// the model's energy (a model check, not imported as a channel).
std::string DynasaurCsv(double gain) {
  std::string s =
      "IMPACTOR;IMPACTOR;Node_7;Node_7;MODEL;MODEL\n"
      "Contactforce_z;Contactforce_z;disp_x;disp_x;Total_Energy;Total_Energy\n"
      "time;force;time;displacement;time;energy\n"
      "millisecond;kilogram * millimeter / millisecond ** 2;millisecond;millimeter;millisecond;"
      "kilogram * millimeter ** 2 / millisecond ** 2\n";
  for (int i = 0; i <= 400; ++i) {
    const double t = 0.1 * i;
    const double f = t < 15 ? t / 5 : std::max(0.0, (30 - t) / 5);
    s += fmt::format("{};{};{};{};{};{}\n", t, gain * f, t, 0.5 * t, t, 1e-3 * t);
  }
  return s;
}

// A study folder inside a git checkout of github.com/someone/validation at kCommit.
fs::path WriteStudy(const TestDir& dir) {
  dir.Write("checkout/.git/HEAD", "ref: refs/heads/main\n");
  dir.Write("checkout/.git/refs/heads/main", std::string(kCommit) + "\n");
  dir.Write("checkout/.git/config",
            "[core]\n\tbare = false\n[remote \"origin\"]\n"
            "\turl = https://github.com/someone/validation.git\n");
  const fs::path study = dir / "checkout" / "validation" / "Doe-1999-Pelvis";
  dir.Write("checkout/validation/Doe-1999-Pelvis/data/experiment_data/dynamic.csv",
            ExperimentCsv());
  dir.Write(
      "checkout/validation/Doe-1999-Pelvis/data/processed/MODEL_A/dynamic/"
      "Dynasaur_output.csv",
      DynasaurCsv(1.0));
  dir.Write(
      "checkout/validation/Doe-1999-Pelvis/data/processed/MODEL_B_2.0/dynamic/"
      "Dynasaur_output.csv",
      DynasaurCsv(1.5));
  return study;
}

// Replaces every `from` in a file by `to`.
void Rename(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = ReadFile(file);
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  std::ofstream(file) << text;
}

// Fills in every draft field of a document with `values` (key path -> YAML text).
void FillIn(const fs::path& file, const std::map<std::string, std::string>& values) {
  YAML::Node root = YAML::LoadFile(file.string());
  for (const auto& [path, text] : values) {
    YAML::Node node = root;
    std::vector<std::string> keys;
    std::string key;
    for (char c : path) {
      if (c == '.') {
        keys.push_back(key);
        key.clear();
      } else {
        key += c;
      }
    }
    keys.push_back(key);
    for (size_t i = 0; i + 1 < keys.size(); ++i) {
      node.reset(std::isdigit(static_cast<unsigned char>(keys[i][0]))
                     ? node[static_cast<size_t>(std::stoul(keys[i]))]
                     : node[keys[i]]);
    }
    node[keys.back()] = YAML::Load(text);
  }
  YAML::Emitter out;
  out << root;
  std::ofstream(file) << out.c_str() << "\n";
}

TEST_CASE("import drafts an entry, its data with git provenance and a response set per model") {
  const TestDir dir("import");
  const fs::path study = WriteStudy(dir);
  const fs::path out = dir / "imported";
  const CommandRun import = RunBiofid("import " + Quoted(study) + " --out " + Quoted(out));
  INFO(import.output);
  REQUIRE(import.exit_code == 0);
  CHECK_THAT(import.output, Contains("1 draft test(s), 1 data file(s), 2 response set(s)"));

  const std::string id = "doe_1999_pelvis_dynamic";
  const fs::path entry = out / "catalog" / (id + ".yaml");
  const fs::path data = out / "corridors" / "data" / "doe_1999_pelvis" / "dynamic.csv";
  REQUIRE(fs::exists(entry));
  // the experiment file byte for byte, its provenance from the checkout
  CHECK(ReadFile(data) == ExperimentCsv());
  const YAML::Node prov = YAML::LoadFile(data.string() + ".provenance.yaml");
  CHECK(prov["source"]["repository"].as<std::string>() == "someone/validation");
  CHECK(prov["source"]["commit"].as<std::string>() == kCommit);
  CHECK(prov["source"]["path"].as<std::string>() ==
        "validation/Doe-1999-Pelvis/data/experiment_data/dynamic.csv");
  CHECK_THAT(prov["format"]["x_unit"].as<std::string>(), Contains("DRAFT:"));

  // what the files say is data: the band, the specimens, the outputs' channels and units
  const YAML::Node e = YAML::LoadFile(entry.string());
  CHECK(e["id"].as<std::string>() == id);
  CHECK_THAT(e["title"].as<std::string>(), Contains("DRAFT:"));
  CHECK_THAT(e["citation"]["year"].as<std::string>(), Contains("Doe-1999-Pelvis"));
  REQUIRE(e["channels"].size() == 2);  // the energy is a model check, not a channel
  CHECK(e["channels"][0]["name"].as<std::string>() == "impactor_contactforce_z");
  CHECK(e["channels"][0]["quantity"].as<std::string>() == "force");
  CHECK(e["channels"][1]["name"].as<std::string>() == "node_7_disp_x");
  CHECK(e["channels"][1]["quantity"].as<std::string>() == "length");
  REQUIRE(e["corridors"].size() == 2);
  CHECK(e["corridors"][0]["lower"].as<std::string>() == "Corr_low_t");
  CHECK(e["corridors"][0]["upper"].as<std::string>() == "Corr_up_t");
  CHECK(e["corridors"][1]["kind"].as<std::string>() == "specimens");
  CHECK(e["corridors"][1]["specimens"].as<std::vector<std::string>>() ==
        std::vector<std::string>{"s1_t", "s2_t"});
  const YAML::Node set =
      YAML::LoadFile((out / "responses" / "model_b_2.0" / "responses.yaml").string());
  CHECK(set["model"]["name"].as<std::string>() == "MODEL_B_2.0");
  CHECK(set["tests"][id]["channels"]["impactor_contactforce_z"]["entity"].as<std::string>() ==
        "IMPACTOR");
  CHECK(ReadFile(out / "responses" / "model_b_2.0" / "dynamic" / "Dynasaur_output.csv") ==
        DynasaurCsv(1.5));

  // lint lists every draft field at its file:line and refuses the draft
  const std::string catalog =
      " --catalog " + Quoted(out / "catalog") + " --data-root " + Quoted(out);
  const CommandRun lint = RunBiofid("lint" + catalog);
  INFO(lint.output);
  CHECK(lint.exit_code == 2);
  CHECK_THAT(lint.output, Contains(id + ".yaml:"));
  CHECK_THAT(lint.output, Contains("title"));
  CHECK_THAT(lint.output, Contains("DRAFT"));
  const CommandRun lint_set =
      RunBiofid("lint --responses " + Quoted(out / "responses" / "model_a"));
  CHECK(lint_set.exit_code == 2);
}

TEST_CASE("an imported draft, filled in, lints and rates each model's outputs") {
  const TestDir dir("import_fill");
  const fs::path study = WriteStudy(dir);
  const fs::path out = dir / "imported";
  REQUIRE(RunBiofid("import " + Quoted(study) + " --out " + Quoted(out)).exit_code == 0);
  const std::string id = "doe_1999_pelvis_dynamic";
  const fs::path data = out / "corridors" / "data" / "doe_1999_pelvis" / "dynamic.csv";
  // what a user fills in (made-up values for made-up data): the channels renamed to the
  // outputs of the model part (in the entry and the response sets), every draft value
  for (const fs::path& f : {out / "catalog" / (id + ".yaml"),
                            out / "responses" / "model_a" / "responses.yaml",
                            out / "responses" / "model_b_2.0" / "responses.yaml"}) {
    Rename(f, "impactor_contactforce_z", "impactor_force");
    Rename(f, "node_7_disp_x", "deflection");
  }
  FillIn(out / "catalog" / (id + ".yaml"),
         {{"title", "Test pelvis impact"},
          {"body_region", "pelvis"},
          {"subjects.type", "PMHS"},
          {"subjects.count", "2"},
          {"subjects.anthropometry.reference", "as tested"},
          {"citation.authors", "[Doe J.]"},
          {"citation.year", "1999"},
          {"citation.title", "A test"},
          {"citation.venue", "Nowhere"},
          {"citation.doi", "10.1234/test"},
          {"setup",
           "{hub_impact: {impactor: {mass: 23.4 kg, diameter: 15 cm, face: rigid flat}, "
           "speed: 5 m/s, location: lateral pelvis, duration: 40 ms}}"},
          {"model.part", "pelvis_lateral"},
          {"channels.0.description", "impactor force"},
          {"channels.1.description", "node displacement"},
          {"corridors.0.kind", "time_band"},
          {"corridors.0.x", "time"},
          {"corridors.0.y", "impactor_force"},
          {"corridors.0.description", "a band"},
          {"corridors.1.x", "time"},
          {"corridors.1.y", "impactor_force"},
          {"corridors.1.construct", "{method: meansd, step: 0.1 ms}"},
          {"corridors.1.description", "the specimens"},
          {"ratings",
           "[{method: containment, corridor: corr_t}, {method: peak, corridor: specimens}]"}});
  FillIn(data.string() + ".provenance.yaml",
         {{"original", "Doe J. (1999) A test."},
          {"source.by", "the test"},
          {"licence", "\"made up for a test\""},
          {"format.x_unit", "ms"},
          {"format.y_unit", "kN"}});
  const std::string catalog =
      " --catalog " + Quoted(out / "catalog") + " --data-root " + Quoted(out);
  const CommandRun lint = RunBiofid("lint" + catalog);
  INFO(lint.output);
  REQUIRE(lint.exit_code == 0);
  for (const std::string model : {"model_a", "model_b_2.0"}) {
    INFO(model);
    const fs::path set = out / "responses" / model;
    FillIn(set / "responses.yaml", {{"model.version", "\"1\""}, {"model.description", "a test"}});
    REQUIRE(RunBiofid("lint" + catalog + " --responses " + Quoted(set)).exit_code == 0);
    const CommandRun rate = RunBiofid("rate --quiet" + catalog + " --responses " + Quoted(set) +
                                      " --out " + Quoted(dir / ("rate_" + model)));
    INFO(rate.output);
    REQUIRE(rate.exit_code == 0);
    const reports::RunResult r = reports::ReadResults(dir / ("rate_" + model) / "results.json");
    REQUIRE(r.tests.size() == 1);
    CHECK(r.tests[0].score.has_value());
  }
}

TEST_CASE("the provenance names the commit of a worktree checkout with packed refs") {
  const TestDir dir("import_worktree");
  // the repository's own folder: its config and packed refs; the worktree's HEAD and commondir
  dir.Write("repo/.git/config",
            "[remote \"origin\"]\n\turl = git@gitlab.com:team/hbm-validation\n");
  dir.Write("repo/.git/packed-refs",
            "# pack-refs with: peeled fully-peeled sorted\n" + std::string(kCommit) +
                " refs/heads/work\n");
  dir.Write("repo/.git/worktrees/wt/HEAD", "ref: refs/heads/work\n");
  dir.Write("repo/.git/worktrees/wt/commondir", "../..\n");
  dir.Write("wt/.git", "gitdir: " + (dir / "repo/.git/worktrees/wt").string() + "\n");
  dir.Write("wt/Doe-1999-Pelvis/data/experiment_data/dynamic.csv", ExperimentCsv());
  const fs::path out = dir / "imported";
  const CommandRun import =
      RunBiofid("import " + Quoted(dir / "wt" / "Doe-1999-Pelvis") + " --out " + Quoted(out));
  INFO(import.output);
  REQUIRE(import.exit_code == 0);
  const YAML::Node prov =
      YAML::LoadFile((out / "corridors/data/doe_1999_pelvis/dynamic.csv.provenance.yaml").string());
  CHECK(prov["source"]["repository"].as<std::string>() == "team/hbm-validation");
  CHECK(prov["source"]["commit"].as<std::string>() == kCommit);
  CHECK(prov["source"]["path"].as<std::string>() ==
        "Doe-1999-Pelvis/data/experiment_data/dynamic.csv");
  // no model outputs: one draft entry rating against the experiment file, no response set
  CHECK_THAT(import.output, Contains("1 draft test(s), 1 data file(s), 0 response set(s)"));
}

TEST_CASE("import refuses a folder that is not in the layout, writing nothing") {
  const TestDir dir("import_bad");
  dir.Write("study/readme.txt", "nothing here\n");
  const fs::path out = dir / "imported";
  const CommandRun none = RunBiofid("import " + Quoted(dir / "study") + " --out " + Quoted(out));
  CHECK(none.exit_code == 2);
  CHECK_THAT(none.output, Contains("data/experiment_data"));
  CHECK_FALSE(fs::exists(out));
  dir.Write("study/data/experiment_data/odd.csv", "a;b;c\n1;2;3\n");
  const CommandRun odd = RunBiofid("import " + Quoted(dir / "study") + " --out " + Quoted(out));
  CHECK(odd.exit_code == 2);
  CHECK_THAT(odd.output, Contains("odd.csv:1"));
  CHECK_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace biofid
