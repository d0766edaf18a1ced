#include "calibration/calibrate.h"

#include "calibration/ceres_fit.h"
#include "calibration/nlopt_fit.h"
#include "calibration/objective.h"
#include "core/source_tree.h"
#include "validation/runner/runner.h"

namespace biofid::calibration {

std::vector<ScoreRow> ScoreTests(const validation::Catalog& catalog,
                                 const std::vector<const validation::LoadedTestCase*>& tests,
                                 const std::vector<double>& before,
                                 const std::vector<double>& after,
                                 bool held_out) {
  const validation::Runner runner(catalog);
  std::vector<ScoreRow> rows;
  for (const auto* t : tests) {
    const validation::CaseResult b = runner.RunCase(*t, before);
    const validation::CaseResult a = runner.RunCase(*t, after);
    rows.push_back({.id = t->spec.id,
                    .held_out = held_out,
                    .before = b.score,
                    .after = a.score,
                    .status_before = validation::StatusName(b.status),
                    .status_after = validation::StatusName(a.status),
                    .threshold = a.gate.threshold});
  }
  return rows;
}

double MeanFittedScore(const Problem& problem,
                       const validation::Catalog& catalog,
                       const std::vector<double>& x) {
  const validation::Runner runner(catalog);
  const std::vector<double> full = problem.FullParametersAt(x);
  double sum = 0, weights = 0;
  for (const TestUse& u : problem.tests) {
    const validation::CaseResult r = runner.RunCase(*u.test, full);
    sum += u.weight * (r.score ? *r.score : 0.0);
    weights += u.weight;
  }
  return weights > 0 ? sum / weights : 0.0;
}

CalibrationResult Calibrate(const Problem& problem,
                            const validation::Catalog& catalog,
                            const FitControl& control) {
  CalibrationResult r;
  r.problem = &problem;
  r.commit = SourceCommit();
  const Objective objective(problem, catalog);
  r.fit = problem.backend == "nlopt" ? FitWithNlopt(objective, problem.nlopt, problem.seed, control)
                                     : FitWithCeres(objective, problem.ceres, control);
  r.parameters = problem.FullParametersAt(r.fit.x);
  std::vector<const validation::LoadedTestCase*> fitted;
  for (const auto& u : problem.tests) fitted.push_back(u.test);
  const std::vector<double> before = problem.FullParametersAt(problem.InitialX());
  r.scores = ScoreTests(catalog, fitted, before, r.parameters, false);
  const auto held = ScoreTests(catalog, problem.held_out, before, r.parameters, true);
  r.scores.insert(r.scores.end(), held.begin(), held.end());
  return r;
}

}  // namespace biofid::calibration
