#include "validation/experiments/table_top.h"

#include <algorithm>

#include "validation/experiments/part_experiment.h"

namespace biofid::validation {
namespace {

// The loading device may travel this many times the target deflection before the run gives up
// on reaching it: a belt stretches and slides over the chest, so the chest deflects less than
// the puller travels (about 0.85 of it with the default parameters).
constexpr double kMaxTravel = 2.0;

class TableTop final : public PartExperiment<TableTop> {
 public:
  TableTop(std::unique_ptr<PartModel> part, solver::SimulateOptions options, double max_deflection)
      : PartExperiment(std::move(part), options), max_deflection_(max_deflection) {}
  template <class T>
  solver::SimulationStatus Run(const solver::Parameters<T>& p, solver::Trace<T>* trace) const {
    const solver::SimulationStatus s = SimulatePart(p, trace);
    if (!s.ok) return s;
    TruncateAfter(FirstReaching(*trace, "chest_deflection", max_deflection_), trace);
    return s;
  }

 private:
  double max_deflection_;
};

size_t BeltsFor(const std::string& loading) {
  return loading == "hub" ? 0 : loading == "belt" ? 1 : 2;
}

}  // namespace

std::string TableTopSetup::Describe() const {
  const char* device = loading == "hub"    ? "rigid hub"
                       : loading == "belt" ? "diagonal belt"
                                           : "double diagonal belt";
  return fmt::format(
      "Table-top loading by a {} at {:.3g} m/s, {}, to {:.1f} mm chest deflection (loading only).",
      device,
      rate,
      location,
      max_deflection * 1e3);
}

std::unique_ptr<Experiment> MakeTableTop(const TableTopSetup& s,
                                         const ExperimentContext& context,
                                         Diagnostics* diag) {
  auto part = PartModel::Load(context);
  const solver::Model& m = part->model();
  bool ok = true;
  if (m.has_beam || m.belts.size() != BeltsFor(s.loading)) {
    diag->Add(SetupDiagnostic(
        context,
        "setup.table_top.loading",
        s.loading,
        fmt::format("the part '{}' is loaded through {} belt(s); '{}' loading needs {}",
                    part->part(),
                    m.belts.size(),
                    s.loading,
                    BeltsFor(s.loading)),
        "use thorax_tabletop_hub, thorax_tabletop_belt or thorax_tabletop_double_belt"));
    ok = false;
  }
  const auto outputs = part->Outputs();
  if (std::none_of(outputs.begin(), outputs.end(), [](const OutputChannel& o) {
        return o.name == "chest_deflection";
      })) {
    diag->Add(SetupDiagnostic(
        context,
        "setup.table_top.max_deflection",
        "",
        fmt::format("the part '{}' records no chest_deflection to end the loading at",
                    part->part())));
    ok = false;
  }
  ok = part->Set("setup/rate", s.rate, "setup.table_top.rate", diag) && ok;
  ok = ok && part->CheckSetupComplete({}, "setup.table_top", diag);
  if (!ok) return nullptr;
  solver::SimulateOptions options = m.simulation;
  options.duration = kMaxTravel * s.max_deflection / s.rate;
  auto experiment = std::make_unique<TableTop>(std::move(part), options, s.max_deflection);
  experiment->Prescribe({"chest_deflection"});  // the loading is driven to max_deflection
  return experiment;
}

}  // namespace biofid::validation
