#include "core/signal.h"

#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

namespace biofid {
namespace {

using Catch::Matchers::Contains;

TEST_CASE("signal checks name the broken sample") {
  Signal s{.name = "f", .dimension = Dimension::Force(), .time = {0, 1, 1}, .value = {0, 1, 2}};
  CHECK_THAT(CheckSignal(s), Contains("time does not increase at sample 2"));
  s.time = {0, 1, 2};
  s.value[1] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THAT(CheckSignal(s), Contains("value sample 1"));
  s.value = {0, 1};
  CHECK_THAT(CheckSignal(s), Contains("3 samples but value has 2"));
  s.value = {0, 1, 2};
  CHECK(CheckSignal(s).empty());
  CHECK_THAT(CheckSignal(s, 10), Contains("at least 10"));
}

TEST_CASE("peaks report value, time and index") {
  Signal s{
      .name = "f", .dimension = Dimension::Force(), .time = {0, 1, 2, 3}, .value = {0, 3, -5, 3}};
  CHECK(MaxOf(s).value == 3);
  CHECK(MaxOf(s).index == 1);
  CHECK(MaxAbsOf(s).value == -5);
  CHECK(MaxAbsOf(s).time == 2);
}

}  // namespace
}  // namespace biofid
