// BuiltInSolver: biofid's own solver as a ResponseSource — each test's experiment (made once by
// the catalog loader) simulated with the run's parameter values of its body model.
//
//   BuiltInSolver solver(catalog, runner.ResolveParameters(options));
//   Responses r = solver.Get(test);
#pragma once

#include <map>
#include <string>
#include <vector>

#include "validation/runner/response_source.h"

namespace biofid::validation {

// The identity of biofid's own model: name "biofid", version this biofid's, source "built-in".
ModelIdentity BuiltInModel();

class BuiltInSolver final : public ResponseSource {
 public:
  // `parameters`: SI values per body model name (every body model the tests use).
  explicit BuiltInSolver(std::map<std::string, std::vector<double>> parameters);
  const ModelIdentity& model() const override { return identity_; }
  Responses Get(const LoadedTestCase& test) const override;

  // The responses of `test` at `parameters` (its body model's values), for one-off runs.
  static Responses Simulate(const LoadedTestCase& test, const std::vector<double>& parameters);

 private:
  std::map<std::string, std::vector<double>> parameters_;
  ModelIdentity identity_;
};

}  // namespace biofid::validation
