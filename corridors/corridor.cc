#include "corridors/corridor.h"

#include <algorithm>
#include <cmath>

namespace biofid::corridors {
namespace {

void Extend(const Curve& c, Extent* e) {
  for (size_t i = 0; i < c.size(); ++i) {
    e->x_min = std::min(e->x_min, c.x[i]);
    e->x_max = std::max(e->x_max, c.x[i]);
    e->y_min = std::min(e->y_min, c.y[i]);
    e->y_max = std::max(e->y_max, c.y[i]);
  }
}

Extent Empty() { return {HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL}; }

}  // namespace

const char* XyPartName(XyPart part) {
  switch (part) {
    case XyPart::kDerived:
      return "derived";
    case XyPart::kLoading:
      return "loading";
    case XyPart::kLoadingAndUnloading:
      return "loading_and_unloading";
  }
  return "derived";
}

Extent ExtentOf(const XyBand& band) {
  Extent e = Empty();
  Extend(band.lower, &e);
  Extend(band.upper, &e);
  return e;
}

Extent ExtentOf(const TimeBand& band) {
  Extent e = Empty();
  Extend(band.lower, &e);
  Extend(band.upper, &e);
  return e;
}

std::vector<std::pair<double, double>> BandPolygon(const Curve& lower, const Curve& upper) {
  std::vector<std::pair<double, double>> polygon;
  polygon.reserve(lower.size() + upper.size());
  for (size_t i = 0; i < upper.size(); ++i) polygon.emplace_back(upper.x[i], upper.y[i]);
  for (size_t i = lower.size(); i-- > 0;) polygon.emplace_back(lower.x[i], lower.y[i]);
  return polygon;
}

bool InsidePolygon(const std::vector<std::pair<double, double>>& polygon, double x, double y) {
  const size_t n = polygon.size();
  if (n < 3) return false;
  bool inside = false;
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const auto [xi, yi] = polygon[i];
    const auto [xj, yj] = polygon[j];
    // on the edge (within rounding of the edge's own length) counts as inside
    const double cross = (xj - xi) * (y - yi) - (yj - yi) * (x - xi);
    const double length = std::hypot(xj - xi, yj - yi);
    if (std::abs(cross) <= 1e-12 * length * length && x >= std::min(xi, xj) &&
        x <= std::max(xi, xj) && y >= std::min(yi, yj) && y <= std::max(yi, yj)) {
      return true;
    }
    if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

}  // namespace biofid::corridors
