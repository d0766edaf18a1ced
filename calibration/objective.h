// Objective: a bound calibration problem (problem.h) as a FitProblem (fit_problem.h) of the
// scaled free parameters x: one residual block per fitted test for Ceres, or one cost for NLopt.
//
// Each block evaluation simulates its test through validation::Experiment (the one simulation
// path, the runner's), processes the channels with the runner's chain
// (differentiable_processing.h) and compares them with the corridors (corridor_residuals.h),
// each corridor's residuals multiplied by sqrt(w_test w_corridor). The cost of a least-squares
// problem is therefore
//     C(x) = 1/2 sum_tests w_t sum_corridors w_c |r_tc(x)|^2 + 1/2 sum_priors ((v_i - m_i)/sd_i)^2
// and a score problem's
//     C(x) = 1 - (sum_t w_t s_t(x)) / (sum_t w_t) + the same prior term,
// with s_t the test's score as Runner::RunCase rates it (method: catalog), or one rating method
// applied to the runner's processed channels and the test's corridors (iso18571, cora).
//
// A simulation that fails, or residuals that are not finite, make the point fail: the residual
// functions return false with the reason (Ceres then shortens the step), Cost() returns nullopt.
// The Objective refers to `problem` and `catalog`, which must outlive it.
//
//   Objective objective(problem, catalog);           // throws InputError if x0 fails
//   std::vector<double> r(objective.block_size(0));
//   bool ok = objective.Residuals(0, x.data(), r.data(), &why);
//   std::optional<double> c = objective.Cost(x, &why);
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "calibration/corridor_residuals.h"
#include "calibration/fit_problem.h"
#include "calibration/problem.h"
#include "validation/experiments/experiment.h"
#include "validation/runner/runner.h"

namespace biofid::calibration {

class Objective final : public FitProblem {
 public:
  // Builds the experiments and corridor terms and evaluates x0 once; throws InputError when
  // the start point cannot be simulated or compared (with the reason).
  Objective(const Problem& problem, const validation::Catalog& catalog);

  const Problem& problem() const { return problem_; }
  const std::vector<FitParameter>& parameters() const override { return parameters_; }
  const std::vector<FitConstraint>& constraints() const override { return constraints_; }
  bool least_squares() const override { return problem_.objective != ObjectiveKind::kScore; }
  int num_blocks() const override { return static_cast<int>(tests_.size()); }
  int block_size(int test) const override {
    return tests_[static_cast<size_t>(test)].num_residuals;
  }
  std::string block_name(int test) const override;

 protected:
  bool DoResiduals(int test, const double* x, double* r, std::string* why) const override;
  bool DoResiduals(int test, const solver::Jet* x, solver::Jet* r, std::string* why) const override;
  std::optional<double> DoCost(const std::vector<double>& x, std::string* why) const override;

 private:
  struct TestTerms {
    const TestUse* use = nullptr;
    std::shared_ptr<const validation::Experiment> experiment;
    std::vector<CorridorTerm> terms;
    std::vector<double> weights;  // sqrt(w_t w_c) per term
    int num_residuals = 0;
  };
  template <class T>
  bool TestResiduals(int test, const T* x, T* r, std::string* why) const;
  template <class T>
  void ToParameters(const T* x, solver::Parameters<T>* p) const;
  std::optional<double> ScoreOf(const TestTerms& t,
                                const std::vector<double>& full,
                                std::string* why) const;

  const Problem& problem_;
  validation::Runner runner_;  // holds the catalog
  std::vector<FitParameter> parameters_;
  std::vector<FitConstraint> constraints_;
  std::vector<TestTerms> tests_;
};

}  // namespace biofid::calibration
