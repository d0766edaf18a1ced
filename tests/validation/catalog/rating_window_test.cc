// The rating window, the time origin and prescribed channels on the runner's one rating path
// (validation/runner/rate.h): a peak after the reference ends is not taken unless the window
// says so, the window cuts the response and the corridor alike and is recorded, the onset is
// found the same way in any record, and a channel the setup prescribes is never scored.
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "core/diagnostics.h"
#include "validation/processing/time_origin.h"
#include "validation/runner/rate.h"

namespace biofid::validation {
namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

// A half-sine force of 3 kN between 10 and 50 ms, then (after "fracture") a 9 kN spike at 80 ms.
ChannelResult Force() {
  ChannelResult c{.name = "force", .dimension = Dimension::Force()};
  c.response = {.name = "force", .dimension = Dimension::Force()};
  for (int i = 0; i <= 1000; ++i) {
    const double t = 1e-4 * i;
    const double u = (t - 0.01) / 0.04;
    double f = u > 0 && u < 1 ? 3000.0 * std::sin(std::numbers::pi * u) : 0.0;
    if (std::abs(t - 0.08) < 5e-5) f = 9000.0;
    c.response.time.push_back(t);
    c.response.value.push_back(f);
  }
  return c;
}

// A band around the half-sine's mean, published from 0 to 60 ms.
CorridorResult Band() {
  Curve lo{.name = "lower", .x_dimension = Dimension::Time(), .y_dimension = Dimension::Force()};
  Curve hi = lo, mean = lo;
  hi.name = "upper";
  mean.name = "mean";
  for (int i = 0; i <= 60; ++i) {
    const double t = 1e-3 * i, u = (t - 0.01) / 0.04;
    const double f = u > 0 && u < 1 ? 3000.0 * std::sin(std::numbers::pi * u) : 0.0;
    lo.x.push_back(t), hi.x.push_back(t), mean.x.push_back(t);
    lo.y.push_back(f - 300), hi.y.push_back(f + 300), mean.y.push_back(f);
  }
  return {.id = "band",
          .kind = "time_band",
          .x = "time",
          .y = "force",
          .corridor = corridors::Corridor{
              .id = "band",
              .x_dimension = Dimension::Time(),
              .y_dimension = Dimension::Force(),
              .shape = corridors::TimeBand{.lower = lo, .upper = hi, .mean = mean}}};
}

double Sub(const RatingResult& r, const std::string& name) {
  for (const SubScore& s : r.subscores) {
    if (s.name == name) return s.value;
  }
  FAIL("no subscore " << name);
  return 0;
}

TEST_CASE("the default window is the reference's span: a peak after it is not taken") {
  const std::vector<ChannelResult> channels = {Force()};
  const CorridorResult band = Band();
  const RatingSpec peak{.method = "peak", .corridor = "band"};
  const RatingOutcome in = RateOne(peak, {.corridor = &band}, channels, {.origin = "t.yaml"});
  REQUIRE(in.result);
  CHECK_THAT(Sub(*in.result, "peak_value_si"), WithinAbs(3000.0, 1e-6));
  REQUIRE(in.rated);
  CHECK(in.rated->start == 0.0);
  CHECK_THAT(in.rated->end, WithinAbs(0.06, 1e-12));
  CHECK_THAT(in.result->parameters, Contains("window=reference .. reference"));
  // a window declared to the response's end takes the spike, and says so
  const RatingOutcome all =
      RateOne(peak,
              {.corridor = &band},
              channels,
              {.origin = "t.yaml", .window = RatingWindowSpec{.start = {}, .end = "response"}});
  CHECK_THAT(Sub(*all.result, "peak_value_si"), WithinAbs(9000.0, 1e-6));
  CHECK_THAT(all.rated->end, WithinAbs(0.1, 1e-12));
  CHECK(all.result->parameters_hash != in.result->parameters_hash);
  // to the response's peak, before the reference's end: the half-sine's crest at 30 ms
  const RatingOutcome to_peak = RateOne(
      {.method = "iso18571", .corridor = "band"},
      {.corridor = &band},
      channels,
      {.origin = "t.yaml", .window = RatingWindowSpec{.start = {}, .end = "response_peak"}});
  CHECK_THAT(to_peak.rated->end, WithinAbs(0.03, 1e-4));
}

TEST_CASE("a window that cannot be resolved is bad input naming the key") {
  const std::vector<ChannelResult> channels = {Force()};
  const CorridorResult band = Band();
  CHECK_THROWS_WITH(RateOne({.method = "peak", .corridor = "band"},
                            {.corridor = &band},
                            channels,
                            {.origin = "t.yaml",
                             .window = RatingWindowSpec{.start = {}, .end = "response_failure"}}),
                    Contains("fractured"));
  CHECK_THROWS_WITH(
      RateOne({.method = "peak", .corridor = "band"},
              {.corridor = &band},
              channels,
              {.origin = "t.yaml", .window = RatingWindowSpec{.start = "40 ms", .end = "20 ms"}}),
      Contains("t.yaml"));
  CHECK_THROWS_WITH(
      RateOne({.method = "peak", .corridor = "band"},
              {.corridor = &band},
              channels,
              {.origin = "t.yaml", .window = RatingWindowSpec{.start = "soon", .end = {}}}),
      Contains("window.start"));
}

TEST_CASE("a channel the setup prescribes is not scored") {
  ChannelResult deflection = Force();
  deflection.name = "deflection";
  CorridorResult band = Band();
  band.y = "deflection";
  const std::vector<ChannelResult> channels = {deflection};
  CHECK_THROWS_WITH(RateOne({.method = "peak", .corridor = "band"},
                            {.corridor = &band},
                            channels,
                            {.origin = "t.yaml", .window = {}, .prescribed = {"deflection"}}),
                    Contains("t.yaml") && Contains("the setup prescribes this channel"));
}

TEST_CASE("the onset is interpolated between the samples around the threshold, in any record") {
  // a ramp of 1 kN/ms sampled every 0.3 ms, from -2 ms: |F| reaches 0.5 kN at 0.5 ms
  std::vector<double> t, f;
  for (int i = 0; i < 30; ++i) {
    t.push_back(-2e-3 + 3e-4 * i);
    f.push_back(std::max(0.0, 1e6 * t.back()));
  }
  const auto onset = OnsetTime(t, f, 500.0);
  REQUIRE(onset);
  CHECK_THAT(*onset, WithinAbs(5e-4, 1e-15));
  // the same record shifted by 7 ms has its onset 7 ms later: the origin follows the record
  std::vector<double> later = t;
  ShiftTime(7e-3, &later);
  CHECK_THAT(*OnsetTime(later, f, 500.0) - *onset, WithinAbs(7e-3, 1e-15));
  // negative forces count by magnitude; a record that never reaches it has no onset
  std::vector<double> negative = f;
  for (double& v : negative) v = -v;
  CHECK_THAT(*OnsetTime(t, negative, 500.0), WithinAbs(5e-4, 1e-15));
  CHECK_FALSE(OnsetTime(t, f, 1e9));
}

}  // namespace
}  // namespace biofid::validation
