#include "validation/processing/cfc_filter.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "core/time_grid.h"
#include "validation/processing/signal_checks.h"

namespace biofid::validation {
namespace {

constexpr double kDesignFactor = 2.0775;  // J211/1: design frequency = 2.0775 CFC
constexpr double kDefaultPadPeriods = 10.0;

void RunSection(const CfcCoefficients& c, std::vector<double>* v) {
  std::vector<double>& x = *v;
  if (x.empty()) return;
  // steady state of the first sample: y = x for a constant input (a0 + a1 + a2 = 1 - b1 - b2)
  double x1 = x[0], x2 = x[0], y1 = x[0], y2 = x[0];
  for (double& xi : x) {
    const double y = c.a0 * xi + c.a1 * x1 + c.a2 * x2 + c.b1 * y1 + c.b2 * y2;
    x2 = x1;
    x1 = xi;
    y2 = y1;
    y1 = y;
    xi = y;
  }
}

double PadValue(const std::string& policy, const std::vector<double>& x, size_t end, size_t k) {
  // end: 0 for the start, x.size() - 1 for the end; k >= 1 steps outside
  const double edge = x[end];
  const size_t inner = end == 0 ? k : end - k;
  if (policy == "odd_reflect") return 2.0 * edge - x[inner];
  if (policy == "even_reflect") return x[inner];
  if (policy == "constant") return edge;
  return 0.0;  // zero
}

}  // namespace

CfcCoefficients CalcCfcCoefficients(double cfc, double dt) {
  const double wd = 2.0 * std::numbers::pi * cfc * kDesignFactor;
  const double wa = std::sin(wd * dt / 2.0) / std::cos(wd * dt / 2.0);
  const double s2 = std::numbers::sqrt2;
  const double den = 1.0 + s2 * wa + wa * wa;
  CfcCoefficients c;
  c.a0 = wa * wa / den;
  c.a1 = 2.0 * c.a0;
  c.a2 = c.a0;
  c.b1 = -2.0 * (wa * wa - 1.0) / den;
  c.b2 = (-1.0 + s2 * wa - wa * wa) / den;
  return c;
}

double CfcGain(double cfc, double dt, double frequency) {
  const double wa = std::tan(2.0 * std::numbers::pi * cfc * kDesignFactor * dt / 2.0);
  const double r = std::tan(std::numbers::pi * frequency * dt) / wa;
  return 1.0 / (1.0 + r * r * r * r);
}

Signal ApplyCfc(const Signal& in, const CfcOptions& options, ProcessingLog* log) {
  RequireValidSignal(in, "signal to filter", 3);
  const double dt = RequireUniformStep(in, "signal to filter");
  const int cfc = options.cfc;
  if (cfc != 60 && cfc != 180 && cfc != 600 && cfc != 1000) {
    ThrowInputError({.file = in.name,
                     .key = "filter.cfc",
                     .value = std::to_string(cfc),
                     .rule = "must be one of 60, 180, 600, 1000 (SAE J211/1)"});
  }
  const std::string& policy = options.padding;
  if (policy != "odd_reflect" && policy != "even_reflect" && policy != "constant" &&
      policy != "zero") {
    ThrowInputError({.file = in.name,
                     .key = "filter.padding",
                     .value = policy,
                     .rule = "must be one of odd_reflect, even_reflect, constant, zero"});
  }
  const double f_design = kDesignFactor * cfc;
  if (!(f_design < 0.5 / dt)) {
    ThrowInputError(
        {.file = in.name,
         .key = "filter.cfc",
         .value = std::to_string(cfc),
         .rule = fmt::format("design frequency {} Hz is above the Nyquist frequency {} Hz of the "
                             "signal (sampled every {} s)",
                             f_design,
                             0.5 / dt,
                             dt),
         .fix = "sample the signal faster or use a lower CFC"});
  }
  const double pad_duration = options.pad_duration.value_or(kDefaultPadPeriods / f_design);
  if (!(pad_duration >= 0.0) || !std::isfinite(pad_duration)) {
    ThrowInputError({.file = in.name,
                     .key = "filter.pad_duration",
                     .value = fmt::format("{} s", pad_duration),
                     .rule = "must be >= 0"});
  }
  const size_t n = in.size();
  size_t pad = static_cast<size_t>(std::ceil(pad_duration / dt - kTimeGridSlack));
  bool capped = false;
  if ((policy == "odd_reflect" || policy == "even_reflect") && pad > n - 1) {
    pad = n - 1;
    capped = true;
  }
  // a constant or zero extension longer than the transient is pointless: at most 10 n samples
  const size_t auto_pad = static_cast<size_t>(std::ceil(kDefaultPadPeriods / f_design / dt));
  if (pad > std::max(10 * n, auto_pad)) {
    pad = std::max(10 * n, auto_pad);
    capped = true;
  }

  std::vector<double> x(n + 2 * pad);
  for (size_t k = 1; k <= pad; ++k) {
    x[pad - k] = PadValue(policy, in.value, 0, k);
    x[pad + n - 1 + k] = PadValue(policy, in.value, n - 1, k);
  }
  std::copy(in.value.begin(), in.value.end(), x.begin() + static_cast<std::ptrdiff_t>(pad));

  const CfcCoefficients c = CalcCfcCoefficients(cfc, dt);
  RunSection(c, &x);
  std::reverse(x.begin(), x.end());
  RunSection(c, &x);
  std::reverse(x.begin(), x.end());

  Signal out = in;
  std::copy(x.begin() + static_cast<std::ptrdiff_t>(pad),
            x.begin() + static_cast<std::ptrdiff_t>(pad + n),
            out.value.begin());

  AppendStep(log,
             {.name = "cfc_filter",
              .description = fmt::format(
                  "SAE J211/1 CFC {} (phaseless 4-pole Butterworth: 2-pole section forward and "
                  "backward, design frequency {} Hz) on '{}', {} padding of {} samples at each "
                  "end{}",
                  cfc,
                  f_design,
                  in.name,
                  policy,
                  pad,
                  capped ? " (capped: reflections at n - 1, extensions at 10 n samples)" : ""),
              .parameters = fmt::format(
                  "cfc={}\npadding={}\npad_samples={}\ndt={}\n", cfc, policy, pad, dt)});
  return out;
}

}  // namespace biofid::validation
