// Thorax injury criteria.
//
// 3 ms clip (FMVSS 208 S6.3, 49 CFR 571.208): the largest level the resultant chest
// acceleration exceeds for a cumulative 3 ms ("shall not exceed 60 g except for intervals whose
// cumulative duration is not more than 3 ms"). biofid measures the time above a level exactly
// on the piecewise-linear signal and bisects the level. Limit: 60 g (50th male).
//
// Chest deflection: the largest compression (positive = compression) [mm]. Risk (Hybrid III
// 50th male, NHTSA NCAP 2008, 73 FR 40016): P(AIS3+) = 1 / (1 + exp(10.5456 - 1.568 D^0.4612)),
// D in mm. Limit: 63 mm (FMVSS 208, 50th male).
//
// Viscous criterion (Lau and Viano 1986, "The viscous criterion", SAE 861882; the form of
// ECE R94 Annex 4 and Euro NCAP):
//   VC(t) = s * V(t) * C(t),  C = D / b,  V = dD/dt
// with V by the 5-point formula of ECE R94 on uniformly sampled D
//   V(t) = (8 (D(t+h) - D(t-h)) - (D(t+2h) - D(t-2h))) / (12 h)
// (the two first and last samples have no V and are skipped). Defaults: Hybrid III 50th male,
// s = 1.3, b = 0.229 m (ECE R94). VC_max is reported in m/s. Limit: 1.0 m/s (ECE R94; Lau and
// Viano: VC = 1.0 m/s ~ 25 % risk of AIS4+ thoracic injury). No risk curve is given: the published
// logistic curves vary with the test mode and were not available to us in a checked form.
#pragma once

#include "core/signal.h"
#include "validation/injury/criterion.h"

namespace biofid::validation::injury {

// Resultant chest acceleration [m/s^2]; `duration` [s] (default 3 ms).
CriterionResult CalcClip(const Signal& acceleration, double duration = 0.003);

// Chest deflection [m], compression positive.
CriterionResult CalcChestDeflection(const Signal& deflection);

struct VcOptions {
  double scale = 1.3;    // s
  double depth = 0.229;  // b [m]
};
// Chest deflection [m], compression positive, uniformly sampled, >= 5 samples.
CriterionResult CalcViscousCriterion(const Signal& deflection, const VcOptions& options = {});

}  // namespace biofid::validation::injury
