// Signal processing: CFC filter conformance (analytic gain, impulse, step, J211 coefficients),
// padding policies, resampling, evaluation interval, alignment, bad input.
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "core/diagnostics.h"
#include "validation/processing/align.h"
#include "validation/processing/cfc_filter.h"
#include "validation/processing/interval.h"
#include "validation/processing/resample.h"

namespace biofid::validation {
namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

Signal Make(size_t n, double dt, double (*f)(double), Dimension d = Dimension::Force()) {
  Signal s{.name = "s", .dimension = d};
  for (size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    s.time.push_back(t);
    s.value.push_back(f(t));
  }
  return s;
}

// Amplitude of the sine at `f` in v[a, b) by least squares against sin and cos.
double Amplitude(const Signal& s, double f, size_t a, size_t b) {
  double ss = 0, cc = 0, sc = 0, ys = 0, yc = 0;
  for (size_t i = a; i < b; ++i) {
    const double w = 2 * std::numbers::pi * f * s.time[i];
    const double si = std::sin(w), ci = std::cos(w);
    ss += si * si;
    cc += ci * ci;
    sc += si * ci;
    ys += s.value[i] * si;
    yc += s.value[i] * ci;
  }
  const double det = ss * cc - sc * sc;
  const double A = (ys * cc - yc * sc) / det, B = (yc * ss - ys * sc) / det;
  return std::hypot(A, B);
}

TEST_CASE("CFC coefficients are the bilinear transform of the 2-pole Butterworth prototype") {
  // H(s) = 1 / (s^2 + sqrt2 s + 1) with s = (1/wa)(1 - z^-1)/(1 + z^-1), derived here
  // independently of the J211 text the filter transcribes.
  for (int cfc : {60, 180, 600, 1000}) {
    for (double dt : {1e-4, 5e-5, 2e-5}) {
      const double wa = std::tan(std::numbers::pi * 2.0775 * cfc * dt);
      const double s2 = std::sqrt(2.0);
      const double d = 1 + s2 * wa + wa * wa;
      const CfcCoefficients c = CalcCfcCoefficients(cfc, dt);
      CHECK_THAT(c.a0, WithinRel(wa * wa / d, 1e-12));
      CHECK_THAT(c.a1, WithinRel(2 * wa * wa / d, 1e-12));
      CHECK_THAT(c.a2, WithinRel(wa * wa / d, 1e-12));
      CHECK_THAT(c.b1, WithinRel(-(2 * wa * wa - 2) / d, 1e-12));
      CHECK_THAT(c.b2, WithinRel(-(1 - s2 * wa + wa * wa) / d, 1e-12));
      // unit gain at DC
      CHECK_THAT((c.a0 + c.a1 + c.a2) / (1 - c.b1 - c.b2), WithinRel(1.0, 1e-12));
    }
  }
}

TEST_CASE("the analytic gain meets the J211 corridor: -6 dB at 2.0775 CFC, ~-3 dB at F_N") {
  for (int cfc : {60, 180, 600, 1000}) {
    const double dt = 1e-5;
    CHECK_THAT(CfcGain(cfc, dt, 2.0775 * cfc), WithinRel(0.5, 1e-12));
    const double db_fh = 20 * std::log10(CfcGain(cfc, dt, cfc));
    CHECK(db_fh <= 0.5);
    CHECK(db_fh >= -1.0);
    const double db_fn = 20 * std::log10(CfcGain(cfc, dt, 5.0 / 3.0 * cfc));
    CHECK(db_fn <= 0.5);  // J211/1 table: F_N within +0.5 / -4 dB
    CHECK(db_fn >= -4.0);
    CHECK_THAT(db_fn, WithinAbs(-3.0, 0.1));
  }
}

TEST_CASE("a sine's filtered amplitude equals the analytic gain") {
  const double dt = 1e-4;
  for (int cfc : {60, 180, 600}) {
    for (double f : {0.5 * cfc, 1.0 * cfc, 2.0775 * cfc, 3.0 * cfc}) {
      INFO("CFC " << cfc << " f " << f);
      Signal s{.name = "sine", .dimension = Dimension::Force()};
      for (size_t i = 0; i < 20000; ++i) {
        s.time.push_back(static_cast<double>(i) * dt);
        s.value.push_back(std::sin(2 * std::numbers::pi * f * s.time.back()));
      }
      const Signal y = ApplyCfc(s, {.cfc = cfc}, nullptr);
      // away from the ends, the zero-phase filter leaves amplitude x gain and no phase
      CHECK_THAT(Amplitude(y, f, 5000, 15000), WithinAbs(CfcGain(cfc, dt, f), 2e-4));
    }
  }
}

TEST_CASE("the impulse response is symmetric (phaseless) and sums to 1") {
  Signal s{.name = "impulse", .dimension = Dimension::Force()};
  const size_t n = 4001, c = 2000;
  for (size_t i = 0; i < n; ++i) {
    s.time.push_back(static_cast<double>(i) * 1e-4);
    s.value.push_back(i == c ? 1.0 : 0.0);
  }
  const Signal y = ApplyCfc(s, {.cfc = 180}, nullptr);
  double sum = 0;
  for (double v : y.value) sum += v;
  CHECK_THAT(sum, WithinAbs(1.0, 1e-9));
  for (size_t k = 1; k < 500; ++k) CHECK_THAT(y.value[c + k], WithinAbs(y.value[c - k], 1e-12));
  for (size_t i = 0; i < n; ++i) CHECK(y.value[i] <= y.value[c]);
}

TEST_CASE("the step response is antisymmetric about the step and settles at 0 and 1") {
  Signal s{.name = "step", .dimension = Dimension::Force()};
  const size_t n = 4000, c = 2000;
  for (size_t i = 0; i < n; ++i) {
    s.time.push_back(static_cast<double>(i) * 1e-4);
    s.value.push_back(i >= c ? 1.0 : 0.0);
  }
  const Signal y = ApplyCfc(s, {.cfc = 60, .padding = "constant"}, nullptr);
  for (size_t k = 0; k < 500; ++k)
    CHECK_THAT(y.value[c + k] + y.value[c - 1 - k], WithinAbs(1.0, 1e-9));
  CHECK_THAT(y.value.front(), WithinAbs(0.0, 1e-9));
  CHECK_THAT(y.value.back(), WithinAbs(1.0, 1e-9));
  // Butterworth overshoot of the forward-backward pair is small but present
  double top = 0;
  for (double v : y.value) top = std::max(top, v);
  CHECK(top > 1.0);
  CHECK(top < 1.1);
}

TEST_CASE("the padding policy is a recorded parameter that changes the ends") {
  // a ramp ending mid-slope: odd reflection continues it, even reflection bends it back
  const Signal ramp = Make(2000, 1e-4, [](double t) { return 1000.0 * t; });
  ProcessingLog log;
  const Signal odd = ApplyCfc(ramp, {.cfc = 180, .padding = "odd_reflect"}, &log);
  const Signal even = ApplyCfc(ramp, {.cfc = 180, .padding = "even_reflect"}, &log);
  const Signal zero = ApplyCfc(ramp, {.cfc = 180, .padding = "zero"}, &log);
  CHECK_THAT(odd.value.back(), WithinAbs(ramp.value.back(), 1e-6));
  CHECK(std::abs(even.value.back() - ramp.value.back()) > 1e-3);
  CHECK(std::abs(zero.value.back() - ramp.value.back()) > 1e-2);
  REQUIRE(log.size() == 3);
  CHECK(log[0].name == "cfc_filter");
  CHECK_THAT(log[0].parameters, Contains("padding=odd_reflect"));
  CHECK_THAT(log[1].parameters, Contains("padding=even_reflect"));
  CHECK_THAT(log[0].parameters, Contains("cfc=180"));
  CHECK_THAT(FormatProcessingLog(log), Contains("cfc_filter: SAE J211/1 CFC 180"));
  // a constant stays constant with every padding but zero
  const Signal flat = Make(500, 1e-4, [](double) { return 7.0; });
  for (const char* p : {"odd_reflect", "even_reflect", "constant"}) {
    const Signal y = ApplyCfc(flat, {.cfc = 60, .padding = p}, nullptr);
    for (double v : y.value) CHECK_THAT(v, WithinAbs(7.0, 1e-9));
  }
}

TEST_CASE("bad input to the filter is refused with the rule broken") {
  Signal s = Make(100, 1e-4, [](double t) { return t; });
  CHECK_THROWS_WITH(ApplyCfc(s, {.cfc = 100}, nullptr), Contains("60, 180, 600, 1000"));
  CHECK_THROWS_WITH(ApplyCfc(s, {.cfc = 600, .padding = "mirror"}, nullptr),
                    Contains("odd_reflect"));
  Signal slow = Make(100, 1e-3, [](double t) { return t; });
  CHECK_THROWS_WITH(ApplyCfc(slow, {.cfc = 1000}, nullptr), Contains("Nyquist"));
  Signal bad = s;
  bad.value[10] = std::nan("");
  CHECK_THROWS_WITH(ApplyCfc(bad, {}, nullptr), Contains("sample 10"));
  Signal jitter = s;
  jitter.time[50] += 3e-5;
  CHECK_THROWS_WITH(ApplyCfc(jitter, {}, nullptr), Contains("uniformly sampled"));
  Signal back = s;
  back.time[20] = back.time[19];
  CHECK_THROWS_WITH(ApplyCfc(back, {}, nullptr), Contains("does not increase"));
  CHECK_THROWS_AS(ApplyCfc(Signal{.name = "empty"}, {}, nullptr), InputError);
}

TEST_CASE("resampling a piecewise-linear signal is exact and never extrapolates") {
  const Signal s = Make(11, 1e-3, [](double t) { return 3.0 + 2000.0 * t; });
  ProcessingLog log;
  const Signal g = Resample(s, {.dt = 1e-4}, &log);
  REQUIRE(g.size() == 101);
  for (size_t i = 0; i < g.size(); ++i)
    CHECK_THAT(g.value[i], WithinAbs(3.0 + 2000.0 * g.time[i], 1e-9));
  CHECK(g.time.back() == s.time.back());
  CHECK(log.size() == 1);
  CHECK_THAT(log[0].parameters, Contains("dt=0.0001"));
  CHECK_THROWS_WITH(Resample(s, {.dt = 1e-4, .t_start = -1e-3}, nullptr), Contains("extrapolate"));
  CHECK_THROWS_WITH(Resample(s, {.dt = 0}, nullptr), Contains("must be > 0"));
  CHECK_THROWS_WITH(Resample(s, {.dt = 1e-12}, nullptr), Contains("coarser grid"));
}

TEST_CASE("an explicit interval keeps the samples inside it") {
  const Signal s = Make(101, 1e-3, [](double t) { return t; });
  ProcessingLog log;
  const Signal c = CutInterval(s, {.start = 0.0105, .end = 0.0300}, &log);
  CHECK(c.time.front() == s.time[11]);
  CHECK(c.time.back() == s.time[30]);
  CHECK_THAT(log.at(0).parameters, Contains("start=0.0105"));
  CHECK_THROWS_WITH(CutInterval(s, {.start = 1.0, .end = 2.0}, nullptr),
                    Contains("keeps 0 samples"));
}

TEST_CASE("the automatic interval follows the CORA thresholds on a half-sine") {
  // 100 ms half-sine from 10 ms: |v| >= 0.03 max first at asin(0.03)/pi of the pulse
  const Signal s = Make(2001, 1e-4, [](double t) {
    const double u = (t - 0.01) / 0.1;
    return u > 0 && u < 1 ? std::sin(std::numbers::pi * u) : 0.0;
  });
  const EvaluationInterval iv = FindAutomaticInterval(s, {}, nullptr);
  const double ta = 0.01 + 0.1 * std::asin(0.03) / std::numbers::pi;
  const double tb = 0.11 - 0.1 * std::asin(0.075) / std::numbers::pi;
  CHECK_THAT(iv.start, WithinAbs(ta - 0.01 * (tb - ta), 2e-4));
  CHECK_THAT(iv.end, WithinAbs(tb + 0.2 * (tb - ta), 2e-4));
  const Signal zero = Make(100, 1e-4, [](double) { return 0.0; });
  CHECK_THROWS_WITH(FindAutomaticInterval(zero, {}, nullptr), Contains("zero everywhere"));
}

TEST_CASE("signals with different rates and lengths are aligned on the reference's samples") {
  const Signal ref = Make(101, 1e-3, [](double t) { return std::sin(30 * t); });
  const Signal cand = Make(401, 2e-4, [](double t) { return std::sin(30 * t); });  // 0..80 ms
  ProcessingLog log;
  const AlignedPair p = AlignToReference(ref, cand, &log);
  REQUIRE(p.reference.size() == 81);
  CHECK(p.reference.time == p.candidate.time);
  for (size_t i = 0; i < 81; ++i)
    CHECK_THAT(p.candidate.value[i], WithinAbs(p.reference.value[i], 1e-4));
  CHECK_THAT(log.at(0).parameters, Contains("policy=reference_grid"));
  const AlignedPair q = AlignOnGrid(ref, cand, 5e-4, nullptr);
  CHECK(q.reference.size() == 161);
  Signal late = cand;
  for (double& t : late.time) t += 1.0;
  CHECK_THROWS_WITH(AlignToReference(ref, late, nullptr), Contains("does not overlap"));
  Signal moment = cand;
  moment.dimension = Dimension::Moment();
  CHECK_THROWS_WITH(AlignToReference(ref, moment, nullptr), Contains("mismatched units"));
}

}  // namespace
}  // namespace biofid::validation

#include "core/yaml_archive.h"
#include "validation/ratings/iso18571.h"

namespace biofid::validation {
namespace {

TEST_CASE("processing and rating options read strictly from catalog YAML") {
  Diagnostics diag;
  const CfcOptions f = ReadYaml<CfcOptions>(
      LoadYamlString("cfc: 180\npadding: constant\npad_duration: 5 ms\n", "case.yaml", &diag),
      "case.yaml",
      &diag);
  CHECK(diag.empty());
  CHECK(f.cfc == 180);
  CHECK(f.padding == "constant");
  REQUIRE(f.pad_duration);
  CHECK_THAT(*f.pad_duration, WithinAbs(0.005, 1e-15));
  Diagnostics bad;
  ReadYaml<CfcOptions>(
      LoadYamlString("cfc: 600\npaddng: zero\n", "case.yaml", &bad), "case.yaml", &bad);
  REQUIRE(bad.size() == 1);
  CHECK_THAT(bad.Format(), Contains("case.yaml:2:1"));
  CHECK_THAT(bad.Format(), Contains("did you mean 'padding'"));
  Diagnostics iso;
  const Iso18571Options o = ReadYaml<Iso18571Options>(
      LoadYamlString("k_z: 1\nalignment: none\n", "case.yaml", &iso), "case.yaml", &iso);
  CHECK(iso.empty());
  CHECK(o.k_z == 1);
  CHECK(o.alignment == "none");
  const ResampleOptions r = ReadYaml<ResampleOptions>(
      LoadYamlString("dt: 0.1 ms\n", "case.yaml", &iso), "case.yaml", &iso);
  CHECK_THAT(r.dt, WithinAbs(1e-4, 1e-18));
  CHECK(iso.empty());
}

}  // namespace
}  // namespace biofid::validation
