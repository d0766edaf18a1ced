// SAE J211/1 channel frequency class (CFC) filter: the phaseless 4-pole Butterworth low-pass
// of crash-test data processing (also ISO 6487).
//
// A 2-pole Butterworth section designed by the bilinear transform with pre-warping is run
// forward and then backward over the signal, which cancels its phase and squares its gain
// (SAE J211/1 (2014) Appendix C; ISO 6487:2015 Annex A):
//
//   wd = 2 pi CFC 2.0775,   wa = tan(wd T / 2)              T = sampling interval [s]
//   a0 = wa^2 / (1 + sqrt2 wa + wa^2),   a1 = 2 a0,   a2 = a0
//   b1 = -2 (wa^2 - 1) / (1 + sqrt2 wa + wa^2)
//   b2 = (-1 + sqrt2 wa - wa^2) / (1 + sqrt2 wa + wa^2)
//   y[t] = a0 x[t] + a1 x[t-1] + a2 x[t-2] + b1 y[t-1] + b2 y[t-2]
//
// The gain of the forward-backward pair is G(f) = 1 / (1 + (tan(pi f T) / wa)^4): exactly 1/2
// (-6.02 dB) at the design frequency 2.0775 CFC, about -3 dB at 1.667 CFC (J211's F_N) and
// within +0.5/-1 dB up to CFC (J211's F_H).
//
// Padding (the tools of the field disagree; biofid makes it a parameter and records it): before
// filtering the signal is extended at both ends by `pad_duration` (default: 10 periods of the
// design frequency, at most n - 1 samples for the reflections):
//   odd_reflect  (default) 2 x[0] - x[k]: continues value and slope, so a signal that ends
//                mid-pulse is not bent back (the convention of scipy's filtfilt);
//   even_reflect x[k]: mirror image (DIAdem's convention);
//   constant     x[0]: hold the end values;
//   zero         0: a filter started from rest, as a naive implementation does.
// The recursion starts from the steady state of the first padded sample (y = x), which removes
// the start-up transient of a constant signal exactly. The padded part is dropped afterwards.
//
//   ProcessingLog log;
//   Signal f = ApplyCfc(raw, {.cfc = 600}, &log);   // raw: uniformly sampled
//
// Preconditions (InputError otherwise): finite samples, strictly increasing uniform time, at
// least 3 samples, design frequency below Nyquist (2.0775 CFC < 1 / (2 T)).
#pragma once

#include <optional>
#include <string>

#include "core/field.h"
#include "core/signal.h"
#include "core/units.h"
#include "validation/processing/processing_log.h"

namespace biofid::validation {

struct CfcOptions {
  int cfc = 600;                        // 60, 180, 600 or 1000
  std::string padding = "odd_reflect";  // odd_reflect, even_reflect, constant, zero
  std::optional<double> pad_duration;   // s; default 10 / (2.0775 CFC)

  template <class A>
  void Serialize(A* a) {
    a->Visit("cfc",
             &cfc,
             {.doc = "SAE J211 channel frequency class: 60, 180, 600 or 1000", .optional = true});
    a->Visit("padding",
             &padding,
             {.doc = "how the signal is extended before filtering",
              .optional = true,
              .one_of = {"odd_reflect", "even_reflect", "constant", "zero"}});
    a->Visit("pad_duration",
             &pad_duration,
             {.doc = "length of the padding at each end (default 10 periods of 2.0775 CFC)",
              .optional = true,
              .unit = Dimension::Time(),
              .ge = 0.0});
  }
};

struct CfcCoefficients {
  double a0 = 0, a1 = 0, a2 = 0, b1 = 0, b2 = 0;
};

// The J211/1 Appendix C coefficients of one 2-pole pass for `cfc` at sampling interval `dt`.
CfcCoefficients CalcCfcCoefficients(double cfc, double dt);

// Analytic gain (amplitude ratio) of the forward-backward filter at `frequency` [Hz].
double CfcGain(double cfc, double dt, double frequency);

// Filters `in` (see above) and appends a step to `log`.
Signal ApplyCfc(const Signal& in, const CfcOptions& options, ProcessingLog* log);

}  // namespace biofid::validation
