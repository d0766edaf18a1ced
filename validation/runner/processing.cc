#include "validation/runner/processing.h"

#include <cmath>

#include <ceres/jet.h>
#include <fmt/format.h>

#include "core/interpolate.h"
#include "core/time_grid.h"
#include "validation/processing/cfc_filter.h"
#include "validation/processing/time_origin.h"
#include "validation/ratings/rating.h"

namespace biofid::validation {

template <class T>
ProcessedSignal<T> ResampleAndWindow(ProcessedSignal<T> s,
                                     const Processing& spec,
                                     ProcessingLog* log) {
  if (s.time.empty()) return s;
  if (spec.sample_interval) {
    const double dt = *spec.sample_interval;
    const double t0 = s.time.front(), t1 = s.time.back();
    const size_t n = static_cast<size_t>(std::floor((t1 - t0) / dt + kTimeGridSlack)) + 1;
    std::vector<double> grid(n);
    for (size_t i = 0; i < n; ++i) grid[i] = t0 + static_cast<double>(i) * dt;
    s.value = InterpolateLinearOnGrid(s.time, s.value, grid);
    s.time = std::move(grid);
    AppendStep(log,
               {"resample",
                fmt::format("linear interpolation onto a {:g} ms grid", dt * 1e3),
                fmt::format("sample_interval_s={:.17g}", dt)});
  }
  if (spec.interval && (spec.interval->start || spec.interval->end)) {
    const double a = spec.interval->start.value_or(s.time.front());
    const double b = spec.interval->end.value_or(s.time.back());
    const double tol = TimeGridTolerance(SmallestInterval(s.time));
    ProcessedSignal<T> w;
    for (size_t i = 0; i < s.size(); ++i) {
      if (s.time[i] >= a - tol && s.time[i] <= b + tol) {
        w.time.push_back(s.time[i]);
        w.value.push_back(s.value[i]);
      }
    }
    s = std::move(w);
    AppendStep(log,
               {"window",
                fmt::format("evaluation interval {:g} ms to {:g} ms", a * 1e3, b * 1e3),
                fmt::format("start_s={:.17g}\nend_s={:.17g}", a, b)});
  }
  return s;
}

template ProcessedSignal<double> ResampleAndWindow<double>(ProcessedSignal<double>,
                                                           const Processing&,
                                                           ProcessingLog*);
template ProcessedSignal<solver::Jet> ResampleAndWindow<solver::Jet>(ProcessedSignal<solver::Jet>,
                                                                     const Processing&,
                                                                     ProcessingLog*);

std::string ShiftToTimeOrigin(double threshold,
                              const std::string& rule_text,
                              size_t origin_index,
                              std::vector<Signal*> channels,
                              ProcessingLog* log) {
  const Signal& o = *channels.at(origin_index);
  const std::optional<double> t0 = OnsetTime(o.time, o.value, threshold);
  if (!t0) {
    throw RatingError(
        fmt::format("{}: the response's '{}' never reaches the threshold, so it "
                    "cannot be put on the experiment's time axis",
                    rule_text,
                    o.name));
  }
  for (Signal* s : channels) ShiftTime(-*t0, &s->time);
  const std::string text =
      fmt::format("{}: the model's onset at {:.4g} ms of the simulation", rule_text, *t0 * 1e3);
  AppendStep(log, {"time_origin", text, fmt::format("onset_s={:.17g}", *t0)});
  return text;
}

Signal ProcessChannel(const Signal& raw, const Processing& spec, ProcessingLog* log) {
  Signal s = raw;
  if (spec.cfc) {
    CfcOptions filter;
    filter.cfc = *spec.cfc;
    if (spec.padding) filter.padding = *spec.padding;
    filter.pad_duration = spec.pad_duration;
    s = ApplyCfc(s, filter, log);
  }
  ProcessedSignal<double> p =
      ResampleAndWindow<double>({std::move(s.time), std::move(s.value)}, spec, log);
  s.time = std::move(p.time);
  s.value = std::move(p.value);
  return s;
}

}  // namespace biofid::validation
