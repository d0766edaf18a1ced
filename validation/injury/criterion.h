// The result every injury criterion returns: the value, where in time it occurs, the injury
// risks its published risk functions give, and the limits it is judged against, each with its
// source, so that a report can print "HIC15 = 612 (t = 42.1-55.3 ms), P(AIS3+) = 12 % [NHTSA
// 2008]" without knowing the criterion.
#pragma once

#include <string>
#include <vector>

namespace biofid::validation::injury {

struct Risk {
  std::string level;   // e.g. "AIS3+"
  double probability;  // [0, 1]
  std::string source;  // the risk function's publication
};

struct Limit {
  std::string name;  // e.g. "FMVSS 208", "Euro NCAP higher performance"
  double value;      // in the criterion's unit
  std::string source;
};

struct CriterionResult {
  std::string criterion;  // "HIC15", "RTI", ...
  double value = 0;       // in `unit`
  std::string unit;       // "1" for dimensionless, else the display unit ("g", "mm", ...)
  double time = 0;        // s, when the value occurs (window start for windowed criteria)
  double time_end = 0;    // s, window end (= time for instantaneous criteria)
  std::vector<Risk> risks;
  std::vector<Limit> limits;
  std::string source;  // definition of the criterion
  std::vector<std::string> notes;
};

// Standard normal cumulative distribution (for lognormal risk functions).
double NormalCdf(double z);
// 1 / (1 + exp(-x)).
double Logistic(double x);

}  // namespace biofid::validation::injury
