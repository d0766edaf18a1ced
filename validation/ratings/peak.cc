#include "validation/ratings/peak.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "validation/processing/signal_checks.h"
#include "validation/ratings/band_reference.h"
#include "validation/ratings/options.h"

namespace biofid::validation {
namespace {

struct Extreme {
  double value = 0;
  double time = 0;
};

Extreme ExtremeOf(const std::vector<double>& t,
                  const std::vector<double>& v,
                  const std::string& direction) {
  Extreme e{v[0], t[0]};
  for (size_t i = 1; i < v.size(); ++i) {
    const bool better = direction == "max"   ? v[i] > e.value
                        : direction == "min" ? v[i] < e.value
                                             : std::abs(v[i]) > std::abs(e.value);
    if (better) e = {v[i], t[i]};
  }
  if (direction == "abs") e.value = std::abs(e.value);
  return e;
}

// "auto": the sign of the largest magnitude among the given values.
std::string Resolve(const std::string& direction,
                    const std::vector<const std::vector<double>*>& vs) {
  if (direction != "auto") return direction;
  double best = 0;
  for (const auto* v : vs) {
    for (double x : *v) {
      if (std::abs(x) > std::abs(best)) best = x;
    }
  }
  return best < 0 ? "min" : "max";
}

struct Range {
  double lo = 0, hi = 0;
  std::optional<double> t_lo, t_hi;  // s from the corridor's start
};

RatingResult Finish(const Extreme& p,
                    const Range& range,
                    double t_start,
                    const std::string& direction,
                    const PeakOptions& o,
                    const std::string& reference_text,
                    const std::string& what) {
  RatingResult r;
  r.method = "peak";
  r.parameters = "method=peak\ndeviation=relative_to_nearer_bound\n" + CanonicalOptions(o) +
                 fmt::format("direction_used={}\n", direction) + reference_text;
  SealParameters(&r);
  const double dv = PeakDeviation(p.value, range.lo, range.hi);
  const double sv = PeakScore(dv, o.tolerance);
  r.subscores = {{"peak_value", sv},
                 {"value_deviation", dv},
                 {"within_tolerance", std::abs(dv) <= o.tolerance ? 1.0 : 0.0},
                 {"peak_value_si", p.value}};
  r.score = sv;
  std::string time_text = "peak time not rated";
  if (o.rate_time && range.t_lo && range.t_hi) {
    const double dt = PeakDeviation(p.time - t_start, *range.t_lo, *range.t_hi);
    const double st = PeakScore(dt, o.time_tolerance);
    r.subscores.push_back({"peak_time", st});
    r.subscores.push_back({"time_deviation", dt});
    r.score = 0.5 * (sv + st);
    time_text = fmt::format("time {:.4g} s vs [{:.4g}, {:.4g}] s (deviation {:+.1f} %)",
                            p.time,
                            t_start + std::min(*range.t_lo, *range.t_hi),
                            t_start + std::max(*range.t_lo, *range.t_hi),
                            100 * dt);
  }
  r.subscores.push_back({"peak_time_s", p.time});
  r.summary = fmt::format("{} peak {:.4g} vs {} range [{:.4g}, {:.4g}] (deviation {:+.1f} %); {}",
                          direction,
                          p.value,
                          what,
                          std::min(range.lo, range.hi),
                          std::max(range.lo, range.hi),
                          100 * dv,
                          time_text);
  return r;
}

Range MeanSd(const std::vector<double>& v, double k) {
  double m = 0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - m) * (x - m);
  const double sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  return {.lo = m - k * sd, .hi = m + k * sd};
}

}  // namespace

double PeakDeviation(double value, double a, double b) {
  const double lo = std::min(a, b), hi = std::max(a, b);
  if (value >= lo && value <= hi) return 0.0;
  const double bound = value < lo ? lo : hi;
  // a bound of 0 has no relative scale: use the range's larger magnitude, else call it 100 %
  double scale = std::abs(bound);
  if (!(scale > 0)) scale = std::max(std::abs(lo), std::abs(hi));
  if (!(scale > 0)) return value < lo ? -1.0 : 1.0;
  return (value - bound) / scale;
}

double PeakScore(double deviation, double tolerance) {
  if (deviation == 0.0) return 1.0;
  return std::max(0.0, 1.0 - std::abs(deviation) / tolerance);
}

RatingResult RatePeak(const Signal& response,
                      const corridors::Corridor& corridor,
                      const PeakOptions& o) {
  RequireValidSignal(response, "response", 1);
  RequireCorridorDimension(corridor, response.dimension, response.name);
  if (const auto* band = std::get_if<corridors::TimeBand>(&corridor.shape)) {
    for (const Curve* c : {&band->lower, &band->upper}) {
      const std::string why = CheckCurve(*c, 1);
      if (!why.empty()) ThrowInputError({.file = c->name, .key = "corridor", .rule = why});
    }
    const std::string dir = Resolve(o.direction, {&band->lower.y, &band->upper.y});
    const Extreme lo = ExtremeOf(band->lower.x, band->lower.y, dir);
    const Extreme hi = ExtremeOf(band->upper.x, band->upper.y, dir);
    const double t0 = std::min(band->lower.x.front(), band->upper.x.front());
    const Range range{.lo = lo.value, .hi = hi.value, .t_lo = lo.time - t0, .t_hi = hi.time - t0};
    return Finish(ExtremeOf(response.time, response.value, dir),
                  range,
                  t0,
                  dir,
                  o,
                  "reference=time_band\nrange=extremes_of_boundaries\n",
                  "corridor peak");
  }
  if (const auto* target = std::get_if<corridors::PeakTarget>(&corridor.shape)) {
    const std::vector<double> m{target->mean};
    const std::string dir = Resolve(o.direction, {&m});
    const double mean = dir == "abs" ? std::abs(target->mean) : target->mean;
    Range range{.lo = mean - o.sd_factor * target->sd, .hi = mean + o.sd_factor * target->sd};
    if (target->time_mean) {
      const double sd = target->time_sd.value_or(0.0);
      range.t_lo = *target->time_mean - o.sd_factor * sd;
      range.t_hi = *target->time_mean + o.sd_factor * sd;
    }
    return Finish(ExtremeOf(response.time, response.value, dir),
                  range,
                  0.0,
                  dir,
                  o,
                  "reference=peak_target\nrange=mean+-sd_factor*sd\n",
                  "target");
  }
  if (const auto* set = std::get_if<corridors::SpecimenSet>(&corridor.shape)) {
    if (!set->time_history || set->curves.size() < 2) {
      ThrowInputError({.file = response.name,
                       .key = "corridor",
                       .rule = "a peak rating against specimens needs at least 2 specimen time "
                               "histories"});
    }
    std::vector<const std::vector<double>*> ys;
    for (const Curve& c : set->curves) {
      const std::string why = CheckCurve(c, 1);
      if (!why.empty()) ThrowInputError({.file = c.name, .key = "specimen", .rule = why});
      ys.push_back(&c.y);
    }
    const std::string dir = Resolve(o.direction, ys);
    std::vector<double> values, times;
    double t0 = HUGE_VAL;
    for (const Curve& c : set->curves) t0 = std::min(t0, c.x.front());
    for (const Curve& c : set->curves) {
      const Extreme e = ExtremeOf(c.x, c.y, dir);
      values.push_back(e.value);
      times.push_back(e.time - t0);
    }
    Range range = MeanSd(values, o.sd_factor);
    const Range tr = MeanSd(times, o.sd_factor);
    range.t_lo = tr.lo;
    range.t_hi = tr.hi;
    return Finish(ExtremeOf(response.time, response.value, dir),
                  range,
                  t0,
                  dir,
                  o,
                  fmt::format("reference=specimens\nspecimens={}\nrange=mean+-sd_factor*sd of "
                              "specimen peaks\n",
                              set->curves.size()),
                  "specimens' peak");
  }
  ThrowInputError({.file = response.name,
                   .key = "corridor",
                   .rule = "a time-history peak rating needs a time band, peak target or specimen "
                           "set; an x-y band needs an x-y response"});
}

RatingResult RateXyPeak(const Curve& response,
                        const corridors::XyBand& band,
                        const PeakOptions& o,
                        const corridors::SpecimenSet* specimens,
                        bool x_prescribed) {
  for (const Curve* c : {&response, &band.lower, &band.upper}) {
    const std::string why = CheckCurve(*c, 1);
    if (!why.empty()) ThrowInputError({.file = c->name, .key = "x-y curve", .rule = why});
  }
  auto max_of = [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); };
  const double py = max_of(response.y), px = max_of(response.x);
  Range ry{.lo = max_of(band.lower.y), .hi = max_of(band.upper.y)};
  Range rx{.lo = max_of(band.lower.x), .hi = max_of(band.upper.x)};
  std::string range_text = "range=max_of_boundaries\n";
  if (specimens != nullptr && specimens->curves.size() >= 2) {
    std::vector<double> ys, xs;
    for (const Curve& c : specimens->curves) {
      const std::string why = CheckCurve(c, 1);
      if (!why.empty()) ThrowInputError({.file = c.name, .key = "specimen", .rule = why});
      ys.push_back(max_of(c.y));
      xs.push_back(max_of(c.x));
    }
    ry = MeanSd(ys, o.sd_factor);
    rx = MeanSd(xs, o.sd_factor);
    range_text = fmt::format("range=mean+-sd_factor*sd of the {} specimens' largest y and x\n",
                             specimens->curves.size());
  }
  const double dy = PeakDeviation(py, ry.lo, ry.hi);
  const double dx = PeakDeviation(px, rx.lo, rx.hi);
  const double sy = PeakScore(dy, o.tolerance), sx = PeakScore(dx, o.tolerance);
  RatingResult r;
  r.method = "peak";
  r.parameters = "method=peak\ndeviation=relative_to_nearer_bound\n" + CanonicalOptions(o) +
                 "reference=xy_band\n" + range_text + "direction_used=max\n" +
                 (x_prescribed ? "x=prescribed_by_the_setup (not scored)\n" : "");
  SealParameters(&r);
  if (x_prescribed) {
    r.score = sy;
    r.subscores = {{"peak_y", sy},
                   {"y_deviation", dy},
                   {"within_tolerance", std::abs(dy) <= o.tolerance ? 1.0 : 0.0},
                   {"peak_y_si", py},
                   {"peak_x_si", px}};
    r.summary = fmt::format(
        "peak y {:.4g} (deviation {:+.1f} %) against the x-y band's {}; x ({:.4g}) is prescribed "
        "by the setup and not scored",
        py,
        100 * dy,
        specimens ? "specimens' peaks" : "boundary maxima",
        px);
    return r;
  }
  r.score = 0.5 * (sy + sx);
  r.subscores = {
      {"peak_y", sy},
      {"peak_x", sx},
      {"y_deviation", dy},
      {"x_deviation", dx},
      {"within_tolerance", std::abs(dy) <= o.tolerance && std::abs(dx) <= o.tolerance ? 1.0 : 0.0},
      {"peak_y_si", py},
      {"peak_x_si", px}};
  r.summary = fmt::format(
      "peak y {:.4g} (deviation {:+.1f} %), peak x {:.4g} (deviation "
      "{:+.1f} %) against the x-y band's {}",
      py,
      100 * dy,
      px,
      100 * dx,
      specimens ? "specimens' peaks" : "boundary maxima");
  return r;
}

RatingResult RatePeakAgainstSignal(const Signal& response,
                                   const Signal& reference,
                                   const PeakOptions& o) {
  RequireValidSignal(response, "candidate", 1);
  RequireValidSignal(reference, "reference", 1);
  RequireSameDimension(reference, response);
  const std::string dir = Resolve(o.direction, {&reference.value});
  const Extreme ref = ExtremeOf(reference.time, reference.value, dir);
  const double t0 = reference.time.front();
  const Range range{.lo = ref.value, .hi = ref.value, .t_lo = ref.time - t0, .t_hi = ref.time - t0};
  return Finish(ExtremeOf(response.time, response.value, dir),
                range,
                t0,
                dir,
                o,
                "reference=signal\nrange=reference_peak\n",
                "reference");
}

}  // namespace biofid::validation
