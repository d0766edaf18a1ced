// The model's line in a corridor plot shows what was rated: the rated part as the model's line,
// the rest faint (reports/test_plots.h).
#include <catch2/catch.hpp>

#include "reports/test_plots.h"
#include "tests/reports/sample_run.h"

namespace biofid::reports {
namespace {

using testing::SampleCase;

const Plot& PlotOf(const std::vector<Plot>& plots, const std::string& title) {
  for (const Plot& p : plots) {
    if (p.title == title) return p;
  }
  FAIL("no plot titled " << title);
  return plots.front();
}

std::vector<const PlotSeries*> Labelled(const Plot& p, const std::string& label) {
  std::vector<const PlotSeries*> out;
  for (const PlotSeries& s : p.series) {
    if (s.label == label) out.push_back(&s);
  }
  return out;
}

void SetRated(validation::CaseResult* c, const std::string& corridor, double start, double end) {
  for (auto& o : c->ratings) {
    if (o.spec.corridor == corridor) o.rated = validation::RatedSpan{start, end, "test"};
  }
}

constexpr size_t kSamples = 801;  // 0 .. 80 ms, 0.1 ms apart

TEST_CASE("an x-y plot draws the rated loading part as the model's line, the rest faint") {
  validation::CaseResult c = SampleCase(1, 0, kSamples);
  SetRated(&c, "fd", 0.0, 0.025);  // to the peak deflection of the 50 ms half sine
  const std::vector<Plot> plots = MakeTestPlots(c);
  const Plot& p = PlotOf(plots, "force-deflection corridor");

  const auto rated = Labelled(p, "model");
  REQUIRE(rated.size() == 1);
  REQUIRE(rated[0]->x.size() == 251);  // samples 0 .. 25 ms
  const auto* deflection = &c.channels[1].response;
  CHECK(rated[0]->x.back() == Approx(deflection->value[250] / 1e-3));
  CHECK(rated[0]->y.back() == Approx(c.channels[0].response.value[250]));

  const auto rest = Labelled(p, "model (outside the rated part)");
  REQUIRE(rest.size() == 1);
  CHECK(rest[0]->in_legend);
  CHECK(rest[0]->opacity < 1);
  // it starts where the rated part ends, so the line has no gap, and runs to the last sample
  CHECK(rest[0]->x.front() == rated[0]->x.back());
  CHECK(rest[0]->x.size() == kSamples - 250);
}

TEST_CASE("without a rated span (not rated) the model's line is drawn whole") {
  validation::CaseResult c = SampleCase(1, 0, kSamples);
  const std::vector<Plot> plots = MakeTestPlots(c);
  const Plot& p = PlotOf(plots, "force-deflection corridor");
  const auto line = Labelled(p, "model");
  REQUIRE(line.size() == 1);
  CHECK(line[0]->x.size() == kSamples);
  CHECK(Labelled(p, "model (outside the rated part)").empty());
}

TEST_CASE("a time window inside the response leaves a faint part on each side, named once") {
  validation::CaseResult c = SampleCase(0, 0, kSamples);
  SetRated(&c, "force", 0.010, 0.030);
  const std::vector<Plot> plots = MakeTestPlots(c);
  const Plot& p = PlotOf(plots, "impactor force corridor");

  const auto rated = Labelled(p, "model");
  REQUIRE(rated.size() == 1);
  CHECK(rated[0]->x.front() == Approx(10.0));  // ms
  CHECK(rated[0]->x.back() == Approx(30.0));
  CHECK(rated[0]->x.size() == 201);

  const auto rest = Labelled(p, "model (outside the rated part)");
  REQUIRE(rest.size() == 2);
  CHECK(rest[0]->x.front() == Approx(0.0));
  CHECK(rest[0]->x.back() == Approx(10.0));
  CHECK(rest[1]->x.front() == Approx(30.0));
  CHECK(rest[1]->x.back() == Approx(80.0));
  CHECK(rest[0]->in_legend != rest[1]->in_legend);
}

TEST_CASE("a peak target's plot shows the window its peak was taken in") {
  validation::CaseResult c = SampleCase(2, 0, kSamples);
  REQUIRE_FALSE(c.ratings.empty());
  const std::string id = c.ratings.front().spec.corridor;
  SetRated(&c, id, 0.0, 0.040);
  std::string title;
  for (const auto& k : c.corridors) {
    if (k.id == id) title = k.description.empty() ? k.id : k.description;
  }
  const std::vector<Plot> plots = MakeTestPlots(c);
  const Plot& p = PlotOf(plots, title);
  const auto rated = Labelled(p, "model");
  REQUIRE(rated.size() == 1);
  CHECK(rated[0]->x.back() == Approx(40.0));
  CHECK(Labelled(p, "model (outside the rated part)").size() == 1);
}

}  // namespace
}  // namespace biofid::reports
