#include "solver/model_loader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "core/source_tree.h"
#include "core/yaml_archive.h"
#include "solver/model_compiler.h"
#include "solver/model_file.h"
#include "solver/parameter_declarations.h"

namespace biofid::solver {
namespace internal {

void Compiler::Compile(const file::ModelFile& f, const ParameterTable* base) {
  m_->name = f.name;
  m_->description = f.description;
  // shared parameters first: the same paths at the same indices as in the body model; a
  // caller's base (a body model compiling its part) takes the place of the file's body_model
  ParameterTable shared;
  if (!f.body_model.empty() && base == nullptr) {
    std::filesystem::path path = std::filesystem::path(file_).parent_path() / f.body_model;
    if (!std::filesystem::exists(path)) path = ResolveDataPath(f.body_model);
    try {
      shared = ReadDeclaredParameters(path);
      base = &shared;
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics()) diag_->Add(d);
    }
  }
  if (base != nullptr) {
    for (const ParameterSpec& spec : base->specs()) {
      m_->parameters.Add(spec);
      declared_.insert(spec.path);
    }
  }
  DeclareParameters(f.parameters, root_, file_, &m_->parameters, diag_);
  for (const auto& [path, d] : f.parameters) {
    if (m_->parameters.Find(path) >= 0) declared_.insert(path);
  }
  if (f.gravity.empty()) {
    m_->gravity_x = Add("0 m/s^2",
                        "gravity",
                        "gravity/x",
                        Dimension::Acceleration(),
                        Rule::kAny,
                        "standard gravity (ISO 80000-3), along -y");
    m_->gravity_y = Add("-9.80665 m/s^2",
                        "gravity",
                        "gravity/y",
                        Dimension::Acceleration(),
                        Rule::kAny,
                        "standard gravity (ISO 80000-3), along -y");
  } else if (f.gravity.size() != 2) {
    Error("gravity", "", "must be [gx, gy]", "e.g. [0 m/s^2, -9.81 m/s^2]");
  } else {
    m_->gravity_x = Add(
        f.gravity[0], "gravity[0]", "gravity/x", Dimension::Acceleration(), Rule::kAny, nullptr);
    m_->gravity_y = Add(
        f.gravity[1], "gravity[1]", "gravity/y", Dimension::Acceleration(), Rule::kAny, nullptr);
  }
  CompileInputs(f);
  if (f.base) {
    m_->has_base = true;
    m_->conservative = false;
    m_->base_vx = Param(f.base->initial_velocity,
                        "base.initial_velocity",
                        "base/initial_velocity",
                        Dimension::Velocity(),
                        Rule::kAny,
                        "0 m/s",
                        "assumed: base at rest");
    if (f.base->acceleration_x) {
      m_->base_ax = MakeTable(*f.base->acceleration_x,
                              "base.acceleration_x",
                              "base/acceleration_x",
                              Dimension::Time(),
                              Dimension::Acceleration(),
                              false);
    }
    if (f.base->acceleration_y) {
      m_->base_ay = MakeTable(*f.base->acceleration_y,
                              "base.acceleration_y",
                              "base/acceleration_y",
                              Dimension::Time(),
                              Dimension::Acceleration(),
                              false);
    }
  }
  if (f.beam) {
    if (!f.bodies.empty()) Error("beam", "", "a model has either bodies or a beam, not both");
    CompileBeam(*f.beam);
  } else if (f.bodies.empty()) {
    Error("bodies", "", "is required (or give a `beam:` section)");
  }
  CompileBodies(f);
  CompileElements(f);
  CompileMuscles(f);
  CompileContacts(f);
  CompileBelts(f);
  CompileLoads(f);
  CompileControllers(f);
  CompileOutputs(f);
  if (f.simulation) CompileSimulation(*f.simulation);
}

void Compiler::CompileSimulation(const file::SimulationFile& sim) {
  SimulateOptions& o = m_->simulation;
  o.duration = sim.duration;
  o.step = sim.step;
  o.output_interval = sim.output_interval;
  o.integrator = sim.integrator == "adaptive"              ? Integrator::kAdaptive
                 : sim.integrator == "semi_implicit_euler" ? Integrator::kSemiImplicitEuler
                                                           : Integrator::kRk4;
  o.relative_tolerance = sim.relative_tolerance;
  o.absolute_tolerance = sim.absolute_tolerance;
  o.max_step = sim.max_step;
  o.max_wall_time = sim.max_wall_time;
  o.max_steps = sim.max_steps;
  o.settling_time = sim.settling_time;
  if (o.integrator != Integrator::kAdaptive) {
    const double ratio = o.output_interval / o.step;
    if (std::abs(ratio - std::round(ratio)) > 1e-6 * ratio) {
      Error("simulation.output_interval",
            fmt::format("{} s", o.output_interval),
            fmt::format("must be a whole multiple of the step {} s", o.step));
    }
  }
}

Model Load(const YAML::Node& root,
           const std::string& name,
           Diagnostics* diag,
           const ParameterTable* base) {
  // compile even after reading errors, so that one pass reports everything it can
  const file::ModelFile f = ReadYaml<file::ModelFile>(root, name, diag);
  if (!root.IsDefined() || !root.IsMap()) diag->ThrowIfAny();
  Model model;
  model.file = name;
  Compiler(root, name, diag, &model).Compile(f, base);
  diag->ThrowIfAny();
  return model;
}

}  // namespace internal

int Model::FindBody(const std::string& body_name) const {
  for (size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].name == body_name) return static_cast<int>(i);
  }
  return -1;
}

const std::vector<std::string>& MuscleProperties() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& p : internal::MusclePropertyTable()) out.push_back(p.name);
    return out;
  }();
  return names;
}

Model LoadModel(const std::filesystem::path& file, const ModelLoadOptions& options) {
  Diagnostics diag;
  const YAML::Node root = LoadYamlFile(file, &diag);
  diag.ThrowIfAny();
  return internal::Load(root, file.string(), &diag, options.base);
}

Model LoadModelFromString(const std::string& text,
                          const std::string& name,
                          const ModelLoadOptions& options) {
  Diagnostics diag;
  const YAML::Node root = LoadYamlString(text, name, &diag);
  diag.ThrowIfAny();
  return internal::Load(root, name, &diag, options.base);
}

}  // namespace biofid::solver