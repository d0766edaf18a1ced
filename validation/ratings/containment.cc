#include "validation/ratings/containment.h"

#include <cmath>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "validation/ratings/xy_path.h"

namespace biofid::validation {

RatingResult RateContainment(const SampledBand& b) {
  RatingResult r;
  r.method = "containment";
  r.parameters = "method=containment\nweighting=time_trapezoid\n" + b.reference_text;
  SealParameters(&r);
  const size_t n = b.size();
  double inside = 0, total = 0;
  for (size_t i = 0; i < n; ++i) {
    const double before = i > 0 ? b.time[i] - b.time[i - 1] : 0.0;
    const double after = i + 1 < n ? b.time[i + 1] - b.time[i] : 0.0;
    const double w = 0.5 * (before + after);
    total += w;
    if (b.response[i] >= b.lower[i] && b.response[i] <= b.upper[i]) inside += w;
  }
  r.score = total > 0 ? inside / total : 0.0;
  r.subscores = {{"inside_fraction", r.score}, {"samples", static_cast<double>(n)}};
  r.warnings = b.warnings;
  r.summary = fmt::format("{:.1f} % of the time inside the {}", 100 * r.score, b.description);
  return r;
}

RatingResult RateXyContainment(const Curve& response, const corridors::XyBand& band) {
  const std::string why = CheckCurve(response, 2);
  if (!why.empty()) ThrowInputError({.file = response.name, .key = "response", .rule = why});
  const XyScale scale = ScaleOf(band);
  RatingResult r;
  r.method = "containment";
  r.parameters = fmt::format(
      "method=containment\nweighting=normalised_arc_length\nreference=xy_band\n"
      "rated_part={}{}\n",
      corridors::XyPartName(RatedPartOf(band)),
      band.rated_part == corridors::XyPart::kDerived ? " (derived from the band's forces)" : "");
  SealParameters(&r);
  const auto [first, last] = RatedPart(response, band);
  if (first > last) {
    r.score = 0;
    r.subscores = {{"inside_fraction", 0}};
    r.summary = "the response never reaches the part of the plane the corridor covers";
    r.warnings.push_back(r.summary);
    return r;
  }
  const auto polygon = corridors::BandPolygon(band.lower, band.upper);
  double inside = 0, total = 0;
  for (size_t i = first; i < last; ++i) {
    const double length = std::hypot((response.x[i + 1] - response.x[i]) / scale.x,
                                     (response.y[i + 1] - response.y[i]) / scale.y);
    total += length;
    const double mx = 0.5 * (response.x[i] + response.x[i + 1]);
    const double my = 0.5 * (response.y[i] + response.y[i + 1]);
    if (corridors::InsidePolygon(polygon, mx, my)) inside += length;
  }
  r.score = total > 0 ? inside / total : 0.0;
  r.subscores = {{"inside_fraction", r.score}};
  r.rated_points = std::pair{first, last};
  r.summary = fmt::format(
      "{:.1f} % of the response (by normalised arc length, points {}..{}) inside the x-y band",
      100 * r.score,
      first,
      last);
  return r;
}

}  // namespace biofid::validation
