#include "validation/ratings/xy_path.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/diagnostics.h"

namespace biofid::validation {

XyScale ScaleOf(const corridors::XyBand& band) {
  for (const Curve* c : {&band.lower, &band.upper}) {
    const std::string why = CheckCurve(*c, 2);
    if (!why.empty()) ThrowInputError({.file = c->name, .key = "corridor boundary", .rule = why});
  }
  const corridors::Extent e = corridors::ExtentOf(band);
  const XyScale s{.x = e.x_max - e.x_min, .y = e.y_max - e.y_min};
  if (!(s.x > 0) || !(s.y > 0)) {
    ThrowInputError({.file = band.lower.name,
                     .key = "corridor",
                     .value = fmt::format("width {} x height {}", s.x, s.y),
                     .rule = "an x-y corridor must have a non-zero width and height"});
  }
  return s;
}

corridors::XyPart RatedPartOf(const corridors::XyBand& band) {
  if (band.rated_part != corridors::XyPart::kDerived) return band.rated_part;
  double peak = 0, end = 0;
  for (const Curve* c : {&band.lower, &band.upper}) {
    peak += *std::max_element(c->y.begin(), c->y.end());
    end += c->y.back();
  }
  return end < kUnloadedFraction * peak ? corridors::XyPart::kLoadingAndUnloading
                                        : corridors::XyPart::kLoading;
}

std::pair<size_t, size_t> RatedPart(const Curve& response, const corridors::XyBand& band) {
  const double x_start = std::min(band.lower.x.front(), band.upper.x.front());
  const size_t n = response.size();
  size_t first = n, last = 0;
  for (size_t i = 0; i < n; ++i) {
    if (response.x[i] >= x_start) {
      first = i;
      break;
    }
  }
  if (first >= n) return {1, 0};
  if (RatedPartOf(band) == corridors::XyPart::kLoading) {
    // a loading corridor rates the response's loading: up to its largest deflection
    last = first;
    for (size_t i = first; i < n; ++i) {
      if (response.x[i] > response.x[last]) last = i;
    }
  } else {
    const double y_end = std::min(band.lower.y.back(), band.upper.y.back());
    for (size_t i = n; i-- > 0;) {
      if (response.y[i] >= y_end) {
        last = i;
        break;
      }
    }
  }
  if (last <= first) return {1, 0};
  return {first, last};
}

std::string CutOffRatedPart(const std::vector<double>& x,
                            const std::vector<double>& y,
                            const corridors::XyBand& band) {
  if (x.size() < 2 || y.size() < 2) return "";  // too short to rate: the rating says so
  if (RatedPartOf(band) == corridors::XyPart::kLoading) {
    const auto largest = std::max_element(x.begin(), x.end());  // the first of equal maxima
    if (largest + 1 != x.end()) return "";
    return fmt::format(
        "the response ends still loading (its largest {}, {:.4g} {}, is its last sample): the "
        "loading the corridor rates is cut off",
        band.lower.x_dimension.Name(),
        *largest,
        band.lower.x_dimension.SiUnit());
  }
  const double y_end = std::min(band.lower.y.back(), band.upper.y.back());
  if (y.back() < y_end) return "";
  return fmt::format(
      "the response ends at {:.4g} {}, not below the corridor's final {} of {:.4g} {}: the "
      "unloading the corridor rates is cut off",
      y.back(),
      band.lower.y_dimension.SiUnit(),
      band.lower.y_dimension.Name(),
      y_end,
      band.lower.y_dimension.SiUnit());
}

Curve ResampleByArcLength(const Curve& c, size_t first, size_t last, size_t n, const XyScale& s) {
  std::vector<double> arc(last - first + 1, 0.0);
  for (size_t i = first + 1; i <= last; ++i) {
    arc[i - first] =
        arc[i - first - 1] + std::hypot((c.x[i] - c.x[i - 1]) / s.x, (c.y[i] - c.y[i - 1]) / s.y);
  }
  Curve out{.name = c.name, .x_dimension = c.x_dimension, .y_dimension = c.y_dimension};
  out.x.resize(n);
  out.y.resize(n);
  const double total = arc.back();
  size_t seg = 0;
  for (size_t k = 0; k < n; ++k) {
    if (!(total > 0)) {
      out.x[k] = c.x[first];
      out.y[k] = c.y[first];
      continue;
    }
    const double target = total * static_cast<double>(k) / static_cast<double>(n - 1);
    while (seg + 2 < arc.size() && arc[seg + 1] < target) ++seg;
    const double span = arc[seg + 1] - arc[seg];
    const double f = span > 0 ? std::clamp((target - arc[seg]) / span, 0.0, 1.0) : 0.0;
    out.x[k] = c.x[first + seg] + f * (c.x[first + seg + 1] - c.x[first + seg]);
    out.y[k] = c.y[first + seg] + f * (c.y[first + seg + 1] - c.y[first + seg]);
  }
  return out;
}

double DistanceOutside(const std::vector<std::pair<double, double>>& polygon,
                       double x,
                       double y,
                       const XyScale& s) {
  if (corridors::InsidePolygon(polygon, x, y)) return 0.0;
  double best = HUGE_VAL;
  const size_t n = polygon.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const double ax = polygon[j].first / s.x, ay = polygon[j].second / s.y;
    const double bx = polygon[i].first / s.x, by = polygon[i].second / s.y;
    const double px = x / s.x, py = y / s.y;
    const double dx = bx - ax, dy = by - ay;
    const double len2 = dx * dx + dy * dy;
    const double t =
        len2 > 0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(px - ax - t * dx, py - ay - t * dy));
  }
  return best;
}

}  // namespace biofid::validation
