#include "validation/importer/import_draft.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "core/atomic_file.h"
#include "core/check.h"
#include "core/draft_fields.h"
#include "core/units.h"
#include "validation/importer/git_checkout.h"
#include "validation/readers/dynasaur_reader.h"

namespace biofid::validation {
namespace {

namespace fs = std::filesystem;

// Lower case with every run of other characters than [a-z0-9] (and `keep`) made one '_'.
std::string Slug(const std::string& text, const std::string& keep = "") {
  std::string out;
  for (char c : text) {
    const char l = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const bool ok =
        std::isalnum(static_cast<unsigned char>(l)) || keep.find(l) != std::string::npos;
    if (ok) {
      out += l;
    } else if (!out.empty() && out.back() != '_') {
      out += '_';
    }
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out.empty() ? "unnamed" : out;
}

// A catalog channel made from a model output: its name, and what its unit says.
struct OutputChannel {
  std::string name;       // catalog channel name
  std::string entity;     // Dynasaur object
  std::string component;  // Dynasaur channel
  std::string unit;       // the file's unit in core/units.h notation, or "" when unknown
  std::string file_unit;  // as the file writes it (pint)
  std::optional<Dimension> dimension;
};

// The display unit biofid's catalog uses for a quantity, else the file's own unit.
std::string DisplayUnit(const Dimension& d, const std::string& file_unit) {
  static const std::map<std::string, std::string> kDisplay = {{"force", "kN"},
                                                              {"length", "mm"},
                                                              {"moment", "N*m"},
                                                              {"angle", "deg"},
                                                              {"acceleration", "m/s^2"},
                                                              {"velocity", "m/s"},
                                                              {"time", "ms"}};
  const auto it = kDisplay.find(d.Name());
  return it != kDisplay.end() ? it->second : file_unit;
}

// Dynasaur's model checks (the energies, the added mass) are not responses a corridor rates.
bool IsModelCheck(const std::string& component) {
  std::string c;
  for (char ch : component) c += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return c.find("energy") != std::string::npos || c == "added_mass";
}

// The load case's channels: every output of every model, by object and channel, first seen first.
std::vector<OutputChannel> ChannelsOf(const LoadCase& c) {
  std::vector<OutputChannel> out;
  for (const ModelOutput& m : c.outputs) {
    for (const readers::RawChannel& raw : m.channels.channels) {
      const auto same = [&](const OutputChannel& o) {
        return o.entity == raw.entity && o.component == raw.component;
      };
      if (IsModelCheck(raw.component) || std::any_of(out.begin(), out.end(), same)) continue;
      OutputChannel o{.name = Slug(raw.entity + "_" + raw.component),
                      .entity = raw.entity,
                      .component = raw.component,
                      .unit = readers::DynasaurUnit(raw.unit),
                      .file_unit = raw.unit,
                      .dimension = std::nullopt};
      if (!o.unit.empty()) {
        const UnitParse u = ParseUnit(o.unit);
        if (u.ok()) o.dimension = u.unit->dimension;
      }
      out.push_back(o);
    }
  }
  return out;
}

// Writes YAML with draft values, counting them.
class DraftEmitter {
 public:
  explicit DraftEmitter(int* count) : count_(count) {}
  YAML::Emitter& y() { return y_; }
  void Draft(const std::string& key, const std::string& what) {
    ++*count_;
    y_ << YAML::Key << key << YAML::Value << YAML::DoubleQuoted << DraftValue(what);
  }
  void Value(const std::string& key, const std::string& value) {
    y_ << YAML::Key << key << YAML::Value << value;
  }
  std::string Text(const std::string& comment) {
    BIOFID_CHECK(y_.good()) << y_.GetLastError();
    return comment + std::string(y_.c_str()) + "\n";
  }

 private:
  YAML::Emitter y_;
  int* count_;
};

std::string Provenance(const ExperimentFile& e, int* drafts) {
  DraftEmitter d(drafts);
  auto& y = d.y();
  const std::optional<GitLocation> git = LocateInGit(e.path);
  y << YAML::BeginMap;
  d.Draft("original", "citation of the original experiment (the paper the curves are from)");
  y << YAML::Key << "source" << YAML::Value << YAML::BeginMap;
  d.Draft("by", "who digitised or processed the numbers");
  if (git && !git->repository.empty()) {
    d.Value("repository", git->repository);
  } else {
    d.Draft("repository",
            "the repository the file is from, owner/name (not a git checkout "
            "of GitHub or GitLab)");
  }
  if (git && !git->commit.empty()) {
    d.Value("commit", git->commit);
  } else {
    d.Draft("commit", "the full commit of the repository the file was taken at");
  }
  if (git) d.Value("path", git->path);
  y << YAML::EndMap;
  d.Draft("licence", "the licence of the data (the repository's and the paper's terms)");
  d.Value("copied_from", git ? git->path : e.path.generic_string());
  d.Value("notes",
          fmt::format("Imported by `biofid import`: {} (x, y) column pairs; {} band(s) read "
                      "from the headers (an upper/lower pair), {} specimen curve(s).",
                      e.pairs.size(),
                      e.bands.size(),
                      e.specimens.size()));
  y << YAML::Key << "format" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "delimiter" << YAML::Value << YAML::DoubleQuoted << std::string(1, e.delimiter);
  y << YAML::Key << "header_rows" << YAML::Value << 1;
  d.Value("layout", "pairs");
  y << YAML::Key << "name_row" << YAML::Value << 1;
  d.Draft("x_unit", "unit of the stored x values (the file does not say)");
  d.Draft("y_unit", "unit of the stored y values (the file does not say)");
  y << YAML::EndMap << YAML::EndMap;
  return d.Text(
      fmt::format("# Provenance of {} (verbatim copy), drafted by `biofid import`: "
                  "fill in every \"DRAFT:\" value.\n",
                  e.path.filename().string()));
}

// The experiment file's corridors, as catalog entries.
void Corridors(DraftEmitter& d, const ExperimentFile& e, const std::string& file) {
  auto& y = d.y();
  const auto axes = [&](const std::string& curve) {
    const auto pair =
        std::find_if(e.pairs.begin(), e.pairs.end(), [&](const auto& p) { return p.x == curve; });
    const std::string y_col = pair == e.pairs.end() ? "" : pair->y;
    d.Draft("x", fmt::format("channel on the x axis, or 'time' (the file's column '{}')", curve));
    d.Draft("y", fmt::format("channel on the y axis (the file's column '{}')", y_col));
  };
  for (const auto& b : e.bands) {
    y << YAML::BeginMap;
    d.Value("id", Slug(b.id));
    d.Draft("kind",
            "time_band when x is time, else the kind of an x-y band "
            "(docs/catalog-format.md)");
    axes(b.lower);
    d.Value("file", file);
    d.Value("lower", b.lower);
    d.Value("upper", b.upper);
    d.Draft("description", "what the band is, as its source says");
    y << YAML::EndMap;
  }
  if (!e.specimens.empty()) {
    y << YAML::BeginMap;
    d.Value("id", "specimens");
    d.Value("kind", "specimens");
    axes(e.specimens.front());
    d.Value("file", file);
    y << YAML::Key << "specimens" << YAML::Value << YAML::Flow << e.specimens;
    d.Draft("construct",
            "how biofid builds a band from the specimens, e.g. "
            "{method: meansd, step: 0.1 ms}");
    d.Draft("description", "which specimens these are");
    y << YAML::EndMap;
  }
}

// The hint the study folder's name gives ("Guillemot-1998-Pelvis": Guillemot, 1998).
std::string Hint(const std::string& study) {
  return fmt::format(" (the folder is named '{}')", study);
}

std::string CatalogEntry(const ImportSource& src,
                         const LoadCase& c,
                         const std::string& id,
                         const std::vector<OutputChannel>& channels,
                         const std::string& data_file,
                         int* drafts) {
  DraftEmitter d(drafts);
  auto& y = d.y();
  y << YAML::BeginMap;
  d.Value("id", id);
  d.Draft("title", "one line: the test, its load and the paper" + Hint(src.study));
  d.Draft("body_region", "e.g. thorax, pelvis, lower_extremity");
  y << YAML::Key << "subjects" << YAML::Value << YAML::BeginMap;
  d.Draft("type", "PMHS or volunteer");
  d.Draft("count", "number of subjects");
  y << YAML::Key << "anthropometry" << YAML::Value << YAML::BeginMap;
  d.Draft("reference", "e.g. as tested (unscaled), or the scaling");
  y << YAML::EndMap << YAML::EndMap;
  y << YAML::Key << "citation" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "authors" << YAML::Value << YAML::Flow << YAML::BeginSeq << YAML::DoubleQuoted
    << DraftValue("authors as 'Surname I.'" + Hint(src.study)) << YAML::EndSeq;
  ++*drafts;
  d.Draft("year", "year of publication" + Hint(src.study));
  d.Draft("title", "title of the publication");
  d.Draft("venue", "journal or conference, pages");
  d.Draft("doi", "DOI of the publication (or replace this key by url:)");
  y << YAML::EndMap;
  d.Draft("setup", "the setup kind and its values: impactor, speed, ... (docs/catalog-format.md)");
  y << YAML::Key << "model" << YAML::Value << YAML::BeginMap;
  d.Draft("part", "the part of biofid's body model the test uses (docs/models.md)");
  d.Value("state", "passive");
  y << YAML::EndMap;
  y << YAML::Key << "channels" << YAML::Value << YAML::BeginSeq;
  for (const OutputChannel& o : channels) {
    y << YAML::Flow << YAML::BeginMap;
    d.Value("name", o.name);
    const bool known = o.dimension && Dimension::FromName(o.dimension->Name()) &&
                       !(*o.dimension == Dimension::None());
    if (known) {
      d.Value("quantity", o.dimension->Name());
      d.Value("unit", DisplayUnit(*o.dimension, o.unit));
    } else {
      d.Draft(
          "quantity",
          fmt::format(
              "the quantity of {}/{} (the file states '{}')", o.entity, o.component, o.file_unit));
      d.Draft("unit", "unit for display");
    }
    d.Draft("description",
            fmt::format("what the channel measures (model output {}/{}); rename the channel to "
                        "the output of the model part that measures it, here and in the response "
                        "sets (docs/models.md)",
                        o.entity,
                        o.component));
    y << YAML::EndMap;
  }
  y << YAML::EndSeq;
  if (c.experiment) {
    y << YAML::Key << "corridors" << YAML::Value << YAML::BeginSeq;
    Corridors(d, src.experiments[*c.experiment], data_file);
    y << YAML::EndSeq;
  } else {
    std::string files;
    for (const auto& e : src.experiments) {
      files += (files.empty() ? "" : ", ") + e.path.filename().string();
    }
    d.Draft("corridors",
            fmt::format("the corridors: no experiment file has the load case's name; the "
                        "folder's are {} (imported under corridors/data/)",
                        files.empty() ? "none" : files));
  }
  d.Draft("ratings",
          "the rating methods and the corridors they rate against, e.g. "
          "[{method: iso18571, corridor: specimens}] (docs/ratings.md)");
  // no gate block: the catalog's policy (validation/catalog/gate.yaml) gates it once it is in
  d.Value(
      "notes",
      fmt::format("Drafted by `biofid import` from load case '{}' of '{}'.", c.name, src.study));
  y << YAML::EndMap;
  return d.Text(
      "# Draft catalog entry written by `biofid import`: fill in every \"DRAFT:\" value (biofid\n"
      "# lint lists them), then move it, its data and provenance into the catalog.\n");
}

std::string ResponseSetYaml(const std::string& model,
                            const std::vector<std::pair<std::string, const LoadCase*>>& cases,
                            int* drafts) {
  DraftEmitter d(drafts);
  auto& y = d.y();
  y << YAML::BeginMap;
  y << YAML::Key << "model" << YAML::Value << YAML::BeginMap;
  d.Value("name", model);
  d.Draft("version", fmt::format("the model's version (its outputs folder is '{}')", model));
  d.Draft("description", "the model, solver and settings that produced these outputs");
  y << YAML::EndMap;
  d.Value("format", "dynasaur");
  y << YAML::Key << "tests" << YAML::Value << YAML::BeginMap;
  for (const auto& [id, c] : cases) {
    const auto output = std::find_if(c->outputs.begin(),
                                     c->outputs.end(),
                                     [&](const ModelOutput& m) { return m.model == model; });
    y << YAML::Key << id << YAML::Value << YAML::BeginMap;
    d.Value("file", (fs::path(Slug(c->name, ".")) / "Dynasaur_output.csv").generic_string());
    y << YAML::Key << "channels" << YAML::Value << YAML::BeginMap;
    for (const OutputChannel& o : ChannelsOf(*c)) {
      const bool has = std::any_of(
          output->channels.channels.begin(), output->channels.channels.end(), [&](const auto& r) {
            return r.entity == o.entity && r.component == o.component;
          });
      if (!has) continue;
      y << YAML::Key << o.name << YAML::Value << YAML::Flow << YAML::BeginMap;
      d.Value("entity", o.entity);
      d.Value("component", o.component);
      y << YAML::EndMap;
    }
    y << YAML::EndMap << YAML::EndMap;
  }
  y << YAML::EndMap << YAML::EndMap;
  return d.Text(
      "# A response set (docs/responses-format.md) drafted by `biofid import`: fill in "
      "every \"DRAFT:\" value.\n");
}

}  // namespace

std::string ImportedTestId(const std::string& study, const std::string& load_case) {
  return Slug(study + "_" + load_case, ".");
}

ImportSummary WriteImportDraft(const ImportSource& src, const fs::path& out) {
  ImportSummary summary;
  AtomicFolder folder(out);
  const fs::path root = folder.staging();
  const std::string study = Slug(src.study, ".");
  std::map<size_t, std::string> data_files;  // experiment index -> path relative to out
  for (size_t i = 0; i < src.experiments.size(); ++i) {
    const ExperimentFile& e = src.experiments[i];
    const fs::path rel = fs::path("corridors") / "data" / study / e.path.filename();
    WriteFileAtomically(root / rel, ReadFile(e.path));
    WriteFileAtomically(root / (rel.string() + ".provenance.yaml"),
                        Provenance(e, &summary.draft_fields));
    data_files[i] = rel.generic_string();
    summary.data_files.push_back(rel.generic_string());
  }
  std::map<std::string, std::vector<std::pair<std::string, const LoadCase*>>> by_model;
  for (const LoadCase& c : src.load_cases) {
    const std::string id = ImportedTestId(src.study, c.name);
    summary.tests.push_back(id);
    const std::string data_file = c.experiment ? data_files.at(*c.experiment) : "";
    WriteFileAtomically(root / "catalog" / (id + ".yaml"),
                        CatalogEntry(src, c, id, ChannelsOf(c), data_file, &summary.draft_fields));
    for (const ModelOutput& m : c.outputs) {
      by_model[m.model].push_back({id, &c});
      const fs::path rel =
          fs::path("responses") / Slug(m.model, ".") / Slug(c.name, ".") / "Dynasaur_output.csv";
      WriteFileAtomically(root / rel, ReadFile(m.file));
    }
  }
  for (const auto& [model, cases] : by_model) {
    const fs::path rel = fs::path("responses") / Slug(model, ".");
    WriteFileAtomically(root / rel / "responses.yaml",
                        ResponseSetYaml(model, cases, &summary.draft_fields));
    summary.response_sets.push_back(rel.generic_string());
  }
  folder.Commit();
  return summary;
}

}  // namespace biofid::validation
