#include "validation/experiments/indentation.h"

#include <algorithm>

#include "validation/experiments/part_experiment.h"

namespace biofid::validation {
namespace {

constexpr int kSamples = 200;  // over the indentation: 0.1 mm apart at 20 mm depth

}  // namespace

std::string IndentationSetup::Describe() const {
  return fmt::format(
      "Indentation by a {:.0f} mm indenter, {}, at {:.3g} % activation, {:.3g} mm/s to {:.1f} mm.",
      indenter_diameter * 1e3,
      location,
      activation * 100,
      rate * 1e3,
      depth * 1e3);
}

std::unique_ptr<Experiment> MakeIndentation(const IndentationSetup& s,
                                            const ExperimentContext& context,
                                            Diagnostics* diag) {
  auto part = PartModel::Load(context);
  const solver::Model& m = part->model();
  if (m.has_beam || m.muscles.empty()) {
    diag->Add(SetupDiagnostic(context,
                              "setup.indentation",
                              "",
                              fmt::format("the part '{}' has no muscle", part->part())));
    return nullptr;
  }
  bool ok = true;
  for (const auto& muscle : m.muscles) {
    const double minimum = m.parameters.spec(muscle.min_activation).default_value;
    if (s.activation < minimum) {
      diag->Add(SetupDiagnostic(
          context,
          "setup.indentation.activation",
          fmt::format("{:.4g} %", s.activation * 100),
          fmt::format("is below the minimum activation {:.4g} % of the muscle '{}' in {}",
                      minimum * 100,
                      muscle.name,
                      m.file),
          "lower the muscle's minimum_activation property"));
      ok = false;
    }
  }
  ok = part->Set("setup/activation", s.activation, "setup.indentation.activation", diag) && ok;
  ok = part->Set("setup/rate", s.rate, "setup.indentation.rate", diag) && ok;
  ok = ok && part->CheckSetupComplete({}, "setup.indentation", diag);
  if (!ok) return nullptr;
  solver::SimulateOptions options = m.simulation;
  options.duration = s.depth / s.rate;
  options.output_interval = OutputInterval(options.duration, options.step, kSamples);
  auto experiment = std::make_unique<SimulatedPart>(std::move(part), options);
  experiment->Prescribe({"indentation"});  // the indenter is driven at the rate to the depth
  return experiment;
}

}  // namespace biofid::validation
