// The one reference curve a corridor offers to ratings that compare two signals (ISO/TS 18571
// rates a candidate against one reference curve, never against a band).
//
//  - TimeBand: its published mean. A band without a mean has no reference curve: that is an
//    InputError with the fixes, unless the caller allows the midline (lower + upper) / 2, which
//    is then named so in `text` and `description`, never called a mean.
//  - SpecimenSet (time histories): the specimens' pointwise mean. On the specimens' own samples
//    when they share them inside the span all specimens cover (a CSV of one time column and one
//    column per specimen gives exactly the mean a MEAN.csv of the same numbers gives), else on
//    the response's samples inside that span.
// A reference that is not uniformly sampled (a digitised mean) is interpolated onto the
// response's samples inside its span; `text` says so.
//
//   ReferenceCurve ref = MakeReferenceCurve(corridor, response, /*allow_midline=*/false);
//   RatingResult r = RateIso18571(ref.signal, response, options, ref.text, ref.description);
#pragma once

#include <string>
#include <vector>

#include "core/signal.h"
#include "corridors/corridor.h"

namespace biofid::validation {

struct ReferenceCurve {
  Signal signal;            // the reference, SI
  std::string text;         // canonical "key=value" lines: how it was formed
  std::string description;  // for the summary, e.g. "the mean of 4 specimens"
  std::vector<std::string> warnings;
};

// InputError for a band without a mean (unless `allow_midline`), fewer than 2 specimens,
// curves that are not time histories, or curves sharing no time span.
ReferenceCurve MakeReferenceCurve(const corridors::Corridor& corridor,
                                  const Signal& response,
                                  bool allow_midline);

}  // namespace biofid::validation
