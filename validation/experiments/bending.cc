#include "validation/experiments/bending.h"

#include <cmath>
#include <functional>

#include "validation/experiments/part_experiment.h"

namespace biofid::validation {
namespace {

// Deflection per quasi-static Newton step: 0.05 mm is 1/100 to 1/300 of the bones' fracture
// deflections, fine enough for the elastic-plastic transition of the layered section.
constexpr double kDeflectionStep = 0.05e-3;  // m

class Bending final : public PartExperiment<Bending> {
 public:
  Bending(std::unique_ptr<PartModel> part, solver::SimulateOptions options, double force_factor)
      : PartExperiment(std::move(part), options), force_factor_(force_factor) {}
  template <class T>
  solver::SimulationStatus Run(const solver::Parameters<T>& p, solver::Trace<T>* trace) const {
    const solver::SimulationStatus s = SimulatePart(p, trace);
    const int force = trace->Find("force");  // the beam solver's channel (solver/beam.h)
    if (force >= 0 && force_factor_ != 1.0) {
      for (auto& f : trace->channels[static_cast<size_t>(force)].value) f *= force_factor_;
    }
    return s;
  }

 private:
  double force_factor_;  // 2 for a symmetric half model
};

// What the part's beam is: "" when it fits, else why not.
std::string CheckThreePoint(const solver::BeamModel& b) {
  if (b.impactor) return "its load is an impactor, not a displacement-controlled load point";
  if (b.supports.size() != 2) return fmt::format("it has {} supports, not 2", b.supports.size());
  for (const auto& s : b.supports) {
    if (!s.fix_v || s.fix_theta || (s.node != 0 && s.node != b.elements)) {
      return "its supports are not simple supports at its two ends";
    }
  }
  if (2 * b.load_node != b.elements) return "it is not loaded at mid-span";
  return "";
}

std::string CheckFourPoint(const solver::BeamModel& b, double load_at) {
  if (b.impactor) return "its load is an impactor, not a displacement-controlled load point";
  const bool end = b.supports.size() == 2 && b.supports[0].node == 0 && b.supports[0].fix_v &&
                   !b.supports[0].fix_theta;
  const bool symmetry = b.supports.size() == 2 && b.supports[1].node == b.elements &&
                        b.supports[1].fix_theta && !b.supports[1].fix_v;
  if (!end || !symmetry) {
    return "it is not a symmetric half beam (simple support at node 0, rotation fixed at its last "
           "node)";
  }
  const double at =
      0.5 * static_cast<double>(b.load_node) / b.elements;  // fraction of the full span
  if (std::abs(at - load_at) > 1e-9) {
    return fmt::format(
        "its load sits at {:.4g} % of the span, the setup's at {:.4g} %", at * 100, load_at * 100);
  }
  return "";
}

// What both kinds share: the part is a beam that fits the setup, quasi-static at the rate.
struct BendingRun {
  std::string kind;  // "three_point_bending" or "four_point_bending"
  double rate, max_deflection;
  bool dynamic;
};

std::unique_ptr<Experiment> MakeBending(
    const BendingRun& run,
    const ExperimentContext& context,
    const std::function<std::string(const solver::BeamModel&)>& fits,
    const std::function<bool(PartModel*)>& set_span,
    Diagnostics* diag) {
  const std::string key = "setup." + run.kind;
  auto part = PartModel::Load(context);
  const solver::Model& m = part->model();
  if (!m.has_beam) {
    diag->Add(SetupDiagnostic(context,
                              key,
                              "",
                              fmt::format("the part '{}' is not a beam model", part->part()),
                              "bending runs on femur, tibia, tibia_four_point, fibula"));
    return nullptr;
  }
  bool ok = true;
  if (run.dynamic) {
    diag->Add(SetupDiagnostic(
        context,
        key + ".dynamic",
        "true",
        "dynamic displacement-controlled bending is not available in the catalog: the undamped "
        "beam driven impulsively at the rate rings at its bending modes",
        "use dynamic: false (quasi-static at the test's rate; inertia is not represented)"));
    ok = false;
  }
  const std::string why = fits(m.beam);
  if (!why.empty()) {
    diag->Add(SetupDiagnostic(
        context,
        key,
        "",
        fmt::format("the part '{}' cannot run {}: {}", part->part(), run.kind, why)));
    ok = false;
  }
  ok = set_span(part.get()) && ok;
  ok = part->Set("setup/rate", run.rate, key + ".rate", diag) && ok;
  ok = ok && part->CheckSetupComplete({}, key, diag);
  if (!ok) return nullptr;
  solver::SimulateOptions options = m.simulation;
  options.step = kDeflectionStep / run.rate;
  options.output_interval = options.step;
  options.duration = options.step * std::ceil(run.max_deflection / kDeflectionStep - 1e-9);
  const double force_factor = run.kind == "four_point_bending" ? 2.0 : 1.0;
  auto experiment = std::make_unique<Bending>(std::move(part), options, force_factor);
  experiment->Prescribe({"deflection"});  // displacement-controlled at the rate
  return experiment;
}

}  // namespace

std::string ThreePointBendingSetup::Describe() const {
  return fmt::format(
      "Three-point bending ({}), span {:.0f} mm, {} at {:.3g} m/s to {:.1f} mm or fracture.",
      direction,
      span * 1e3,
      dynamic ? "dynamic" : "quasi-static",
      rate,
      max_deflection * 1e3);
}

std::string FourPointBendingSetup::Describe() const {
  return fmt::format(
      "Four-point bending ({}), span {:.0f} mm, loads at {:.0f} % and {:.0f} % of the span, {} at "
      "{:.3g} m/s to {:.1f} mm or fracture.",
      direction,
      span * 1e3,
      load_at * 100,
      (1 - load_at) * 100,
      dynamic ? "dynamic" : "quasi-static",
      rate,
      max_deflection * 1e3);
}

std::unique_ptr<Experiment> MakeThreePointBending(const ThreePointBendingSetup& s,
                                                  const ExperimentContext& context,
                                                  Diagnostics* diag) {
  return MakeBending(
      {.kind = "three_point_bending",
       .rate = s.rate,
       .max_deflection = s.max_deflection,
       .dynamic = s.dynamic},
      context,
      CheckThreePoint,
      [&](PartModel* part) {
        return part->Set("setup/span", s.span, "setup.three_point_bending.span", diag);
      },
      diag);
}

std::unique_ptr<Experiment> MakeFourPointBending(const FourPointBendingSetup& s,
                                                 const ExperimentContext& context,
                                                 Diagnostics* diag) {
  return MakeBending(
      {.kind = "four_point_bending",
       .rate = s.rate,
       .max_deflection = s.max_deflection,
       .dynamic = s.dynamic},
      context,
      [&](const solver::BeamModel& b) { return CheckFourPoint(b, s.load_at); },
      [&](PartModel* part) {
        return part->Set("setup/half_span", 0.5 * s.span, "setup.four_point_bending.span", diag);
      },
      diag);
}

}  // namespace biofid::validation
