// The rating methods. Adding one: its algorithm (e.g. cora.h/.cc), its entry
// (<name>_method.cc: options, shapes, rate function) and one line in the list below.
#include <algorithm>

#include <fmt/format.h>

#include "validation/ratings/rating_method.h"

namespace biofid::validation {

const std::vector<RatingMethod>& RatingMethods() {
  static const std::vector<RatingMethod> methods = {
      Iso18571Method(),
      Iso18571BandMethod(),
      CoraMethod(),
      BioRankMethod(),
      PeakMethod(),
      ContainmentMethod(),
  };
  return methods;
}

const RatingMethod* FindRatingMethod(const std::string& name) {
  for (const RatingMethod& m : RatingMethods()) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

std::vector<std::string> RatingMethodNames() {
  std::vector<std::string> names;
  for (const RatingMethod& m : RatingMethods()) names.push_back(m.name);
  return names;
}

bool RatingMethod::Accepts(ReferenceShape shape) const {
  return std::find(shapes.begin(), shapes.end(), shape) != shapes.end();
}

const char* ShapeName(ReferenceShape shape) {
  switch (shape) {
    case ReferenceShape::kSignal:
      return "single reference signal";
    case ReferenceShape::kTimeBand:
      return "time band";
    case ReferenceShape::kTimeSpecimens:
      return "specimen set (time)";
    case ReferenceShape::kXySpecimens:
      return "specimen set (x-y)";
    case ReferenceShape::kXyBand:
      return "x-y band";
    case ReferenceShape::kPeak:
      return "peak target";
  }
  return "unknown";
}

ReferenceShape ShapeOf(const corridors::Corridor& c) {
  if (std::holds_alternative<corridors::TimeBand>(c.shape)) return ReferenceShape::kTimeBand;
  if (std::holds_alternative<corridors::XyBand>(c.shape)) return ReferenceShape::kXyBand;
  if (const auto* s = std::get_if<corridors::SpecimenSet>(&c.shape)) {
    return s->time_history ? ReferenceShape::kTimeSpecimens : ReferenceShape::kXySpecimens;
  }
  return ReferenceShape::kPeak;
}

const Signal& NeedResponse(const RatingInput& in,
                           const std::string& method,
                           const std::string& origin) {
  if (in.response == nullptr) {
    ThrowInputError({.file = origin,
                     .key = method,
                     .rule = "this corridor needs a time-history response, but none was given"});
  }
  return *in.response;
}

const Curve& NeedXy(const RatingInput& in, const std::string& method, const std::string& origin) {
  if (in.response_xy == nullptr) {
    ThrowInputError({.file = origin,
                     .key = method,
                     .rule = "an x-y band needs an x-y response (cross-plot), but none was given"});
  }
  const Curve& xy = *in.response_xy;
  const corridors::Corridor& c = *in.corridor;
  if (!(xy.x_dimension == c.x_dimension) || !(xy.y_dimension == c.y_dimension)) {
    ThrowInputError(
        {.file = origin,
         .key = "dimension",
         .value = fmt::format("{} over {}", xy.y_dimension.Name(), xy.x_dimension.Name()),
         .rule = fmt::format("mismatched units: corridor '{}' is {} over {}",
                             c.id,
                             c.y_dimension.Name(),
                             c.x_dimension.Name())});
  }
  return xy;
}

SampledBand SampleCorridor(const RatingInput& in,
                           const std::string& method,
                           const std::string& origin,
                           double sd_factor,
                           size_t min_samples) {
  const Signal& r = NeedResponse(in, method, origin);
  const corridors::Corridor& c = *in.corridor;
  RequireCorridorDimension(c, r.dimension, r.name);
  if (const auto* b = std::get_if<corridors::TimeBand>(&c.shape)) {
    return SampleTimeBand(*b, r, min_samples);
  }
  return SampleSpecimens(std::get<corridors::SpecimenSet>(c.shape), r, sd_factor, min_samples);
}

}  // namespace biofid::validation
