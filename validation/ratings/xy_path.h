// Geometry of x-y responses (force over deflection) for the ratings of cross-plots.
//
// x and y have different units, so every length is measured in coordinates normalised by the
// corridor's extent (x / (x_max - x_min), y / (y_max - y_min) over both boundaries): a step of
// 10 % of the corridor's width counts as much as a step of 10 % of its height.
//
// The rated part of a response is the part the band covers: from its first sample at or beyond
// the band's first x to
//  - its largest deflection (x) for a loading corridor (Kent 2004, Viano 1989
//    force-deflection): the response's loading;
//  - its last sample at or above the band's final y for a corridor that covers unloading
//    (Lebarbé 2012, Lobdell): loading and unloading down to that force.
// Which of the two a band is, is declared (XyBand::rated_part, the catalog's `xy_part:`) or
// derived from the band's forces, never from its x: a band covers unloading when the force at
// the ends of its boundaries has fallen below kUnloadedFraction of their peak forces (summed
// over both boundaries). An end cap that curls back in x (an ARCGen envelope's, or digitising
// noise) does not make a loading corridor an unloading one.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/signal.h"
#include "corridors/corridor.h"

namespace biofid::validation {

struct XyScale {
  double x = 1;  // corridor width  (x_max - x_min), SI
  double y = 1;  // corridor height (y_max - y_min), SI
};

// The band's extent; InputError when it is degenerate (zero width or height) or a boundary
// has fewer than 2 points or a non-finite one.
XyScale ScaleOf(const corridors::XyBand& band);

// The force (y) at a band's end, as a fraction of its peak force, below which it covers
// unloading: Lebarbé 2012 ends at 0.12-0.51 of its peaks, Lobdell at 0.19, ARCGen corridors of
// Kroell's loops near 0; loading corridors (Kent 2004, Viano 1989) at 0.97-1.
inline constexpr double kUnloadedFraction = 0.8;

// The part a band rates: its declared one, or the derived one (above).
corridors::XyPart RatedPartOf(const corridors::XyBand& band);

// Indices [first, last] of the rated part of `response`; empty (first > last) when the
// response never reaches the band.
std::pair<size_t, size_t> RatedPart(const Curve& response, const corridors::XyBand& band);

// Why a response ends before the part `band` rates is over, or "" when it does not: for a
// loading corridor a response still loading at its end (its largest x is its last sample), for
// one that covers unloading a response still at or above the band's final y at its end. A run
// that stopped early is rated only on what it has and could pass; this names it. `x` and `y`
// are the response's two channels' values, each in time order (they may be sampled apart).
std::string CutOffRatedPart(const std::vector<double>& x,
                            const std::vector<double>& y,
                            const corridors::XyBand& band);

// `n` points equally spaced in normalised arc length along the polyline points[first..last].
// A polyline of zero length gives n copies of its first point.
Curve ResampleByArcLength(const Curve& c, size_t first, size_t last, size_t n, const XyScale& s);

// Normalised distance from (x, y) to the polygon's boundary, 0 when inside.
double DistanceOutside(const std::vector<std::pair<double, double>>& polygon,
                       double x,
                       double y,
                       const XyScale& s);

}  // namespace biofid::validation
