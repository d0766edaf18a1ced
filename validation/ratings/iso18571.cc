#include "validation/ratings/iso18571.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "validation/processing/align.h"
#include "validation/processing/signal_checks.h"
#include "validation/ratings/dtw_band.h"
#include "validation/ratings/options.h"
#include "validation/ratings/phase_shift.h"

namespace biofid::validation {
namespace {

// The slope's moving average spans 9 samples; fewer cannot be rated.
constexpr size_t kMinSamples = 9;
// Weights must sum to 1; 1e-9 accepts decimal round-off of values written in YAML.
constexpr double kWeightSumTol = 1e-9;
// ISO/TS 18571 assumes 10 kHz sampling; E_S depends on it.
constexpr double kIsoDt = 1e-4;

double IntPow(double x, int k) {
  double r = x;
  for (int i = 1; i < k; ++i) r *= x;
  return r;
}

double CorridorScore(std::span<const double> t,
                     std::span<const double> c,
                     const Iso18571Options& o,
                     const InnerCorridor* inner,
                     double t_norm) {
  const size_t n = t.size();
  double sum = 0;
  if (inner == nullptr) {
    const double di = o.a_0 * t_norm;
    const double d_o = o.b_0 * t_norm;
    for (size_t i = 0; i < n; ++i) {
      const double d = std::abs(t[i] - c[i]);
      double ci;
      if (t_norm == 0.0) {
        ci = d == 0.0 ? 1.0 : 0.0;  // zero-width corridor: the limit as the width goes to 0
      } else if (d < di) {
        ci = 1.0;
      } else if (d > d_o) {
        ci = 0.0;
      } else {
        ci = IntPow((d_o - d) / (d_o - di), o.k_z);
      }
      sum += ci;
    }
  } else {
    const double ramp = (o.b_0 - o.a_0) * t_norm;
    for (size_t i = 0; i < n; ++i) {
      const double dist = std::max({inner->lower[i] - c[i], c[i] - inner->upper[i], 0.0});
      double ci;
      if (dist == 0.0) {
        ci = 1.0;
      } else if (!(ramp > 0.0) || dist >= ramp) {
        ci = 0.0;
      } else {
        ci = IntPow((ramp - dist) / ramp, o.k_z);
      }
      sum += ci;
    }
  }
  return sum / static_cast<double>(n);
}

// np.gradient with unit spacing (dt cancels in e_slope) and the reference's moving average:
// 9 samples inside, 1, 3, 5, 7 at the ends.
std::vector<double> SmoothedSlope(std::span<const double> v) {
  const size_t m = v.size();
  std::vector<double> g(m);
  g[0] = v[1] - v[0];
  g[m - 1] = v[m - 1] - v[m - 2];
  for (size_t i = 1; i + 1 < m; ++i) g[i] = (v[i + 1] - v[i - 1]) / 2.0;
  std::vector<double> s(m);
  for (size_t e = 0; e < 4; ++e) {
    const size_t count = 2 * e + 1;
    double head = 0, tail = 0;
    for (size_t k = 0; k < count; ++k) {
      head += g[k];
      tail += g[m - 1 - k];
    }
    s[e] = head / static_cast<double>(count);
    s[m - 1 - e] = tail / static_cast<double>(count);
  }
  for (size_t i = 4; i + 4 < m; ++i) {
    double sum = 0;
    for (size_t k = i - 4; k <= i + 4; ++k) sum += g[k];
    s[i] = sum / 9.0;
  }
  return s;
}

}  // namespace

void CheckIso18571Options(const Iso18571Options& o) {
  Diagnostics diag;
  if (!(o.a_0 < o.b_0)) {
    diag.Add({.key = "iso18571.a_0",
              .value = fmt::format("{}", o.a_0),
              .rule = fmt::format("must be smaller than b_0 = {}", o.b_0)});
  }
  for (const auto& [name, k] : {std::pair{"k_z", o.k_z},
                                std::pair{"k_p", o.k_p},
                                std::pair{"k_m", o.k_m},
                                std::pair{"k_s", o.k_s}}) {
    if (k < 1 || k > 3) {
      diag.Add({.key = fmt::format("iso18571.{}", name),
                .value = std::to_string(k),
                .rule = "must be 1, 2 or 3"});
    }
  }
  const double sum = o.w_z + o.w_p + o.w_m + o.w_s;
  if (!(std::abs(sum - 1.0) <= kWeightSumTol) || o.w_z < 0 || o.w_p < 0 || o.w_m < 0 || o.w_s < 0) {
    diag.Add({.key = "iso18571.w_z+w_p+w_m+w_s",
              .value = fmt::format("{}", sum),
              .rule = "the weights must be >= 0 and sum to 1",
              .fix = "biofid does not renormalise weights; adjust them"});
  }
  if (!(o.eps_m > 0) || !(o.e_s > 0) || !(o.max_shift_fraction > 0 && o.max_shift_fraction < 1) ||
      !(o.dtw_window_fraction > 0 && o.dtw_window_fraction <= 1)) {
    diag.Add({.key = "iso18571",
              .rule = "eps_m, e_s > 0; 0 < max_shift_fraction < 1; "
                      "0 < dtw_window_fraction <= 1"});
  }
  if (o.alignment != "reference_grid" && o.alignment != "none") {
    diag.Add({.key = "iso18571.alignment",
              .value = o.alignment,
              .rule = "must be reference_grid or none"});
  }
  diag.ThrowIfAny();
}

Iso18571Scores ScoreIso18571(std::span<const double> t,
                             std::span<const double> c,
                             const Iso18571Options& o,
                             const InnerCorridor* inner,
                             bool search_phase) {
  const size_t n = t.size();
  Iso18571Scores s;
  s.samples = n;
  for (double v : t) s.reference_norm = std::max(s.reference_norm, std::abs(v));
  const bool zero_reference = s.reference_norm == 0.0;
  if (zero_reference) {
    s.warnings.push_back(
        "the reference is zero everywhere: the corridors have zero width, so Z is the fraction "
        "of samples where the candidate is exactly zero; EM and ES are 1 only if the candidate is "
        "zero too (the reference code gives NaN here)");
  }

  // corridor score on the unshifted signals
  s.Z = CorridorScore(t, c, o, inner, s.reference_norm);

  // phase
  const double threshold = o.max_shift_fraction * static_cast<double>(n);
  const auto max_shift = static_cast<size_t>(std::floor(threshold));
  const PhaseShift p = FindPhaseShift(t, c, search_phase ? max_shift : 0, kMinSamples);
  s.shift = p.shift;
  s.reference_start = p.reference_start;
  s.candidate_start = p.candidate_start;
  s.shifted_length = p.length;
  s.correlation = p.correlation;
  if (!p.correlation && !zero_reference && search_phase) {
    s.warnings.push_back(
        "the correlation of reference and candidate is undefined (one of them is constant): no "
        "phase shift is applied, EP = 1, as in the reference code");
  }
  if (s.shift == 0) {
    s.EP = 1.0;
  } else if (static_cast<double>(s.shift) >= threshold) {
    s.EP = 0.0;
  } else {
    s.EP = IntPow((threshold - static_cast<double>(s.shift)) / threshold, o.k_p);
  }

  const std::span<const double> ts = t.subspan(p.reference_start, p.length);
  const std::span<const double> cs = c.subspan(p.candidate_start, p.length);
  const size_t m = p.length;

  // magnitude: DTW of the shifted pair, candidate along rows
  const double r = std::ceil(o.dtw_window_fraction * static_cast<double>(m));
  const size_t radius = std::min(m, std::max<size_t>(1, static_cast<size_t>(r)));
  const WarpedSums w = CalcWarpedSums(cs, ts, radius - 1);
  s.dtw_path_length = w.path_length;
  if (w.abs_reference == 0.0) {
    s.EM = w.abs_difference == 0.0 ? 1.0 : 0.0;
  } else {
    const double e = w.abs_difference / w.abs_reference;
    s.magnitude_error = e;
    if (e == 0.0) {
      s.EM = 1.0;
    } else if (e > o.eps_m) {
      s.EM = 0.0;
    } else {
      s.EM = IntPow((o.eps_m - e) / o.eps_m, o.k_m);
    }
  }

  // slope on the shifted, unwarped pair
  const std::vector<double> st = SmoothedSlope(ts);
  const std::vector<double> sc = SmoothedSlope(cs);
  double num = 0, den = 0;
  for (size_t i = 0; i < m; ++i) {
    num += std::abs(sc[i] - st[i]);
    den += std::abs(st[i]);
  }
  if (den == 0.0) {
    s.ES = num == 0.0 ? 1.0 : 0.0;
    if (!zero_reference) {
      s.warnings.push_back(
          "the reference's slope is zero everywhere: ES is 1 only if the candidate's slope is "
          "zero too");
    }
  } else {
    const double e = num / den;
    s.slope_error = e;
    if (e <= 0.0) {
      s.ES = 1.0;
    } else if (e >= o.e_s) {
      s.ES = 0.0;
    } else {
      s.ES = IntPow((o.e_s - e) / o.e_s, o.k_s);
    }
  }

  s.R = o.w_z * s.Z + o.w_p * s.EP + o.w_m * s.EM + o.w_s * s.ES;
  s.R = std::clamp(s.R, 0.0, 1.0);  // only round-off can leave [0, 1]: weights sum to 1
  return s;
}

RatingResult MakeIso18571Result(const Iso18571Scores& s,
                                const Iso18571Options& options,
                                double dt,
                                const std::string& reference_text,
                                const std::string& summary_prefix,
                                const std::string& method) {
  RatingResult r;
  r.method = method;
  r.score = s.R;
  r.subscores = {{"Z", s.Z}, {"EP", s.EP}, {"EM", s.EM}, {"ES", s.ES}, {"R", s.R}};
  r.subscores.push_back({"shift_samples", static_cast<double>(s.shift)});
  // positive: the candidate is late (it was moved earlier to match)
  const double signed_shift =
      s.candidate_start > 0 ? static_cast<double>(s.shift) : -static_cast<double>(s.shift);
  r.subscores.push_back({"shift_s", signed_shift * dt});
  if (s.correlation) r.subscores.push_back({"correlation", *s.correlation});
  if (s.magnitude_error) r.subscores.push_back({"magnitude_error", *s.magnitude_error});
  if (s.slope_error) r.subscores.push_back({"slope_error", *s.slope_error});
  r.subscores.push_back({"samples", static_cast<double>(s.samples)});
  r.subscores.push_back({"dtw_path_length", static_cast<double>(s.dtw_path_length)});
  r.parameters = method == "iso18571"
                     ? "method=iso18571\nedition=ISO/TS 18571:2024 reference code\n"
                     : fmt::format(
                           "method={}\nvariant=biofid's band variant of ISO/TS 18571 "
                           "(not ISO/TS 18571)\n",
                           method);
  r.parameters += CanonicalOptions(options) + reference_text;
  SealParameters(&r);
  r.warnings = s.warnings;
  r.summary = fmt::format(
      "{}{} R = {:.3f} ({}): Z {:.3f}, EP {:.3f} (shift {} samples = {:.4g} s), EM "
      "{:.3f}, ES {:.3f} over {} samples",
      summary_prefix,
      method == "iso18571" ? "ISO/TS 18571" : "band variant of ISO/TS 18571 (not ISO/TS 18571)",
      s.R,
      GradeOf(s.R),
      s.Z,
      s.EP,
      s.shift,
      signed_shift * dt,
      s.EM,
      s.ES,
      s.samples);
  return r;
}

RatingResult RateIso18571(const Signal& reference,
                          const Signal& candidate,
                          const Iso18571Options& options,
                          const std::string& reference_text,
                          const std::string& description) {
  CheckIso18571Options(options);
  RequireValidSignal(reference, "reference", kMinSamples);
  RequireValidSignal(candidate, "candidate", kMinSamples);
  RequireSameDimension(reference, candidate);
  std::string prefix;
  const Signal* t = &reference;
  const Signal* c = &candidate;
  AlignedPair aligned;
  if (!SameTimeGrid(reference, candidate)) {
    if (options.alignment == "none") {
      ThrowInputError({.file = candidate.name,
                       .key = "iso18571.alignment",
                       .value = "none",
                       .rule = fmt::format("the time grids of '{}' ({} samples) and '{}' ({} "
                                           "samples) differ",
                                           reference.name,
                                           reference.size(),
                                           candidate.name,
                                           candidate.size()),
                       .fix = "resample both onto one grid or use alignment: reference_grid"});
    }
    ProcessingLog log;
    aligned = AlignToReference(reference, candidate, &log);
    RequireValidSignal(aligned.reference, "reference on the common interval", kMinSamples);
    t = &aligned.reference;
    c = &aligned.candidate;
    prefix = log.front().description + "; ";
  }
  if (!description.empty()) prefix = "against " + description + ": " + prefix;
  const double dt = RequireUniformStep(*t, "reference");
  Iso18571Scores s = ScoreIso18571(t->value, c->value, options);
  if (std::abs(dt - kIsoDt) > 1e-6 * kIsoDt) {
    s.warnings.push_back(fmt::format(
        "sampled every {} s, not 1e-4 s (10 kHz) as ISO/TS 18571 assumes: the slope score "
        "smooths over 9 samples, so ES depends on the sampling rate",
        dt));
  }
  // a response that ends before the reference does is rated on less than the reference
  const double h = dt;
  if (candidate.time.front() > reference.time.front() + h ||
      candidate.time.back() < reference.time.back() - h) {
    s.warnings.push_back(fmt::format(
        "the candidate covers only [{} s, {} s] of the reference's span [{} s, {} s]: the rest is "
        "not rated",
        std::max(candidate.time.front(), reference.time.front()),
        std::min(candidate.time.back(), reference.time.back()),
        reference.time.front(),
        reference.time.back()));
  }
  return MakeIso18571Result(s, options, dt, reference_text, prefix);
}

}  // namespace biofid::validation
