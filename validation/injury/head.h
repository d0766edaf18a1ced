// Head injury criteria: HIC (translational acceleration) and BrIC (rotational velocity).
//
// HIC (Versace 1971; the form of FMVSS 208, 49 CFR 571.208 S6.2):
//   HIC = max over t1 < t2, t2 - t1 <= W of (t2 - t1) [ (1/(t2 - t1)) int_t1^t2 a(t) dt ]^2.5
// with a the resultant head acceleration in g (9.80665 m/s^2) and W = 15 ms (HIC15) or 36 ms
// (HIC36). biofid maximises over every window of the piecewise-linear acceleration: first over
// all pairs of samples (exact integrals of the trapezoids), then continuously inside the
// neighbouring sample intervals of the best pair (golden-section search on the exact integral),
// so the value does not depend on where the samples fall.
// Risk functions:
//   HIC15: P(AIS3+) = Phi((ln HIC15 - 7.45231) / 0.73998)   (NHTSA, Eppinger et al. 1999;
//          NHTSA NCAP 2008 Federal Register notice 73 FR 40016)
//   HIC36: P(AIS4+) = 1 / (1 + exp(4.9 + 200 / HIC36 - 0.00351 HIC36))   (Prasad and Mertz 1985,
//          SAE 851246)
// Limits: HIC15 700, HIC36 1000 (FMVSS 208, 50th male).
//
// BrIC (Takhounts et al. 2013, Stapp Car Crash J. 57, "Development of brain injury criteria"):
//   BrIC = sqrt((wx_max/66.25)^2 + (wy_max/56.45)^2 + (wz_max/42.87)^2)
//   w_max = max |w_i(t)| in rad/s
// Risk functions (MPS-based, Weibull, Takhounts et al. 2013 as used in NHTSA's 2015 NCAP RFC):
//   AIS1+: 1 - exp(-(BrIC/0.120)^2.84);  AISk+: 1 - exp(-((BrIC - 0.523)/s_k)^1.8) with
//   s_2 = 0.324, s_3 = 0.531, s_4 = 0.647, s_5 = 0.711 (0 below BrIC 0.523).
// The risk constants are quoted from those publications as we have them; they were not
// re-derived here.
//
//   CriterionResult h = CalcHic(head_acceleration, 0.015);   // acceleration in m/s^2 (SI)
#pragma once

#include "core/signal.h"
#include "validation/injury/criterion.h"

namespace biofid::validation::injury {

// `acceleration`: resultant head acceleration [m/s^2], finite, increasing time, >= 2 samples;
// `max_window` [s] > 0. Negative samples are allowed (the integral decides).
CriterionResult CalcHic(const Signal& acceleration, double max_window);

// Components of the head's angular velocity [rad/s] (any length; each >= 1 sample).
CriterionResult CalcBric(const Signal& wx, const Signal& wy, const Signal& wz);

}  // namespace biofid::validation::injury
