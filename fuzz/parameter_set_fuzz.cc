// A parameter set (solver/parameters.h) against the shipped body model's table.
#include "fuzz/harness.h"
#include "solver/body_model.h"
#include "solver/parameters.h"

BIOFID_FUZZ_HARNESS(parameter_set) {
  using namespace biofid;
  static const solver::BodyModel am50 =
      solver::LoadBodyModel(fuzz::Source() / "solver/models/am50.yaml");
  const auto path = fuzz::ScratchFile("set.yaml", text);
  const solver::ParameterSet set = solver::LoadParameterSet(path.string(), am50.parameters);
  auto p = am50.parameters.MakeDefaults();
  solver::ApplyParameterSet(am50.parameters, set, path.string(), &p);
}
