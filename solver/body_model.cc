#include "solver/body_model.h"

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "core/source_tree.h"
#include "core/yaml_archive.h"
#include "core/yaml_locator.h"
#include "solver/model_loader.h"

namespace biofid::solver {
namespace {

struct ParameterEntry {
  std::string unit;
  double default_value = 0;
  double lower = 0;
  double upper = 0;
  std::string source;
  std::string description;
  template <class A>
  void Serialize(A* a) {
    a->Visit("unit", &unit, {.doc = "unit of default and bounds, e.g. kN/m", .non_empty = true});
    a->Visit("default", &default_value, {.doc = "default value in `unit`"});
    a->Visit("lower", &lower, {.doc = "lower bound in `unit`"});
    a->Visit("upper", &upper, {.doc = "upper bound in `unit`"});
    a->Visit("source",
             &source,
             {.doc = "where the default comes from (paper and table, or 'assumed: why')",
              .non_empty = true});
    a->Visit("description", &description, {.doc = "what the parameter is", .non_empty = true});
  }
};

struct PartEntry {
  std::string kind;
  std::string description;
  std::string model;
  template <class A>
  void Serialize(A* a) {
    a->Visit(
        "kind", &kind, {.doc = "solver model implementing the part", .one_of = KnownPartKinds()});
    a->Visit("description", &description, {.doc = "what the part models", .non_empty = true});
    a->Visit("model",
             &model,
             {.doc = "kind multibody: model YAML, relative to this file", .optional = true});
  }
};

struct BodyModelFile {
  std::string name;
  std::string description;
  std::map<std::string, ParameterEntry> parameters;
  std::map<std::string, PartEntry> parts;
  template <class A>
  void Serialize(A* a) {
    a->Visit("name", &name, {.doc = "body model name", .pattern = "[a-z0-9_-]+"});
    a->Visit("description", &description, {.doc = "what the model is"});
    a->Visit("parameters", &parameters, {.doc = "path -> parameter declaration"});
    a->Visit("parts", &parts, {.doc = "part name -> part"});
  }
};

}  // namespace

const std::vector<std::string>& KnownPartKinds() {
  static const std::vector<std::string> kinds = {"lumped_thorax", "multibody"};
  return kinds;
}

BodyModel LoadBodyModel(const std::filesystem::path& path) {
  const std::string file = path.string();
  Diagnostics diag;
  const YAML::Node root = LoadYamlFile(path, &diag);
  const BodyModelFile raw = ReadYaml<BodyModelFile>(root, file, &diag);
  diag.ThrowIfAny();

  BodyModel model{.name = raw.name,
                  .description = raw.description,
                  .file = file,
                  .parameters = {},
                  .parts = {}};
  const YAML::Node params = root["parameters"];
  for (const auto& [param_path, e] : raw.parameters) {
    const YAML::Node node = params[param_path];
    const std::string key = "parameters." + param_path;
    const UnitParse unit = ParseUnit(e.unit);
    if (!unit.ok()) {
      diag.Add(DiagnosticAt(file, node["unit"].Mark(), key + ".unit", e.unit, unit.error));
      continue;
    }
    const double f = unit.unit->factor;
    ParameterSpec spec{.path = param_path,
                       .dimension = unit.unit->dimension,
                       .unit = e.unit,
                       .default_value = e.default_value * f,
                       .lower = e.lower * f,
                       .upper = e.upper * f,
                       .source = e.source,
                       .description = e.description};
    if (!(spec.lower <= spec.default_value && spec.default_value <= spec.upper)) {
      diag.Add(DiagnosticAt(
          file,
          node["default"].Mark(),
          key + ".default",
          fmt::format("{}", e.default_value),
          fmt::format("must lie within [lower, upper] = [{}, {}] {}", e.lower, e.upper, e.unit)));
      continue;
    }
    model.parameters.Add(std::move(spec));
  }
  const YAML::Node parts = root["parts"];
  for (const auto& [part, e] : raw.parts) {
    BodyPart bp{e.kind, e.description, ""};
    const std::string key = "parts." + part;
    if (e.kind == "multibody") {
      if (e.model.empty()) {
        diag.Add(DiagnosticAt(
            file, parts[part].Mark(), key + ".model", "", "a multibody part needs its model file"));
      } else {
        std::filesystem::path resolved = path.parent_path() / e.model;
        if (!std::filesystem::exists(resolved)) resolved = ResolveDataPath(e.model);
        bp.model = resolved.string();
        try {
          LoadModel(resolved, {.base = &model.parameters});  // every error of the part's model
        } catch (const InputError& error) {
          for (const auto& d : error.diagnostics()) diag.Add(d);
        }
      }
    } else if (!e.model.empty()) {
      diag.Add(DiagnosticAt(file,
                            parts[part]["model"].Mark(),
                            key + ".model",
                            e.model,
                            "only multibody parts have a model file"));
    }
    model.parts[part] = bp;
  }
  diag.ThrowIfAny();
  return model;
}

}  // namespace biofid::solver
