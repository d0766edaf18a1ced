// Experiment: a catalog test's setup run on a body-model part, for double and for Jet.
//
// The runner (biofid run), the nightly report, the CI gate and every calibration evaluation
// simulate a test case through this one interface, so there is exactly one path from YAML to
// response. Each setup kind (hub_impact, table_top, ...) is one file of this folder that
// declares its values, how it describes itself and how it makes its experiment on a part of
// the body model; setup_kinds.cc lists them (setup.h). An experiment is made once per test
// case, when the catalog is loaded, and is then only simulated: Simulate is const and
// thread-safe.
//
//   Diagnostics diag;
//   std::unique_ptr<Experiment> e = MakeExperiment(setup, context, &diag);  // null + diag
//   solver::Trace<double> trace;
//   solver::SimulationStatus s = e->Simulate(params, &trace);
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "core/units.h"
#include "solver/body_model.h"
#include "solver/parameters.h"
#include "solver/scalar.h"
#include "solver/status.h"
#include "solver/trace.h"

namespace biofid::validation {

struct OutputChannel {
  std::string name;
  Dimension dimension;
};

class Experiment {
 public:
  virtual ~Experiment() = default;
  // The channels the simulation outputs.
  virtual std::vector<OutputChannel> channels() const = 0;
  // The channels whose values the setup drives (a deflection-controlled test's deflection):
  // the runner refuses to score them (validation/runner/rate.h).
  virtual std::vector<std::string> prescribed_channels() const { return {}; }
  // `p`: the body model's parameter values (its table's order).
  virtual solver::SimulationStatus Simulate(const solver::Parameters<double>& p,
                                            solver::Trace<double>* trace) const = 0;
  virtual solver::SimulationStatus Simulate(const solver::Parameters<solver::Jet>& p,
                                            solver::Trace<solver::Jet>* trace) const = 0;
};

// What a setup kind needs besides its own values to make its experiment: the body model and
// the part the test names (`model:`), the subjects' state, and the test's file for diagnostics.
struct ExperimentContext {
  const solver::BodyModel* body = nullptr;
  std::string part;   // a part of `body` (checked by the loader)
  std::string state;  // "passive" (PMHS) or "active" (volunteers)
  std::string file;   // the test case's file
  // what the setup's data paths (time histories under corridors/data) are relative to: the
  // catalog's data root (core/source_tree.h)
  std::filesystem::path data_root;
};

class Setup;

// The experiment of `setup` on the context's part, or null with diagnostics (the part cannot
// run this setup, or the setup's values are outside what the part's model declares), each
// naming the test file and the setup key.
std::unique_ptr<Experiment> MakeExperiment(const Setup& setup,
                                           const ExperimentContext& context,
                                           Diagnostics* diag);

}  // namespace biofid::validation
