#include "validation/injury/neck.h"

#include <cmath>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "validation/processing/align.h"
#include "validation/processing/signal_checks.h"

namespace biofid::validation::injury {
CriterionResult CalcNij(const Signal& fz, const Signal& my, const NijIntercepts& c) {
  RequireValidSignal(fz, "neck axial force", 1);
  RequireValidSignal(my, "neck moment", 1);
  RequireDimension(fz, Dimension::Force(), "neck axial force");
  RequireDimension(my, Dimension::Moment(), "neck moment");
  if (!SameTimeGrid(fz, my) && !(fz.size() == 1 && my.size() == 1)) {
    ThrowInputError({.file = my.name,
                     .key = "neck moment",
                     .rule = "must be sampled at the same times as the axial force",
                     .fix = "resample both onto one grid"});
  }
  if (!(c.tension > 0 && c.compression > 0 && c.flexion > 0 && c.extension > 0)) {
    ThrowInputError({.key = "Nij intercepts", .rule = "all four intercepts must be > 0"});
  }
  CriterionResult r{.criterion = "Nij", .unit = "1"};
  std::string which = "NTE";
  for (size_t i = 0; i < fz.size(); ++i) {
    const double f = fz.value[i], m = my.value[i];
    const double n =
        (f >= 0 ? f / c.tension : -f / c.compression) + (m >= 0 ? m / c.flexion : -m / c.extension);
    if (n > r.value) {
      r.value = n;
      r.time = r.time_end = fz.time[i];
      which = std::string(f >= 0 ? "NT" : "NC") + (m >= 0 ? "F" : "E");
    }
  }
  r.notes.push_back("load case " + which);
  r.source = fmt::format(
      "Eppinger et al. 1999 (NHTSA); FMVSS 208 S6.6: intercepts {:g} N tension, "
      "{:g} N compression, {:g} N m flexion, {:g} N m extension",
      c.tension,
      c.compression,
      c.flexion,
      c.extension);
  r.risks.push_back({"AIS3+",
                     1.0 / (1.0 + std::exp(3.2269 - 1.9688 * r.value)),
                     "NHTSA NCAP 2008 (73 FR 40016): 1 / (1 + exp(3.2269 - 1.9688 Nij))"});
  r.limits.push_back({"FMVSS 208", 1.0, "49 CFR 571.208 S6.6"});
  return r;
}

CriterionResult CalcNeckElongation(const Signal& length) {
  RequireValidSignal(length, "neck length", 1);
  RequireDimension(length, Dimension::Length(), "neck length");
  CriterionResult r{.criterion = "neck elongation", .unit = "mm"};
  for (size_t i = 0; i < length.size(); ++i) {
    const double e = (length.value[i] - length.value[0]) * 1e3;
    if (e > r.value) r.value = e, r.time = r.time_end = length.time[i];
  }
  r.source =
      "largest increase of the neck landmark distance over its initial value "
      "(literature 004: posterior T1 spinous process to posterior atlanto-occipital membrane)";
  r.notes.push_back("no injury threshold is published with this measure; for comparison only");
  return r;
}

}  // namespace biofid::validation::injury
