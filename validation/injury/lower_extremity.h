// Lower-extremity injury criteria.
//
// Revised Tibia Index (Kuppa et al. 2001, "Lower extremity injuries and associated injury
// criteria", 17th ESV, paper 457):
//   RTI(t) = F(t) / 12 kN + M(t) / 240 N m
// with F the compressive axial tibia force (tension counts 0) and M = sqrt(Mx^2 + My^2) the
// resultant bending moment. Erratum: literature 001 (muscle tension and lower extremity impact
// responses) prints RTI = F/240 + M/12; the constants are swapped there. biofid uses Kuppa's.
// No risk function is implemented: Kuppa's risk-curve constants were not available to us in a
// checked form (001 quotes RTI 0.91, 1.0, 1.16 for 50 %, 33 %, 25 % AIS2+ risk, which is not
// monotone and cannot be used as a curve).
//
// Tibia Index (Mertz 1993, "Anthropomorphic test devices", in Accidental Injury; ECE R94 and
// Euro NCAP): TI(t) = |M(t)| / 225 N m + |F(t)| / 35.9 kN (Hybrid III 50th male critical
// values). Limit 1.3 (ECE R94).
//
// Femur force: the largest axial compression (compression positive) [kN]. Risk (NHTSA NCAP
// 2008, 73 FR 40016, knee-thigh-hip AIS2+): P = 1 / (1 + exp(5.7949 - 0.5196 F)), F in kN.
// Limit: 10 kN (FMVSS 208, 50th male).
//
// Knee shear displacement and bending angle (pedestrian legform, Euro NCAP; literature 003):
// the largest |value| of each against the Euro NCAP limits quoted in 003: shear 3.5 mm (higher
// performance) and 6 mm (upper limit), bending angle 15 deg. `score` rates them on Euro NCAP's
// sliding scale: 1 at or below the higher-performance limit, 0 at or above the upper limit,
// linear between (a single limit is pass/fail).
#pragma once

#include "core/signal.h"
#include "validation/injury/criterion.h"

namespace biofid::validation::injury {

// Axial tibia force [N] (compression positive) and bending moments [N m], same time grid.
CriterionResult CalcRevisedTibiaIndex(const Signal& axial_force,
                                      const Signal& mx,
                                      const Signal& my);
CriterionResult CalcTibiaIndex(const Signal& axial_force, const Signal& mx, const Signal& my);

// Axial femur force [N], compression positive.
CriterionResult CalcFemurForce(const Signal& axial_force);

struct SlidingScale {
  double higher = 0;  // value at or below which the score is 1
  double lower = 0;   // value at or above which the score is 0
};
// Linear sliding scale (Euro NCAP): 1 at <= higher, 0 at >= lower.
double SlidingScore(double value, const SlidingScale& scale);

struct KneeResult {
  CriterionResult shear;    // mm
  CriterionResult bending;  // deg
  double shear_score = 0;
  double bending_score = 0;
};
// Knee shear displacement [m] and bending angle [rad].
KneeResult CalcKnee(const Signal& shear_displacement,
                    const Signal& bending_angle,
                    const SlidingScale& shear_limits_mm = {3.5, 6.0},
                    const SlidingScale& bending_limits_deg = {15.0, 15.0});

}  // namespace biofid::validation::injury
