#include "validation/injury/thorax.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "validation/processing/signal_checks.h"

namespace biofid::validation::injury {
namespace {

constexpr double kG = 9.80665;

// Time the piecewise-linear signal spends above `level`.
double TimeAbove(const Signal& s, double level) {
  double total = 0;
  for (size_t i = 1; i < s.size(); ++i) {
    const double a = s.value[i - 1], b = s.value[i], h = s.time[i] - s.time[i - 1];
    if (a > level && b > level) {
      total += h;
    } else if (a > level || b > level) {
      const double top = std::max(a, b);
      total += h * (top - level) / std::abs(b - a);
    }
  }
  return total;
}

}  // namespace

CriterionResult CalcClip(const Signal& acceleration, double duration) {
  RequireValidSignal(acceleration, "chest acceleration", 2);
  RequireDimension(acceleration, Dimension::Acceleration(), "chest acceleration");
  if (!(duration > 0)) {
    ThrowInputError(
        {.key = "clip duration", .value = fmt::format("{} s", duration), .rule = "must be > 0"});
  }
  double hi = *std::max_element(acceleration.value.begin(), acceleration.value.end());
  double lo =
      std::min(0.0, *std::min_element(acceleration.value.begin(), acceleration.value.end()));
  CriterionResult r{.criterion = fmt::format("{:g} ms clip", duration * 1e3), .unit = "g"};
  r.source = "FMVSS 208 S6.3 (49 CFR 571.208): level exceeded for a cumulative duration";
  r.limits.push_back({"FMVSS 208 (50th male)", 60.0, "49 CFR 571.208 S6.3"});
  if (TimeAbove(acceleration, lo) < duration) {
    r.value = lo / kG;
    r.notes.push_back("the signal lasts less than the clip duration above its minimum");
    return r;
  }
  for (int it = 0; it < 200 && hi - lo > 1e-12 * std::max(1.0, std::abs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi);
    (TimeAbove(acceleration, mid) >= duration ? lo : hi) = mid;
  }
  r.value = lo / kG;
  return r;
}

CriterionResult CalcChestDeflection(const Signal& deflection) {
  RequireValidSignal(deflection, "chest deflection", 1);
  RequireDimension(deflection, Dimension::Length(), "chest deflection");
  const auto it = std::max_element(deflection.value.begin(), deflection.value.end());
  const size_t i = static_cast<size_t>(it - deflection.value.begin());
  CriterionResult r{.criterion = "chest deflection",
                    .value = *it * 1e3,
                    .unit = "mm",
                    .time = deflection.time[i],
                    .time_end = deflection.time[i]};
  r.source = "largest compression of the chest (positive = compression)";
  const double d = std::max(0.0, r.value);
  r.risks.push_back({"AIS3+",
                     1.0 / (1.0 + std::exp(10.5456 - 1.568 * std::pow(d, 0.4612))),
                     "NHTSA NCAP 2008 (73 FR 40016), Hybrid III 50th male: "
                     "1 / (1 + exp(10.5456 - 1.568 D^0.4612)), D in mm"});
  r.limits.push_back({"FMVSS 208 (50th male)", 63.0, "49 CFR 571.208 S6.4"});
  return r;
}

CriterionResult CalcViscousCriterion(const Signal& deflection, const VcOptions& o) {
  RequireValidSignal(deflection, "chest deflection", 5);
  RequireDimension(deflection, Dimension::Length(), "chest deflection");
  const double h = RequireUniformStep(deflection, "chest deflection");
  if (!(o.scale > 0) || !(o.depth > 0)) {
    ThrowInputError({.key = "VC",
                     .value = fmt::format("scale {}, depth {} m", o.scale, o.depth),
                     .rule = "scale and chest depth must be > 0"});
  }
  const std::vector<double>& d = deflection.value;
  double best = 0;
  size_t at = 2;
  for (size_t i = 2; i + 2 < d.size(); ++i) {
    const double v = (8.0 * (d[i + 1] - d[i - 1]) - (d[i + 2] - d[i - 2])) / (12.0 * h);
    const double vc = o.scale * v * d[i] / o.depth;
    if (vc > best) best = vc, at = i;
  }
  CriterionResult r{.criterion = "VC",
                    .value = best,
                    .unit = "m/s",
                    .time = deflection.time[at],
                    .time_end = deflection.time[at]};
  r.source = fmt::format(
      "Lau and Viano 1986 (SAE 861882); ECE R94 Annex 4: VC = s V D/b, 5-point "
      "velocity, s = {:g}, b = {:g} m",
      o.scale,
      o.depth);
  r.limits.push_back({"ECE R94", 1.0, "UN ECE Regulation 94, Annex 4"});
  return r;
}

}  // namespace biofid::validation::injury
