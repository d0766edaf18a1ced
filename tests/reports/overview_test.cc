// Overview counts and which sub-scores carry a grade.
#include <catch2/catch.hpp>

#include "reports/overview.h"
#include "tests/reports/sample_run.h"

namespace biofid::reports {
namespace {

TEST_CASE(
    "grades are counted per region x subject type, per region, per subject type and overall") {
  const Overview o = MakeOverview(testing::MakeSampleRun({.copies = 3}));
  CHECK(o.all.counts.total() == 18);
  CHECK(o.all.counts.good == 3);       // 0.86
  CHECK(o.all.counts.poor == 6);       // 0.38 and 0.55
  CHECK(o.all.counts.excellent == 3);  // 0.97
  CHECK(o.all.counts.not_rated == 3);
  CHECK(o.all.counts.errored == 3);
  CHECK(o.all.counts.below_threshold == 3);
  CHECK(*o.all.counts.score == Approx((0.86 + 0.38 + 0.55 + 0.97) / 4));
  REQUIRE(o.rows.size() == 4);
  CHECK(o.rows[0].body_region == "abdomen");
  CHECK(o.rows[0].counts.total() == 6);
  REQUIRE(o.by_subject.size() == 2);
  CHECK(o.by_subject[0].subject_type == "PMHS");
  CHECK(o.by_subject[0].counts.total() == 15);
  CHECK(o.by_subject[1].counts.excellent == 3);
  CHECK(o.rows[1].body_region == "lower_extremity");
  CHECK_FALSE(o.rows[1].counts.score.has_value());  // only the errored test
}

TEST_CASE("sub-scores that are diagnostics get no grade") {
  for (const char* name :
       {"Z", "EP", "EM", "ES", "inside_fraction", "peak_value", "peak_time", "CORA", "CC"}) {
    CHECK(IsGradedSubscore({name, 0.9}));
  }
  for (const char* name : {"shift_s",
                           "samples",
                           "shift_samples",
                           "peak_time_s",
                           "peak_value_si",
                           "DCV_si2",
                           "value_deviation",
                           "magnitude_error",
                           "within_tolerance",
                           "B_rank",
                           "correlation"}) {
    INFO(name);
    CHECK_FALSE(IsGradedSubscore({name, 0.5}));
  }
  CHECK_FALSE(IsGradedSubscore({"Z", 1.5}));  // out of [0, 1]: not a score
}

}  // namespace
}  // namespace biofid::reports
