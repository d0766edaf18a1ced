// The differentiable processing is the runner's chain: the same doubles for every catalog test,
// and for resampling and windows the catalog does not use yet.
#include <cmath>

#include <ceres/jet.h>
#include <catch2/catch.hpp>

#include "calibration/differentiable_processing.h"
#include "tests/calibration/fixture.h"
#include "validation/runner/processing.h"
#include "validation/runner/runner.h"

namespace biofid::calibration {
namespace {

TEST_CASE("every catalog test's channels come out of both chains identical") {
  const validation::Catalog catalog = testing::LoadRealCatalog();
  const validation::Runner runner(catalog);
  int compared = 0;
  for (const auto& t : catalog.tests) {
    const auto& e = t.experiment;
    if (!e || t.spec.processing.cfc) continue;  // calibration refuses CFC (problem binder)
    // the runner moves t = 0 to the onset after processing; calibration takes only peaks of
    // such tests (problem binder), which do not depend on t = 0
    if (t.time_origin) continue;
    const auto p = t.body_model->parameters.MakeDefaults();
    const validation::CaseResult r = runner.RunCase(t, p);
    if (r.status == validation::CaseStatus::kErrored) continue;
    solver::Trace<double> trace;
    REQUIRE(e->Simulate(p, &trace).ok);
    for (const auto& ch : r.channels) {
      INFO(t.spec.id << " " << ch.name);
      const ProcessedSignal<double> s = ProcessTraceChannel(trace, ch.name, t.spec.processing);
      REQUIRE(s.time == ch.response.time);
      REQUIRE(s.value == ch.response.value);  // bit for bit
      ++compared;
    }
  }
  CHECK(compared >= 6);  // the three thorax tests, two or three channels each
}

TEST_CASE("resampling and windows agree with validation::ProcessChannel, and carry derivatives") {
  solver::Trace<double> trace;
  trace.AddChannel("f", Dimension::Force());
  solver::Trace<solver::Jet> jet_trace;
  jet_trace.AddChannel("f", Dimension::Force());
  for (int i = 0; i <= 200; ++i) {
    const double t = 1e-4 * i + 1e-4 * 0.3 * std::sin(i);  // uneven samples
    const double v = std::sin(40.0 * t) * 1000.0;
    trace.time.push_back(t);
    trace.channels[0].value.push_back(v);
    jet_trace.time.push_back(t);
    solver::Jet j(v);
    j.v[0] = v;  // the value of p v and its derivative at p = 1
    jet_trace.channels[0].value.push_back(j * 2.0);
  }
  validation::Processing spec;
  spec.sample_interval = 0.25e-3;
  spec.interval = validation::Interval{.start = 3e-3, .end = 15e-3};
  const Signal raw = solver::ToSignal(trace, "f");
  const Signal reference = validation::ProcessChannel(raw, spec, nullptr);
  const ProcessedSignal<double> mine = ProcessTraceChannel(trace, "f", spec);
  REQUIRE(mine.time == reference.time);
  REQUIRE(mine.value == reference.value);
  const ProcessedSignal<solver::Jet> jets = ProcessTraceChannel(jet_trace, "f", spec);
  REQUIRE(jets.size() == mine.size());
  for (size_t i = 0; i < jets.size(); ++i) {
    // linear in the values: the derivative is processed like the value
    CHECK(jets.value[i].a == Approx(2 * mine.value[i]).margin(1e-9));
    CHECK(jets.value[i].v[0] == Approx(2 * mine.value[i]).margin(1e-9));
  }
}

}  // namespace
}  // namespace biofid::calibration
