#include "validation/ratings/band_iso18571.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "validation/processing/signal_checks.h"
#include "validation/ratings/options.h"
#include "validation/ratings/xy_path.h"

namespace biofid::validation {
namespace {

double IntPow(double x, int k) {
  double r = x;
  for (int i = 1; i < k; ++i) r *= x;
  return r;
}

}  // namespace

RatingResult RateIso18571Band(const SampledBand& band, const Iso18571Options& options) {
  CheckIso18571Options(options);
  const Signal grid{
      .name = "response on the corridor's span", .time = band.time, .value = band.response};
  const double dt = RequireUniformStep(grid, "response");
  const InnerCorridor inner{band.lower, band.upper};
  Iso18571Scores s = ScoreIso18571(band.mean, band.response, options, &inner);
  s.warnings.insert(s.warnings.begin(), band.warnings.begin(), band.warnings.end());
  return MakeIso18571Result(
      s,
      options,
      dt,
      band.reference_text + "inner_corridor=band\nouter_corridor=band+-(b_0-a_0)*max|reference|\n",
      "against the " + band.description + ": ",
      "iso18571_band");
}

RatingResult RateIso18571Xy(const Curve& response,
                            const corridors::XyBand& band,
                            const Iso18571Options& o,
                            const XyArcOptions& arc) {
  CheckIso18571Options(o);
  const std::string why = CheckCurve(response, 2);
  if (!why.empty()) ThrowInputError({.file = response.name, .key = "response", .rule = why});
  if (arc.arc_samples < 9) {
    ThrowInputError({.key = "iso18571.arc_samples",
                     .value = std::to_string(arc.arc_samples),
                     .rule = "must be >= 9"});
  }
  const XyScale scale = ScaleOf(band);
  const auto n = static_cast<size_t>(arc.arc_samples);
  RatingResult r;
  r.method = "iso18571_band";
  r.parameters =
      "method=iso18571_band\nvariant=biofid's band variant of ISO/TS 18571 (not "
      "ISO/TS 18571)\n" +
      CanonicalOptions(o) + CanonicalOptions(arc) +
      fmt::format(
          "reference=xy_band\nreference_curve={}\nparametrisation="
          "normalised_arc_length\nnormalisation=corridor_extent\n"
          "phase=none\nR=(w_z*Z+w_m*EM+w_s*ES)/(w_z+w_m+w_s)\nrated_part={}\n",
          band.mean ? "mean" : "midline",
          corridors::XyPartName(RatedPartOf(band)));
  SealParameters(&r);
  const auto [first, last] = RatedPart(response, band);
  if (first > last) {
    r.score = 0;
    r.subscores = {{"Z", 0}, {"EM", 0}, {"ES", 0}, {"R", 0}};
    r.summary = "the response never reaches the part of the plane the corridor covers";
    r.warnings.push_back(r.summary);
    return r;
  }
  const Curve resp = ResampleByArcLength(response, first, last, n, scale);
  Curve ref;
  if (band.mean) {
    ref = ResampleByArcLength(*band.mean, 0, band.mean->size() - 1, n, scale);
  } else {
    const Curve lo = ResampleByArcLength(band.lower, 0, band.lower.size() - 1, n, scale);
    const Curve up = ResampleByArcLength(band.upper, 0, band.upper.size() - 1, n, scale);
    ref = lo;
    for (size_t k = 0; k < n; ++k) {
      ref.x[k] = 0.5 * (lo.x[k] + up.x[k]);
      ref.y[k] = 0.5 * (lo.y[k] + up.y[k]);
    }
  }

  // Z against the band polygon, in normalised units (the corridor's extent is 1)
  const auto polygon = corridors::BandPolygon(band.lower, band.upper);
  const double ramp = o.b_0 - o.a_0;
  double z = 0;
  for (size_t k = 0; k < n; ++k) {
    const double dist = DistanceOutside(polygon, resp.x[k], resp.y[k], scale);
    z += dist == 0.0 ? 1.0 : (dist >= ramp ? 0.0 : IntPow((ramp - dist) / ramp, o.k_z));
  }
  z /= static_cast<double>(n);

  std::vector<double> rx(n), ry(n), cx(n), cy(n);
  for (size_t k = 0; k < n; ++k) {
    rx[k] = ref.x[k] / scale.x;
    ry[k] = ref.y[k] / scale.y;
    cx[k] = resp.x[k] / scale.x;
    cy[k] = resp.y[k] / scale.y;
  }
  // arc length fixes both ends: no phase search; R renormalises the other weights
  const Iso18571Scores sx = ScoreIso18571(rx, cx, o, nullptr, false);
  const Iso18571Scores sy = ScoreIso18571(ry, cy, o, nullptr, false);
  const double em = 0.5 * (sx.EM + sy.EM), es = 0.5 * (sx.ES + sy.ES);
  const double weights = o.w_z + o.w_m + o.w_s;
  const double rr =
      weights > 0 ? std::clamp((o.w_z * z + o.w_m * em + o.w_s * es) / weights, 0.0, 1.0) : 0.0;
  r.score = rr;
  r.rated_points = std::pair{first, last};
  r.subscores = {{"Z", z},
                 {"EM", em},
                 {"ES", es},
                 {"R", rr},
                 {"EM_x", sx.EM},
                 {"EM_y", sy.EM},
                 {"ES_x", sx.ES},
                 {"ES_y", sy.ES},
                 {"arc_samples", static_cast<double>(n)}};
  for (const auto* s : {&sx, &sy}) {
    for (const std::string& w : s->warnings) r.warnings.push_back(w);
  }
  r.summary = fmt::format(
      "band variant of ISO/TS 18571 (not ISO/TS 18571) along normalised arc length against the "
      "x-y band ({} as reference): R = "
      "{:.3f} ({}), Z {:.3f}, EM {:.3f}, ES {:.3f} (no phase along arc length); response points "
      "{}..{} rated",
      band.mean ? "its mean" : "its midline",
      rr,
      GradeOf(rr),
      z,
      em,
      es,
      first,
      last);
  return r;
}

}  // namespace biofid::validation
