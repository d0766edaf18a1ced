#include "validation/experiments/experiment.h"

#include <fmt/format.h>

#include "validation/experiments/hub_impact.h"
#include "validation/experiments/part_experiments.h"

namespace biofid::validation {

std::unique_ptr<Experiment> MakeExperiment(const TestCase& test,
                                           const solver::BodyModel& model,
                                           Diagnostics* diag) {
  const auto part = model.parts.find(test.model.part);
  if (part == model.parts.end()) return nullptr;  // reported by the catalog loader
  const std::string& kind = part->second.kind;
  if (test.setup.hub_impact && kind == "lumped_thorax") {
    return MakeHubImpactOnThorax(*test.setup.hub_impact, model);
  }
  if (kind == "multibody" && test.setup.Kinds().size() == 1) {
    if (test.setup.hub_impact) return MakeHubImpactOnPart(test, model, diag);
    if (test.setup.table_top) return MakeTableTop(test, model, diag);
    if (test.setup.three_point_bending || test.setup.four_point_bending)
      return MakeBending(test, model, diag);
    if (test.setup.knee_impact) return MakeKneeImpact(test, model, diag);
    if (test.setup.indentation) return MakeIndentation(test, model, diag);
  }
  const auto kinds = test.setup.Kinds();
  diag->Add({.file = test.file,
             .key = "setup",
             .value = kinds.empty() ? "" : kinds.front(),
             .rule = fmt::format(
                 "the body-model part '{}' (kind {}) cannot run this setup", test.model.part, kind),
             .fix = "see docs/catalog-format.md for the setups each part supports"});
  return nullptr;
}

}  // namespace biofid::validation
