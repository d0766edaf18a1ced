// Ratings against corridors: band ISO/TS 18571 (time and x-y), containment, peak, CORA,
// BioRank and the Rate() dispatcher, with hand-computed cases.
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "core/diagnostics.h"
#include "validation/ratings/biorank.h"
#include "validation/ratings/cora.h"
#include "validation/ratings/iso18571.h"
#include "validation/ratings/peak.h"
#include "validation/ratings/rate.h"
#include "validation/ratings/xy_path.h"

namespace biofid::validation {
namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using corridors::Corridor;

constexpr double kDt = 1e-4;

double PulseAt(double t, double scale, double delay) {
  const double u = (t - 0.005 - delay) / 0.04;
  return u > 0 && u < 1 ? scale * 3000.0 * std::sin(std::numbers::pi * u) : 0.0;
}

Signal Pulse(double scale, double delay, size_t n = 601) {
  Signal s{.name = "response", .dimension = Dimension::Force()};
  for (size_t i = 0; i < n; ++i) {
    s.time.push_back(static_cast<double>(i) * kDt);
    s.value.push_back(PulseAt(s.time.back(), scale, delay));
  }
  return s;
}

Curve AsCurve(const Signal& s, double offset, const std::string& name) {
  Curve c{.name = name, .x_dimension = Dimension::Time(), .y_dimension = s.dimension};
  c.x = s.time;
  for (double v : s.value) c.y.push_back(v + offset);
  return c;
}

Corridor TimeBandAround(const Signal& mean, double half_width, bool with_mean) {
  corridors::TimeBand b{.lower = AsCurve(mean, -half_width, "lower"),
                        .upper = AsCurve(mean, half_width, "upper")};
  if (with_mean) b.mean = AsCurve(mean, 0, "mean");
  return Corridor{.id = "force",
                  .x_dimension = Dimension::Time(),
                  .y_dimension = Dimension::Force(),
                  .shape = b};
}

double Sub(const RatingResult& r, const std::string& name) {
  for (const SubScore& s : r.subscores) {
    if (s.name == name) return s.value;
  }
  FAIL("no subscore " << name);
  return 0;
}

TEST_CASE("iso18571 against a band rates its published mean exactly as the standard does") {
  const Signal ref = Pulse(1.0, 0), cand = Pulse(1.15, 1e-3);
  // a band much wider than the standard's inner corridor: the standard ignores the band
  const Corridor c = TimeBandAround(ref, 0.4 * 3000.0, true);
  const RatingResult iso = Rate("iso18571", {.response = &cand, .corridor = &c}, {});
  const RatingResult plain = RateIso18571(ref, cand, {});
  for (const char* k : {"Z", "EP", "EM", "ES", "R"}) {
    INFO(k);
    CHECK(Sub(iso, k) == Sub(plain, k));
  }
  CHECK_THAT(iso.parameters, Contains("reference_curve=mean"));
  // the band variant is a different number under a different name
  const RatingResult band = Rate("iso18571_band", {.response = &cand, .corridor = &c}, {});
  CHECK(Sub(band, "Z") > Sub(iso, "Z"));
}

TEST_CASE("a band equal to the standard's inner corridor rates as the standard does") {
  const Signal ref = Pulse(1.0, 0), cand = Pulse(1.15, 1e-3);
  const Corridor c = TimeBandAround(ref, 0.05 * 3000.0, true);
  const RatingResult band = Rate("iso18571_band", {.response = &cand, .corridor = &c}, {});
  const RatingResult plain = RateIso18571(ref, cand, {});
  for (const char* k : {"Z", "EP", "EM", "ES", "R"}) {
    INFO(k);
    CHECK_THAT(Sub(band, k), WithinAbs(Sub(plain, k), 1e-12));
  }
  CHECK_THAT(band.parameters, Contains("inner_corridor=band"));
  CHECK(band.parameters_hash != plain.parameters_hash);
}

TEST_CASE("inside the band the corridor score is 1, the midline is the reference without a mean") {
  const Signal ref = Pulse(1.0, 0);
  const Corridor c = TimeBandAround(ref, 600.0, false);
  const Signal inside = Pulse(1.1, 0);  // at most 300 N from the midline
  const RatingResult r = Rate("iso18571_band", {.response = &inside, .corridor = &c}, {});
  CHECK(Sub(r, "Z") == 1.0);
  CHECK_THAT(r.parameters, Contains("reference_curve=midline"));
  // the standard has no reference curve in a band without a mean: it refuses, unless asked
  CHECK_THROWS_WITH(Rate("iso18571", {.response = &inside, .corridor = &c}, {}),
                    Contains("no mean curve") && Contains("iso18571_band"));
  const RatingResult mid =
      Rate("iso18571", {.response = &inside, .corridor = &c}, {{"reference", "midline"}});
  CHECK_THAT(mid.parameters,
             Contains("reference_curve=midline") && Contains("not a published mean"));
  CHECK(Sub(mid, "Z") < 1.0);
  const RatingResult k = Rate("containment", {.response = &inside, .corridor = &c}, {});
  CHECK(k.score == 1.0);
}

TEST_CASE("containment is the fraction of the time inside the band") {
  // band [0, 1] for 0..100 ms; the response is 0.5 for the first 40 ms, then 2
  Signal r{.name = "r", .dimension = Dimension::Force()};
  for (size_t i = 0; i <= 1000; ++i) {
    r.time.push_back(static_cast<double>(i) * kDt);
    r.value.push_back(r.time.back() <= 0.04 + 1e-12 ? 0.5 : 2.0);
  }
  Curve lo{.name = "lo", .x = {0, 0.1}, .y = {0, 0}}, hi{.name = "hi", .x = {0, 0.1}, .y = {1, 1}};
  const Corridor c{.id = "c",
                   .x_dimension = Dimension::Time(),
                   .y_dimension = Dimension::Force(),
                   .shape = corridors::TimeBand{.lower = lo, .upper = hi}};
  const RatingResult k = Rate("containment", {.response = &r, .corridor = &c}, {});
  // samples 0..400 inside: trapezoid weights give 400.5 of 1000 intervals
  CHECK_THAT(k.score, WithinAbs(0.4005, 1e-12));
}

TEST_CASE("specimen sets become mean -+ SD, BioRank counts the distance in SDs") {
  corridors::SpecimenSet set{.time_history = true};
  for (double s : {0.9, 1.0, 1.1}) set.curves.push_back(AsCurve(Pulse(s, 0), 0, "pmhs"));
  const Corridor c{
      .id = "c", .x_dimension = Dimension::Time(), .y_dimension = Dimension::Force(), .shape = set};
  // SD of {0.9, 1, 1.1} = 0.1, so the band is 0.9..1.1 times the pulse: the mean scores B = 0
  const Signal mean = Pulse(1.0, 0);
  const RatingResult b0 = Rate("biorank", {.response = &mean, .corridor = &c}, {});
  CHECK_THAT(Sub(b0, "B_rank"), WithinAbs(0.0, 1e-9));
  // the specimens' mean is the reference of ISO/TS 18571 and CORA
  CHECK_THAT(Rate("iso18571", {.response = &mean, .corridor = &c}, {}).score, WithinAbs(1.0, 1e-9));
  CHECK_THAT(Rate("cora", {.response = &mean, .corridor = &c}, {}).score, WithinAbs(1.0, 1e-9));
  CHECK_THAT(Rate("iso18571", {.response = &mean, .corridor = &c}, {}).parameters,
             Contains("reference=specimens\nspecimens=3"));
  CHECK_THAT(b0.score, WithinAbs(1.0, 1e-9));
  // mean + 1 SD everywhere: B = 1 -> 0.94; + 2 SD: B = 2 -> 0.80 (the grade follows the rank)
  const Signal one = Pulse(1.1, 0), two = Pulse(1.2, 0);
  const RatingResult b1 = Rate("biorank", {.response = &one, .corridor = &c}, {});
  const RatingResult b2 = Rate("biorank", {.response = &two, .corridor = &c}, {});
  CHECK_THAT(Sub(b1, "B_rank"), WithinAbs(1.0, 1e-9));
  CHECK_THAT(b1.score, WithinAbs(0.94, 1e-9));
  CHECK_THAT(Sub(b2, "B_rank"), WithinAbs(2.0, 1e-9));
  CHECK_THAT(b2.score, WithinAbs(0.80, 1e-9));
  CHECK_THAT(BioRankScore(3.0, {}), WithinAbs(0.58, 1e-12));
  CHECK(BioRankScore(7.0, {}) == 0.0);
  // containment with sd_factor 2 takes in mean + 1.5 SD
  const Signal mid = Pulse(1.15, 0);
  CHECK(Rate("containment", {.response = &mid, .corridor = &c}, {{"sd_factor", "2"}}).score == 1.0);
  // with 1 SD only the 20 of 60 ms before and after the pulse (all zero) are inside
  CHECK_THAT(Rate("containment", {.response = &mid, .corridor = &c}, {}).score,
             WithinAbs(20.0 / 60.0, 0.01));
}

TEST_CASE("peak: within X % of the corridor, defined by the nearer bound") {
  // band peaks at 2700 (lower) and 3300 (upper) N
  const Corridor c = TimeBandAround(Pulse(1.0, 0), 300.0, false);
  const Signal above = Pulse(1.21, 0);  // 3630 N = 10 % above the upper peak
  const RatingResult r = Rate("peak", {.response = &above, .corridor = &c}, {});
  CHECK_THAT(Sub(r, "value_deviation"), WithinAbs(0.10, 1e-9));
  CHECK_THAT(Sub(r, "peak_value"), WithinAbs(0.5, 1e-9));  // linear to 0 at 20 %
  CHECK(Sub(r, "within_tolerance") == 1.0);
  CHECK(Sub(r, "peak_time") == 1.0);
  CHECK_THAT(r.score, WithinAbs(0.75, 1e-9));
  const RatingResult strict = Rate(
      "peak", {.response = &above, .corridor = &c}, {{"tolerance", "5 %"}, {"rate_time", "false"}});
  CHECK(Sub(strict, "within_tolerance") == 0.0);
  CHECK(strict.score == 0.0);
  // a peak target with a time
  const Corridor t{.id = "p",
                   .x_dimension = Dimension::Time(),
                   .y_dimension = Dimension::Force(),
                   .shape = corridors::PeakTarget{.dimension = Dimension::Force(),
                                                  .mean = 3000,
                                                  .sd = 200,
                                                  .time_mean = 0.025,
                                                  .time_sd = 0.002}};
  const Signal ok = Pulse(1.05, 0);
  const RatingResult p = Rate("peak", {.response = &ok, .corridor = &t}, {});
  CHECK(p.score == 1.0);
  const Signal late = Pulse(1.0, 0.0075);  // peak at 32.5 ms: 0.5 ms past 27 ms + 20 %
  const RatingResult q = Rate("peak", {.response = &late, .corridor = &t}, {});
  CHECK_THAT(Sub(q, "time_deviation"), WithinAbs((0.0325 - 0.027) / 0.027, 1e-6));
}

TEST_CASE("x-y bands: containment and ISO/TS 18571 along arc length") {
  // a force-deflection band, loading only (y ~ x^1.5), y -+ 10 %
  Curve lo{.name = "lo", .x_dimension = Dimension::Length(), .y_dimension = Dimension::Force()};
  Curve hi = lo, mid = lo;
  hi.name = "hi";
  mid.name = "response";
  auto add = [&](double x, double y) {
    lo.x.push_back(x), lo.y.push_back(0.9 * y);
    hi.x.push_back(x), hi.y.push_back(1.1 * y);
    mid.x.push_back(x), mid.y.push_back(y);
  };
  for (int i = 0; i <= 50; ++i) add(0.001 * i, 5000 * std::pow(i / 50.0, 1.5));
  const Corridor c{.id = "fd",
                   .x_dimension = Dimension::Length(),
                   .y_dimension = Dimension::Force(),
                   .shape = corridors::XyBand{.lower = lo, .upper = hi}};
  CHECK(Rate("containment", {.response_xy = &mid, .corridor = &c}, {}).score == 1.0);
  const RatingResult iso = Rate("iso18571_band", {.response_xy = &mid, .corridor = &c}, {});
  CHECK(Sub(iso, "Z") == 1.0);
  // the midline (lower and upper each resampled along their own arc length) is close to mid
  CHECK(iso.score > 0.99);
  CHECK(iso.score < 1.0);
  // with mid as the published mean, the response is the reference: every score 1
  Corridor with_mean = c;
  std::get<corridors::XyBand>(with_mean.shape).mean = mid;
  const RatingResult exact =
      Rate("iso18571_band", {.response_xy = &mid, .corridor = &with_mean}, {});
  CHECK_THAT(exact.score, WithinAbs(1.0, 1e-12));
  CHECK_THAT(exact.parameters, Contains("phase=none"));
  CHECK_THAT(iso.parameters, Contains("normalised_arc_length"));
  // a stiffer response leaves the band
  Curve stiff = mid;
  for (double& y : stiff.y) y *= 1.3;
  const RatingResult s = Rate("iso18571_band", {.response_xy = &stiff, .corridor = &c}, {});
  CHECK(Sub(s, "Z") < 1.0);
  CHECK(s.score < iso.score);
  const RatingResult pk = Rate("peak", {.response_xy = &stiff, .corridor = &c}, {});
  CHECK_THAT(Sub(pk, "y_deviation"), WithinAbs(6500.0 / 5500.0 - 1.0, 1e-9));
  CHECK(Sub(pk, "x_deviation") == 0.0);
  // a loading corridor rates the response's loading: its unloading (here first at full force,
  // far outside the band, then back to zero) is not held against it; an overshoot beyond the
  // band's deflection is
  Curve unloading = mid;
  for (int i = 49; i >= 30; --i) unloading.x.push_back(0.001 * i), unloading.y.push_back(5000.0);
  for (int i = 29; i >= 0; --i) unloading.x.push_back(0.001 * i), unloading.y.push_back(0.0);
  CHECK(Rate("containment", {.response_xy = &unloading, .corridor = &c}, {}).score == 1.0);
  Curve overshoot = mid;
  for (int i = 51; i <= 60; ++i)
    overshoot.x.push_back(0.001 * i), overshoot.y.push_back(5000 * std::pow(i / 50.0, 1.5));
  CHECK(Rate("containment", {.response_xy = &overshoot, .corridor = &c}, {}).score < 0.95);
  // wrong units
  Curve angle = mid;
  angle.x_dimension = Dimension::Angle();
  CHECK_THROWS_WITH(Rate("containment", {.response_xy = &angle, .corridor = &c}, {}),
                    Contains("mismatched units"));
}

TEST_CASE("CORA: hand-computed sub-ratings of a scaled copy") {
  // C = 0.5 T: K = 1 at shift 0, size = 0.25, progression 1, phase 1
  const Signal t = Pulse(1.0, 0), h = Pulse(0.5, 0);
  const RatingResult r = Rate("cora", {.response = &h, .reference = &t}, {});
  CHECK(Sub(r, "shift_samples") == 0);
  CHECK_THAT(Sub(r, "EV"), WithinAbs(1.0, 1e-12));
  CHECK_THAT(Sub(r, "EG"), WithinAbs(0.25, 1e-12));
  CHECK(Sub(r, "EP") == 1.0);
  CHECK_THAT(Sub(r, "CC"), WithinAbs(0.5 + 0.25 * 0.25 + 0.25, 1e-12));
  // corridor: d = |T|/2, inner 150 N, outer 1500 N, K = 2
  double z = 0;
  for (double v : t.value) {
    const double d = 0.5 * std::abs(v);
    z += d <= 150 ? 1.0 : (d >= 1500 ? 0.0 : std::pow((1500 - d) / 1350, 2));
  }
  z /= static_cast<double>(t.size());
  CHECK_THAT(Sub(r, "Z"), WithinAbs(z, 1e-12));
  CHECK_THAT(r.score, WithinAbs(0.5 * z + 0.5 * Sub(r, "CC"), 1e-12));
  // a delay of 3 ms in 601 samples: phase ((0.12 N - 30) / (0.11 N))
  const Signal late = Pulse(1.0, 3e-3);
  const RatingResult p = Rate("cora", {.response = &late, .reference = &t}, {});
  CHECK(Sub(p, "shift_samples") == 30);
  CHECK_THAT(Sub(p, "EP"), WithinAbs((0.12 * 601 - 30) / (0.11 * 601), 1e-12));
  CHECK_THAT(Sub(p, "EV"), WithinAbs(1.0, 1e-9));
  CHECK(Rate("cora", {.response = &t, .reference = &t}, {}).score == 1.0);
  CHECK_THAT(p.parameters, Contains("k_v=10"));
}

TEST_CASE("the dispatcher names the method, the option and the shape it cannot rate") {
  const Signal t = Pulse(1.0, 0);
  const Corridor c = TimeBandAround(t, 300.0, true);
  CHECK_THROWS_WITH(Rate("iso1857", {.response = &t, .corridor = &c}, {}),
                    Contains("did you mean 'iso18571'"));
  CHECK_THROWS_WITH(Rate("iso18571", {.response = &t, .corridor = &c}, {{"kz", "2"}}),
                    Contains("unknown option"));
  const Corridor target{.id = "p",
                        .x_dimension = Dimension::Time(),
                        .y_dimension = Dimension::Force(),
                        .shape = corridors::PeakTarget{.dimension = Dimension::Force(), .mean = 1}};
  CHECK_THROWS_WITH(Rate("biorank", {.response = &t, .corridor = &target}, {}),
                    Contains("cannot rate against a peak target"));
  CHECK_THROWS_WITH(Rate("iso18571", {.response = &t}, {}), Contains("exactly one"));
  Signal moment = t;
  moment.dimension = Dimension::Moment();
  CHECK_THROWS_WITH(Rate("cora", {.response = &moment, .corridor = &c}, {}),
                    Contains("mismatched units"));
  Diagnostics diag;
  CheckRatingOptions("cora", {{"k_v", "10"}, {"gv", "1"}}, "x.yaml", &diag);
  CHECK(diag.size() == 1);
  CheckRatingOptions("peak", {{"tolerance", "-1"}}, "x.yaml", &diag);
  CHECK(diag.size() == 2);
  for (const std::string& m : RatingMethodNames()) {
    Diagnostics ok;
    CheckRatingOptions(m, {}, "x.yaml", &ok);
    CHECK(ok.empty());
  }
}

TEST_CASE("a response that covers only part of the corridor is rated there, with a warning") {
  const Corridor c = TimeBandAround(Pulse(1.0, 0, 601), 300.0, true);
  const Signal short_response = Pulse(1.0, 0, 301);
  const RatingResult r = Rate("iso18571", {.response = &short_response, .corridor = &c}, {});
  REQUIRE_FALSE(r.warnings.empty());
  CHECK_THAT(r.warnings.front(), Contains("covers only"));
  CHECK(Sub(r, "samples") == 301);
}

TEST_CASE("a band built from specimens takes its peak-time target from the specimens' peaks") {
  // three specimens peaking at 20, 25 and 30 ms; their mean -+ SD band peaks at one instant
  corridors::SpecimenSet set{.time_history = true};
  for (double delay : {-0.005, 0.0, 0.005})
    set.curves.push_back(AsCurve(Pulse(1.0, delay), 0, "s"));
  const Signal mean = Pulse(1.0, 0);
  const Corridor band = TimeBandAround(mean, 100.0, true);
  const Signal late = Pulse(1.0, 0.003);  // peaks at 28 ms: 12 % after the band's peak
  const RatingResult from_band = Rate("peak", {.response = &late, .corridor = &band}, {});
  const RatingResult from_specimens =
      Rate("peak", {.response = &late, .corridor = &band, .specimens = &set}, {});
  CHECK(Sub(from_band, "peak_time") < 1.0);
  CHECK(Sub(from_specimens, "peak_time") == 1.0);  // inside 25 ms -+ 5 ms
  CHECK(from_specimens.parameters_hash != from_band.parameters_hash);
}

TEST_CASE("an x-y end cap that curls back in x by digitising noise stays a loading corridor") {
  // loading band y ~ x^1.5 to 50 mm; both boundaries end curling back by 0.4 mm at full force
  Curve lo{.name = "lo", .x_dimension = Dimension::Length(), .y_dimension = Dimension::Force()};
  Curve hi = lo;
  hi.name = "hi";
  for (int i = 0; i <= 50; ++i) {
    const double x = 0.001 * i, y = 5000 * std::pow(i / 50.0, 1.5);
    lo.x.push_back(x), lo.y.push_back(0.9 * y);
    hi.x.push_back(x), hi.y.push_back(1.1 * y);
  }
  lo.x.push_back(0.0496), lo.y.push_back(0.9 * 4990);
  hi.x.push_back(0.0496), hi.y.push_back(1.1 * 4990);
  corridors::XyBand xy{.lower = lo, .upper = hi};
  CHECK(RatedPartOf(xy) == corridors::XyPart::kLoading);
  // a response inside the band while loading, then unloading to zero (outside the band)
  Curve response{
      .name = "r", .x_dimension = Dimension::Length(), .y_dimension = Dimension::Force()};
  for (int i = 0; i <= 50; ++i) {
    response.x.push_back(0.001 * i), response.y.push_back(5000 * std::pow(i / 50.0, 1.5));
  }
  for (int i = 49; i >= 0; --i) response.x.push_back(0.001 * i), response.y.push_back(100.0 * i);
  const Corridor c{.id = "fd",
                   .x_dimension = Dimension::Length(),
                   .y_dimension = Dimension::Force(),
                   .shape = xy};
  CHECK(Rate("containment", {.response_xy = &response, .corridor = &c}, {}).score == 1.0);
  // declared as covering unloading, the unloading is rated (and is outside the band)
  Corridor declared = c;
  std::get<corridors::XyBand>(declared.shape).rated_part = corridors::XyPart::kLoadingAndUnloading;
  CHECK(RatedPartOf(std::get<corridors::XyBand>(declared.shape)) ==
        corridors::XyPart::kLoadingAndUnloading);
}

TEST_CASE("a response that ends before the rated part is over is named as cut off") {
  // a loading band y ~ x^1.5 to 50 mm, and one that covers unloading (back to 20 % force)
  Curve lo{.name = "lo", .x_dimension = Dimension::Length(), .y_dimension = Dimension::Force()};
  Curve hi = lo;
  for (int i = 0; i <= 50; ++i) {
    const double x = 0.001 * i, y = 5000 * std::pow(i / 50.0, 1.5);
    lo.x.push_back(x), lo.y.push_back(0.9 * y);
    hi.x.push_back(x), hi.y.push_back(1.1 * y);
  }
  const corridors::XyBand loading{.lower = lo, .upper = hi};
  corridors::XyBand unloading = loading;
  for (int i = 49; i >= 30; --i) {
    for (Curve* c : {&unloading.lower, &unloading.upper}) {
      c->x.push_back(0.001 * i), c->y.push_back(c->y.back() - 200.0);
    }
  }
  REQUIRE(RatedPartOf(unloading) == corridors::XyPart::kLoadingAndUnloading);
  // a whole run: loading to 50 mm, then unloading to zero force
  std::vector<double> x, y;
  for (int i = 0; i <= 50; ++i) x.push_back(0.001 * i), y.push_back(5000 * std::pow(i / 50.0, 1.5));
  for (int i = 49; i >= 0; --i) x.push_back(0.001 * i), y.push_back(100.0 * i);
  CHECK(CutOffRatedPart(x, y, loading).empty());
  CHECK(CutOffRatedPart(x, y, unloading).empty());
  // stopped at 20 mm, still loading: both corridors' parts are cut off
  const std::vector<double> x_cut(x.begin(), x.begin() + 21), y_cut(y.begin(), y.begin() + 21);
  CHECK_THAT(CutOffRatedPart(x_cut, y_cut, loading),
             Contains("still loading") && Contains("0.02 m"));
  CHECK_THAT(CutOffRatedPart(x_cut, y_cut, unloading), Contains("unloading"));
  // stopped while unloading, at 3000 N: the loading part is whole, the unloading is not
  const std::vector<double> x_mid(x.begin(), x.begin() + 71), y_mid(y.begin(), y.begin() + 71);
  CHECK(CutOffRatedPart(x_mid, y_mid, loading).empty());
  CHECK_THAT(CutOffRatedPart(x_mid, y_mid, unloading), Contains("3000 N"));
  // a deflection that holds its largest value to the end (a plateau) is not cut off
  std::vector<double> held = x_cut;
  held.push_back(held.back());
  CHECK(CutOffRatedPart(held, y_cut, loading).empty());
}

}  // namespace
}  // namespace biofid::validation
