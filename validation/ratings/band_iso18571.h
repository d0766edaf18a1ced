// biofid's band variant of ISO/TS 18571 (the rating method "iso18571_band"): against a corridor
// instead of one reference curve. It is NOT ISO/TS 18571, which rates a signal against a signal
// (the method "iso18571", reference_curve.h); its results say so. docs/ratings.md, "The band
// variant".
//
// Time histories (TimeBand, SpecimenSet via band_reference.h):
//   reference T = the band's mean (or midline, or the specimens' mean);
//   Z: the band itself is the inner corridor; a sample outside it scores
//      ((w - dist) / w)^k_z with dist its distance to the band and w = (b_0 - a_0) max|T|, so the
//      score falls to 0 where the standard's outer corridor would be (the standard's corridor is
//      the special case band = T -+ a_0 max|T|);
//   EP, EM, ES: the standard's, on T and the response.
//
// x-y cross-plots (XyBand), rated along arc length:
//   the rated part of the response (xy_path.h) and the reference curve (band mean, or the
//   midline of lower and upper) are each resampled at `arc_samples` points equally spaced in
//   normalised arc length (coordinates / corridor extent);
//   Z: as above with dist = normalised distance outside the band polygon and w = b_0 - a_0;
//   EM, ES: the mean of the standard's scores of the x(s) and y(s) components (normalised);
//   no phase score: the arc-length parametrisation fixes both ends, and on the nearly linear
//   components of a loading curve the correlation is 1 - O(round-off) at every shift, so the
//   phase search would pick shifts at random;
//   R = (w_z Z + w_m EM + w_s ES) / (w_z + w_m + w_s).
// A response that never reaches the corridor's part of the plane scores 0 with a warning.
#pragma once

#include "core/field.h"
#include "core/signal.h"
#include "corridors/corridor.h"
#include "validation/ratings/band_reference.h"
#include "validation/ratings/iso18571.h"
#include "validation/ratings/rating.h"

namespace biofid::validation {

RatingResult RateIso18571Band(const SampledBand& band, const Iso18571Options& options);

struct XyArcOptions {
  int arc_samples = 1001;  // points along the normalised arc length (>= 9)

  template <class A>
  void Serialize(A* a) {
    a->Visit("arc_samples",
             &arc_samples,
             {.doc = "x-y ratings: points along the normalised arc length",
              .optional = true,
              .ge = 9.0,
              .le = 1000000.0});
  }
};

RatingResult RateIso18571Xy(const Curve& response,
                            const corridors::XyBand& band,
                            const Iso18571Options& options,
                            const XyArcOptions& arc);

}  // namespace biofid::validation
