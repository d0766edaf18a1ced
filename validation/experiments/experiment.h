// Experiment: a catalog test's setup run on a body-model part, for double and for Jet.
//
// The runner (biofid run), the nightly report, the CI gate and every calibration evaluation
// simulate a test case through this one interface, so there is exactly one path from YAML to
// response. Each setup kind (hub_impact, table_top, ...) on each part kind (lumped_thorax,
// multibody) is one implementation, registered in experiment.cc; the multibody and beam parts'
// experiments are listed in part_experiments.h.
//
//   Diagnostics diag;
//   std::unique_ptr<Experiment> e = MakeExperiment(test, body_model, &diag);  // null + diag
//   solver::Trace<double> trace;
//   solver::SimulationStatus s = e->Simulate(params, &trace);
#pragma once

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
#include "validation/loader/test_case.h"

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
  virtual solver::SimulationStatus Simulate(const solver::Parameters<double>& p,
                                            solver::Trace<double>* trace) const = 0;
  virtual solver::SimulationStatus Simulate(const solver::Parameters<solver::Jet>& p,
                                            solver::Trace<solver::Jet>* trace) const = 0;
};

// The experiment for a test case, or null with diagnostics (unknown setup/part combination,
// or setup values the part cannot run) located in `test.file`.
std::unique_ptr<Experiment> MakeExperiment(const TestCase& test,
                                           const solver::BodyModel& model,
                                           Diagnostics* diag);

}  // namespace biofid::validation
