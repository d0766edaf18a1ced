// The rating method "iso18571": exactly ISO/TS 18571 (iso18571.h), a response against one
// reference curve — a reference signal, a time band's published mean, or a specimen set's
// pointwise mean (reference_curve.h). Against a band without a mean it refuses, unless the
// option `reference: midline` says to rate against (lower + upper) / 2, which the result then
// names. biofid's band-as-corridor and x-y variants are the method "iso18571_band".
#include "validation/ratings/iso18571.h"
#include "validation/ratings/rating_method.h"
#include "validation/ratings/reference_curve.h"

namespace biofid::validation {
namespace {

constexpr char kName[] = "iso18571";

struct Iso18571MethodOptions {
  Iso18571Options iso;
  std::string reference = "mean";
  template <class A>
  void Serialize(A* a) {
    iso.Serialize(a);
    a->Visit("reference",
             &reference,
             {.doc = "time bands: the reference curve, the published mean or (only when asked for) "
                     "the midline (lower + upper) / 2",
              .optional = true,
              .one_of = {"mean", "midline"}});
  }
};

void Check(const OptionMap& options, const std::string& origin, Diagnostics* diag) {
  const auto o = ReadOptions<Iso18571MethodOptions>(options, kName, origin, diag);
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
  const auto o = ReadOptionsOrThrow<Iso18571MethodOptions>(kName, options, origin);
  const Signal& response = NeedResponse(in, kName, origin);
  if (in.reference) return RateIso18571(*in.reference, response, o.iso);
  RequireCorridorDimension(*in.corridor, response.dimension, response.name);
  ReferenceCurve ref = MakeReferenceCurve(*in.corridor, response, o.reference == "midline");
  RatingResult r = RateIso18571(ref.signal, response, o.iso, ref.text, ref.description);
  r.warnings.insert(r.warnings.begin(), ref.warnings.begin(), ref.warnings.end());
  return r;
}

}  // namespace

RatingMethod Iso18571Method() {
  return {.name = kName,
          .summary =
              "ISO/TS 18571 against one reference curve (a signal, a band's published mean, "
              "the specimens' mean)",
          .shapes = {ReferenceShape::kSignal,
                     ReferenceShape::kTimeBand,
                     ReferenceShape::kTimeSpecimens},
          .check_options = Check,
          .rate = Rate};
}

}  // namespace biofid::validation
