// RatingMethod: one rating method, declared once — its name, what it rates against (reference
// shapes), how its options are read (its options struct's Serialize, read strictly by
// options.h), and the function that computes it. rating_methods.cc lists the methods; the
// dispatcher (rate.h, for the catalog runner and `biofid score`), the catalog's lint and its
// schema all read that list, so adding a method is its own file(s) plus one line there
// (docs/architecture.md, "How to add").
//
//   RatingMethod Iso18571Method();   // in iso18571_method.cc
//   const RatingMethod* m = FindRatingMethod("cora");
//   m->Accepts(ReferenceShape::kTimeBand);
#pragma once

#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "core/signal.h"
#include "corridors/corridor.h"
#include "validation/ratings/band_reference.h"
#include "validation/ratings/options.h"
#include "validation/ratings/rating.h"

namespace biofid::validation {

// What a response is rated against.
enum class ReferenceShape {
  kSignal,         // one reference curve over time (`biofid score REF CAND`)
  kTimeBand,       // lower/upper (and mean) over time
  kTimeSpecimens,  // individual specimens over time
  kXySpecimens,    // individual x-y specimens (rated only once constructed into a band)
  kXyBand,         // lower/upper (and mean) of an x-y cross-plot
  kPeak,           // a peak value (and time) with its SD
};
const char* ShapeName(ReferenceShape shape);
ReferenceShape ShapeOf(const corridors::Corridor& corridor);

struct RatingInput {
  const Signal* response = nullptr;               // a time-history response
  const Curve* response_xy = nullptr;             // an x-y response (cross-plot of two channels)
  const Signal* reference = nullptr;              // a reference signal, or
  const corridors::Corridor* corridor = nullptr;  // a corridor
  // the specimens a constructed band was built from (peak targets come from them), or null
  const corridors::SpecimenSet* specimens = nullptr;
  bool x_prescribed = false;  // x-y: the setup prescribes the x channel (its peak is not scored)
};

struct RatingMethod {
  std::string name;     // e.g. "iso18571"
  std::string summary;  // one line for docs and --help
  std::vector<ReferenceShape> shapes;
  // Reads the options strictly (unknown keys, bounds) into `diag`.
  void (*check_options)(const OptionMap& options, const std::string& origin, Diagnostics* diag);
  // Rates; `input` holds a reference of one of `shapes` (checked by the dispatcher).
  RatingResult (*rate)(const RatingInput& input,
                       const OptionMap& options,
                       const std::string& origin);

  bool Accepts(ReferenceShape shape) const;
};

// Every method, in the order docs and the schema list them (rating_methods.cc).
const std::vector<RatingMethod>& RatingMethods();
const RatingMethod* FindRatingMethod(const std::string& name);
std::vector<std::string> RatingMethodNames();

// The methods' entries (one file each).
RatingMethod Iso18571Method();
RatingMethod Iso18571BandMethod();
RatingMethod CoraMethod();
RatingMethod BioRankMethod();
RatingMethod PeakMethod();
RatingMethod ContainmentMethod();

// -- for the methods' files ---------------------------------------------------------------
// The options of `method` read strictly; InputError on any problem.
template <class Options>
Options ReadOptionsOrThrow(const std::string& method,
                           const OptionMap& options,
                           const std::string& origin) {
  Diagnostics diag;
  Options o = ReadOptions<Options>(options, method, origin, &diag);
  diag.ThrowIfAny();
  return o;
}
// The time-history response (InputError when the caller gave none).
const Signal& NeedResponse(const RatingInput& in,
                           const std::string& method,
                           const std::string& origin);
// The x-y response, with the corridor's dimensions (InputError otherwise).
const Curve& NeedXy(const RatingInput& in, const std::string& method, const std::string& origin);
// The corridor's time band or time specimens with the response's dimension checked; the
// specimens give their mean -+ sd_factor SD. `min_samples`: the rating's minimum.
SampledBand SampleCorridor(const RatingInput& in,
                           const std::string& method,
                           const std::string& origin,
                           double sd_factor,
                           size_t min_samples);

}  // namespace biofid::validation
