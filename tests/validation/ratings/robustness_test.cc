// Property: whatever valid signals come in, every method returns a finite score in [0, 1]
// (never NaN), for random pulses, spikes, constants, zeros and sign changes.
#include <cmath>
#include <cstdint>
#include <string>

#include <catch2/catch.hpp>

#include "validation/ratings/rate.h"

namespace biofid::validation {
namespace {

struct Rng {
  uint64_t s = 0x2545F4914F6CDD1DULL;
  double Uniform() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return static_cast<double>(s % 1000003) / 1000003.0;
  }
};

Signal RandomSignal(Rng* rng, size_t n, int kind) {
  Signal s{.name = "random", .dimension = Dimension::Force()};
  const double scale = std::pow(10.0, 6 * rng->Uniform() - 3);
  for (size_t i = 0; i < n; ++i) {
    s.time.push_back(static_cast<double>(i) * 1e-4);
    double v = 0;
    switch (kind) {
      case 0:
        v = scale * std::sin(0.02 * static_cast<double>(i)) * (rng->Uniform() + 0.5);
        break;
      case 1:
        v = i == n / 2 ? scale : 0.0;
        break;  // a spike
      case 2:
        v = scale;
        break;  // constant
      case 3:
        v = 0.0;
        break;  // zero
      default:
        v = scale * (rng->Uniform() - 0.5);
        break;  // noise
    }
    s.value.push_back(v);
  }
  return s;
}

TEST_CASE("every method returns a finite score in [0, 1] for any valid input") {
  Rng rng;
  int rated = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const size_t n = 9 + static_cast<size_t>(300 * rng.Uniform());
    const Signal ref = RandomSignal(&rng, n, trial % 5);
    const Signal cand = RandomSignal(&rng, n, (trial / 5) % 5);
    for (const char* method : {"iso18571", "cora", "peak"}) {
      INFO(method << " trial " << trial << " kinds " << trial % 5 << "," << (trial / 5) % 5);
      const RatingResult r = Rate(method, {.response = &cand, .reference = &ref}, {});
      CHECK(std::isfinite(r.score));
      CHECK(r.score >= 0.0);
      CHECK(r.score <= 1.0);
      for (const SubScore& s : r.subscores) CHECK(std::isfinite(s.value));
      CHECK(r.parameters_hash.size() == 16);
      ++rated;
    }
    // against a band around the reference (zero width where the reference is zero)
    corridors::TimeBand band{.lower = {.name = "lo", .x = ref.time, .y = ref.value},
                             .upper = {.name = "hi", .x = ref.time, .y = ref.value}};
    for (double& y : band.upper.y) y += std::abs(y) * 0.1;
    const corridors::Corridor c{.id = "c",
                                .x_dimension = Dimension::Time(),
                                .y_dimension = Dimension::Force(),
                                .shape = band};
    for (const char* method : {"iso18571_band", "cora", "peak", "containment"}) {
      INFO(method << " band trial " << trial);
      const RatingResult r = Rate(method, {.response = &cand, .corridor = &c}, {});
      CHECK(std::isfinite(r.score));
      CHECK(r.score >= 0.0);
      CHECK(r.score <= 1.0);
      for (const SubScore& s : r.subscores) CHECK(std::isfinite(s.value));
      ++rated;
    }
  }
  CHECK(rated == 60 * 7);
}

}  // namespace
}  // namespace biofid::validation
