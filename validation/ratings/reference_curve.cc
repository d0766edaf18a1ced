#include "validation/ratings/reference_curve.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "core/interpolate.h"
#include "validation/processing/signal_checks.h"

namespace biofid::validation {
namespace {

bool IsUniform(const std::vector<double>& t) {
  if (t.size() < 2) return false;
  const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  for (size_t i = 1; i < t.size(); ++i) {
    if (std::abs(t[i] - t[i - 1] - dt) > kUniformStepTol * dt) return false;
  }
  return dt > 0;
}

void RequireTimeHistory(const Curve& c, const std::string& role) {
  std::string why = CheckCurve(c, 2);
  for (size_t i = 1; why.empty() && i < c.size(); ++i) {
    if (!(c.x[i] > c.x[i - 1])) why = fmt::format("time does not increase at point {}", i);
  }
  if (!why.empty()) ThrowInputError({.file = c.name, .key = role, .rule = why});
}

// The response's sample times inside [t0, t1] (at least 2, else InputError).
std::vector<double> ResponseTimes(const Signal& response, double t0, double t1) {
  std::vector<double> t;
  const double tol = 1e-9 * std::max(std::abs(t1 - t0), 1e-30);
  for (double s : response.time) {
    if (s >= t0 - tol && s <= t1 + tol) t.push_back(std::clamp(s, t0, t1));
  }
  if (t.size() < 2) {
    ThrowInputError(
        {.file = response.name,
         .key = "time",
         .value = fmt::format("[{} s, {} s]", response.time.front(), response.time.back()),
         .rule = fmt::format(
             "has {} samples inside the reference's span [{} s, {} s]", t.size(), t0, t1),
         .fix = "simulate the whole corridor duration or sample the response finer"});
  }
  return t;
}

Signal AsSignal(const std::string& name,
                const Dimension& d,
                std::vector<double> t,
                std::vector<double> v) {
  return Signal{.name = name, .dimension = d, .time = std::move(t), .value = std::move(v)};
}

// A published curve as the reference: kept when uniformly sampled, else interpolated onto the
// response's samples inside its span.
void Take(const Curve& c, const Signal& response, const Dimension& d, ReferenceCurve* out) {
  if (IsUniform(c.x)) {
    out->signal = AsSignal(c.name, d, c.x, c.y);
    return;
  }
  std::vector<double> t = ResponseTimes(response, c.x.front(), c.x.back());
  std::vector<double> v = InterpolateLinear(c.x, c.y, t);
  out->signal = AsSignal(c.name, d, std::move(t), std::move(v));
  out->text += "reference_grid=response_samples (the curve is not uniformly sampled)\n";
}

}  // namespace

ReferenceCurve MakeReferenceCurve(const corridors::Corridor& corridor,
                                  const Signal& response,
                                  bool allow_midline) {
  ReferenceCurve out;
  if (const auto* b = std::get_if<corridors::TimeBand>(&corridor.shape)) {
    if (b->mean) {
      RequireTimeHistory(*b->mean, "corridor mean");
      out.text = "reference=time_band\nreference_curve=mean\n";
      out.description = fmt::format("the mean of time band '{}'", corridor.id);
      Take(*b->mean, response, corridor.y_dimension, &out);
      return out;
    }
    if (!allow_midline) {
      ThrowInputError(
          {.file = corridor.id,
           .key = "corridor",
           .rule = "the time band has no mean curve, and ISO/TS 18571 rates a response against one "
                   "reference curve (a published mean), not against a band",
           .fix = "give the corridor its published `mean:` curve; or rate with iso18571_band "
                  "(biofid's band variant, not ISO/TS 18571); or set the option `reference: "
                  "midline` to rate against (lower + upper) / 2, which is then reported as the "
                  "midline"});
    }
    RequireTimeHistory(b->lower, "corridor lower boundary");
    RequireTimeHistory(b->upper, "corridor upper boundary");
    const double t0 = std::max(b->lower.x.front(), b->upper.x.front());
    const double t1 = std::min(b->lower.x.back(), b->upper.x.back());
    if (!(t1 > t0)) {
      ThrowInputError({.file = b->lower.name,
                       .key = "corridor",
                       .rule = "the lower and upper curves share no time span"});
    }
    std::vector<double> t = ResponseTimes(response, t0, t1);
    const std::vector<double> lo = InterpolateLinear(b->lower.x, b->lower.y, t);
    const std::vector<double> up = InterpolateLinear(b->upper.x, b->upper.y, t);
    std::vector<double> mid(t.size());
    for (size_t i = 0; i < t.size(); ++i) mid[i] = 0.5 * (lo[i] + up[i]);
    out.signal = AsSignal(corridor.id + " midline", corridor.y_dimension, std::move(t), mid);
    out.text =
        "reference=time_band\nreference_curve=midline (lower+upper)/2, not a published mean\n"
        "reference_grid=response_samples\n";
    out.description =
        fmt::format("the midline (lower + upper) / 2 of time band '{}' (it has no published mean)",
                    corridor.id);
    out.warnings.push_back(
        fmt::format("rated against the midline of time band '{}': the band has no published mean",
                    corridor.id));
    return out;
  }
  const auto* set = std::get_if<corridors::SpecimenSet>(&corridor.shape);
  if (set == nullptr || !set->time_history) {
    ThrowInputError({.file = corridor.id,
                     .key = "corridor",
                     .rule = "has no reference curve over time (it is an x-y band, x-y specimens "
                             "or a peak target)"});
  }
  if (set->curves.size() < 2) {
    ThrowInputError({.file = corridor.id,
                     .key = "corridor.specimens",
                     .value = std::to_string(set->curves.size()),
                     .rule = "at least 2 specimens are needed for a mean"});
  }
  double t0 = -HUGE_VAL, t1 = HUGE_VAL;
  for (const Curve& c : set->curves) {
    RequireTimeHistory(c, "specimen");
    t0 = std::max(t0, c.x.front());
    t1 = std::min(t1, c.x.back());
  }
  if (!(t1 > t0)) {
    ThrowInputError({.file = set->curves.front().name,
                     .key = "corridor.specimens",
                     .rule = "the specimen curves share no time span"});
  }
  // the specimens' own samples inside the common span, when they all have the same ones
  auto inside = [&](const Curve& c) {
    std::vector<double> t;
    for (double x : c.x) {
      if (x >= t0 && x <= t1) t.push_back(x);
    }
    return t;
  };
  std::vector<double> grid = inside(set->curves.front());
  bool shared = IsUniform(grid);
  for (size_t k = 1; shared && k < set->curves.size(); ++k) shared = inside(set->curves[k]) == grid;
  if (!shared) grid = ResponseTimes(response, t0, t1);
  std::vector<double> mean(grid.size(), 0.0);
  for (const Curve& c : set->curves) {
    std::vector<double> v;
    if (shared) {  // the specimens' own values, not re-interpolated at their own samples
      for (size_t i = 0; i < c.size(); ++i) {
        if (c.x[i] >= t0 && c.x[i] <= t1) v.push_back(c.y[i]);
      }
    } else {
      v = InterpolateLinear(c.x, c.y, grid);
    }
    for (size_t i = 0; i < grid.size(); ++i) mean[i] += v[i];
  }
  for (double& m : mean) m /= static_cast<double>(set->curves.size());
  out.signal =
      AsSignal(corridor.id + " mean", corridor.y_dimension, std::move(grid), std::move(mean));
  out.text = fmt::format(
      "reference=specimens\nspecimens={}\nreference_curve=pointwise_mean\n"
      "reference_grid={}\n",
      set->curves.size(),
      shared ? "specimen_samples" : "response_samples");
  out.description =
      fmt::format("the pointwise mean of {} specimens ('{}')", set->curves.size(), corridor.id);
  return out;
}

}  // namespace biofid::validation
