// The model compiler: turns the model file's structs (model_file.h) into a Model, creating
// a parameter for every value and collecting every diagnostic. Internal to model_loader*.cc.
#pragma once

#include <limits>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "core/diagnostics.h"
#include "core/yaml_locator.h"
#include "solver/model.h"
#include "solver/model_file.h"

namespace biofid::solver::internal {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

enum class Rule { kAny, kPositive, kNonNegative, kFraction };

// Rule, bounds and wording for a parameter created from a value in the model file.
struct RuleInfo {
  double lower, upper;
  const char* text;
};
inline RuleInfo InfoOf(Rule r) {
  switch (r) {
    case Rule::kPositive:
      return {0.0, kInf, "must be > 0"};
    case Rule::kNonNegative:
      return {0.0, kInf, "must be >= 0"};
    case Rule::kFraction:
      return {0.0, 1.0, "must lie in [0, 1]"};
    case Rule::kAny:
      break;
  }
  return {-kInf, kInf, ""};
}
inline bool Satisfies(Rule r, double v) {
  switch (r) {
    case Rule::kPositive:
      return v > 0;
    case Rule::kNonNegative:
      return v >= 0;
    case Rule::kFraction:
      return v >= 0 && v <= 1;
    case Rule::kAny:
      break;
  }
  return true;
}

inline std::string UnitPart(const std::string& text) {
  size_t i = 0;
  while (i < text.size() &&
         (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.' || text[i] == '-' ||
          text[i] == '+' || text[i] == 'e' || text[i] == 'E')) {
    // "e" may begin a unit only after whitespace; numbers like 1e5 keep it
    ++i;
  }
  while (i < text.size() && text[i] == ' ') ++i;
  const std::string unit = text.substr(i);
  return unit.empty() ? "1" : unit;
}

class Compiler {
 public:
  Compiler(const YAML::Node& root, std::string file, Diagnostics* diag, Model* model)
      : root_(root), at_(root, file), file_(std::move(file)), diag_(diag), m_(model) {}

  void Compile(const file::ModelFile& f, const ParameterTable* base);

 private:
  // -- diagnostics -----------------------------------------------------------------------
  void Error(const std::string& key,
             const std::string& value,
             const std::string& rule,
             const std::string& fix = "") {
    diag_->Add(at_.AtKey(key, value, rule, fix));
  }
  std::string Source(const std::string& key) const {
    return fmt::format("given in {}:{}", file_, at_.AtKey(key, "", "").line);
  }

  // -- values --------------------------------------------------------------------------
  // A parameter from `text` (a quantity or "$path"), or from `fallback` when absent. Returns
  // -1 when absent without a fallback (and reports it when `required`).
  int Param(const file::Text& text,
            const std::string& key,
            const std::string& path,
            Dimension dim,
            Rule rule,
            const char* fallback = nullptr,
            const char* fallback_source = nullptr,
            bool required = true) {
    if (!text) {
      if (fallback == nullptr) {
        if (required)
          Error(key,
                "",
                "is required but missing",
                fmt::format("add it with a unit of {}", dim.Name()));
        return -1;
      }
      return Add(fallback, key, path, dim, rule, fallback_source);
    }
    return Add(*text, key, path, dim, rule, nullptr);
  }
  int Add(const std::string& text,
          const std::string& key,
          const std::string& path,
          Dimension dim,
          Rule rule,
          const char* source) {
    if (!text.empty() && text[0] == '$') {
      const std::string ref = text.substr(1);
      const int i = m_->parameters.Find(ref);
      if (i < 0 || !declared_.count(ref)) {
        const std::string guess =
            DidYouMean(ref, std::vector<std::string>(declared_.begin(), declared_.end()));
        Error(key,
              text,
              "refers to a parameter that is not declared under `parameters:`",
              guess.empty() ? "" : fmt::format("did you mean '${}'?", guess));
        return -1;
      }
      const ParameterSpec& s = m_->parameters.spec(i);
      if (!(s.dimension == dim)) {
        Error(
            key, text, fmt::format("is a {} but a {} is expected", s.dimension.Name(), dim.Name()));
        return -1;
      }
      if (!Satisfies(rule, s.lower) || !Satisfies(rule, s.upper)) {
        Error(key,
              text,
              fmt::format("its declared bounds [{}, {}] allow values that break the rule: {}",
                          s.lower,
                          s.upper,
                          InfoOf(rule).text));
      }
      return i;
    }
    const Quantity q = ParseQuantity(text, dim);
    if (!q.ok()) {
      Error(key, text, q.error);
      return -1;
    }
    if (!Satisfies(rule, q.si)) {
      Error(key, text, InfoOf(rule).text);
      return -1;
    }
    if (m_->parameters.Find(path) >= 0) {
      Error(key,
            text,
            fmt::format("creates the parameter '{}' twice", path),
            "give every element a unique name");
      return -1;
    }
    const RuleInfo info = InfoOf(rule);
    return m_->parameters.Add({.path = path,
                               .dimension = dim,
                               .unit = UnitPart(text),
                               .default_value = q.si,
                               .lower = info.lower,
                               .upper = info.upper,
                               .source = source ? source : Source(key),
                               .description = key});
  }
  // A 2-vector of lengths; an empty list is (0, 0) when `optional`.
  std::pair<int, int> Vec2(const std::vector<std::string>& v,
                           const std::string& key,
                           const std::string& path,
                           bool optional) {
    if (v.empty() && optional) {
      return {Add("0 m", key, path + "/x", Dimension::Length(), Rule::kAny, "assumed: origin"),
              Add("0 m", key, path + "/y", Dimension::Length(), Rule::kAny, "assumed: origin")};
    }
    if (v.size() != 2) {
      Error(key, fmt::format("{} values", v.size()), "must be [x, y]", "e.g. [0.1 m, 0 m]");
      return {-1, -1};
    }
    return {Add(v[0], key + "[0]", path + "/x", Dimension::Length(), Rule::kAny, nullptr),
            Add(v[1], key + "[1]", path + "/y", Dimension::Length(), Rule::kAny, nullptr)};
  }
  Table MakeTable(const file::TableFile& t,
                  const std::string& key,
                  const std::string& path,
                  Dimension dx,
                  Dimension dy,
                  bool extrapolate,
                  Rule rule = Rule::kAny) {
    if (!t.input.empty()) return InputTable(t, key, dx, dy);
    if (t.unit_x.empty() || t.unit_y.empty() || t.points.empty()) {
      Error(key, "", "needs unit_x, unit_y and points (or input: <name> of `inputs:`)");
      return Table{};
    }
    Table out;
    out.extrapolate = extrapolate;
    const UnitParse ux = ParseUnit(t.unit_x, dx), uy = ParseUnit(t.unit_y, dy);
    if (!ux.ok()) Error(key + ".unit_x", t.unit_x, ux.error);
    if (!uy.ok()) Error(key + ".unit_y", t.unit_y, uy.error);
    if (!ux.ok() || !uy.ok()) return out;
    for (size_t i = 0; i < t.points.size(); ++i) {
      const std::string pk = fmt::format("{}.points[{}]", key, i);
      if (t.points[i].size() != 2) {
        Error(pk, "", "must be a pair [x, y]");
        return Table{};
      }
      const double x = t.points[i][0] * ux.unit->factor, y = t.points[i][1] * uy.unit->factor;
      if (!out.x.empty() && !(x > out.x.back())) {
        Error(pk,
              fmt::format("{}", t.points[i][0]),
              "abscissae must increase strictly",
              fmt::format(
                  "the previous point is at {} {}", out.x.back() / ux.unit->factor, t.unit_x));
        return Table{};
      }
      if (!Satisfies(rule, y)) {
        Error(pk, fmt::format("{}", t.points[i][1]), InfoOf(rule).text);
        return Table{};
      }
      const RuleInfo info = InfoOf(rule);
      out.x.push_back(x);
      const std::string ppath = fmt::format("{}/{}", path, i);
      if (m_->parameters.Find(ppath) >= 0) {
        Error(key, "", fmt::format("creates the parameter '{}' twice", ppath));
        return Table{};
      }
      out.y.push_back(m_->parameters.Add({.path = ppath,
                                          .dimension = dy,
                                          .unit = t.unit_y,
                                          .default_value = y,
                                          .lower = info.lower,
                                          .upper = info.upper,
                                          .source = Source(pk),
                                          .description = key + " ordinate"}));
    }
    return out;
  }
  int BodyRef(const std::string& name, const std::string& key, bool allow_fixed) {
    if (allow_fixed && name == "world") return kWorld;
    if (allow_fixed && name == "base") {
      if (!m_->has_base) Error(key, name, "there is no moving base", "add a `base:` section");
      return kBase;
    }
    const int i = m_->FindBody(name);
    if (i < 0) {
      std::vector<std::string> names;
      for (const auto& b : m_->bodies) names.push_back(b.name);
      if (allow_fixed) names.insert(names.end(), {"world", "base"});
      const std::string guess = DidYouMean(name, names);
      Error(key,
            name,
            "is not a known body",
            guess.empty() ? "" : fmt::format("did you mean '{}'?", guess));
    }
    return i;
  }
  PointRef Point(const file::PointFile& p, const std::string& key, const std::string& path) {
    PointRef r;
    r.body = BodyRef(p.body, key + ".body", true);
    std::tie(r.x, r.y) = Vec2(p.at, key + ".at", path, false);
    return r;
  }
  template <class T>
  int Find(const std::vector<T>& items,
           const std::string& name,
           const std::string& key,
           const char* what) {
    std::vector<std::string> names;
    for (size_t i = 0; i < items.size(); ++i) {
      if (items[i].name == name) return static_cast<int>(i);
      names.push_back(items[i].name);
    }
    const std::string guess = DidYouMean(name, names);
    Error(key,
          name,
          fmt::format("is not a known {}", what),
          guess.empty() ? "" : fmt::format("did you mean '{}'?", guess));
    return -1;
  }
  void Law(const file::LawFile& l,
           const std::string& key,
           const std::string& path,
           Dimension dx,
           Dimension force,
           Dimension stiffness,
           Dimension damping,
           Characteristic* out) {
    if (l.stiffness && l.loading)
      Error(key + ".loading", "", "give either stiffness or loading, not both");
    out->stiffness = Param(l.stiffness,
                           key + ".stiffness",
                           path + "/stiffness",
                           stiffness,
                           Rule::kNonNegative,
                           nullptr,
                           nullptr,
                           false);
    if (l.loading)
      out->loading = MakeTable(*l.loading, key + ".loading", path + "/loading", dx, force, true);
    if (l.unloading) {
      if (!l.loading) Error(key + ".unloading", "", "needs a loading table");
      out->unloading =
          MakeTable(*l.unloading, key + ".unloading", path + "/unloading", dx, force, true);
    }
    out->damping = Param(l.damping,
                         key + ".damping",
                         path + "/damping",
                         damping,
                         Rule::kNonNegative,
                         nullptr,
                         nullptr,
                         false);
    out->failure = Param(l.failure,
                         key + ".failure",
                         path + "/failure",
                         force,
                         Rule::kPositive,
                         nullptr,
                         nullptr,
                         false);
  }
  void Unique(const std::string& kind, const std::string& name, const std::string& key) {
    if (!names_.insert(kind + "/" + name).second)
      Error(key, name, fmt::format("another {} has this name", kind));
  }

  // model_loader_inputs.cc: the `inputs:` section, and a table that refers to one of them
  void CompileInputs(const file::ModelFile& f);
  Table InputTable(const file::TableFile& t, const std::string& key, Dimension dx, Dimension dy);

  void CompileBodies(const file::ModelFile& f);
  void CompileElements(const file::ModelFile& f);
  void CompileMuscles(const file::ModelFile& f);
  void CompileContacts(const file::ModelFile& f);
  void CompileBelts(const file::ModelFile& f);
  void CompileLoads(const file::ModelFile& f);
  void CompileControllers(const file::ModelFile& f);
  void CompileOutputs(const file::ModelFile& f);
  void CompileSimulation(const file::SimulationFile& sim);
  bool SumTerms(const file::OutputFile& o, const std::string& key, Output* out);
  void CompileBeam(const file::BeamFile& b);

  YAML::Node root_;
  YamlLocator at_;
  std::string file_;
  Diagnostics* diag_;
  Model* m_;
  std::set<std::string> declared_;
  std::set<std::string> names_;
};

struct MuscleProperty {
  const char* name;
  Dimension dim;
  Rule rule;
  const char* fallback;  // nullptr: required
  const char* source;
};
const std::vector<MuscleProperty>& MusclePropertyTable();

}  // namespace biofid::solver::internal
