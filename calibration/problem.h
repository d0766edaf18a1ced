// Problem: a calibration problem (calibration/problem_file.h) bound to a catalog and its body
// model, with every name resolved, every quantity in SI and every rule checked.
//
// Binding is where bad input is caught, all of it at once, each with file:line, key, value,
// rule and fix: unknown parameter paths (with "did you mean"), tied paths of different
// dimensions, bounds outside the parameter's declared bounds, an initial value outside the
// bounds, unknown tests, corridors or channels, a test that is both fitted and held out, a
// corridor least squares cannot use, an objective the back end cannot minimise (a score is
// not smooth: NLopt only), constraints an algorithm cannot take.
//
// The optimiser works on x_i = value_i / scale_i (scale = |initial|, or the bound range when the
// initial value is 0), so that a stiffness in N/m and a mass in kg move on the same footing.
//
//   const Catalog catalog = LoadCatalog({});
//   const Problem problem = LoadProblem("calibration/problems/thorax_frontal_hub.yaml", catalog);
//   for (const FreeParameter& f : problem.parameters) ... f.name, f.paths, f.lower, f.upper
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "calibration/corridor_residuals.h"
#include "calibration/problem_file.h"
#include "solver/body_model.h"
#include "validation/loader/catalog.h"

namespace biofid::calibration {

struct FreeParameter {
  std::string name;
  std::vector<std::string> paths;  // body-model paths that take this value
  std::vector<int> indices;        // their indices in the body model's parameter table
  Dimension dimension;
  std::string unit;                            // display unit (the first path's)
  double lower = 0, upper = 0;                 // SI
  double initial = 0;                          // SI
  double scale = 1;                            // x = value / scale
  std::optional<double> prior_mean, prior_sd;  // SI
};

struct CorridorUse {
  std::string id;
  const corridors::Corridor* corridor = nullptr;
  std::string x, y;  // channels ("time" for x of a time history)
  double weight = 1;
  TermKind kind = TermKind::kCorridor;  // the whole curve or its peak (least squares, peak)
};

struct TestUse {
  const validation::LoadedTestCase* test = nullptr;
  double weight = 1;
  std::vector<CorridorUse> corridors;
};

enum class ObjectiveKind { kLeastSquares, kPeak, kScore };

// a <= factor * b between free parameters (indices into Problem::parameters)
struct Constraint {
  int lhs = 0;
  double factor = 1;
  int rhs = 0;
};

struct Problem {
  std::string name;
  std::string description;
  std::string file;                               // where it was read from
  std::string file_hash;                          // hash of the file's text
  const solver::BodyModel* body_model = nullptr;  // owned by the catalog
  std::string start_from;     // parameter-set file of the fixed values, or "" (defaults)
  std::vector<double> start;  // every parameter of the body model before the fit, SI
  std::vector<FreeParameter> parameters;
  std::vector<TestUse> tests;
  std::vector<const validation::LoadedTestCase*> held_out;
  ObjectiveKind objective = ObjectiveKind::kLeastSquares;
  TermOptions terms;  // its kind is the default of every corridor's (CorridorUse::kind)
  ScoreObjectiveFile score;
  std::string backend;  // "ceres" or "nlopt"
  CeresFile ceres;      // defaults when not given
  NloptFile nlopt;
  std::vector<Constraint> constraints;
  unsigned seed = 1;

  int num_parameters() const { return static_cast<int>(parameters.size()); }
  // x at the initial values
  std::vector<double> InitialX() const;
  // SI values of the free parameters at x
  std::vector<double> ValuesAt(const std::vector<double>& x) const;
  // every body-model parameter at x (start values for those that do not move)
  std::vector<double> FullParametersAt(const std::vector<double>& x) const;
};

// Reads and binds; throws InputError with every problem found.
Problem LoadProblem(const std::filesystem::path& file, const validation::Catalog& catalog);
Problem LoadProblemFromString(const std::string& text,
                              const std::string& name,
                              const validation::Catalog& catalog);

}  // namespace biofid::calibration
