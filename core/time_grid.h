// One slack for "the same instant" on a sampled time axis. Time columns carry round-off (t built
// as t0 + k*dt, or read back from text), never a real offset of a billionth of a sample: two
// instants closer than kTimeGridSlack sample intervals are one sample. Every window, interval
// and grid comparison of the validation path uses it.
//
//   const double tol = TimeGridTolerance(SmallestInterval(s.time));
//   if (t >= start - tol && t <= end + tol) ...  // t is in [start, end]
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace biofid {

inline constexpr double kTimeGridSlack = 1e-9;  // of a sample interval

inline double TimeGridTolerance(double sample_interval) { return kTimeGridSlack * sample_interval; }

// The smallest spacing of a time column; HUGE_VAL for fewer than two samples (no slack needed).
inline double SmallestInterval(const std::vector<double>& time) {
  double h = HUGE_VAL;
  for (size_t i = 1; i < time.size(); ++i) h = std::min(h, time[i] - time[i - 1]);
  return h;
}

}  // namespace biofid
