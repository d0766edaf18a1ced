#include "validation/importer/import_source.h"

#include <algorithm>
#include <cctype>
#include <map>

#include <fmt/format.h>

#include "core/csv.h"
#include "core/diagnostics.h"
#include "validation/readers/formats.h"

namespace biofid::validation {
namespace {

namespace fs = std::filesystem;

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Splits a column header into its '_'/'-'/' ' separated words.
std::vector<std::string> Words(const std::string& name) {
  std::vector<std::string> out(1);
  for (char c : Lower(name)) {
    if (c == '_' || c == '-' || c == ' ') {
      if (!out.back().empty()) out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  if (out.back().empty()) out.pop_back();
  return out;
}

// "upper" or "lower" when a word of the header says it, and the header without that word.
std::pair<std::string, std::string> BoundOf(const std::string& header) {
  std::vector<std::string> words = Words(header);
  for (size_t i = 0; i < words.size(); ++i) {
    std::string role;
    if (words[i] == "up" || words[i] == "upper" || words[i] == "max" || words[i] == "high")
      role = "upper";
    if (words[i] == "low" || words[i] == "lower" || words[i] == "min") role = "lower";
    if (role.empty()) continue;
    words.erase(words.begin() + static_cast<long>(i));
    std::string rest;
    for (const auto& w : words) rest += (rest.empty() ? "" : "_") + w;
    return {role, rest};
  }
  return {"", ""};
}

ExperimentFile ReadExperiment(const fs::path& path) {
  const CsvTable t = ReadCsv(path, {.delimiter = 0, .header_rows = 1});
  ExperimentFile e{.path = path, .name = path.stem().string(), .delimiter = t.delimiter};
  const auto& header = t.header.front();
  if (header.size() < 2 || header.size() % 2 != 0) {
    ThrowInputError({.file = path.string(),
                     .line = 1,
                     .value = std::to_string(header.size()) + " columns",
                     .rule = "an experiment data file holds (x, y) column pairs: an even number "
                             "of columns",
                     .fix = "import a folder in the layout of saferhbm/validation"});
  }
  for (size_t i = 0; i + 1 < header.size(); i += 2) e.pairs.push_back({header[i], header[i + 1]});
  // bands: an upper and a lower pair with the same rest of the name
  std::map<std::string, std::pair<std::string, std::string>> bounds;  // rest -> lower, upper
  for (const auto& p : e.pairs) {
    const auto [role, rest] = BoundOf(p.x);
    if (role.empty()) continue;
    (role == "lower" ? bounds[rest].first : bounds[rest].second) = p.x;
  }
  std::vector<std::string> in_band;
  for (const auto& [rest, b] : bounds) {
    if (b.first.empty() || b.second.empty()) continue;
    e.bands.push_back({.id = rest.empty() ? "band" : rest, .lower = b.first, .upper = b.second});
    in_band.push_back(b.first);
    in_band.push_back(b.second);
  }
  for (const auto& p : e.pairs) {
    if (std::find(in_band.begin(), in_band.end(), p.x) == in_band.end()) e.specimens.push_back(p.x);
  }
  return e;
}

std::vector<fs::path> Sorted(std::vector<fs::path> v) {
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

ImportSource ReadImportSource(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    ThrowInputError({.file = dir.string(),
                     .rule = fs::exists(dir, ec) ? "is not a folder" : "no such folder",
                     .fix = "name a load-case folder (data/experiment_data, data/processed)"});
  }
  ImportSource src{.dir = dir, .study = fs::absolute(dir).lexically_normal().filename().string()};
  if (src.study.empty())
    src.study = fs::absolute(dir).lexically_normal().parent_path().filename().string();
  const fs::path experiments = dir / "data" / "experiment_data";
  const fs::path processed = dir / "data" / "processed";
  if (!fs::is_directory(experiments, ec) && !fs::is_directory(processed, ec)) {
    ThrowInputError({.file = dir.string(),
                     .rule = "holds neither data/experiment_data nor data/processed",
                     .fix = "biofid import reads the layout of saferhbm/validation: "
                            "data/experiment_data/*.csv and data/processed/<model>/<load case>/"
                            "Dynasaur_output.csv"});
  }
  std::vector<fs::path> csvs;
  for (const auto& e : fs::directory_iterator(experiments, ec)) {
    if (e.is_regular_file() && Lower(e.path().extension().string()) == ".csv")
      csvs.push_back(e.path());
  }
  for (const auto& p : Sorted(csvs)) src.experiments.push_back(ReadExperiment(p));
  std::map<std::string, size_t> cases;
  std::vector<fs::path> model_dirs;
  for (const auto& e : fs::directory_iterator(processed, ec)) {
    if (e.is_directory()) model_dirs.push_back(e.path());
  }
  for (const auto& model_dir : Sorted(model_dirs)) {
    const std::string model = model_dir.filename().string();
    src.models.push_back(model);
    std::vector<fs::path> outputs;
    for (const auto& e : fs::recursive_directory_iterator(model_dir, ec)) {
      if (e.is_regular_file() && e.path().filename() == "Dynasaur_output.csv")
        outputs.push_back(e.path());
    }
    for (const auto& file : Sorted(outputs)) {
      const std::string name = file.parent_path().lexically_relative(model_dir).generic_string();
      auto it = cases.find(name);
      if (it == cases.end()) {
        it = cases.emplace(name, src.load_cases.size()).first;
        src.load_cases.push_back({.name = name == "." ? model : name});
      }
      src.load_cases[it->second].outputs.push_back(
          {.model = model, .file = file, .channels = readers::ReadChannels(file, "dynasaur")});
    }
  }
  // which experiment file is a load case's: the one of its name, else the only one
  for (LoadCase& c : src.load_cases) {
    const std::string leaf = Lower(fs::path(c.name).filename().string());
    for (size_t i = 0; i < src.experiments.size(); ++i) {
      if (Lower(src.experiments[i].name) == leaf) c.experiment = i;
    }
    if (!c.experiment && src.experiments.size() == 1) c.experiment = 0;
  }
  // experiment files no model has outputs for are load cases too (a draft without responses)
  for (size_t i = 0; i < src.experiments.size(); ++i) {
    const bool used = std::any_of(src.load_cases.begin(), src.load_cases.end(), [&](const auto& c) {
      return c.experiment == i;
    });
    if (!used && src.load_cases.empty()) {
      src.load_cases.push_back({.name = src.experiments[i].name, .experiment = i, .outputs = {}});
    }
  }
  if (src.load_cases.empty()) {
    ThrowInputError({.file = dir.string(),
                     .rule = "holds no experiment data file and no model output",
                     .fix = "data/experiment_data/*.csv, data/processed/<model>/<load "
                            "case>/Dynasaur_output.csv"});
  }
  return src;
}

}  // namespace biofid::validation
