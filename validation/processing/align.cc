#include "validation/processing/align.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "core/time_grid.h"
#include "validation/processing/interval.h"
#include "validation/processing/resample.h"
#include "validation/processing/signal_checks.h"

namespace biofid::validation {
namespace {

EvaluationInterval Common(const Signal& r, const Signal& c) {
  const EvaluationInterval iv{.start = std::max(r.time.front(), c.time.front()),
                              .end = std::min(r.time.back(), c.time.back())};
  if (!(iv.end > iv.start)) {
    ThrowInputError({.file = c.name,
                     .key = "time",
                     .value = fmt::format("[{} s, {} s]", c.time.front(), c.time.back()),
                     .rule = fmt::format("does not overlap the reference '{}' [{} s, {} s]",
                                         r.name,
                                         r.time.front(),
                                         r.time.back())});
  }
  return iv;
}

}  // namespace

bool SameTimeGrid(const Signal& a, const Signal& b) {
  if (a.size() != b.size() || a.size() < 2) return false;
  const double h = (a.time.back() - a.time.front()) / static_cast<double>(a.size() - 1);
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::abs(a.time[i] - b.time[i]) > TimeGridTolerance(h)) return false;
  }
  return true;
}

AlignedPair AlignToReference(const Signal& reference, const Signal& candidate, ProcessingLog* log) {
  RequireValidSignal(reference, "reference", 2);
  RequireValidSignal(candidate, "candidate", 2);
  RequireSameDimension(reference, candidate);
  if (SameTimeGrid(reference, candidate)) {
    AlignedPair p{reference, candidate};
    p.candidate.time = reference.time;
    return p;
  }
  const EvaluationInterval iv = Common(reference, candidate);
  AlignedPair p;
  p.reference = CutInterval(reference, iv, nullptr);
  p.candidate = ResampleOnto(candidate, p.reference.time, nullptr);
  AppendStep(
      log,
      {.name = "align",
       .description =
           fmt::format("cut '{}' and '{}' to their common interval [{} s, {} s] and interpolated "
                       "the candidate linearly onto the reference's {} samples",
                       reference.name,
                       candidate.name,
                       iv.start,
                       iv.end,
                       p.reference.size()),
       .parameters = fmt::format("policy=reference_grid\nstart={}\nend={}\n", iv.start, iv.end)});
  return p;
}

AlignedPair AlignOnGrid(const Signal& reference,
                        const Signal& candidate,
                        double dt,
                        ProcessingLog* log) {
  RequireValidSignal(reference, "reference", 2);
  RequireValidSignal(candidate, "candidate", 2);
  RequireSameDimension(reference, candidate);
  const EvaluationInterval iv = Common(reference, candidate);
  const ResampleOptions grid{.dt = dt, .t_start = iv.start, .t_end = iv.end};
  AlignedPair p{Resample(reference, grid, nullptr), Resample(candidate, grid, nullptr)};
  AppendStep(log,
             {.name = "align",
              .description = fmt::format(
                  "cut '{}' and '{}' to their common interval [{} s, {} s] and interpolated "
                  "both linearly onto a grid of {} s ({} samples)",
                  reference.name,
                  candidate.name,
                  iv.start,
                  iv.end,
                  dt,
                  p.reference.size()),
              .parameters = fmt::format(
                  "policy=common_grid\ndt={}\nstart={}\nend={}\n", dt, iv.start, iv.end)});
  return p;
}

}  // namespace biofid::validation
