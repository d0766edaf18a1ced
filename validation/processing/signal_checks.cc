#include "validation/processing/signal_checks.h"

#include <cmath>

#include <fmt/format.h>

#include "core/diagnostics.h"

namespace biofid::validation {

void RequireValidSignal(const Signal& s, const std::string& role, size_t min_samples) {
  const std::string why = CheckSignal(s, min_samples);
  if (why.empty()) return;
  ThrowInputError({.file = s.name,
                   .key = role,
                   .rule = why,
                   .fix = s.size() < min_samples ? "give a longer signal" : ""});
}

double RequireUniformStep(const Signal& s, const std::string& role) {
  const size_t n = s.size();
  const double dt = (s.time[n - 1] - s.time[0]) / static_cast<double>(n - 1);
  for (size_t i = 1; i < n; ++i) {
    const double step = s.time[i] - s.time[i - 1];
    if (std::abs(step - dt) > kUniformStepTol * dt) {
      ThrowInputError({.file = s.name,
                       .key = role,
                       .value = fmt::format("{} s at sample {}", step, i),
                       .rule = fmt::format("must be uniformly sampled (mean interval {} s)", dt),
                       .fix = "resample it onto a uniform grid first (the catalog's processing: "
                              "sample_interval; biofid score --resample)"});
    }
  }
  return dt;
}

void RequireDimension(const Signal& s, Dimension d, const char* what) {
  if (s.dimension == d) return;
  ThrowInputError(
      {.file = s.name,
       .key = what,
       .value = s.dimension.Name(),
       .rule = fmt::format("mismatched units: must be a {} ({})", d.Name(), d.SiUnit())});
}

void RequireSameDimension(const Signal& a, const Signal& b) {
  if (a.dimension == b.dimension) return;
  ThrowInputError({.file = b.name,
                   .key = "dimension",
                   .value = b.dimension.Name(),
                   .rule = fmt::format("mismatched units: '{}' is a {} ({}) but '{}' is a {} ({})",
                                       a.name,
                                       a.dimension.Name(),
                                       a.dimension.SiUnit(),
                                       b.name,
                                       b.dimension.Name(),
                                       b.dimension.SiUnit())});
}

}  // namespace biofid::validation
