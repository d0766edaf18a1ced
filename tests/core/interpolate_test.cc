#include "core/interpolate.h"

#include <catch2/catch.hpp>

namespace biofid {
namespace {

TEST_CASE("linear interpolation reproduces a line exactly and holds the ends") {
  const std::vector<double> x{0, 1, 3}, y{1, 3, 7};  // y = 2x + 1
  CHECK(InterpolateLinear(x, y, 2.0) == Approx(5.0));
  CHECK(InterpolateLinear(x, y, -1.0) == 1.0);
  CHECK(InterpolateLinear(x, y, 9.0) == 7.0);
  const auto v = InterpolateLinear(x, y, std::vector<double>{0.5, 1.0, 2.5});
  CHECK(v[0] == Approx(2.0));
  CHECK(v[1] == Approx(3.0));
  CHECK(v[2] == Approx(6.0));
  CHECK(Linspace(0, 1, 5) == std::vector<double>{0, 0.25, 0.5, 0.75, 1.0});
  // the end is b itself: 0.1 + (0.3 - 0.1) is 0.30000000000000004
  CHECK(Linspace(0.1, 0.3, 3).back() == 0.3);
  CHECK(Linspace(0.0437312, 0.299, 250).back() == 0.299);
}

}  // namespace
}  // namespace biofid
