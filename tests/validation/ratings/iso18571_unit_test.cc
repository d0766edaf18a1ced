// ISO/TS 18571 pieces against straightforward implementations, properties, options, bad input.
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include <catch2/catch.hpp>

#include "core/diagnostics.h"
#include "validation/ratings/dtw_band.h"
#include "validation/ratings/iso18571.h"
#include "validation/ratings/kernels.h"
#include "validation/ratings/options.h"
#include "validation/ratings/phase_shift.h"

namespace biofid::validation {
namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

struct Rng {  // xorshift64: reproducible data without <random>'s distribution differences
  uint64_t s = 0x9E3779B97F4A7C15ULL;
  double Uniform() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return static_cast<double>(s % 1000003) / 1000003.0;
  }
};

// The reference algorithm as written in algorithm.md: full matrix, explicit back-tracking.
WarpedSums NaiveDtw(const std::vector<double>& x, const std::vector<double>& y, size_t w) {
  const size_t m = x.size();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> D(m * m, inf);
  auto at = [&](size_t i, size_t j) -> double& { return D[i * m + j]; };
  for (size_t i = 0; i < m; ++i) {
    for (size_t j = 0; j < m; ++j) {
      if ((i > j ? i - j : j - i) > w) continue;
      const double d = (x[i] - y[j]) * (x[i] - y[j]);
      if (i == 0 && j == 0) {
        at(i, j) = d;
        continue;
      }
      double best = inf;
      if (i > 0) best = std::min(best, at(i - 1, j));
      if (j > 0) best = std::min(best, at(i, j - 1));
      if (i > 0 && j > 0) best = std::min(best, at(i - 1, j - 1));
      at(i, j) = best + d;
    }
  }
  WarpedSums s;
  size_t i = m - 1, j = m - 1;
  for (;;) {
    s.abs_difference += std::abs(x[i] - y[j]);
    s.abs_reference += std::abs(y[j]);
    ++s.path_length;
    if (i == 0 && j == 0) break;
    double best = inf;
    int step = -1;
    if (i > 0 && at(i - 1, j) < best) best = at(i - 1, j), step = 0;
    if (j > 0 && at(i, j - 1) < best) best = at(i, j - 1), step = 1;
    if (i > 0 && j > 0 && at(i - 1, j - 1) < best) best = at(i - 1, j - 1), step = 2;
    if (step == 0)
      --i;
    else if (step == 1)
      --j;
    else
      --i, --j;
  }
  return s;
}

double NaivePearson(const double* a, const double* b, size_t n) {
  double ma = 0, mb = 0;
  for (size_t i = 0; i < n; ++i) ma += a[i], mb += b[i];
  ma /= static_cast<double>(n);
  mb /= static_cast<double>(n);
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < n; ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

TEST_CASE("banded DTW equals the full-matrix reference exactly, ties included") {
  INFO("kernel: " << kernels::KernelIsa());
  Rng rng;
  for (size_t m : {1u, 2u, 9u, 17u, 64u, 203u}) {
    for (size_t w : {size_t{0}, size_t{1}, m / 10, m / 3, m - 1}) {
      if (w >= m) continue;
      for (int quantised = 0; quantised < 2; ++quantised) {
        std::vector<double> x(m), y(m);
        for (size_t i = 0; i < m; ++i) {
          x[i] = quantised ? std::floor(4 * rng.Uniform()) : rng.Uniform();
          y[i] = quantised ? std::floor(4 * rng.Uniform()) : rng.Uniform();
        }
        INFO("m " << m << " w " << w << " quantised " << quantised);
        const WarpedSums a = CalcWarpedSums(x, y, w);
        const WarpedSums b = NaiveDtw(x, y, w);
        CHECK(a.path_length == b.path_length);
        CHECK(a.abs_difference == b.abs_difference);
        CHECK(a.abs_reference == b.abs_reference);
      }
    }
  }
}

TEST_CASE("the strided dot product does not depend on the vector width") {
  Rng rng;
  std::vector<double> a(1003), b(1003);
  for (size_t i = 0; i < a.size(); ++i) a[i] = rng.Uniform() - 0.5, b[i] = rng.Uniform();
  for (size_t n : {0u, 1u, 7u, 8u, 9u, 1003u}) {
    double lane[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    for (size_t i = 0; i < n; ++i) lane[i % 8] += a[i] * b[i];
    const double expected =
        ((lane[0] + lane[1]) + (lane[2] + lane[3])) + ((lane[4] + lane[5]) + (lane[6] + lane[7]));
    CHECK(kernels::StridedDot(a.data(), b.data(), n) == expected);
  }
}

TEST_CASE("the phase search finds the shift a two-pass Pearson search finds") {
  Rng rng;
  const size_t n = 400;
  for (int lag : {-37, -5, 0, 3, 60}) {
    std::vector<double> t(n), c(n);
    for (size_t i = 0; i < n; ++i) {
      const double u = static_cast<double>(i) / n;
      t[i] = std::sin(3 * std::numbers::pi * u) * std::exp(-2 * u);
    }
    for (size_t i = 0; i < n; ++i) {
      const long j = static_cast<long>(i) - lag;
      c[i] = (j >= 0 && j < static_cast<long>(n) ? t[static_cast<size_t>(j)] : 0.0) +
             0.01 * (rng.Uniform() - 0.5);
    }
    // straightforward search in the reference's order
    double best = NaivePearson(t.data(), c.data(), n);
    size_t shift = 0;
    for (size_t k = 1; k <= n / 5; ++k) {
      const double l = NaivePearson(t.data(), c.data() + k, n - k);
      if (l > best) best = l, shift = k;
      const double r = NaivePearson(t.data() + k, c.data(), n - k);
      if (r > best) best = r, shift = k;
    }
    const PhaseShift p = FindPhaseShift(t, c, n / 5, 9);
    INFO("lag " << lag);
    CHECK(p.shift == shift);
    CHECK(p.shift == static_cast<size_t>(std::abs(lag)));
    REQUIRE(p.correlation);
    CHECK_THAT(*p.correlation, WithinAbs(best, 1e-12));
  }
}

Signal Pulse(size_t n, double scale, double delay) {
  Signal s{.name = "pulse", .dimension = Dimension::Force()};
  for (size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * 1e-4;
    const double u = (t - 0.01 - delay) / 0.05;
    s.time.push_back(t);
    s.value.push_back(u > 0 && u < 1 ? scale * 2000 * std::sin(std::numbers::pi * u) : 0.0);
  }
  return s;
}

double Sub(const RatingResult& r, const std::string& name) {
  for (const SubScore& s : r.subscores) {
    if (s.name == name) return s.value;
  }
  FAIL("no subscore " << name);
  return 0;
}

TEST_CASE("identical signals score 1 and a candidate's delay is reported with its sign") {
  const Signal ref = Pulse(1001, 1.0, 0);
  const RatingResult same = RateIso18571(ref, ref, {});
  CHECK(same.score == 1.0);
  CHECK(std::string(GradeOf(same.score)) == "excellent");
  const RatingResult late = RateIso18571(ref, Pulse(1001, 1.0, 2e-3), {});
  CHECK(Sub(late, "shift_samples") == 20);
  CHECK_THAT(Sub(late, "shift_s"), WithinAbs(2e-3, 1e-12));
  const RatingResult early = RateIso18571(ref, Pulse(1001, 1.0, -2e-3), {});
  CHECK_THAT(Sub(early, "shift_s"), WithinAbs(-2e-3, 1e-12));
  CHECK_THAT(Sub(late, "EP"), WithinAbs((200.2 - 20) / 200.2, 1e-12));
}

TEST_CASE("the parameters are canonical text and their hash changes with any option") {
  const Signal ref = Pulse(500, 1.0, 0), cand = Pulse(500, 0.9, 1e-3);
  const RatingResult a = RateIso18571(ref, cand, {});
  const RatingResult b = RateIso18571(ref, cand, {});
  CHECK(a.parameters == b.parameters);
  CHECK(a.parameters_hash == b.parameters_hash);
  CHECK(a.parameters_hash.size() == 16);
  CHECK_THAT(a.parameters, Contains("k_z=2\n"));
  CHECK_THAT(a.parameters, Contains("a_0=0.05\n"));
  CHECK_THAT(a.parameters, Contains("reference=signal\n"));
  const RatingResult c = RateIso18571(ref, cand, {.k_z = 1});
  CHECK(c.parameters_hash != a.parameters_hash);
  CHECK(Sub(c, "Z") >= Sub(a, "Z"));  // exponent 1 penalises less than 2
}

TEST_CASE("options are read strictly from text") {
  Diagnostics diag;
  const auto o =
      ReadOptions<Iso18571Options>({{"k_z", "3"}, {"a_0", "0.1"}}, "iso18571", "x.yaml", &diag);
  CHECK(diag.empty());
  CHECK(o.k_z == 3);
  CHECK(o.a_0 == 0.1);
  Diagnostics bad;
  ReadOptions<Iso18571Options>(
      {{"k_zz", "2"}, {"k_p", "4"}, {"eps_m", "abc"}, {"alignment", "grid"}},
      "iso18571",
      "x.yaml",
      &bad);
  REQUIRE(bad.size() == 4);
  const std::string text = bad.Format();
  CHECK_THAT(text, Contains("did you mean 'k_z'?"));
  CHECK_THAT(text, Contains("iso18571.k_p"));
  CHECK_THAT(text, Contains("must be one of: 1, 2, 3"));
  CHECK_THAT(text, Contains("eps_m"));
  CHECK_THAT(text, Contains("x.yaml"));
  CHECK_THROWS_WITH(RateIso18571(Pulse(100, 1, 0), Pulse(100, 1, 0), {.w_z = 0.5}),
                    Contains("sum to 1"));
  CHECK_THROWS_WITH(RateIso18571(Pulse(100, 1, 0), Pulse(100, 1, 0), {.a_0 = 0.6}),
                    Contains("smaller than b_0"));
}

TEST_CASE("bad input gets a clear error, never a NaN score") {
  const Signal ref = Pulse(300, 1.0, 0);
  Signal nan = ref;
  nan.value[17] = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(RateIso18571(ref, nan, {}), Contains("sample 17"));
  CHECK_THROWS_WITH(RateIso18571(Pulse(8, 1, 0), Pulse(8, 1, 0), {}), Contains("at least 9"));
  CHECK_THROWS_AS(RateIso18571(Signal{.name = "empty"}, ref, {}), InputError);
  Signal moment = ref;
  moment.dimension = Dimension::Moment();
  CHECK_THROWS_WITH(RateIso18571(ref, moment, {}), Contains("mismatched units"));
  Signal coarse = Pulse(300, 1.0, 0);
  for (double& t : coarse.time) t *= 2;
  CHECK_THROWS_WITH(RateIso18571(ref, coarse, {.alignment = "none"}), Contains("differ"));
  // aligned by default, with the step in the summary
  const RatingResult r = RateIso18571(ref, coarse, {});
  CHECK_THAT(r.summary, Contains("common interval"));
  CHECK(std::isfinite(r.score));
  // a constant candidate: correlation undefined, documented fallback
  Signal flat = ref;
  for (double& v : flat.value) v = 5.0;
  const RatingResult f = RateIso18571(ref, flat, {});
  CHECK(Sub(f, "EP") == 1.0);
  CHECK_FALSE(f.warnings.empty());
  // 5 kHz: the rating warns that ES depends on the sampling rate
  CHECK_FALSE(RateIso18571(coarse, coarse, {}).warnings.empty());
}

}  // namespace
}  // namespace biofid::validation

namespace biofid::validation {
namespace {

TEST_CASE("every vector implementation of the kernels gives the scalar code's bits") {
  Rng rng;
  const size_t n = 203;
  std::vector<double> up(n), left(n), diag(n), x(n), y(n);
  for (size_t i = 0; i < n; ++i) {
    // ties and infinities on purpose: quantised values, some cells outside the band
    up[i] = std::floor(3 * rng.Uniform());
    left[i] = std::floor(3 * rng.Uniform());
    diag[i] = i % 17 == 0 ? std::numeric_limits<double>::infinity() : std::floor(3 * rng.Uniform());
    x[i] = rng.Uniform();
    y[i] = rng.Uniform();
  }
  std::vector<double> d_ref(n);
  std::vector<uint8_t> m_ref(2 * (n + 7) / 8);
  REQUIRE(kernels::DtwDiagonalStepWith("scalar",
                                       up.data(),
                                       left.data(),
                                       diag.data(),
                                       x.data(),
                                       y.data(),
                                       d_ref.data(),
                                       m_ref.data(),
                                       n));
  double dot_ref = 0;
  REQUIRE(kernels::StridedDotWith("scalar", x.data(), y.data(), n, &dot_ref));
  for (const char* isa : {"avx2", "avx512"}) {
    std::vector<double> d(n);
    std::vector<uint8_t> m(m_ref.size());
    if (!kernels::DtwDiagonalStepWith(
            isa, up.data(), left.data(), diag.data(), x.data(), y.data(), d.data(), m.data(), n)) {
      WARN(isa << " not available on this machine: not checked");
      continue;
    }
    INFO(isa);
    CHECK(d == d_ref);
    for (size_t k = 0; k < n; ++k)
      CHECK(kernels::DtwStepOf(m.data(), k) == kernels::DtwStepOf(m_ref.data(), k));
    double dot = 0;
    REQUIRE(kernels::StridedDotWith(isa, x.data(), y.data(), n, &dot));
    CHECK(dot == dot_ref);
  }
}

}  // namespace
}  // namespace biofid::validation
