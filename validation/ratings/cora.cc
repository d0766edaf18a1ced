#include "validation/ratings/cora.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "validation/processing/align.h"
#include "validation/processing/signal_checks.h"
#include "validation/ratings/kernels.h"
#include "validation/ratings/options.h"

namespace biofid::validation {
namespace {

constexpr size_t kMinSamples = 3;

void CheckCoraOptions(const CoraOptions& o) {
  Diagnostics diag;
  if (!(o.a_0 < o.b_0)) {
    diag.Add({.key = "cora.a_0",
              .value = fmt::format("{}", o.a_0),
              .rule = fmt::format("must be smaller than b_0 = {}", o.b_0)});
  }
  if (!(o.d_min < o.d_max)) {
    diag.Add({.key = "cora.d_min",
              .value = fmt::format("{}", o.d_min),
              .rule = fmt::format("must be smaller than d_max = {}", o.d_max)});
  }
  if (!(o.g_1 + o.g_2 > 0) || !(o.g_v + o.g_g + o.g_p > 0)) {
    diag.Add({.key = "cora.g_*", .rule = "the weights of each group must not all be 0"});
  }
  diag.ThrowIfAny();
}

}  // namespace

CoraScores ScoreCora(const std::vector<double>& t,
                     const std::vector<double>& c,
                     const std::vector<double>& sigma,
                     const CoraOptions& o) {
  const size_t n = t.size();
  CoraScores s;
  for (double v : t) s.y_norm = std::max(s.y_norm, std::abs(v));
  s.y_norm = std::max(s.y_norm, o.min_norm);

  // corridor method
  double z = 0;
  for (size_t i = 0; i < n; ++i) {
    const double sg = sigma.empty() ? 0.0 : sigma[i];
    const double di = o.a_0 * s.y_norm + o.a_sigma * sg;
    const double d_o = o.b_0 * s.y_norm + o.b_sigma * sg;
    const double d = std::abs(t[i] - c[i]);
    if (d <= di) {
      z += 1.0;
    } else if (d < d_o) {
      z += std::pow((d_o - d) / (d_o - di), o.k);
    }
  }
  s.Z = z / static_cast<double>(n);
  if (s.y_norm == 0.0) {
    s.warnings.push_back(
        "the reference is zero everywhere: the corridors have zero width, Z is the fraction of "
        "samples where the candidate is exactly zero");
  }

  // cross-correlation method
  std::vector<double> pt(n + 1, 0.0), pc(n + 1, 0.0);
  for (size_t i = 0; i < n; ++i) {
    pt[i + 1] = pt[i] + t[i] * t[i];
    pc[i + 1] = pc[i] + c[i] * c[i];
  }
  const auto max_shift = static_cast<long>(std::floor((1.0 - o.int_min) * static_cast<double>(n)));
  bool found = false;
  double best = 0;
  long best_shift = 0;
  double area_t = 0, area_c = 0;
  for (long mag = 0; mag <= max_shift && static_cast<size_t>(mag) + 2 <= n; ++mag) {
    for (long sign : {1L, -1L}) {
      if (mag == 0 && sign < 0) continue;
      const long delta = sign * mag;  // + : candidate late, compare T[i] with C[i + delta]
      const size_t length = n - static_cast<size_t>(mag);
      const size_t t0 = delta >= 0 ? 0 : static_cast<size_t>(mag);
      const size_t c0 = delta >= 0 ? static_cast<size_t>(mag) : 0;
      const double et = pt[t0 + length] - pt[t0];
      const double ec = pc[c0 + length] - pc[c0];
      if (!(et > 0) || !(ec > 0)) continue;
      const double k =
          kernels::StridedDot(t.data() + t0, c.data() + c0, length) / std::sqrt(et * ec);
      if (!found || k > best) {
        found = true;
        best = std::clamp(k, -1.0, 1.0);
        best_shift = delta;
        area_t = et;
        area_c = ec;
      }
    }
  }
  if (!found) {
    // a signal with no energy: nothing to correlate
    const bool both_zero = pt[n] == 0.0 && pc[n] == 0.0;
    s.EV = s.EG = both_zero ? 1.0 : 0.0;
    s.EP = 1.0;
    s.warnings.push_back(both_zero ? "both signals are zero everywhere: the cross-correlation "
                                     "sub-ratings are 1"
                                   : "one signal is zero everywhere: the cross-correlation is "
                                     "undefined, progression and size are rated 0, phase 1");
  } else {
    s.shift = best_shift;
    s.correlation = best;
    const double a = std::abs(static_cast<double>(best_shift));
    const double lo = o.d_min * static_cast<double>(n), hi = o.d_max * static_cast<double>(n);
    s.EP = a <= lo ? 1.0 : (a >= hi ? 0.0 : std::pow((hi - a) / (hi - lo), o.k_p));
    s.EG = std::pow(std::min(area_t, area_c) / std::max(area_t, area_c), o.k_g);
    s.EV = std::pow(0.5 * (1.0 + best), o.k_v);
  }
  s.CC = (o.g_v * s.EV + o.g_g * s.EG + o.g_p * s.EP) / (o.g_v + o.g_g + o.g_p);
  s.cora = std::clamp((o.g_1 * s.Z + o.g_2 * s.CC) / (o.g_1 + o.g_2), 0.0, 1.0);
  return s;
}

namespace {

RatingResult MakeResult(const CoraScores& s,
                        const CoraOptions& o,
                        double dt,
                        const std::string& reference_text,
                        const std::string& what,
                        size_t samples) {
  RatingResult r;
  r.method = "cora";
  r.score = s.cora;
  r.subscores = {{"Z", s.Z},
                 {"EP", s.EP},
                 {"EG", s.EG},
                 {"EV", s.EV},
                 {"CC", s.CC},
                 {"CORA", s.cora},
                 {"shift_samples", static_cast<double>(s.shift)},
                 {"shift_s", static_cast<double>(s.shift) * dt},
                 {"correlation", s.correlation},
                 {"samples", static_cast<double>(samples)}};
  r.parameters =
      "method=cora\nversion=CORA 3.6 parameter set\n" + CanonicalOptions(o) + reference_text;
  SealParameters(&r);
  r.warnings = s.warnings;
  r.summary = fmt::format(
      "CORA {:.3f} ({}) against {}: corridor {:.3f}; cross-correlation {:.3f} (phase {:.3f} at "
      "shift {} samples, size {:.3f}, progression {:.3f}) over {} samples",
      s.cora,
      GradeOf(s.cora),
      what,
      s.Z,
      s.CC,
      s.EP,
      s.shift,
      s.EG,
      s.EV,
      samples);
  return r;
}

// The automatic interval as an index range of the samples.
std::pair<size_t, size_t> AutomaticRange(const std::vector<double>& time,
                                         const std::vector<double>& t,
                                         const CoraOptions& o,
                                         std::string* text) {
  const Signal ref{.name = "reference", .time = time, .value = t};
  const EvaluationInterval iv = FindAutomaticInterval(ref, o.automatic, nullptr);
  size_t a = 0, b = time.size() - 1;
  while (a < b && time[a] < iv.start) ++a;
  while (b > a && time[b] > iv.end) --b;
  *text = fmt::format("interval_used=[{},{}]\n", time[a], time[b]);
  return {a, b};
}

}  // namespace

RatingResult RateCora(const Signal& reference, const Signal& candidate, const CoraOptions& o) {
  CheckCoraOptions(o);
  RequireValidSignal(reference, "reference", kMinSamples);
  RequireValidSignal(candidate, "candidate", kMinSamples);
  RequireSameDimension(reference, candidate);
  AlignedPair p{reference, candidate};
  std::string what = "the reference signal";
  if (!SameTimeGrid(reference, candidate)) {
    if (o.alignment == "none") {
      ThrowInputError({.file = candidate.name,
                       .key = "cora.alignment",
                       .value = "none",
                       .rule = "the time grids of reference and candidate differ",
                       .fix = "resample both onto one grid or use alignment: reference_grid"});
    }
    p = AlignToReference(reference, candidate, nullptr);
    what += " (candidate interpolated onto its samples in the common interval)";
  }
  const double dt = RequireUniformStep(p.reference, "reference");
  std::string text = "reference=signal\n";
  std::vector<double> t = p.reference.value, c = p.candidate.value;
  if (o.interval == "automatic") {
    const auto [a, b] = AutomaticRange(p.reference.time, t, o, &text);
    t.assign(p.reference.value.begin() + static_cast<long>(a),
             p.reference.value.begin() + static_cast<long>(b) + 1);
    c.assign(p.candidate.value.begin() + static_cast<long>(a),
             p.candidate.value.begin() + static_cast<long>(b) + 1);
    text = "reference=signal\n" + text;
  }
  if (t.size() < kMinSamples) {
    ThrowInputError(
        {.file = reference.name, .key = "cora", .rule = "fewer than 3 samples to rate"});
  }
  return MakeResult(ScoreCora(t, c, {}, o), o, dt, text, what, t.size());
}

RatingResult RateCoraBand(const SampledBand& band, const CoraOptions& o) {
  CheckCoraOptions(o);
  const Signal grid{
      .name = "response on the corridor's span", .time = band.time, .value = band.response};
  const double dt = RequireUniformStep(grid, "response");
  std::vector<double> t = band.mean, c = band.response, sg = band.sd;
  std::string text = band.reference_text + "sigma=band_sd\n";
  if (o.interval == "automatic") {
    std::string iv;
    const auto [a, b] = AutomaticRange(band.time, band.mean, o, &iv);
    t.assign(band.mean.begin() + static_cast<long>(a),
             band.mean.begin() + static_cast<long>(b) + 1);
    c.assign(band.response.begin() + static_cast<long>(a),
             band.response.begin() + static_cast<long>(b) + 1);
    sg.assign(band.sd.begin() + static_cast<long>(a), band.sd.begin() + static_cast<long>(b) + 1);
    text += iv;
  }
  CoraScores s = ScoreCora(t, c, sg, o);
  s.warnings.insert(s.warnings.begin(), band.warnings.begin(), band.warnings.end());
  return MakeResult(s, o, dt, text, "the " + band.description, t.size());
}

}  // namespace biofid::validation
