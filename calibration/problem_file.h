// The calibration problem as written in YAML (calibration/problems/*.yaml, docs/calibration.md).
//
// A problem says which named body-model parameters move (bounds, optional prior), which test
// cases and corridors enter with which weights, the objective, the optimiser and its options,
// which tests are held out, and the seed. It is read strictly (unknown keys are errors with a
// "did you mean", every problem of the file is reported at once); quantities whose dimension
// depends on the parameter they belong to ("150 lb/in") are kept as text here and checked when
// the problem is bound to a catalog (calibration/problem.h), with file:line of each value.
//
//   name: thorax_frontal_hub
//   body_model: am50
//   parameters:
//     - {path: thorax/stiffness, lower: 20 lb/in, upper: 1000 lb/in}
//     - {name: maxwell, paths: [thorax/maxwell_stiffness], prior: {mean: 75 lb/in, sd: 40 lb/in}}
//   tests:
//     - {test: lebarbe2012_hub_4.3ms, corridors: [{id: force_deflection}]}
//   held_out: [kroell1971_hub_16mph]
//   objective: {kind: corridor_least_squares, points: 100}
//   optimizer: {backend: ceres, ceres: {derivatives: autodiff}}
//   seed: 1
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/field.h"
#include "core/units.h"

namespace biofid::calibration {

struct PriorFile {
  std::string mean;  // quantity in the parameter's dimension
  std::string sd;
  template <class A>
  void Serialize(A* a) {
    a->Visit("mean", &mean, {.doc = "prior mean, with unit", .non_empty = true});
    a->Visit("sd", &sd, {.doc = "prior standard deviation, with unit", .non_empty = true});
  }
};

struct ParameterFile {
  std::optional<std::string> name;                // default: the first path
  std::optional<std::string> path;                // one model path, or
  std::optional<std::vector<std::string>> paths;  // several tied to one value
  std::optional<std::string> lower;               // default: the declared bound
  std::optional<std::string> upper;
  std::optional<std::string> initial;  // default: the start value of the path
  std::optional<PriorFile> prior;
  template <class A>
  void Serialize(A* a) {
    a->Visit("name",
             &name,
             {.doc = "name of the free parameter (default: its first path)",
              .pattern = "[A-Za-z0-9_./-]+"});
    a->Visit("path", &path, {.doc = "body-model parameter path, e.g. thorax/stiffness"});
    a->Visit("paths",
             &paths,
             {.doc = "several body-model paths that take the same value", .non_empty = true});
    a->Visit("lower", &lower, {.doc = "lower bound with unit (default: the declared bound)"});
    a->Visit("upper", &upper, {.doc = "upper bound with unit (default: the declared bound)"});
    a->Visit("initial", &initial, {.doc = "start value with unit (default: the start set's)"});
    a->Visit("prior", &prior, {.doc = "Gaussian prior: a residual (value - mean) / sd"});
  }
};

struct CorridorUseFile {
  std::string id;
  double weight = 1.0;
  std::optional<std::string> residuals;  // default: as objective.kind says
  template <class A>
  void Serialize(A* a) {
    a->Visit("id", &id, {.doc = "a corridor id of the test case", .non_empty = true});
    a->Visit("weight",
             &weight,
             {.doc = "weight of this corridor within the test", .optional = true, .gt = 0.0});
    a->Visit("residuals",
             &residuals,
             {.doc = "how this corridor enters a least-squares objective: corridor (the whole "
                     "curve) or peak (its peak only; a specimen set only so); default: as "
                     "objective.kind says",
              .one_of = {"corridor", "peak"}});
  }
};

struct TestUseFile {
  std::string test;
  double weight = 1.0;
  std::optional<std::vector<CorridorUseFile>> corridors;  // default: those the ratings use
  std::optional<std::vector<std::string>> channels;       // only corridors whose y is one of these
  template <class A>
  void Serialize(A* a) {
    a->Visit("test", &test, {.doc = "test case id in the catalog", .non_empty = true});
    a->Visit("weight", &weight, {.doc = "weight of the test", .optional = true, .gt = 0.0});
    a->Visit("corridors",
             &corridors,
             {.doc = "corridors that enter (default: every corridor the test's ratings use)",
              .non_empty = true});
    a->Visit("channels",
             &channels,
             {.doc = "only corridors whose y channel is one of these", .non_empty = true});
  }
};

struct ScoreObjectiveFile {
  std::string method = "catalog";  // the test's own ratings, or one method on its corridors
  std::map<std::string, std::string> options;
  template <class A>
  void Serialize(A* a) {
    a->Visit("method",
             &method,
             {.doc = "catalog (the test's ratings, as biofid run scores it), iso18571 or cora",
              .optional = true,
              .one_of = {"catalog", "iso18571", "cora"}});
    a->Visit("options", &options, {.doc = "options of the rating method", .optional = true});
  }
};

struct ObjectiveFile {
  std::string kind = "corridor_least_squares";
  int points = 100;
  double inner_band = 0.0;
  std::optional<ScoreObjectiveFile> score;
  template <class A>
  void Serialize(A* a) {
    a->Visit("kind",
             &kind,
             {.doc = "corridor_least_squares (smooth), peak (peak errors, smooth) or score "
                     "(1 - rating score, not smooth: NLopt only)",
              .optional = true,
              .one_of = {"corridor_least_squares", "peak", "score"}});
    a->Visit("points",
             &points,
             {.doc = "x-y corridors: arc-length registration points",
              .optional = true,
              .ge = 2.0,
              .le = 10000.0});
    a->Visit("inner_band",
             &inner_band,
             {.doc = "residuals inside this fraction of the half-width count zero",
              .optional = true,
              .ge = 0.0,
              .lt = 1.0});
    a->Visit("score", &score, {.doc = "kind score: the rating method"});
  }
};

struct LossFile {
  std::string kind = "none";
  double scale = 1.0;
  template <class A>
  void Serialize(A* a) {
    a->Visit("kind",
             &kind,
             {.doc = "robust loss on each test's squared residual norm",
              .optional = true,
              .one_of = {"none", "huber", "soft_l1", "cauchy", "arctan"}});
    a->Visit(
        "scale",
        &scale,
        {.doc = "where the loss starts to discount (in cost units)", .optional = true, .gt = 0.0});
  }
};

struct CeresFile {
  std::string derivatives = "autodiff";
  std::string numeric_method = "central";
  double numeric_relative_step = 1e-6;
  LossFile loss;
  int max_iterations = 100;
  double function_tolerance = 1e-14;
  double gradient_tolerance = 1e-14;
  double parameter_tolerance = 1e-12;
  std::optional<double> max_time;  // s
  bool covariance = true;
  int threads = 1;
  template <class A>
  void Serialize(A* a) {
    a->Visit("derivatives",
             &derivatives,
             {.doc = "autodiff (Jets through the simulation) or numeric (finite differences)",
              .optional = true,
              .one_of = {"autodiff", "numeric"}});
    a->Visit("numeric_method",
             &numeric_method,
             {.doc = "finite differences",
              .optional = true,
              .one_of = {"central", "forward", "ridders"}});
    a->Visit("numeric_relative_step",
             &numeric_relative_step,
             {.doc = "finite-difference step relative to the (scaled) parameter",
              .optional = true,
              .gt = 0.0,
              .lt = 1.0});
    a->Visit("loss", &loss, {.doc = "robust loss", .optional = true});
    a->Visit("max_iterations",
             &max_iterations,
             {.doc = "iteration budget", .optional = true, .ge = 1.0});
    a->Visit(
        "function_tolerance",
        &function_tolerance,
        {.doc = "stop when the relative cost change is below this", .optional = true, .gt = 0.0});
    a->Visit("gradient_tolerance",
             &gradient_tolerance,
             {.doc = "stop when the projected gradient's max norm is below this",
              .optional = true,
              .gt = 0.0});
    a->Visit("parameter_tolerance",
             &parameter_tolerance,
             {.doc = "stop when the relative step is below this", .optional = true, .gt = 0.0});
    a->Visit(
        "max_time", &max_time, {.doc = "wall-time budget", .unit = Dimension::Time(), .gt = 0.0});
    a->Visit("covariance",
             &covariance,
             {.doc = "estimate the parameter covariance at the solution", .optional = true});
    a->Visit(
        "threads",
        &threads,
        {.doc = "threads evaluating residual blocks", .optional = true, .ge = 1.0, .le = 256.0});
  }
};

struct NloptFile {
  std::string algorithm = "bobyqa";
  std::string local_algorithm = "bobyqa";
  int max_evaluations = 2000;
  std::optional<double> max_time;  // s
  double xtol_rel = 1e-10;
  double ftol_rel = 0.0;
  double ftol_abs = 0.0;
  std::optional<double> stop_value;
  std::optional<int> population;
  double initial_step = 0.1;
  template <class A>
  void Serialize(A* a) {
    a->Visit("algorithm",
             &algorithm,
             {.doc = "local derivative-free: bobyqa, cobyla, sbplx; global: direct_l, crs2, "
                     "mlsl (with local_algorithm), isres (constraints)",
              .optional = true,
              .one_of = {"bobyqa", "cobyla", "sbplx", "direct_l", "crs2", "mlsl", "isres"}});
    a->Visit("local_algorithm",
             &local_algorithm,
             {.doc = "mlsl: the local optimiser",
              .optional = true,
              .one_of = {"bobyqa", "cobyla", "sbplx"}});
    a->Visit("max_evaluations",
             &max_evaluations,
             {.doc = "budget in objective evaluations", .optional = true, .ge = 1.0});
    a->Visit(
        "max_time", &max_time, {.doc = "wall-time budget", .unit = Dimension::Time(), .gt = 0.0});
    a->Visit("xtol_rel",
             &xtol_rel,
             {.doc = "stop on a relative step below this", .optional = true, .ge = 0.0});
    a->Visit("ftol_rel",
             &ftol_rel,
             {.doc = "stop on a relative cost change below this", .optional = true, .ge = 0.0});
    a->Visit("ftol_abs",
             &ftol_abs,
             {.doc = "stop on an absolute cost change below this", .optional = true, .ge = 0.0});
    a->Visit("stop_value", &stop_value, {.doc = "stop when the cost reaches this"});
    a->Visit("population", &population, {.doc = "crs2, mlsl, isres: population size", .ge = 1.0});
    a->Visit("initial_step",
             &initial_step,
             {.doc = "local methods: first step as a fraction of each parameter's bound range",
              .optional = true,
              .gt = 0.0,
              .le = 1.0});
  }
};

struct OptimizerFile {
  std::string backend = "ceres";
  std::optional<CeresFile> ceres;
  std::optional<NloptFile> nlopt;
  template <class A>
  void Serialize(A* a) {
    a->Visit("backend",
             &backend,
             {.doc = "ceres (least squares, derivatives) or nlopt "
                     "(global and derivative-free)",
              .optional = true,
              .one_of = {"ceres", "nlopt"}});
    a->Visit("ceres", &ceres, {.doc = "options of the ceres back end"});
    a->Visit("nlopt", &nlopt, {.doc = "options of the nlopt back end"});
  }
};

// a (path) <= factor * b (path): an inequality between two free parameters (NLopt cobyla and
// isres; mlsl, direct_l and crs2 cannot take it).
struct ConstraintFile {
  std::string lhs;
  double factor = 1.0;
  std::string rhs;
  template <class A>
  void Serialize(A* a) {
    a->Visit("lhs", &lhs, {.doc = "name of a free parameter", .non_empty = true});
    a->Visit("factor", &factor, {.doc = "lhs <= factor * rhs", .optional = true, .gt = 0.0});
    a->Visit("rhs", &rhs, {.doc = "name of a free parameter", .non_empty = true});
  }
};

struct ProblemFile {
  std::string name;
  std::string description;
  std::string body_model = "am50";
  std::optional<std::string> start_from;  // parameter-set file for the values that do not move
  std::vector<ParameterFile> parameters;
  std::vector<TestUseFile> tests;
  std::vector<std::string> held_out;
  ObjectiveFile objective;
  OptimizerFile optimizer;
  std::vector<ConstraintFile> constraints;
  int seed = 1;
  template <class A>
  void Serialize(A* a) {
    a->Visit(
        "name",
        &name,
        {.doc = "name of the problem (names the parameter set)", .pattern = "[A-Za-z0-9_.-]+"});
    a->Visit("description",
             &description,
             {.doc = "what the problem calibrates and why", .optional = true});
    a->Visit("body_model",
             &body_model,
             {.doc = "body model whose parameters move", .optional = true, .non_empty = true});
    a->Visit("start_from",
             &start_from,
             {.doc = "parameter-set file with the values of the parameters that do not move"});
    a->Visit("parameters", &parameters, {.doc = "the free parameters", .non_empty = true});
    a->Visit("tests", &tests, {.doc = "test cases that enter the objective", .non_empty = true});
    a->Visit("held_out",
             &held_out,
             {.doc = "test ids scored before and after, not fitted; a glob (*) holds out every "
                     "matching test that is not fitted",
              .optional = true});
    a->Visit("objective", &objective, {.doc = "what is minimised", .optional = true});
    a->Visit("optimizer", &optimizer, {.doc = "back end and options", .optional = true});
    a->Visit("constraints",
             &constraints,
             {.doc = "inequalities between free parameters", .optional = true});
    a->Visit("seed",
             &seed,
             {.doc = "random seed of stochastic optimisers", .optional = true, .ge = 0.0});
  }
};

}  // namespace biofid::calibration
