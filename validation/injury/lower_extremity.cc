#include "validation/injury/lower_extremity.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "validation/processing/align.h"
#include "validation/processing/signal_checks.h"

namespace biofid::validation::injury {
namespace {

void RequireTibiaInputs(const Signal& f, const Signal& mx, const Signal& my) {
  RequireValidSignal(f, "tibia axial force", 1);
  RequireValidSignal(mx, "tibia moment x", 1);
  RequireValidSignal(my, "tibia moment y", 1);
  RequireDimension(f, Dimension::Force(), "tibia axial force");
  RequireDimension(mx, Dimension::Moment(), "tibia moment x");
  RequireDimension(my, Dimension::Moment(), "tibia moment y");
  if (f.size() > 1 && (!SameTimeGrid(f, mx) || !SameTimeGrid(f, my))) {
    ThrowInputError({.file = mx.name,
                     .key = "tibia moments",
                     .rule = "must be sampled at the same times as the axial force",
                     .fix = "resample all three onto one grid"});
  }
}

}  // namespace

CriterionResult CalcRevisedTibiaIndex(const Signal& f, const Signal& mx, const Signal& my) {
  RequireTibiaInputs(f, mx, my);
  CriterionResult r{.criterion = "RTI", .unit = "1"};
  for (size_t i = 0; i < f.size(); ++i) {
    const double m = std::hypot(mx.value[i], my.value[i]);
    const double rti = std::max(0.0, f.value[i]) / 12000.0 + m / 240.0;
    if (rti > r.value) r.value = rti, r.time = r.time_end = f.time[i];
  }
  r.source =
      "Kuppa et al. 2001 (17th ESV): RTI = F/12 kN + M/240 N m, F compressive axial force, "
      "M resultant bending moment (literature 001 prints the constants swapped)";
  r.notes.push_back("no risk function implemented (see validation/injury/lower_extremity.h)");
  return r;
}

CriterionResult CalcTibiaIndex(const Signal& f, const Signal& mx, const Signal& my) {
  RequireTibiaInputs(f, mx, my);
  CriterionResult r{.criterion = "TI", .unit = "1"};
  for (size_t i = 0; i < f.size(); ++i) {
    const double m = std::hypot(mx.value[i], my.value[i]);
    const double ti = m / 225.0 + std::abs(f.value[i]) / 35900.0;
    if (ti > r.value) r.value = ti, r.time = r.time_end = f.time[i];
  }
  r.source = "Mertz 1993: TI = |M|/225 N m + |F|/35.9 kN (Hybrid III 50th male)";
  r.limits.push_back({"ECE R94", 1.3, "UN ECE Regulation 94"});
  return r;
}

CriterionResult CalcFemurForce(const Signal& f) {
  RequireValidSignal(f, "femur axial force", 1);
  RequireDimension(f, Dimension::Force(), "femur axial force");
  CriterionResult r{.criterion = "femur force", .unit = "kN"};
  for (size_t i = 0; i < f.size(); ++i) {
    if (f.value[i] / 1e3 > r.value) r.value = f.value[i] / 1e3, r.time = r.time_end = f.time[i];
  }
  r.source = "largest axial femur compression";
  r.risks.push_back({"AIS2+ (knee-thigh-hip)",
                     1.0 / (1.0 + std::exp(5.7949 - 0.5196 * r.value)),
                     "NHTSA NCAP 2008 (73 FR 40016): 1 / (1 + exp(5.7949 - 0.5196 F)), F in kN"});
  r.limits.push_back({"FMVSS 208 (50th male)", 10.0, "49 CFR 571.208 S6.5"});
  return r;
}

double SlidingScore(double value, const SlidingScale& s) {
  if (value <= s.higher) return 1.0;
  if (value >= s.lower) return 0.0;
  return (s.lower - value) / (s.lower - s.higher);
}

KneeResult CalcKnee(const Signal& shear,
                    const Signal& bending,
                    const SlidingScale& shear_mm,
                    const SlidingScale& bending_deg) {
  RequireValidSignal(shear, "knee shear displacement", 1);
  RequireValidSignal(bending, "knee bending angle", 1);
  RequireDimension(shear, Dimension::Length(), "knee shear displacement");
  RequireDimension(bending, Dimension::Angle(), "knee bending angle");
  if (!(shear_mm.higher <= shear_mm.lower) || !(bending_deg.higher <= bending_deg.lower)) {
    ThrowInputError({.key = "knee limits",
                     .rule = "the higher-performance limit must not exceed the upper limit"});
  }
  KneeResult k;
  k.shear = {.criterion = "knee shear displacement", .unit = "mm"};
  for (size_t i = 0; i < shear.size(); ++i) {
    const double v = std::abs(shear.value[i]) * 1e3;
    if (v > k.shear.value) k.shear.value = v, k.shear.time = k.shear.time_end = shear.time[i];
  }
  k.bending = {.criterion = "knee bending angle", .unit = "deg"};
  for (size_t i = 0; i < bending.size(); ++i) {
    const double v = std::abs(bending.value[i]) * 180.0 / std::numbers::pi;
    if (v > k.bending.value)
      k.bending.value = v, k.bending.time = k.bending.time_end = bending.time[i];
  }
  const std::string src = "Euro NCAP pedestrian legform limits as quoted in literature 003 [34]";
  k.shear.source = "largest |knee shear displacement|";
  k.shear.limits = {{"Euro NCAP higher performance", shear_mm.higher, src},
                    {"Euro NCAP upper limit", shear_mm.lower, src}};
  k.bending.source = "largest |knee bending angle|";
  k.bending.limits = {{"Euro NCAP higher performance", bending_deg.higher, src},
                      {"Euro NCAP upper limit", bending_deg.lower, src}};
  k.shear_score = SlidingScore(k.shear.value, shear_mm);
  k.bending_score = SlidingScore(k.bending.value, bending_deg);
  return k;
}

}  // namespace biofid::validation::injury
