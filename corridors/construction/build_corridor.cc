#include "corridors/construction/build_corridor.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "core/interpolate.h"
#include "corridors/construction/arcgen.h"
#include "corridors/construction/mean_sd.h"

namespace biofid::corridors {
namespace {

SdConvention ConventionOf(const ConstructionOptions& o) {
  const auto c = ParseSdConvention(o.sd);
  if (!c) ThrowInputError({.key = "sd", .value = o.sd, .rule = "must be 'sample' or 'population'"});
  return *c;
}

size_t PositiveCount(int value, const char* key) {
  if (value < 2)
    ThrowInputError({.key = key, .value = std::to_string(value), .rule = "must be >= 2"});
  return static_cast<size_t>(value);
}

Curve CurveOf(const std::string& name, const Curve& like, const Polyline& p) {
  Curve c{.name = name,
          .x_dimension = like.x_dimension,
          .y_dimension = like.y_dimension,
          .x = {},
          .y = {}};
  c.x.reserve(p.size());
  c.y.reserve(p.size());
  for (const Point& q : p) {
    c.x.push_back(q.x);
    c.y.push_back(q.y);
  }
  return c;
}

Curve CurveOf(const std::string& name,
              const Curve& like,
              const std::vector<double>& t,
              const std::vector<double>& v) {
  return Curve{.name = name,
               .x_dimension = like.x_dimension,
               .y_dimension = like.y_dimension,
               .x = t,
               .y = v};
}

// A time band from ARCGen's corridor region: its vertical extent at `n` evenly spaced times
// across the region. The boundary arcs themselves can double back in time at a sharp onset (the
// ellipses bulge backwards), a section cannot.
TimeBand TimeSections(const ArcgenResult& r, const Curve& like, size_t n) {
  double t0 = HUGE_VAL, t1 = -HUGE_VAL;
  for (const Point& p : r.envelope) {
    t0 = std::min(t0, p.x);
    t1 = std::max(t1, p.x);
  }
  std::vector<double> t = Linspace(t0, t1, n), lo(n), hi(n);
  for (size_t k = 0; k < n; ++k) {
    // the grid's ends are the region's extreme points (Linspace ends on them exactly), which
    // always have a section
    const auto s = VerticalSection(r.envelope, t[k]);
    if (!s) {
      ThrowInputError({.key = "specimens",
                       .value = fmt::format("t = {} s", t[k]),
                       .rule = "ARCGen's corridor region has no vertical section at this time",
                       .fix = "increase grid or points"});
    }
    lo[k] = s->lower;
    hi[k] = s->upper;
  }
  return TimeBand{.lower = CurveOf("arcgen_lower", like, t, lo),
                  .upper = CurveOf("arcgen_upper", like, t, hi),
                  .mean = CurveOf("arcgen_mean", like, r.average)};
}

}  // namespace

std::string ConstructionRecord::Describe() const {
  const ConstructionOptions& o = options;
  if (o.method == "meansd") {
    return fmt::format(
        "pointwise mean -+ {} SD ({} SD) of {} time histories over [{:.6g} s, {:.6g} s], {}",
        o.k_sd,
        o.sd,
        specimens.size(),
        t0.value_or(0),
        t1.value_or(0),
        o.step ? fmt::format("step {:.6g} s", *o.step) : fmt::format("{} grid points", o.points));
  }
  return fmt::format(
      "ARCGen characteristic average and ellipse-envelope corridor (Hartlen & Cronin 2022, {}) of "
      "{} "
      "specimens: {} arc-length points, k = {} SD ({} SD), {}x{} grid{}{}",
      o.warp_points > 0
          ? fmt::format(
                "registration with {} control points, penalty {}", o.warp_points, o.warp_penalty)
          : "no registration",
      specimens.size(),
      o.points,
      o.k_sd,
      o.sd,
      o.grid,
      o.grid,
      o.normalize ? "" : ", arc length not normalised",
      o.min_width > 0 ? fmt::format(", SD floor {} of the largest", o.min_width) : "");
}

ConstructedBand BuildCorridor(const SpecimenSet& set, const ConstructionOptions& options) {
  ConstructedBand out;
  out.record.options = options;
  for (const Curve& c : set.curves) out.record.specimens.push_back(c.name);
  const SdConvention sd = ConventionOf(options);
  const size_t points = PositiveCount(options.points, "points");
  if (set.curves.empty())
    ThrowInputError({.key = "specimens", .value = "0", .rule = "a corridor needs specimen curves"});
  const Curve& like = set.curves.front();

  if (options.method == "meansd") {
    if (!set.time_history) {
      ThrowInputError({.key = "method",
                       .value = "meansd",
                       .rule = "averages at equal times, but the specimens are x-y curves",
                       .fix = "use method arcgen for x-y curves (force-deflection loops)"});
    }
    if (options.warp_points > 0) {
      ThrowInputError(
          {.key = "warp_points",
           .value = std::to_string(options.warp_points),
           .rule = "registration applies to method arcgen only (meansd averages at equal times)"});
    }
    const MeanSdBand b = ComputeMeanSd(
        set.curves,
        {.points = points, .step = options.step.value_or(0.0), .k_sd = options.k_sd, .sd = sd});
    out.record.t0 = b.t0;
    out.record.t1 = b.t1;
    out.band = TimeBand{.lower = CurveOf("meansd_lower", like, b.time, b.lower),
                        .upper = CurveOf("meansd_upper", like, b.time, b.upper),
                        .mean = CurveOf("meansd_mean", like, b.time, b.mean)};
    return out;
  }
  if (options.method != "arcgen") {
    ThrowInputError(
        {.key = "method", .value = options.method, .rule = "must be 'arcgen' or 'meansd'"});
  }
  if (options.step) {
    ThrowInputError(
        {.key = "step",
         .value = fmt::format("{} s", *options.step),
         .rule = "applies to method meansd only (arcgen resamples by arc length: use points)"});
  }
  const ArcgenResult r = ComputeArcgen(set.curves,
                                       {.points = points,
                                        .grid = static_cast<size_t>(std::max(options.grid, 0)),
                                        .k_sd = options.k_sd,
                                        .sd = sd,
                                        .normalize = options.normalize,
                                        .min_width = options.min_width,
                                        .warp_points = options.warp_points,
                                        .warp_penalty = options.warp_penalty});
  if (set.time_history && !r.zero_width) {
    out.band = TimeSections(r, like, points);
  } else if (set.time_history) {
    out.band = TimeBand{CurveOf("arcgen_lower", like, r.inner),
                        CurveOf("arcgen_upper", like, r.outer),
                        CurveOf("arcgen_mean", like, r.average)};
  } else {
    out.band = XyBand{CurveOf("arcgen_lower", like, r.inner),
                      CurveOf("arcgen_upper", like, r.outer),
                      CurveOf("arcgen_mean", like, r.average)};
  }
  return out;
}

}  // namespace biofid::corridors
