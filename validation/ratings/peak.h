// Peak ratings: the response's peak value and its time against the corridor's peak range,
// with "within X % of the corridor" defined precisely (after the MADYMO active human model's
// quality report, Meijer et al., which counts peaks "within 20 % deviation from the response
// corridors": literature 002).
//
// Peak range [lo, hi] of the corridor, by shape:
//   TimeBand      extremes of the lower and of the upper boundary (in the rated direction), and
//                 the times they occur at
//   XyBand        max y and max x of each boundary (peak force and peak deflection, rated
//                 separately and averaged); a band built from specimens: mean -+ sd_factor SD
//                 of the specimens' largest y and x; an x the setup prescribes (a
//                 deflection-controlled test) is not scored, only y is
//   PeakTarget    mean -+ sd_factor SD (value; time when published)
//   SpecimenSet   mean -+ sd_factor SD of the specimens' peaks (value and time); a time band
//                 built from specimens is rated against them (the catalog runner passes them),
//                 not against where its boundaries peak, which collapses to one instant when
//                 both peak at the same sample
//   Signal        the reference's own peak (a single point)
// Direction: max, min, abs, or auto (the sign of the corridor's largest magnitude).
//
// Deviation of a peak P from [lo, hi]: 0 inside, else |P - B| / |B| with B the nearer bound,
// signed (+ above, - below). P is "within X % of the corridor" iff |deviation| <= X / 100.
// Score of a value: 1 inside, falling linearly to 0 at |deviation| = tolerance (default 0.2).
// Peak times are measured from the corridor's start (0 for a PeakTarget) and scored the same
// way with `time_tolerance`. The rating is the mean of the value and time scores (the value
// alone when no peak time is known or rate_time is false).
#pragma once

#include <string>

#include "core/field.h"
#include "core/signal.h"
#include "corridors/corridor.h"
#include "validation/ratings/rating.h"

namespace biofid::validation {

struct PeakOptions {
  double tolerance = 0.2;       // relative deviation at which the value score reaches 0
  double time_tolerance = 0.2;  // the same for the peak time
  std::string direction = "auto";
  bool rate_time = true;
  double sd_factor = 1.0;  // PeakTarget and specimens: range mean -+ sd_factor SD

  template <class A>
  void Serialize(A* a) {
    a->Visit("tolerance",
             &tolerance,
             {.doc = "relative deviation from the corridor's peak range where the score is 0",
              .optional = true,
              .quantity = true,
              .gt = 0.0});
    a->Visit("time_tolerance",
             &time_tolerance,
             {.doc = "the same for the peak time (measured from the corridor's start)",
              .optional = true,
              .quantity = true,
              .gt = 0.0});
    a->Visit("direction",
             &direction,
             {.doc = "which peak: max, min, abs or auto",
              .optional = true,
              .one_of = {"auto", "max", "min", "abs"}});
    a->Visit("rate_time", &rate_time, {.doc = "rate the peak's time too", .optional = true});
    a->Visit("sd_factor",
             &sd_factor,
             {.doc = "peak targets and specimen sets: range mean -+ sd_factor SD",
              .optional = true,
              .gt = 0.0});
  }
};

// Signed relative deviation of `value` from [a, b] (either order): 0 inside. A nearer bound
// of 0 is measured against the range's larger magnitude (or counts as 100 % when both are 0).
double PeakDeviation(double value, double a, double b);
// 1 inside, linearly to 0 at |deviation| = tolerance.
double PeakScore(double deviation, double tolerance);

RatingResult RatePeak(const Signal& response,
                      const corridors::Corridor& corridor,
                      const PeakOptions& options);
// `specimens`: the x-y curves the band was built from (null: published band); `x_prescribed`:
// the setup drives x, its peak is not scored.
RatingResult RateXyPeak(const Curve& response,
                        const corridors::XyBand& band,
                        const PeakOptions& options,
                        const corridors::SpecimenSet* specimens = nullptr,
                        bool x_prescribed = false);
RatingResult RatePeakAgainstSignal(const Signal& response,
                                   const Signal& reference,
                                   const PeakOptions& options);

}  // namespace biofid::validation
