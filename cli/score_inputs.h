// The files `biofid score` rates: the reference as the catalog would hold it (a corridor, or
// one reference curve) and the candidate as the runner would get it (raw channels), so that the
// command then takes the catalog's own path (validation/runner/rate.h).
//
// Reference:
//   FILE.csv with a sidecar FILE.csv.provenance.yaml   a corridor data file, read as the
//                                                      catalog reads it (docs/corridor-data.md)
//   a plain CSV of time histories                      the readers' CSV (a header is optional,
//                                                      units in [ms] or (ms), one time column
//                                                      or (t, value) pairs, columns of unequal
//                                                      length kept as they are)
//   a plain CSV of x-y curves (--xy)                   (x, y) column pairs, named by the y
//                                                      column's header
// Its shape: curves named by --lower/--upper (and --mean), or named `lower` and `upper`, make a
// band; one curve is a reference signal; several are a specimen set (--specimens picks them).
//
// Candidate: one time history (time + one value column), or with --xy (time, x, y) or (x, y)
// columns; (x, y) without time is rated point by point (its "time" is the point number).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/signal.h"
#include "validation/loader/catalog.h"

namespace biofid::cli {

struct ScoreInputOptions {
  bool xy = false;
  std::string time_unit = "s";  // time columns without a unit
  std::string value_unit;       // value columns without a unit (default SI)
  std::string quantity;         // what the values are: checks the units
  std::string x_unit, y_unit;   // x-y columns without a unit
  std::string x_quantity;       // x-y: what x is (default: from its unit)
  std::string lower, upper, mean;
  std::vector<std::string> specimens;
};

struct ScoreReference {
  std::optional<validation::LoadedCorridor> corridor;  // a band or a specimen set
  std::optional<Signal> signal;                        // or one reference curve over time
  std::string description;                             // what was read, for the output
};

struct ScoreCandidate {
  Signal y;                 // the rated values over time (SI)
  std::optional<Signal> x;  // x-y: the x values over the same times
  bool has_time = true;     // false: an (x, y) file; time is the point number
  std::vector<std::string> warnings;
};

ScoreReference ReadScoreReference(const std::string& file, const ScoreInputOptions& o);
ScoreCandidate ReadScoreCandidate(const std::string& file, const ScoreInputOptions& o);

}  // namespace biofid::cli
