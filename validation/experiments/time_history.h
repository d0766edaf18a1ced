// TimeHistory: a time history a test supplies to its part's model as a run input (a sled pulse,
// the measured T1 motion), as the catalog declares it: a curve of a published data file under
// corridors/data (with its .provenance.yaml sidecar), or an inline table with its source.
//
//   pulse:                                     # from published data ...
//     file: corridors/data/sled_volunteer_pmhs/nbdl_15g_frontal/T1_XAccel.csv
//     curve: pointwise_mean
//   pulse:                                     # ... or declared here, with where it comes from
//     table: {unit_x: ms, unit_y: g, points: [[0, 0], [10, -14], [80, -14], [90, 0]]}
//     source: "idealised from the description in Shaw et al. 2009 (40 km/h, 12-15 g, square)"
//
// Read in SI with ReadTimeHistory: the file through corridors/data_file.h (its units, time
// strictly increasing), the table through core/units.h; every problem is a diagnostic at the
// test file's key (e.g. `setup.frontal_sled.pulse.table.points[2]`).
//
// @pre a table has at least one point, [t, value] pairs with t strictly increasing and finite.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "core/field.h"
#include "core/units.h"
#include "validation/experiments/experiment.h"

namespace biofid::validation {

struct HistoryTable {
  std::string unit_x, unit_y;
  std::vector<std::vector<double>> points;
  template <class A>
  void Serialize(A* a) {
    a->Visit("unit_x", &unit_x, {.doc = "unit of the times, e.g. ms", .non_empty = true});
    a->Visit("unit_y", &unit_y, {.doc = "unit of the values, e.g. g", .non_empty = true});
    a->Visit("points", &points, {.doc = "[time, value] pairs, time increasing", .non_empty = true});
  }
};

struct TimeHistorySpec {
  std::optional<std::string> file;    // a data file under corridors/data (with provenance)
  std::optional<std::string> curve;   // its curve
  std::optional<HistoryTable> table;  // or the samples here ...
  std::optional<std::string> source;  // ... and where they come from
  template <class A>
  void Serialize(A* a) {
    a->Visit("file",
             &file,
             {.doc = "published data file under corridors/data (with its .provenance.yaml)"});
    a->Visit("curve", &curve, {.doc = "the curve of the file"});
    a->Visit("table", &table, {.doc = "instead of a file: the samples, with their `source`"});
    a->Visit(
        "source",
        &source,
        {.doc = "where the table's numbers come from (required with a table)", .non_empty = true});
  }
  // One line for reports: the file and curve, or the table's source.
  std::string Describe() const;
};

struct SampledHistory {
  std::vector<double> time;   // s
  std::vector<double> value;  // SI
  // linear interpolation, ends held
  double At(double t) const;
};

// The history in SI, its values of dimension `dimension`; nothing (with diagnostics at `key`)
// when it cannot be read.
std::optional<SampledHistory> ReadTimeHistory(const TimeHistorySpec& spec,
                                              Dimension dimension,
                                              const ExperimentContext& context,
                                              const std::string& key,
                                              Diagnostics* diag);

}  // namespace biofid::validation
