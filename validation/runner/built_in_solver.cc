#include "validation/runner/built_in_solver.h"

#include "core/check.h"
#include "solver/trace.h"

namespace biofid::validation {

void ResponseSource::Prepare(const std::vector<const LoadedTestCase*>&) const {}

ModelIdentity BuiltInModel() {
  return {.name = "biofid",
          .version = BIOFID_VERSION,
          .description = "biofid's reduced-order human body model (built-in solver)",
          .source = "built-in"};
}

BuiltInSolver::BuiltInSolver(std::map<std::string, std::vector<double>> parameters)
    : parameters_(std::move(parameters)), identity_(BuiltInModel()) {}

Responses BuiltInSolver::Get(const LoadedTestCase& test) const {
  const auto it = parameters_.find(test.spec.model.body_model);
  BIOFID_CHECK(it != parameters_.end())
      << "no parameter values for body model '" << test.spec.model.body_model << "'";
  return Simulate(test, it->second);
}

Responses BuiltInSolver::Simulate(const LoadedTestCase& test,
                                  const std::vector<double>& parameters) {
  BIOFID_CHECK(test.experiment != nullptr)
      << "test " << test.spec.id << " has no experiment: the catalog loader makes one or fails";
  Responses out;
  solver::Trace<double> trace;
  const solver::SimulationStatus status = test.experiment->Simulate(parameters, &trace);
  out.samples = static_cast<long>(trace.time.size());
  if (!status.ok) {
    out.status = Responses::Status::kErrored;
    out.reason = status.Describe();
    return out;
  }
  for (const Channel& c : test.spec.channels)
    out.channels.push_back(solver::ToSignal(trace, c.name));
  return out;
}

}  // namespace biofid::validation
