// The rating method "iso18571_band": biofid's band variant of ISO/TS 18571, which is not the
// standard (band_iso18571.h): the band (or the specimens' mean -+ sd_factor SD) is the inner
// corridor, and x-y bands are rated along normalised arc length. Its results say so in their
// parameters and summary, and the report labels them "not ISO/TS 18571".
#include "validation/ratings/band_iso18571.h"
#include "validation/ratings/iso18571.h"
#include "validation/ratings/rating_method.h"

namespace biofid::validation {
namespace {

constexpr char kName[] = "iso18571_band";

struct Iso18571BandOptions {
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

void Check(const OptionMap& options, const std::string& origin, Diagnostics* diag) {
  const auto o = ReadOptions<Iso18571BandOptions>(options, kName, origin, diag);
  try {
    CheckIso18571Options(o.iso);
  } catch (const InputError& e) {
    for (Diagnostic d : e.diagnostics()) {
      d.file = origin;
      diag->Add(d);
    }
  }
}

RatingResult Rate(const RatingInput& in, const OptionMap& options, const std::string& origin) {
  const auto o = ReadOptionsOrThrow<Iso18571BandOptions>(kName, options, origin);
  if (const auto* b = std::get_if<corridors::XyBand>(&in.corridor->shape)) {
    return RateIso18571Xy(NeedXy(in, kName, origin), *b, o.iso, o.arc);
  }
  return RateIso18571Band(SampleCorridor(in, kName, origin, o.sd_factor, 9), o.iso);
}

}  // namespace

RatingMethod Iso18571BandMethod() {
  return {.name = kName,
          .summary =
              "biofid's band variant of ISO/TS 18571, not the standard: the band is the "
              "inner corridor; x-y bands along arc length",
          .shapes = {ReferenceShape::kTimeBand,
                     ReferenceShape::kTimeSpecimens,
                     ReferenceShape::kXyBand},
          .check_options = Check,
          .rate = Rate};
}

}  // namespace biofid::validation
