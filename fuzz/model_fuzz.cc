// A model file of the solver (docs/model-format.md), sharing the body model's parameters, then
// a short simulation of whatever compiles.
#include <algorithm>

#include "fuzz/harness.h"
#include "solver/body_model.h"
#include "solver/model_loader.h"
#include "solver/simulate.h"

BIOFID_FUZZ_HARNESS(model) {
  using namespace biofid;
  static const solver::BodyModel am50 =
      solver::LoadBodyModel(fuzz::Source() / "solver/models/am50.yaml");
  const solver::Model m =
      solver::LoadModelFromString(std::string(text), "model.yaml", {.base = &am50.parameters});
  solver::SimulateOptions o = m.simulation;
  // a bounded run: the fuzzer looks for crashes and hangs, not for long simulations
  o.max_steps = std::min(o.max_steps, 2000L);
  o.max_wall_time = std::min(o.max_wall_time, 1.0);
  solver::Trace<double> trace;
  solver::Simulate(m, solver::MakeModelParameters(m, am50.parameters.MakeDefaults()), o, &trace);
}
