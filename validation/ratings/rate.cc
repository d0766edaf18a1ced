#include "validation/ratings/rate.h"

#include <algorithm>

#include <fmt/format.h>

#include "validation/ratings/band_iso18571.h"
#include "validation/ratings/band_reference.h"
#include "validation/ratings/biorank.h"
#include "validation/ratings/containment.h"
#include "validation/ratings/cora.h"
#include "validation/ratings/iso18571.h"
#include "validation/ratings/peak.h"

namespace biofid::validation {
namespace {

struct Iso18571MethodOptions {
  Iso18571Options iso;
  XyArcOptions arc;
  double sd_factor = 1.0;
  template <class A>
  void Serialize(A* a) {
    iso.Serialize(a);
    arc.Serialize(a);
    a->Visit("sd_factor",
             &sd_factor,
             {.doc = "specimen sets: band = mean -+ sd_factor SD", .optional = true, .gt = 0.0});
  }
};

struct ContainmentOptions {
  double sd_factor = 1.0;
  template <class A>
  void Serialize(A* a) {
    a->Visit("sd_factor",
             &sd_factor,
             {.doc = "specimen sets: band = mean -+ sd_factor SD", .optional = true, .gt = 0.0});
  }
};

template <class T>
T Read(const std::string& method, const OptionMap& options, const std::string& origin) {
  Diagnostics diag;
  T o = ReadOptions<T>(options, method, origin, &diag);
  diag.ThrowIfAny();
  return o;
}

const char* ShapeName(const corridors::Corridor& c) {
  switch (c.shape.index()) {
    case 0:
      return "time band";
    case 1:
      return "x-y band";
    case 2:
      return std::get<corridors::SpecimenSet>(c.shape).time_history ? "specimen set (time)"
                                                                    : "specimen set (x-y)";
    default:
      return "peak target";
  }
}

[[noreturn]] void Unsupported(const std::string& method,
                              const std::string& what,
                              const std::string& origin) {
  ThrowInputError({.file = origin,
                   .key = method,
                   .value = what,
                   .rule = fmt::format("rating method '{}' cannot rate against a {}", method, what),
                   .fix = "see docs/ratings.md for the corridor shapes each method rates"});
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

const Curve& NeedXy(const RatingInput& in,
                    const corridors::Corridor& c,
                    const std::string& method,
                    const std::string& origin) {
  if (in.response_xy == nullptr) {
    ThrowInputError({.file = origin,
                     .key = method,
                     .rule = "an x-y band needs an x-y response (cross-plot), but none was given"});
  }
  const Curve& xy = *in.response_xy;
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

RatingResult RateWith(const std::string& method,
                      const RatingInput& in,
                      const OptionMap& options,
                      const std::string& origin) {
  const corridors::Corridor* c = in.corridor;
  if (method == "iso18571") {
    const auto o = Read<Iso18571MethodOptions>(method, options, origin);
    if (in.reference) return RateIso18571(*in.reference, NeedResponse(in, method, origin), o.iso);
    if (const auto* b = std::get_if<corridors::TimeBand>(&c->shape)) {
      const Signal& r = NeedResponse(in, method, origin);
      RequireCorridorDimension(*c, r.dimension, r.name);
      return RateIso18571Band(SampleTimeBand(*b, r, 9), o.iso);
    }
    if (const auto* s = std::get_if<corridors::SpecimenSet>(&c->shape); s && s->time_history) {
      const Signal& r = NeedResponse(in, method, origin);
      RequireCorridorDimension(*c, r.dimension, r.name);
      return RateIso18571Band(SampleSpecimens(*s, r, o.sd_factor, 9), o.iso);
    }
    if (const auto* b = std::get_if<corridors::XyBand>(&c->shape)) {
      return RateIso18571Xy(NeedXy(in, *c, method, origin), *b, o.iso, o.arc);
    }
    Unsupported(method, ShapeName(*c), origin);
  }
  if (method == "cora") {
    const auto o = Read<CoraOptions>(method, options, origin);
    if (in.reference) return RateCora(*in.reference, NeedResponse(in, method, origin), o);
    const Signal& r = NeedResponse(in, method, origin);
    if (const auto* b = std::get_if<corridors::TimeBand>(&c->shape)) {
      RequireCorridorDimension(*c, r.dimension, r.name);
      return RateCoraBand(SampleTimeBand(*b, r, 3), o);
    }
    if (const auto* s = std::get_if<corridors::SpecimenSet>(&c->shape); s && s->time_history) {
      RequireCorridorDimension(*c, r.dimension, r.name);
      return RateCoraBand(SampleSpecimens(*s, r, 1.0, 3), o);
    }
    Unsupported(method, ShapeName(*c), origin);
  }
  if (method == "biorank") {
    const auto o = Read<BioRankOptions>(method, options, origin);
    if (in.reference) Unsupported(method, "single reference signal (it has no SD)", origin);
    const Signal& r = NeedResponse(in, method, origin);
    if (const auto* b = std::get_if<corridors::TimeBand>(&c->shape)) {
      RequireCorridorDimension(*c, r.dimension, r.name);
      return RateBioRank(SampleTimeBand(*b, r, 2), o);
    }
    if (const auto* s = std::get_if<corridors::SpecimenSet>(&c->shape); s && s->time_history) {
      RequireCorridorDimension(*c, r.dimension, r.name);
      return RateBioRank(SampleSpecimens(*s, r, 1.0, 2), o);
    }
    Unsupported(method, ShapeName(*c), origin);
  }
  if (method == "peak") {
    const auto o = Read<PeakOptions>(method, options, origin);
    if (in.reference)
      return RatePeakAgainstSignal(NeedResponse(in, method, origin), *in.reference, o);
    if (const auto* b = std::get_if<corridors::XyBand>(&c->shape)) {
      return RateXyPeak(NeedXy(in, *c, method, origin), *b, o);
    }
    return RatePeak(NeedResponse(in, method, origin), *c, o);
  }
  if (method == "containment") {
    const auto o = Read<ContainmentOptions>(method, options, origin);
    if (in.reference) Unsupported(method, "single reference signal (it has no band)", origin);
    if (const auto* b = std::get_if<corridors::XyBand>(&c->shape)) {
      return RateXyContainment(NeedXy(in, *c, method, origin), *b);
    }
    const Signal& r = NeedResponse(in, method, origin);
    if (const auto* b = std::get_if<corridors::TimeBand>(&c->shape)) {
      RequireCorridorDimension(*c, r.dimension, r.name);
      return RateContainment(SampleTimeBand(*b, r, 2));
    }
    if (const auto* s = std::get_if<corridors::SpecimenSet>(&c->shape); s && s->time_history) {
      RequireCorridorDimension(*c, r.dimension, r.name);
      return RateContainment(SampleSpecimens(*s, r, o.sd_factor, 2));
    }
    Unsupported(method, ShapeName(*c), origin);
  }
  Unsupported(method, "anything (unknown method)", origin);
}

void RequireKnown(const std::string& method, const std::string& origin) {
  const auto& m = RatingMethods();
  if (std::find(m.begin(), m.end(), method) != m.end()) return;
  const std::string guess = DidYouMean(method, m);
  ThrowInputError({.file = origin,
                   .key = "method",
                   .value = method,
                   .rule = fmt::format("unknown rating method; known: {}", fmt::join(m, ", ")),
                   .fix = guess.empty() ? "" : fmt::format("did you mean '{}'?", guess)});
}

}  // namespace

const std::vector<std::string>& RatingMethods() {
  static const std::vector<std::string> methods{
      "iso18571", "cora", "biorank", "peak", "containment"};
  return methods;
}

RatingResult Rate(const std::string& method,
                  const RatingInput& in,
                  const OptionMap& options,
                  const std::string& origin) {
  RequireKnown(method, origin);
  if ((in.reference == nullptr) == (in.corridor == nullptr)) {
    ThrowInputError({.file = origin,
                     .key = method,
                     .rule = "give exactly one of a reference signal and a corridor"});
  }
  RatingResult r = RateWith(method, in, options, origin);
  if (r.parameters_hash.empty()) SealParameters(&r);
  return r;
}

void CheckRatingOptions(const std::string& method,
                        const OptionMap& options,
                        const std::string& origin,
                        Diagnostics* diag) {
  try {
    RequireKnown(method, origin);
  } catch (const InputError& e) {
    for (const Diagnostic& d : e.diagnostics()) diag->Add(d);
    return;
  }
  if (method == "iso18571") {
    const auto o = ReadOptions<Iso18571MethodOptions>(options, method, origin, diag);
    try {
      CheckIso18571Options(o.iso);
    } catch (const InputError& e) {
      for (Diagnostic d : e.diagnostics()) {
        d.file = origin;
        diag->Add(d);
      }
    }
  } else if (method == "cora") {
    ReadOptions<CoraOptions>(options, method, origin, diag);
  } else if (method == "biorank") {
    ReadOptions<BioRankOptions>(options, method, origin, diag);
  } else if (method == "peak") {
    ReadOptions<PeakOptions>(options, method, origin, diag);
  } else {
    ReadOptions<ContainmentOptions>(options, method, origin, diag);
  }
}

}  // namespace biofid::validation
