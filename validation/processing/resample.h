// Resampling to a uniform grid by linear interpolation.
//
// The grid is t_k = t_start + k dt (computed, not accumulated) for every k with
// t_k <= t_end (+1e-9 dt for round-off). t_start and t_end default to the signal's first and
// last sample and must lie inside it: biofid never extrapolates. Linear interpolation is
// exact for the piecewise-linear signal the samples describe; resampling to a coarser grid
// does not low-pass filter, so filter first (CFC) when the new step is coarser than the
// content of the signal allows.
//
//   Signal g = Resample(f, {.dt = 1e-4}, &log);
//   Signal h = ResampleOnto(f, reference.time, &log);   // on another signal's samples
#pragma once

#include <optional>
#include <vector>

#include "core/field.h"
#include "core/signal.h"
#include "core/units.h"
#include "validation/processing/processing_log.h"

namespace biofid::validation {

struct ResampleOptions {
  double dt = 1e-4;               // s, > 0
  std::optional<double> t_start;  // s; default first sample
  std::optional<double> t_end;    // s; default last sample

  template <class A>
  void Serialize(A* a) {
    a->Visit("dt",
             &dt,
             {.doc = "sampling interval of the new grid", .unit = Dimension::Time(), .gt = 0.0});
    a->Visit("t_start", &t_start, {.doc = "first grid time", .unit = Dimension::Time()});
    a->Visit("t_end", &t_end, {.doc = "last grid time (at most)", .unit = Dimension::Time()});
  }
};

Signal Resample(const Signal& in, const ResampleOptions& options, ProcessingLog* log);

// Linear interpolation of `in` on the given times, which must be increasing and inside the
// signal's span (within 1e-9 of its sampling interval).
Signal ResampleOnto(const Signal& in, const std::vector<double>& times, ProcessingLog* log);

}  // namespace biofid::validation
