#include "validation/processing/interval.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "core/time_grid.h"
#include "validation/processing/signal_checks.h"

namespace biofid::validation {

Signal CutInterval(const Signal& s, const EvaluationInterval& iv, ProcessingLog* log) {
  RequireValidSignal(s, "signal to cut", 2);
  if (!(iv.end > iv.start) || !std::isfinite(iv.start) || !std::isfinite(iv.end)) {
    ThrowInputError({.file = s.name,
                     .key = "interval",
                     .value = fmt::format("[{} s, {} s]", iv.start, iv.end),
                     .rule = "end must be after start"});
  }
  const double tol = TimeGridTolerance(SmallestInterval(s.time));
  Signal out{.name = s.name, .dimension = s.dimension};
  for (size_t i = 0; i < s.size(); ++i) {
    if (s.time[i] >= iv.start - tol && s.time[i] <= iv.end + tol) {
      out.time.push_back(s.time[i]);
      out.value.push_back(s.value[i]);
    }
  }
  if (out.size() < 2) {
    ThrowInputError({.file = s.name,
                     .key = "interval",
                     .value = fmt::format("[{} s, {} s]", iv.start, iv.end),
                     .rule = fmt::format("keeps {} samples of a signal spanning [{} s, {} s]; at "
                                         "least 2 are needed",
                                         out.size(),
                                         s.time.front(),
                                         s.time.back())});
  }
  AppendStep(
      log,
      {.name = "interval",
       .description = fmt::format(
           "kept the {} samples of '{}' in [{} s, {} s]", out.size(), s.name, iv.start, iv.end),
       .parameters = fmt::format("start={}\nend={}\n", iv.start, iv.end)});
  return out;
}

EvaluationInterval FindAutomaticInterval(const Signal& reference,
                                         const AutoIntervalOptions& o,
                                         ProcessingLog* log) {
  RequireValidSignal(reference, "reference", 2);
  double y = 0;
  for (double v : reference.value) y = std::max(y, std::abs(v));
  if (y == 0.0) {
    ThrowInputError({.file = reference.name,
                     .key = "interval",
                     .value = "automatic",
                     .rule = "the reference is zero everywhere, so no response interval exists",
                     .fix = "give the interval explicitly (interval: {start: ..., end: ...})"});
  }
  size_t a = 0;
  while (std::abs(reference.value[a]) < o.a_thres * y) ++a;
  size_t b = reference.size() - 1;
  while (std::abs(reference.value[b]) < o.b_thres * y) --b;
  const double ta = reference.time[a];
  const double tb = reference.time[b];
  const double length = tb - ta;
  EvaluationInterval iv{.start = std::max(reference.time.front(), ta - o.a_eval * length),
                        .end = std::min(reference.time.back(), tb + o.b_delta_end * length)};
  if (!(iv.end > iv.start)) {  // a single-sample response: keep its neighbours
    iv.start = reference.time[a == 0 ? 0 : a - 1];
    iv.end = reference.time[std::min(reference.size() - 1, b + 1)];
  }
  AppendStep(log,
             {.name = "interval",
              .description = fmt::format(
                  "automatic (CORA-style) interval of '{}': |reference| first reaches {} of "
                  "its maximum at {} s and last reaches {} at {} s; widened to [{} s, {} s]",
                  reference.name,
                  o.a_thres,
                  ta,
                  o.b_thres,
                  tb,
                  iv.start,
                  iv.end),
              .parameters = fmt::format("mode=automatic\na_thres={}\nb_thres={}\na_eval={}\n"
                                        "b_delta_end={}\nstart={}\nend={}\n",
                                        o.a_thres,
                                        o.b_thres,
                                        o.a_eval,
                                        o.b_delta_end,
                                        iv.start,
                                        iv.end)});
  return iv;
}

}  // namespace biofid::validation
