#include "validation/processing/resample.h"

#include <cmath>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "core/interpolate.h"
#include "core/time_grid.h"
#include "validation/processing/signal_checks.h"

namespace biofid::validation {
namespace {

// A grid beyond this is a mistake (0.1 ms over 10^4 s), not a request.
constexpr double kMaxSamples = 1e8;

}  // namespace

Signal ResampleOnto(const Signal& in, const std::vector<double>& times, ProcessingLog* log) {
  RequireValidSignal(in, "signal to resample", 2);
  if (times.empty()) {
    ThrowInputError({.file = in.name, .key = "resample", .rule = "the target grid is empty"});
  }
  const double tol = TimeGridTolerance(SmallestInterval(in.time));  // ends missed by round-off
  const double t0 = in.time.front();
  const double t1 = in.time.back();
  for (size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k]) || times[k] < t0 - tol || times[k] > t1 + tol ||
        (k > 0 && !(times[k] > times[k - 1]))) {
      ThrowInputError(
          {.file = in.name,
           .key = "resample",
           .value = fmt::format("{} s", times[k]),
           .rule = fmt::format("grid time {} must be increasing and inside the signal's span "
                               "[{} s, {} s]: biofid does not extrapolate",
                               k,
                               t0,
                               t1),
           .fix = "cut the evaluation interval to the span both signals cover"});
    }
  }
  Signal out{.name = in.name,
             .dimension = in.dimension,
             .time = times,
             .value = InterpolateLinear(in.time, in.value, times)};
  AppendStep(log,
             {.name = "resample",
              .description =
                  fmt::format("linear interpolation of '{}' onto {} given times from {} s to {} s",
                              in.name,
                              times.size(),
                              times.front(),
                              times.back()),
              .parameters = fmt::format("method=linear\nsamples={}\nt_start={}\nt_end={}\n",
                                        times.size(),
                                        times.front(),
                                        times.back())});
  return out;
}

Signal Resample(const Signal& in, const ResampleOptions& options, ProcessingLog* log) {
  RequireValidSignal(in, "signal to resample", 2);
  if (!(options.dt > 0.0) || !std::isfinite(options.dt)) {
    ThrowInputError({.file = in.name,
                     .key = "resample.dt",
                     .value = fmt::format("{} s", options.dt),
                     .rule = "must be > 0"});
  }
  const double dt = options.dt;
  const double t_start = options.t_start.value_or(in.time.front());
  const double t_end = options.t_end.value_or(in.time.back());
  if (!(t_end >= t_start)) {
    ThrowInputError({.file = in.name,
                     .key = "resample.t_end",
                     .value = fmt::format("{} s", t_end),
                     .rule = fmt::format("must be >= t_start = {} s", t_start)});
  }
  const double count = std::floor((t_end - t_start) / dt + kTimeGridSlack) + 1;
  if (count > kMaxSamples) {
    ThrowInputError(
        {.file = in.name,
         .key = "resample.dt",
         .value = fmt::format("{} s", dt),
         .rule = fmt::format("would make {:.3g} samples over [{} s, {} s]; at most {:.0e}",
                             count,
                             t_start,
                             t_end,
                             kMaxSamples),
         .fix = "use a coarser grid or a shorter interval"});
  }
  const auto n = static_cast<size_t>(count);
  std::vector<double> times(n);
  for (size_t k = 0; k < n; ++k) times[k] = t_start + static_cast<double>(k) * dt;
  // the last grid time may exceed the signal's end by round-off only
  const double tol = TimeGridTolerance(SmallestInterval(in.time));  // ends missed by round-off
  if (times.back() > in.time.back() && times.back() <= in.time.back() + tol) {
    times.back() = in.time.back();
  }
  if (times.front() < in.time.front() && times.front() >= in.time.front() - tol) {
    times.front() = in.time.front();
  }
  Signal out = ResampleOnto(in, times, nullptr);
  AppendStep(log,
             {.name = "resample",
              .description = fmt::format("linear interpolation of '{}' onto a uniform grid "
                                         "of {} s from {} s to {} s ({} samples)",
                                         in.name,
                                         dt,
                                         t_start,
                                         times.back(),
                                         n),
              .parameters = fmt::format(
                  "method=linear\ndt={}\nt_start={}\nt_end={}\n", dt, t_start, times.back())});
  return out;
}

}  // namespace biofid::validation
