// A corridor turned into a reference on the response's own samples, for the ratings that
// compare sample by sample (ISO/TS 18571, CORA, BioRank, containment of time histories).
//
//  - TimeBand: lower, upper (and mean, when published) interpolated linearly at the response's
//    samples inside the band's time span. The reference curve is the mean; without one, the
//    midline (lower + upper) / 2. `sd` is the half-width (upper - lower) / 2: biofid reads a
//    published band as mean +- 1 SD unless told otherwise.
//  - SpecimenSet (time histories): every specimen interpolated at the response's samples inside
//    the span all specimens cover; mean and sample standard deviation (n - 1) per sample; the
//    band is mean -+ sd_factor SD.
// Only the response's samples inside the span are rated. When the response does not cover the
// whole span a warning says which part is missing (the rating then covers less than the
// corridor does).
//
//   SampledBand b = SampleTimeBand(band, response);
//   // b.time, b.response, b.mean, b.lower, b.upper, b.sd: one entry per rated sample
#pragma once

#include <string>
#include <vector>

#include "core/signal.h"
#include "corridors/corridor.h"

namespace biofid::validation {

struct SampledBand {
  std::vector<double> time;      // s, the response's samples inside the corridor's span
  std::vector<double> response;  // response values there
  std::vector<double> mean;      // reference curve
  std::vector<double> lower;
  std::vector<double> upper;
  std::vector<double> sd;      // half-width (bands) or specimen SD
  std::string reference_text;  // canonical "key=value" lines: how the reference was formed
  std::string description;     // one sentence for the summary
  std::vector<std::string> warnings;

  size_t size() const { return time.size(); }
};

// `min_samples`: the rating's minimum; fewer rated samples throw InputError.
SampledBand SampleTimeBand(const corridors::TimeBand& band,
                           const Signal& response,
                           size_t min_samples);
SampledBand SampleSpecimens(const corridors::SpecimenSet& set,
                            const Signal& response,
                            double sd_factor,
                            size_t min_samples);

// Checks that the corridor's y dimension is the response's (InputError "mismatched units").
void RequireCorridorDimension(const corridors::Corridor& corridor,
                              const Dimension& y,
                              const std::string& response_name);

}  // namespace biofid::validation
