// Injury criteria on hand-computed cases (closed forms), sources and bad input.
#include <cmath>
#include <functional>
#include <numbers>

#include <catch2/catch.hpp>

#include "core/diagnostics.h"
#include "validation/injury/head.h"
#include "validation/injury/lower_extremity.h"
#include "validation/injury/neck.h"
#include "validation/injury/thorax.h"

namespace biofid::validation::injury {
namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

constexpr double kG = 9.80665;

Signal Sample(
    double t0, double t1, double dt, Dimension d, const std::function<double(double)>& f) {
  Signal s{.name = "s", .dimension = d};
  for (double t = t0; t <= t1 + 1e-12; t += dt) {
    s.time.push_back(t);
    s.value.push_back(f(t));
  }
  return s;
}

// HIC of the half-sine A sin(pi t / T) over symmetric windows of width w (closed form):
//   w ((2 A T / (pi w)) sin(pi w / (2 T)))^2.5
double HalfSineHic(double a, double duration, double w) {
  const double mean =
      2 * a * duration / (std::numbers::pi * w) * std::sin(std::numbers::pi * w / (2 * duration));
  return w * std::pow(mean, 2.5);
}

double MaxHalfSineHic(double a, double duration, double window, double* best_w) {
  // unimodal in w (optimum at tan(x)/x = 5/3, x = pi w / 2T): golden section on (0, min(T, W)]
  double lo = 1e-9, hi = std::min(duration, window);
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int i = 0; i < 200; ++i) {
    const double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    (HalfSineHic(a, duration, x1) < HalfSineHic(a, duration, x2) ? lo : hi) =
        (HalfSineHic(a, duration, x1) < HalfSineHic(a, duration, x2) ? x1 : x2);
  }
  *best_w = 0.5 * (lo + hi);
  return HalfSineHic(a, duration, *best_w);
}

TEST_CASE("HIC of a half-sine matches the closed form, window-limited or not") {
  // 10 us sampling: the trapezoids' chord error on the sine is ~2e-7 of HIC
  const double a = 60.0, duration = 0.030, start = 0.0012345;  // start off the sample grid
  const Signal s = Sample(0, 0.06, 1e-5, Dimension::Acceleration(), [&](double t) {
    const double u = (t - start) / duration;
    return u > 0 && u < 1 ? a * kG * std::sin(std::numbers::pi * u) : 0.0;
  });
  double w36 = 0, w15 = 0;
  const double hic36 = MaxHalfSineHic(a, duration, 0.036, &w36);
  const double hic15 = MaxHalfSineHic(a, duration, 0.015, &w15);
  CHECK_THAT(w36, WithinRel(0.668 * duration, 0.01));  // the unconstrained optimum
  CHECK_THAT(w15, WithinAbs(0.015, 1e-9));             // limited by the window
  const CriterionResult r36 = CalcHic(s, 0.036);
  const CriterionResult r15 = CalcHic(s, 0.015);
  CHECK(r36.criterion == "HIC36");
  CHECK(r15.criterion == "HIC15");
  CHECK_THAT(r36.value, WithinRel(hic36, 1e-6));
  CHECK_THAT(r15.value, WithinRel(hic15, 1e-6));
  // the window is centred on the peak
  CHECK_THAT(0.5 * (r15.time + r15.time_end), WithinAbs(start + duration / 2, 1e-6));
  CHECK_THAT(r15.time_end - r15.time, WithinAbs(0.015, 1e-9));
  // risk: NHTSA lognormal
  REQUIRE(r15.risks.size() == 1);
  CHECK_THAT(r15.risks[0].probability,
             WithinAbs(NormalCdf((std::log(r15.value) - 7.45231) / 0.73998), 1e-15));
  CHECK_THAT(r15.risks[0].source, Contains("7.45231"));
  CHECK(r15.limits.at(0).value == 700);
}

TEST_CASE("HIC bad input is refused") {
  Signal s = Sample(0, 0.01, 1e-4, Dimension::Acceleration(), [](double) { return 1.0; });
  s.value[3] = std::nan("");
  CHECK_THROWS_WITH(CalcHic(s, 0.015), Contains("sample 3"));
  Signal f = Sample(0, 0.01, 1e-4, Dimension::Force(), [](double) { return 1.0; });
  CHECK_THROWS_WITH(CalcHic(f, 0.015), Contains("mismatched units"));
  CHECK_THROWS_AS(CalcHic(Signal{.name = "e", .dimension = Dimension::Acceleration()}, 0.015),
                  InputError);
  CHECK(
      CalcHic(Sample(0, 0.01, 1e-4, Dimension::Acceleration(), [](double) { return -5.0; }), 0.015)
          .value == 0.0);
}

TEST_CASE("3 ms clip: the level exceeded for a cumulative 3 ms") {
  // triangle to 80 g at 10 ms and back at 20 ms: time above c is 20 ms (1 - c/80 g)
  const Signal tri = Sample(0, 0.03, 1e-4, Dimension::Acceleration(), [](double t) {
    return t < 0.01 ? 8000 * t * kG : (t < 0.02 ? 8000 * (0.02 - t) * kG : 0.0);
  });
  const CriterionResult c = CalcClip(tri);
  CHECK_THAT(c.value, WithinRel(80 * (1 - 3.0 / 20.0), 1e-6));
  CHECK(c.unit == "g");
  // two separate 2 ms plateaus of 50 g count together (cumulative, FMVSS 208)
  const Signal two = Sample(0, 0.03, 1e-5, Dimension::Acceleration(), [](double t) {
    return ((t > 0.005 && t < 0.007) || (t > 0.015 && t < 0.017)) ? 50 * kG : 0.0;
  });
  CHECK_THAT(CalcClip(two).value, WithinRel(50.0, 1e-3));
}

TEST_CASE("chest deflection and the viscous criterion on a constant-rate compression") {
  // D = 2 m/s * t up to 25 ms: V = 2 m/s exactly (5-point formula), VC peaks at the last rated
  // sample
  const Signal d = Sample(0, 0.025, 1e-4, Dimension::Length(), [](double t) { return 2.0 * t; });
  const CriterionResult vc = CalcViscousCriterion(d);
  const double d_last = d.value[d.size() - 3];
  CHECK_THAT(vc.value, WithinRel(1.3 * 2.0 * d_last / 0.229, 1e-9));
  const CriterionResult cd = CalcChestDeflection(d);
  CHECK_THAT(cd.value, WithinRel(50.0, 1e-9));
  CHECK_THAT(cd.risks.at(0).probability,
             WithinAbs(1.0 / (1.0 + std::exp(10.5456 - 1.568 * std::pow(50.0, 0.4612))), 1e-12));
  CHECK_THROWS_WITH(
      CalcViscousCriterion(Sample(0, 3e-4, 1e-4, Dimension::Length(), [](double) { return 0.0; })),
      Contains("at least 5"));
}

TEST_CASE("Nij picks the load case and its intercepts") {
  auto one = [](double v, Dimension d) {
    return Signal{.name = "x", .dimension = d, .time = {0.0}, .value = {v}};
  };
  const CriterionResult ntf = CalcNij(one(3403, Dimension::Force()), one(155, Dimension::Moment()));
  CHECK_THAT(ntf.value, WithinAbs(1.0, 1e-12));
  CHECK(ntf.notes.at(0) == "load case NTF");
  const CriterionResult nce =
      CalcNij(one(-3080, Dimension::Force()), one(-67.5, Dimension::Moment()));
  CHECK_THAT(nce.value, WithinAbs(1.0, 1e-12));
  CHECK(nce.notes.at(0) == "load case NCE");
  CHECK_THAT(nce.risks.at(0).probability,
             WithinAbs(1.0 / (1.0 + std::exp(3.2269 - 1.9688)), 1e-15));
  CHECK_THROWS_WITH(CalcNij(one(1, Dimension::Force()), one(1, Dimension::Force())),
                    Contains("mismatched units"));
}

TEST_CASE("RTI uses Kuppa's constants (12 kN, 240 N m), not the swapped ones") {
  auto one = [](double v, Dimension d) {
    return Signal{.name = "x", .dimension = d, .time = {0.0}, .value = {v}};
  };
  // 6 kN compression, moments 72 and 96 N m (resultant 120): 0.5 + 0.5
  const CriterionResult rti = CalcRevisedTibiaIndex(
      one(6000, Dimension::Force()), one(72, Dimension::Moment()), one(96, Dimension::Moment()));
  CHECK_THAT(rti.value, WithinAbs(1.0, 1e-12));
  CHECK_THAT(rti.source, Contains("swapped"));
  // tension does not count
  CHECK_THAT(CalcRevisedTibiaIndex(one(-6000, Dimension::Force()),
                                   one(72, Dimension::Moment()),
                                   one(96, Dimension::Moment()))
                 .value,
             WithinAbs(0.5, 1e-12));
  // Tibia Index: 112.5 N m and 17.95 kN
  CHECK_THAT(CalcTibiaIndex(one(-17950, Dimension::Force()),
                            one(112.5, Dimension::Moment()),
                            one(0, Dimension::Moment()))
                 .value,
             WithinAbs(1.0, 1e-12));
}

TEST_CASE("femur force, knee limits on the sliding scale, neck elongation, BrIC") {
  const Signal f = Sample(0, 0.01, 1e-3, Dimension::Force(), [](double t) { return 5e5 * t; });
  const CriterionResult fr = CalcFemurForce(f);
  CHECK_THAT(fr.value, WithinAbs(5.0, 1e-9));
  CHECK_THAT(fr.risks.at(0).probability,
             WithinAbs(1.0 / (1.0 + std::exp(5.7949 - 0.5196 * 5.0)), 1e-12));

  const Signal shear =
      Sample(0, 0.01, 1e-3, Dimension::Length(), [](double t) { return -0.475 * t; });
  const Signal bend = Sample(0, 0.01, 1e-3, Dimension::Angle(), [](double t) {
    return 10.0 * std::numbers::pi / 180.0 * t / 0.01;
  });
  const KneeResult k = CalcKnee(shear, bend);
  CHECK_THAT(k.shear.value, WithinAbs(4.75, 1e-9));
  CHECK_THAT(k.shear_score, WithinAbs(0.5, 1e-9));
  CHECK_THAT(k.bending.value, WithinAbs(10.0, 1e-9));
  CHECK(k.bending_score == 1.0);
  CHECK(SlidingScore(20.0, {15.0, 15.0}) == 0.0);

  const Signal len =
      Sample(0, 0.1, 1e-3, Dimension::Length(), [](double t) { return 0.1 + 0.39 * t; });
  CHECK_THAT(CalcNeckElongation(len).value, WithinAbs(39.0, 1e-9));

  const Signal wx =
      Sample(0, 0.01, 1e-3, Dimension::AngularVelocity(), [](double t) { return -6625.0 * t; });
  const Signal zero =
      Sample(0, 0.01, 1e-3, Dimension::AngularVelocity(), [](double) { return 0.0; });
  const CriterionResult b = CalcBric(wx, zero, zero);
  CHECK_THAT(b.value, WithinAbs(1.0, 1e-12));
  CHECK_THAT(b.risks.at(1).probability,
             WithinAbs(1 - std::exp(-std::pow(0.477 / 0.324, 1.8)), 1e-12));
  CHECK(b.risks.at(1).level == "AIS2+");
}

}  // namespace
}  // namespace biofid::validation::injury

namespace biofid::validation::injury {
namespace {

TEST_CASE("HIC refuses a window search that would run for minutes") {
  Signal s{.name = "1 MHz for 1 s", .dimension = Dimension::Acceleration()};
  s.time.resize(1000001);
  s.value.assign(s.time.size(), 0.0);
  for (size_t i = 0; i < s.time.size(); ++i) s.time[i] = static_cast<double>(i) * 1e-6;
  CHECK_THROWS_WITH(CalcHic(s, 0.036), Contains("resample to 10-20 kHz"));
}

}  // namespace
}  // namespace biofid::validation::injury
