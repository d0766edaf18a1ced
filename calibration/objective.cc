#include "calibration/objective.h"

#include <cmath>

#include <fmt/format.h>

#include "solver/scalar_math.h"
#include "validation/ratings/rate.h"

namespace biofid::calibration {
namespace {

using solver::IsFiniteScalar;

}  // namespace

Objective::Objective(const Problem& problem, const validation::Catalog& catalog)
    : problem_(problem), runner_(catalog) {
  for (const FreeParameter& f : problem_.parameters) {
    parameters_.push_back({.name = f.name,
                           .si_unit = f.dimension.SiUnit(),
                           .lower = f.lower,
                           .upper = f.upper,
                           .initial = f.initial,
                           .scale = f.scale,
                           .prior_mean = f.prior_mean,
                           .prior_sd = f.prior_sd});
  }
  for (const Constraint& c : problem_.constraints) {
    constraints_.push_back({.lhs = c.lhs, .factor = c.factor, .rhs = c.rhs});
  }
  const std::vector<double> x0 = problem_.InitialX();
  const std::vector<double> p0 = problem_.FullParametersAt(x0);
  for (const TestUse& use : problem_.tests) {
    TestTerms t;
    t.use = &use;
    t.experiment = use.test->experiment;  // made once, by the catalog loader
    if (least_squares()) {
      // the processed grid of the start point decides which samples time bands compare
      solver::Trace<double> trace;
      const solver::SimulationStatus s = t.experiment->Simulate(p0, &trace);
      if (!s.ok) {
        ThrowInputError({.file = problem_.file,
                         .key = "tests." + use.test->spec.id,
                         .rule = "the start point cannot be simulated: " + s.Describe(),
                         .fix = "start from other values (initial:, start_from:)"});
      }
      for (const CorridorUse& c : use.corridors) {
        TermOptions options = problem_.terms;
        options.kind = c.kind;
        CorridorTerm term(*c.corridor, c.x, c.y, options);
        const auto y = ProcessTraceChannel(trace, c.y, use.test->spec.processing);
        try {
          term.Prepare(y.time);
        } catch (const std::invalid_argument& e) {
          ThrowInputError({.file = problem_.file,
                           .key = fmt::format("tests.{}.corridors.{}", use.test->spec.id, c.id),
                           .rule = e.what()});
        }
        t.num_residuals += term.num_residuals();
        t.weights.push_back(std::sqrt(use.weight * c.weight));
        t.terms.push_back(std::move(term));
      }
    }
    tests_.push_back(std::move(t));
  }
  std::string why;
  if (!Cost(x0, &why)) {
    ThrowInputError({.file = problem_.file,
                     .key = "parameters",
                     .rule = "the objective cannot be evaluated at the start point: " + why,
                     .fix = "start from other values (initial:, start_from:)"});
  }
  ResetCounters();
}

std::string Objective::block_name(int test) const {
  return tests_[static_cast<size_t>(test)].use->test->spec.id;
}

bool Objective::DoResiduals(int test, const double* x, double* r, std::string* why) const {
  return TestResiduals(test, x, r, why);
}

bool Objective::DoResiduals(int test,
                            const solver::Jet* x,
                            solver::Jet* r,
                            std::string* why) const {
  return TestResiduals(test, x, r, why);
}

template <class T>
void Objective::ToParameters(const T* x, solver::Parameters<T>* p) const {
  p->clear();
  p->reserve(problem_.start.size());
  for (double v : problem_.start) p->push_back(T(v));
  for (size_t i = 0; i < problem_.parameters.size(); ++i) {
    const FreeParameter& f = problem_.parameters[i];
    for (int k : f.indices) (*p)[static_cast<size_t>(k)] = x[i] * f.scale;
  }
}

template <class T>
bool Objective::TestResiduals(int test, const T* x, T* r, std::string* why) const {
  const TestTerms& t = tests_[static_cast<size_t>(test)];
  solver::Parameters<T> p;
  ToParameters(x, &p);
  solver::Trace<T> trace;
  const solver::SimulationStatus s = t.experiment->Simulate(p, &trace);
  if (!s.ok) {
    *why = fmt::format("{}: {}", t.use->test->spec.id, s.Describe());
    return false;
  }
  const validation::Processing& processing = t.use->test->spec.processing;
  int offset = 0;
  for (size_t k = 0; k < t.terms.size(); ++k) {
    const CorridorTerm& term = t.terms[k];
    const ProcessedSignal<T> y = ProcessTraceChannel(trace, term.y_channel(), processing);
    std::optional<ProcessedSignal<T>> xs;
    if (term.uses_x()) xs = ProcessTraceChannel(trace, term.x_channel(), processing);
    T* out = r + offset;
    if (!term.CalcResiduals(xs ? &*xs : nullptr, y, out, why)) {
      *why = fmt::format("{}: {}", t.use->test->spec.id, *why);
      return false;
    }
    for (int j = 0; j < term.num_residuals(); ++j) {
      out[j] = out[j] * t.weights[k];
      if (!IsFiniteScalar(out[j])) {
        *why = fmt::format("{}: residual {} of corridor '{}' is not finite",
                           t.use->test->spec.id,
                           j,
                           t.use->corridors[k].id);
        return false;
      }
    }
    offset += term.num_residuals();
  }
  return true;
}

std::optional<double> Objective::ScoreOf(const TestTerms& t,
                                         const std::vector<double>& full,
                                         std::string* why) const {
  const validation::CaseResult r = runner_.RunCase(*t.use->test, full);
  if (r.status == validation::CaseStatus::kErrored) {
    *why = fmt::format("{}: {}", t.use->test->spec.id, r.error);
    return std::nullopt;
  }
  if (problem_.score.method == "catalog") {
    if (!r.score) {
      *why = fmt::format("{}: not rated", t.use->test->spec.id);
      return std::nullopt;
    }
    return *r.score;
  }
  double sum = 0, weights = 0;
  for (const CorridorUse& c : t.use->corridors) {
    auto channel = [&](const std::string& name) -> const validation::ChannelResult* {
      for (const auto& ch : r.channels) {
        if (ch.name == name) return &ch;
      }
      return nullptr;
    };
    const validation::ChannelResult* y = channel(c.y);
    const validation::ChannelResult* x = c.x == "time" ? nullptr : channel(c.x);
    if (!y || (c.x != "time" && !x)) {
      *why = fmt::format(
          "{}: corridor '{}' needs channels the test does not output", t.use->test->spec.id, c.id);
      return std::nullopt;
    }
    validation::RatingInput in;
    in.corridor = c.corridor;
    Curve xy;
    if (x) {
      xy = CrossPlot(x->response, y->response, c.x + " vs " + c.y);
      in.response_xy = &xy;
    } else {
      in.response = &y->response;
    }
    try {
      const validation::RatingResult rating =
          validation::Rate(problem_.score.method, in, problem_.score.options, problem_.file);
      sum += c.weight * rating.score;
      weights += c.weight;
    } catch (const std::exception& e) {
      *why = fmt::format("{}: {} on corridor '{}': {}",
                         t.use->test->spec.id,
                         problem_.score.method,
                         c.id,
                         e.what());
      return std::nullopt;
    }
  }
  if (!(weights > 0)) {
    *why = fmt::format("{}: no corridor to rate", t.use->test->spec.id);
    return std::nullopt;
  }
  return sum / weights;
}

std::optional<double> Objective::DoCost(const std::vector<double>& x, std::string* why) const {
  const std::vector<double> full = problem_.FullParametersAt(x);
  double sum = 0, weights = 0;
  for (const TestTerms& t : tests_) {
    const auto s = ScoreOf(t, full, why);
    if (!s) return std::nullopt;
    sum += t.use->weight * *s;
    weights += t.use->weight;
  }
  return 1.0 - sum / weights;
}

}  // namespace biofid::calibration
