#include "validation/ratings/band_reference.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "core/interpolate.h"
#include "core/time_grid.h"
#include "validation/processing/signal_checks.h"

namespace biofid::validation {
namespace {

// Span and samples of the response inside [t0, t1], with a warning when it covers less.
void PickSamples(const Signal& response,
                 double t0,
                 double t1,
                 const std::string& what,
                 size_t min_samples,
                 SampledBand* b) {
  const double h = SmallestInterval(response.time);
  const double tol = TimeGridTolerance(h);
  for (size_t i = 0; i < response.size(); ++i) {
    if (response.time[i] >= t0 - tol && response.time[i] <= t1 + tol) {
      b->time.push_back(std::clamp(response.time[i], t0, t1));
      b->response.push_back(response.value[i]);
    }
  }
  if (b->size() < min_samples) {
    ThrowInputError(
        {.file = response.name,
         .key = "time",
         .value = fmt::format("[{} s, {} s]", response.time.front(), response.time.back()),
         .rule = fmt::format("has {} samples inside the {}'s span [{} s, {} s]; the rating needs "
                             "at least {}",
                             b->size(),
                             what,
                             t0,
                             t1,
                             min_samples),
         .fix = "simulate the whole corridor duration or sample the response finer"});
  }
  if (b->time.front() > t0 + h || b->time.back() < t1 - h) {
    b->warnings.push_back(fmt::format(
        "the response covers only [{} s, {} s] of the {}'s span [{} s, {} s]: the rest is not "
        "rated",
        b->time.front(),
        b->time.back(),
        what,
        t0,
        t1));
  }
}

void RequireCurve(const Curve& c, const std::string& role) {
  const std::string why = CheckCurve(c, 2);
  std::string order;
  for (size_t i = 1; why.empty() && order.empty() && i < c.size(); ++i) {
    if (!(c.x[i] > c.x[i - 1])) order = fmt::format("time does not increase at point {}", i);
  }
  if (!why.empty() || !order.empty()) {
    ThrowInputError({.file = c.name, .key = role, .rule = why.empty() ? order : why});
  }
}

}  // namespace

void RequireCorridorDimension(const corridors::Corridor& corridor,
                              const Dimension& y,
                              const std::string& response_name) {
  if (corridor.y_dimension == y) return;
  ThrowInputError({.file = response_name,
                   .key = "dimension",
                   .value = y.Name(),
                   .rule = fmt::format("mismatched units: the response is a {} ({}) but "
                                       "corridor '{}' is a {} ({})",
                                       y.Name(),
                                       y.SiUnit(),
                                       corridor.id,
                                       corridor.y_dimension.Name(),
                                       corridor.y_dimension.SiUnit())});
}

SampledBand SampleTimeBand(const corridors::TimeBand& band,
                           const Signal& response,
                           size_t min_samples) {
  RequireValidSignal(response, "response", 2);
  RequireCurve(band.lower, "corridor lower boundary");
  RequireCurve(band.upper, "corridor upper boundary");
  if (band.mean) RequireCurve(*band.mean, "corridor mean");
  double t0 = std::max(band.lower.x.front(), band.upper.x.front());
  double t1 = std::min(band.lower.x.back(), band.upper.x.back());
  if (band.mean) {
    t0 = std::max(t0, band.mean->x.front());
    t1 = std::min(t1, band.mean->x.back());
  }
  if (!(t1 > t0)) {
    ThrowInputError({.file = band.lower.name,
                     .key = "corridor",
                     .rule = "the lower, upper (and mean) curves share no time span"});
  }
  SampledBand b;
  PickSamples(response, t0, t1, "corridor", min_samples, &b);
  b.lower = InterpolateLinear(band.lower.x, band.lower.y, b.time);
  b.upper = InterpolateLinear(band.upper.x, band.upper.y, b.time);
  b.mean.resize(b.size());
  b.sd.resize(b.size());
  size_t crossed = 0;
  for (size_t i = 0; i < b.size(); ++i) {
    if (b.lower[i] > b.upper[i]) {
      std::swap(b.lower[i], b.upper[i]);
      ++crossed;
    }
    b.sd[i] = 0.5 * (b.upper[i] - b.lower[i]);
  }
  if (band.mean) {
    b.mean = InterpolateLinear(band.mean->x, band.mean->y, b.time);
  } else {
    for (size_t i = 0; i < b.size(); ++i) b.mean[i] = 0.5 * (b.lower[i] + b.upper[i]);
  }
  if (crossed > 0) {
    b.warnings.push_back(fmt::format(
        "the corridor's lower boundary lies above the upper one at {} of {} samples; they were "
        "swapped there",
        crossed,
        b.size()));
  }
  b.reference_text = fmt::format("reference=time_band\nreference_curve={}\nband_sd=half_width\n",
                                 band.mean ? "mean" : "midline");
  b.description = fmt::format("time band ({} as reference), {} samples in [{} s, {} s]",
                              band.mean ? "its mean" : "its midline",
                              b.size(),
                              b.time.front(),
                              b.time.back());
  return b;
}

SampledBand SampleSpecimens(const corridors::SpecimenSet& set,
                            const Signal& response,
                            double sd_factor,
                            size_t min_samples) {
  RequireValidSignal(response, "response", 2);
  if (!set.time_history) {
    ThrowInputError({.file = response.name,
                     .key = "corridor",
                     .rule = "this rating needs specimen time histories, but the specimen set is "
                             "an x-y cross-plot",
                     .fix = "build an x-y band from the specimens (corridors/) and rate that"});
  }
  if (set.curves.size() < 2) {
    ThrowInputError(
        {.file = response.name,
         .key = "corridor.specimens",
         .value = std::to_string(set.curves.size()),
         .rule = "at least 2 specimens are needed for a mean and a standard deviation"});
  }
  double t0 = -HUGE_VAL, t1 = HUGE_VAL;
  for (const Curve& c : set.curves) {
    RequireCurve(c, "specimen");
    t0 = std::max(t0, c.x.front());
    t1 = std::min(t1, c.x.back());
  }
  if (!(t1 > t0)) {
    ThrowInputError({.file = set.curves.front().name,
                     .key = "corridor.specimens",
                     .rule = "the specimen curves share no time span"});
  }
  SampledBand b;
  PickSamples(response, t0, t1, "specimens", min_samples, &b);
  const size_t n = b.size();
  const auto k = static_cast<double>(set.curves.size());
  std::vector<double> sum(n, 0.0), sum2(n, 0.0);
  std::vector<std::vector<double>> values;
  for (const Curve& c : set.curves) values.push_back(InterpolateLinear(c.x, c.y, b.time));
  b.mean.assign(n, 0.0);
  b.sd.assign(n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    double s = 0;
    for (const auto& v : values) s += v[i];
    b.mean[i] = s / k;
    double ss = 0;
    for (const auto& v : values) ss += (v[i] - b.mean[i]) * (v[i] - b.mean[i]);
    b.sd[i] = std::sqrt(ss / (k - 1.0));
  }
  b.lower.resize(n);
  b.upper.resize(n);
  for (size_t i = 0; i < n; ++i) {
    b.lower[i] = b.mean[i] - sd_factor * b.sd[i];
    b.upper[i] = b.mean[i] + sd_factor * b.sd[i];
  }
  b.reference_text = fmt::format(
      "reference=specimens\nspecimens={}\nreference_curve=mean\nband=mean+-{}sd\nsd=sample(n-1)\n",
      set.curves.size(),
      sd_factor);
  b.description =
      fmt::format("mean of {} specimens (band mean +- {} SD), {} samples in [{} s, {} s]",
                  set.curves.size(),
                  sd_factor,
                  n,
                  b.time.front(),
                  b.time.back());
  return b;
}

}  // namespace biofid::validation
