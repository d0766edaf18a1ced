// The rating method "peak": the response's peak value and time against the corridor's peak
// range (peak.h).
#include "validation/ratings/peak.h"
#include "validation/ratings/rating_method.h"

namespace biofid::validation {
namespace {

constexpr char kName[] = "peak";

void Check(const OptionMap& options, const std::string& origin, Diagnostics* diag) {
  ReadOptions<PeakOptions>(options, kName, origin, diag);
}

RatingResult Rate(const RatingInput& in, const OptionMap& options, const std::string& origin) {
  const auto o = ReadOptionsOrThrow<PeakOptions>(kName, options, origin);
  if (in.reference) return RatePeakAgainstSignal(NeedResponse(in, kName, origin), *in.reference, o);
  if (const auto* b = std::get_if<corridors::XyBand>(&in.corridor->shape)) {
    return RateXyPeak(NeedXy(in, kName, origin), *b, o, in.specimens, in.x_prescribed);
  }
  if (in.specimens != nullptr && in.specimens->time_history &&
      std::holds_alternative<corridors::TimeBand>(in.corridor->shape)) {
    // a band built from specimens: their peaks and peak times, not its boundaries' (peak.h)
    const corridors::Corridor from{.id = in.corridor->id,
                                   .x_dimension = in.corridor->x_dimension,
                                   .y_dimension = in.corridor->y_dimension,
                                   .shape = *in.specimens};
    return RatePeak(NeedResponse(in, kName, origin), from, o);
  }
  return RatePeak(NeedResponse(in, kName, origin), *in.corridor, o);
}

}  // namespace

RatingMethod PeakMethod() {
  return {.name = kName,
          .summary = "peak value (and time) within a tolerance of the corridor's peak range",
          .shapes = {ReferenceShape::kSignal,
                     ReferenceShape::kTimeBand,
                     ReferenceShape::kPeak,
                     ReferenceShape::kTimeSpecimens,
                     ReferenceShape::kXyBand},
          .check_options = Check,
          .rate = Rate};
}

}  // namespace biofid::validation
