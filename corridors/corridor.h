// Corridors: the experimental targets a model response is rated against.
//
// Published corridors come in four shapes, each kept as published (SI inside):
//  - TimeBand:   lower and upper boundary over time, optionally a mean (e.g. Viano 1989
//                force-time). Boundaries are polylines with their own sample times.
//  - XyBand:     lower and upper boundary in an x-y cross-plot, optionally a mean
//                (e.g. Lebarbé 2012 force-deflection). Boundaries may loop back (unloading),
//                so they are polylines, not functions of x.
//  - SpecimenSet: the individual subjects' curves (e.g. Kroell 1971's eight PMHS); a band is
//                built from them (corridors/construction) or they are rated directly (BioRank).
//  - PeakTarget: a peak value (and optionally its time) as mean ± SD.
//
//   const Corridor& c = ...;
//   if (const auto* band = std::get_if<XyBand>(&c.shape)) ... band->upper.x ...
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/signal.h"
#include "core/units.h"

namespace biofid::corridors {

struct TimeBand {
  Curve lower;  // x = time [s]
  Curve upper;  // x = time [s]
  std::optional<Curve> mean;
};

// Which part of an x-y response an XyBand rates (validation/ratings/xy_path.h): declared by the
// catalog (`xy_part:`) or derived from the band's forces.
enum class XyPart {
  kDerived,              // loading unless the band's force falls below 80 % of its peak at its end
  kLoading,              // up to the response's largest x (deflection)
  kLoadingAndUnloading,  // to the response's last point at or above the band's final y
};
const char* XyPartName(XyPart part);

struct XyBand {
  Curve lower;
  Curve upper;
  std::optional<Curve> mean;
  XyPart rated_part = XyPart::kDerived;
};

struct SpecimenSet {
  std::vector<Curve> curves;  // one per subject; Curve::name is the subject id
  bool time_history = false;  // x is time [s] (else an x-y cross-plot)
};

struct PeakTarget {
  Dimension dimension;
  double mean = 0;                  // SI
  double sd = 0;                    // SI, >= 0
  std::optional<double> time_mean;  // s
  std::optional<double> time_sd;    // s
};

struct Corridor {
  std::string id;         // unique within a test case, e.g. "force_deflection"
  Dimension x_dimension;  // Time for time histories
  Dimension y_dimension;
  std::variant<TimeBand, XyBand, SpecimenSet, PeakTarget> shape;

  bool IsTimeHistory() const { return x_dimension == Dimension::Time(); }
};

// Range of y values and of x values over all boundary points of a band.
struct Extent {
  double x_min, x_max, y_min, y_max;
};
Extent ExtentOf(const XyBand& band);
Extent ExtentOf(const TimeBand& band);

// Polygon (closed, counter-clockwise or not) of a band: upper boundary then the lower one
// reversed. Points inside it lie "in the corridor".
std::vector<std::pair<double, double>> BandPolygon(const Curve& lower, const Curve& upper);

// Point-in-polygon by the even-odd rule; points on an edge count as inside.
bool InsidePolygon(const std::vector<std::pair<double, double>>& polygon, double x, double y);

}  // namespace biofid::corridors
