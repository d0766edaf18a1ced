// hub_impact on a multibody part: a rigid impactor at the test's mass and speed strikes a
// lumped body region (the Viano 1989 lateral pendulum on thorax_lateral, abdomen_lateral,
// pelvis_lateral) for the test's duration. The model declares setup/impactor_mass and
// setup/impact_speed; the impactor's diameter and face are not represented (a lumped contact).
#include "validation/experiments/part_experiments.h"

namespace biofid::validation {
std::unique_ptr<Experiment> MakeHubImpactOnPart(const TestCase& test,
                                                const solver::BodyModel& body,
                                                Diagnostics* diag) {
  const HubImpactSetup& s = *test.setup.hub_impact;
  auto part = PartModel::Load(test, body, diag);
  if (!part) return nullptr;
  if (part->model().has_beam) {
    diag->Add(SetupDiagnostic(test,
                              "setup.hub_impact",
                              "",
                              fmt::format("the part '{}' is a beam model", part->part()),
                              "bones take three_point_bending or four_point_bending"));
    return nullptr;
  }
  bool ok =
      part->Set("setup/impactor_mass", s.impactor.mass, "setup.hub_impact.impactor.mass", diag);
  ok = part->Set("setup/impact_speed", s.speed, "setup.hub_impact.speed", diag) && ok;
  ok = ok && part->CheckSetupComplete({}, "setup.hub_impact", diag);
  if (!ok) return nullptr;
  solver::SimulateOptions options = part->model().simulation;
  options.duration = s.duration;
  return std::make_unique<SimulatedPart>(std::move(part), options);
}

}  // namespace biofid::validation
