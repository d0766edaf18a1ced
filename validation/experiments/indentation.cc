// indentation on the biceps part (Iwamoto 2009 as literature 000 describes it): the indenter
// is driven at the test's rate (setup/rate) to its depth with the muscle at the test's constant
// activation (setup/activation). An activation below a muscle's minimum activation would be
// clamped silently by the muscle model: such a setup is refused.
#include <algorithm>

#include "validation/experiments/part_experiments.h"

namespace biofid::validation {
namespace {

constexpr int kSamples = 200;  // over the indentation: 0.1 mm apart at 20 mm depth

}  // namespace

std::unique_ptr<Experiment> MakeIndentation(const TestCase& test,
                                            const solver::BodyModel& body,
                                            Diagnostics* diag) {
  const IndentationSetup& s = *test.setup.indentation;
  auto part = PartModel::Load(test, body, diag);
  if (!part) return nullptr;
  const solver::Model& m = part->model();
  if (m.has_beam || m.muscles.empty()) {
    diag->Add(SetupDiagnostic(
        test, "setup.indentation", "", fmt::format("the part '{}' has no muscle", part->part())));
    return nullptr;
  }
  bool ok = true;
  for (const auto& muscle : m.muscles) {
    const double minimum = m.parameters.spec(muscle.min_activation).default_value;
    if (s.activation < minimum) {
      diag->Add(SetupDiagnostic(
          test,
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
  return std::make_unique<SimulatedPart>(std::move(part), options);
}

}  // namespace biofid::validation
