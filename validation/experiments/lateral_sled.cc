#include "validation/experiments/lateral_sled.h"

#include "validation/experiments/part_experiment.h"
#include "validation/experiments/sled_common.h"

namespace biofid::validation {

std::string LateralSledSetup::Describe() const {
  return fmt::format(
      "Near-side lateral sled: {}; wall at {:.3g} m/s from first contact, {:.0f} ms "
      "simulated.",
      description,
      wall_speed,
      duration * 1e3);
}

std::unique_ptr<Experiment> MakeLateralSled(const LateralSledSetup& s,
                                            const ExperimentContext& context,
                                            Diagnostics* diag) {
  auto part = PartModel::Load(context);
  if (part->model().has_beam) {
    diag->Add(SetupDiagnostic(context,
                              "setup.lateral_sled",
                              "",
                              fmt::format("the part '{}' is a beam model", part->part()),
                              "use occupant_lateral"));
    return nullptr;
  }
  solver::SimulateOptions options = part->model().simulation;
  options.duration = s.duration;
  bool ok = part->Set("setup/wall_speed", s.wall_speed, "setup.lateral_sled.wall_speed", diag);
  ok = ApplyState(context, "model.state", part.get(), &options, diag) && ok;
  ok = ok && part->CheckSetupComplete({}, "setup.lateral_sled", diag);
  if (!ok) return nullptr;
  return std::make_unique<SimulatedPart>(std::move(part), options);
}

}  // namespace biofid::validation
