#include "validation/responses/rating_window.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "validation/ratings/xy_path.h"
#include "validation/runner/runner.h"

namespace biofid::validation {
namespace {

// The span a time-history rating samples (band_reference.cc), or nothing.
bool SpanOf(const corridors::Corridor& c, double* t0, double* t1) {
  *t0 = -std::numeric_limits<double>::infinity();
  *t1 = std::numeric_limits<double>::infinity();
  auto narrow = [&](const Curve& k) {
    if (k.x.empty()) return;
    *t0 = std::max(*t0, k.x.front());
    *t1 = std::min(*t1, k.x.back());
  };
  if (const auto* band = std::get_if<corridors::TimeBand>(&c.shape)) {
    narrow(band->lower);
    narrow(band->upper);
    if (band->mean) narrow(*band->mean);
  } else if (const auto* set = std::get_if<corridors::SpecimenSet>(&c.shape)) {
    if (!set->time_history) return false;
    for (const Curve& k : set->curves) narrow(k);
  } else {
    return false;
  }
  return std::isfinite(*t0) && std::isfinite(*t1) && *t1 > *t0;
}

}  // namespace

std::vector<RatingWindow> RatingWindows(const LoadedTestCase& test, const std::string& channel) {
  std::vector<RatingWindow> out;
  const TestCase& s = test.spec;
  if (s.processing.interval && IsRatedChannel(s, channel)) {
    const Interval& i = *s.processing.interval;
    if (i.start || i.end) {
      out.push_back({.start = i.start.value_or(-std::numeric_limits<double>::infinity()),
                     .end = i.end.value_or(std::numeric_limits<double>::infinity()),
                     .what = "the test's evaluation interval (processing.interval)"});
    }
  }
  for (const RatingSpec& r : s.ratings) {
    if (r.method == "peak") continue;
    const CorridorSpec* spec = nullptr;
    for (const CorridorSpec& c : s.corridors) {
      if (c.id == r.corridor) spec = &c;
    }
    if (spec == nullptr || spec->x != "time" || spec->y != channel) continue;
    const LoadedCorridor* loaded = test.FindCorridor(spec->id);
    if (loaded == nullptr || !loaded->corridor) continue;  // no data: nothing is rated
    double t0 = 0, t1 = 0;
    if (!SpanOf(*loaded->corridor, &t0, &t1)) continue;
    // a run starts at the test's time zero: a digitised corridor that reaches left of it (Miller
    // 2013's start a few ms before) asks nothing of a response there, and the rating rates the
    // overlap, as for the built-in solver's response
    out.push_back({.start = std::max(t0, 0.0),
                   .end = t1,
                   .what = fmt::format("the {} '{}' ({} rating)",
                                       loaded->kind == "time_band" ? "time band" : "specimen set",
                                       spec->id,
                                       r.method)});
  }
  return out;
}

std::string CheckCoverage(const Signal& s, const std::vector<RatingWindow>& windows) {
  if (windows.empty() || s.size() < 2) return "";
  // the ratings' tolerance: a sample interval of the response at each end
  const double h0 = s.time[1] - s.time[0];
  const double h1 = s.time[s.size() - 1] - s.time[s.size() - 2];
  for (const RatingWindow& w : windows) {
    const bool starts_late = std::isfinite(w.start) && s.time.front() > w.start + h0;
    const bool ends_early = std::isfinite(w.end) && s.time.back() < w.end - h1;
    if (!starts_late && !ends_early) continue;
    auto ms = [](double t) { return std::isfinite(t) ? fmt::format("{:g} ms", t * 1e3) : "-"; };
    return fmt::format(
        "the response covers {} to {}, shorter than the rating window: {} runs from {} to {}",
        ms(s.time.front()),
        ms(s.time.back()),
        w.what,
        ms(w.start),
        ms(w.end));
  }
  return "";
}

std::vector<CutOffCrossPlot> CheckCrossPlots(const LoadedTestCase& test,
                                             const std::vector<Signal>& channels) {
  auto find = [&](const std::string& name) -> const Signal* {
    for (const Signal& s : channels) {
      if (s.name == name && s.size() >= 2) return &s;
    }
    return nullptr;
  };
  std::vector<CutOffCrossPlot> out;
  for (const CorridorSpec& spec : test.spec.corridors) {
    const bool rated = std::any_of(test.spec.ratings.begin(),
                                   test.spec.ratings.end(),
                                   [&](const RatingSpec& r) { return r.corridor == spec.id; });
    const LoadedCorridor* loaded = test.FindCorridor(spec.id);
    if (!rated || spec.x == "time" || loaded == nullptr || !loaded->corridor) continue;
    // a prescribed x ends where the setup ends it (a deflection-controlled test at its peak)
    if (test.experiment) {
      const auto prescribed = test.experiment->prescribed_channels();
      if (std::find(prescribed.begin(), prescribed.end(), spec.x) != prescribed.end()) continue;
    }
    const auto* band = std::get_if<corridors::XyBand>(&loaded->corridor->shape);
    const Signal* x = find(spec.x);
    const Signal* y = find(spec.y);
    if (band == nullptr || x == nullptr || y == nullptr) continue;
    const std::string why = CutOffRatedPart(x->value, y->value, *band);
    if (why.empty()) continue;
    const bool loading = RatedPartOf(*band) == corridors::XyPart::kLoading;
    out.push_back({.channel = loading ? spec.x : spec.y,
                   .why = fmt::format("x-y corridor '{}': {}", spec.id, why)});
  }
  return out;
}

}  // namespace biofid::validation
