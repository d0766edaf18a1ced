#include "validation/injury/head.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "validation/processing/signal_checks.h"

namespace biofid::validation::injury {
namespace {

constexpr double kG = 9.80665;  // m/s^2 per g (SAE J211)
// 2e9 window evaluations is ~10 s: far more than 10 kHz data of any crash (1 s x 360 per window).
constexpr double kMaxPairs = 2e9;

// Exact integral of the piecewise-linear a from t[0] to any time.
class PiecewiseLinear {
 public:
  PiecewiseLinear(const std::vector<double>& t, const std::vector<double>& a)
      : t_(t), a_(a), c_(t.size(), 0.0) {
    for (size_t i = 1; i < t.size(); ++i)
      c_[i] = c_[i - 1] + 0.5 * (a[i] + a[i - 1]) * (t[i] - t[i - 1]);
  }
  double At(size_t i) const { return c_[i]; }
  double Integral(double time) const {
    const auto it = std::upper_bound(t_.begin(), t_.end(), time);
    size_t k = it == t_.begin() ? 0 : static_cast<size_t>(it - t_.begin()) - 1;
    k = std::min(k, t_.size() - 2);
    const double h = time - t_[k];
    const double slope = (a_[k + 1] - a_[k]) / (t_[k + 1] - t_[k]);
    return c_[k] + h * a_[k] + 0.5 * h * h * slope;
  }

 private:
  const std::vector<double>& t_;
  const std::vector<double>& a_;
  std::vector<double> c_;
};

double HicOf(double dv, double dt) {
  if (!(dt > 0) || !(dv > 0)) return 0.0;
  const double avg = dv / dt;
  return dt * avg * avg * std::sqrt(avg);
}

// Golden-section maximum of f on [lo, hi].
template <class F>
double GoldenMax(F f, double lo, double hi, double* best_x) {
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = lo, b = hi;
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 80 && b - a > 1e-15; ++it) {
    if (f1 < f2) {
      a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = f(x2);
    } else {
      b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = f(x1);
    }
  }
  *best_x = f1 > f2 ? x1 : x2;
  return std::max(f1, f2);
}

}  // namespace

CriterionResult CalcHic(const Signal& acceleration, double max_window) {
  RequireValidSignal(acceleration, "head acceleration", 2);
  RequireDimension(acceleration, Dimension::Acceleration(), "head acceleration");
  if (!(max_window > 0) || !std::isfinite(max_window)) {
    ThrowInputError(
        {.key = "HIC window", .value = fmt::format("{} s", max_window), .rule = "must be > 0"});
  }
  const std::vector<double>& t = acceleration.time;
  std::vector<double> a(acceleration.value);
  for (double& v : a) v /= kG;
  const size_t n = t.size();
  const PiecewiseLinear v(t, a);
  const double tol = 1e-9 * max_window;
  // the pair search costs N x (samples per window): refuse what would run for minutes
  const double per_window = max_window / ((t.back() - t.front()) / static_cast<double>(n - 1));
  if (static_cast<double>(n) * std::min(per_window, static_cast<double>(n)) > kMaxPairs) {
    ThrowInputError(
        {.file = acceleration.name,
         .key = "head acceleration",
         .value = fmt::format("{} samples, {:.0f} per window", n, per_window),
         .rule = fmt::format("HIC's window search would take {:.2g} evaluations (at most {:.0e})",
                             static_cast<double>(n) * per_window,
                             kMaxPairs),
         .fix = "filter (CFC 1000) and resample to 10-20 kHz first, as SAE J211 does"});
  }

  double best = 0;
  size_t bi = 0, bj = 0;
  for (size_t i = 0; i + 1 < n; ++i) {
    for (size_t j = i + 1; j < n && t[j] - t[i] <= max_window + tol; ++j) {
      const double h = HicOf(v.At(j) - v.At(i), t[j] - t[i]);
      if (h > best) best = h, bi = i, bj = j;
    }
  }
  double t1 = t[bi], t2 = t[bj];
  if (best > 0) {
    // continuous refinement inside the neighbouring intervals, the window limit respected
    const double lo1 = t[bi > 0 ? bi - 1 : 0], hi1 = t[std::min(bi + 1, n - 1)];
    const double lo2 = t[bj > 0 ? bj - 1 : 0], hi2 = t[std::min(bj + 1, n - 1)];
    // coordinate-wise golden sections: slide the window, then move each end alone
    auto hic = [&](double from, double to) {
      return HicOf(v.Integral(to) - v.Integral(from), to - from);
    };
    for (int round = 0; round < 30; ++round) {
      double x = 0;
      const double s_lo = std::max(lo1 - t1, lo2 - t2), s_hi = std::min(hi1 - t1, hi2 - t2);
      if (s_hi > s_lo) {
        const double h = GoldenMax([&](double d) { return hic(t1 + d, t2 + d); }, s_lo, s_hi, &x);
        if (h > best) best = h, t1 += x, t2 += x;
      }
      const double a2 = std::max(lo2, t1 + 1e-12), b2 = std::min(hi2, t1 + max_window);
      if (b2 > a2) {
        const double h = GoldenMax([&](double e) { return hic(t1, e); }, a2, b2, &x);
        if (h > best) best = h, t2 = x;
      }
      const double a1 = std::max(lo1, t2 - max_window), b1 = std::min(hi1, t2 - 1e-12);
      if (b1 > a1) {
        const double h = GoldenMax([&](double e) { return hic(e, t2); }, a1, b1, &x);
        if (h > best) best = h, t1 = x;
      }
    }
  }
  CriterionResult r;
  const bool is15 = std::abs(max_window - 0.015) < 1e-9;
  const bool is36 = std::abs(max_window - 0.036) < 1e-9;
  r.criterion = is15 ? "HIC15" : is36 ? "HIC36" : fmt::format("HIC({:g} ms)", max_window * 1e3);
  r.value = best;
  r.unit = "1";
  r.time = t1;
  r.time_end = t2;
  r.source =
      "Versace 1971; FMVSS 208 (49 CFR 571.208 S6.2): max over windows <= W of "
      "(t2 - t1) [mean acceleration in g]^2.5";
  if (is15) {
    r.risks.push_back({"AIS3+",
                       best > 0 ? NormalCdf((std::log(best) - 7.45231) / 0.73998) : 0.0,
                       "NHTSA (Eppinger et al. 1999; NCAP, 73 FR 40016, 2008): "
                       "Phi((ln HIC15 - 7.45231) / 0.73998)"});
    r.limits.push_back({"FMVSS 208 (50th male)", 700, "49 CFR 571.208 S6.2"});
  }
  if (is36) {
    r.risks.push_back(
        {"AIS4+",
         best > 0 ? 1.0 / (1.0 + std::exp(4.9 + 200.0 / best - 0.00351 * best)) : 0.0,
         "Prasad and Mertz 1985 (SAE 851246): 1 / (1 + exp(4.9 + 200/HIC - 0.00351 HIC))"});
    r.limits.push_back({"FMVSS 208 (1997, 50th male)", 1000, "49 CFR 571.208"});
  }
  return r;
}

CriterionResult CalcBric(const Signal& wx, const Signal& wy, const Signal& wz) {
  double w[3] = {0, 0, 0}, when[3] = {0, 0, 0};
  const Signal* s[3] = {&wx, &wy, &wz};
  for (int k = 0; k < 3; ++k) {
    RequireValidSignal(*s[k], "head angular velocity", 1);
    RequireDimension(*s[k], Dimension::AngularVelocity(), "head angular velocity");
    for (size_t i = 0; i < s[k]->size(); ++i) {
      if (std::abs(s[k]->value[i]) > w[k]) w[k] = std::abs(s[k]->value[i]), when[k] = s[k]->time[i];
    }
  }
  const double bric =
      std::sqrt(std::pow(w[0] / 66.25, 2) + std::pow(w[1] / 56.45, 2) + std::pow(w[2] / 42.87, 2));
  CriterionResult r{.criterion = "BrIC", .value = bric, .unit = "1"};
  r.time = std::min({when[0], when[1], when[2]});
  r.time_end = std::max({when[0], when[1], when[2]});
  r.source = "Takhounts et al. 2013 (Stapp Car Crash J. 57): critical 66.25, 56.45, 42.87 rad/s";
  const std::string src = "Takhounts et al. 2013 (MPS-based Weibull)";
  r.risks.push_back({"AIS1+", 1.0 - std::exp(-std::pow(bric / 0.120, 2.84)), src});
  const double scales[4] = {0.324, 0.531, 0.647, 0.711};
  for (int k = 0; k < 4; ++k) {
    const double x = std::max(0.0, bric - 0.523) / scales[k];
    r.risks.push_back({fmt::format("AIS{}+", k + 2), 1.0 - std::exp(-std::pow(x, 1.8)), src});
  }
  r.notes.push_back(
      "component maxima are taken independently (they need not occur at the same time)");
  return r;
}

}  // namespace biofid::validation::injury
