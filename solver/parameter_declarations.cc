#include "solver/parameter_declarations.h"

#include <fmt/format.h>

#include "core/units.h"
#include "core/yaml_archive.h"
#include "core/yaml_locator.h"

namespace biofid::solver {

void DeclareParameters(const std::map<std::string, ParameterDecl>& declarations,
                       const YAML::Node& root,
                       const std::string& file,
                       ParameterTable* table,
                       Diagnostics* diag) {
  const YamlLocator at(root, file);
  for (const auto& [path, d] : declarations) {
    const std::string key = "parameters." + path;
    auto report = [&](const char* field, std::string value, std::string rule) {
      diag->Add(at.At({"parameters", path, field}, key + "." + field, value, rule));
    };
    if (table->Find(path) >= 0) {
      diag->Add(
          at.At({"parameters", path}, key, "", "is already a parameter of the shared body model"));
      continue;
    }
    const UnitParse unit = ParseUnit(d.unit);
    if (!unit.ok()) {
      report("unit", d.unit, unit.error);
      continue;
    }
    const double f = unit.unit->factor;
    ParameterSpec spec{.path = path,
                       .dimension = unit.unit->dimension,
                       .unit = d.unit,
                       .default_value = d.default_value * f,
                       .lower = d.lower * f,
                       .upper = d.upper * f,
                       .source = d.source,
                       .description = d.description};
    if (!(spec.lower <= spec.default_value && spec.default_value <= spec.upper)) {
      report("default",
             fmt::format("{}", d.default_value),
             fmt::format("must lie within [lower, upper] = [{}, {}] {}", d.lower, d.upper, d.unit));
      continue;
    }
    table->Add(std::move(spec));
  }
}

ParameterTable ReadDeclaredParameters(const std::filesystem::path& body_model_file) {
  Diagnostics diag;
  const std::string file = body_model_file.string();
  const YAML::Node root = LoadYamlFile(body_model_file, &diag);
  std::map<std::string, ParameterDecl> declarations;
  if (root.IsDefined()) {
    // only the declarations: the rest of the body model (its parts) is not this reader's
    YamlReadArchive archive(root, file, "", &diag);
    archive.Visit("parameters", &declarations, {.doc = "path -> parameter declaration"});
  }
  ParameterTable table;
  DeclareParameters(declarations, root, file, &table, &diag);
  diag.ThrowIfAny();
  return table;
}

}  // namespace biofid::solver
