// Rate: one entry point for every rating method, by name, as the catalog runner and
// `biofid score` call it.
//
//   RatingInput in{.response = &force, .corridor = &corridor};
//   RatingResult r = Rate("iso18571", in, {{"k_z", "2"}}, "catalog/thorax/x.yaml");
//
// Methods and what they rate (anything else is an InputError naming the method and the shape):
//   iso18571     reference signal; TimeBand; SpecimenSet (time); XyBand with an x-y response
//   cora         reference signal; TimeBand; SpecimenSet (time)
//   biorank      TimeBand (half-width = 1 SD); SpecimenSet (time)
//   peak         reference signal; TimeBand; PeakTarget; SpecimenSet (time); XyBand (x-y)
//   containment  TimeBand; SpecimenSet (time, band mean -+ sd_factor SD); XyBand (x-y)
// Options arrive as text (YAML scalars or command-line values) and are read strictly: an
// unknown option is an error with a "did you mean". Each method's options and defaults are
// its options struct (iso18571.h, band_iso18571.h, cora.h, biorank.h, peak.h) plus, where
// specimens become a band, `sd_factor` (default 1). docs/ratings.md lists them all.
//
// The response must already be processed (filtered, resampled, cut) by the caller; ratings
// that compare sample by sample need it uniformly sampled.
#pragma once

#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "core/signal.h"
#include "corridors/corridor.h"
#include "validation/rating.h"
#include "validation/ratings/options.h"

namespace biofid::validation {

struct RatingInput {
  const Signal* response = nullptr;               // a time-history response
  const Curve* response_xy = nullptr;             // an x-y response (cross-plot of two channels)
  const Signal* reference = nullptr;              // a reference signal, or
  const corridors::Corridor* corridor = nullptr;  // a corridor
};

RatingResult Rate(const std::string& method,
                  const RatingInput& input,
                  const OptionMap& options,
                  const std::string& origin = "");

// Checks a method name and its options without rating (for lint); problems go to `diag`.
void CheckRatingOptions(const std::string& method,
                        const OptionMap& options,
                        const std::string& origin,
                        Diagnostics* diag);

// "iso18571", "cora", "biorank", "peak", "containment".
const std::vector<std::string>& RatingMethods();

}  // namespace biofid::validation
