// Helpers for the component-test physics tests: the shipped body model, test cases written as
// YAML text (so they go through the same strict reader as the catalog), experiments run with
// the body model's default values, and a Jet-against-central-differences check.
#pragma once

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <ceres/jet.h>
#include <fmt/format.h>
#include <catch2/catch.hpp>

#include "core/diagnostics.h"
#include "core/interpolate.h"
#include "core/source_tree.h"
#include "core/yaml_archive.h"
#include "solver/body_model.h"
#include "solver/trace.h"
#include "validation/experiments/experiment.h"
#include "validation/loader/test_case.h"

namespace biofid::validation::testing {

inline const solver::BodyModel& Am50() {
  static const solver::BodyModel model =
      solver::LoadBodyModel(SourceDir() / "solver/models/am50.yaml");
  return model;
}

// A test case with the given part and setup block (YAML, indented under `setup:`); the rest is
// a minimal valid case. Only the setup and the model reach the experiment.
inline TestCase MakeTest(const std::string& part, const std::string& setup) {
  const std::string text = fmt::format(R"(id: component_test
title: component test
body_region: whole_body
subjects: {{type: PMHS, count: 1, anthropometry: {{reference: none}}}}
citation: {{authors: [Test A.], year: 2024, title: test, venue: test}}
setup:
{}
model: {{part: {}, state: passive}}
channels: [{{name: x, quantity: force, unit: N, description: x}}]
corridors: [{{id: c, kind: peak, x: time, y: x, peak: {{mean: 1 N, sd: 1 N, source: none}}, description: c}}]
ratings: [{{method: peak, corridor: c}}]
gate: {{threshold: 0.5, reason: the fixture's own threshold}}
)",
                                       setup,
                                       part);
  Diagnostics diag;
  const YAML::Node root = LoadYamlString(text, "component_test.yaml", &diag);
  TestCase t = ReadYaml<TestCase>(root, "component_test.yaml", &diag);
  t.file = "component_test.yaml";
  diag.ThrowIfAny();
  return t;
}

// The experiment, or the diagnostics' text as an exception (tests of bad setups catch it).
inline std::unique_ptr<Experiment> Make(const TestCase& test) {
  Diagnostics diag;
  auto e = MakeExperiment(test, Am50(), &diag);
  if (!e) throw std::invalid_argument(diag.Format());
  return e;
}

// What MakeExperiment says about a setup it refuses ("" when it accepts it).
inline std::string Refusal(const TestCase& test) {
  Diagnostics diag;
  return MakeExperiment(test, Am50(), &diag) ? std::string() : diag.Format();
}

inline std::vector<double> Defaults() { return Am50().parameters.MakeDefaults(); }

inline solver::Trace<double> Run(const Experiment& e, const std::vector<double>& p = Defaults()) {
  solver::Trace<double> trace;
  const solver::SimulationStatus s = e.Simulate(p, &trace);
  INFO(s.Describe());
  REQUIRE(s.ok);
  return trace;
}

inline const std::vector<double>& Channel(const solver::Trace<double>& t, const std::string& name) {
  const int i = t.Find(name);
  if (i < 0) throw std::out_of_range("no channel " + name);
  return t.channels[static_cast<size_t>(i)].value;
}

inline double Max(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

// y(x) on a rising x, linearly interpolated.
inline double At(const std::vector<double>& x, const std::vector<double>& y, double at) {
  return InterpolateLinear(x, y, at);
}

// Central differences with h = 1e-6 |p|: truncation ~ h^2 f''' and rounding ~ 1e-16 |f| / h are
// both far below the 1e-5 relative agreement asked for (as tests/solver/derivative_test.cc).
constexpr double kRelativeStep = 1e-6;
constexpr double kDerivativeTolerance = 1e-5;

// d(channel at sample)/d(parameter) from the Jet run against central differences.
inline void CheckDerivative(const Experiment& e,
                            const std::string& path,
                            const std::string& channel,
                            size_t sample) {
  const auto& table = Am50().parameters;
  const size_t i = static_cast<size_t>(table.Index(path));
  const std::vector<double> p0 = Defaults();
  std::vector<solver::Jet> pj(p0.begin(), p0.end());
  pj[i].v[0] = 1.0;
  solver::Trace<solver::Jet> tj;
  REQUIRE(e.Simulate(pj, &tj).ok);
  const int c = tj.Find(channel);
  REQUIRE(c >= 0);
  REQUIRE(sample < tj.time.size());
  const double jet = tj.channels[static_cast<size_t>(c)].value[sample].v[0];
  const double h = kRelativeStep * std::abs(p0[i]);
  auto plus = p0, minus = p0;
  plus[i] += h;
  minus[i] -= h;
  const auto tp = Run(e, plus), tm = Run(e, minus);
  REQUIRE(tp.time.size() > sample);
  REQUIRE(tm.time.size() > sample);
  const double fd = (Channel(tp, channel)[sample] - Channel(tm, channel)[sample]) / (2 * h);
  INFO(fmt::format(
      "d {}[{}] / d {}: jet {:.10g}, central differences {:.10g}", channel, sample, path, jet, fd));
  CHECK(jet == Approx(fd).epsilon(kDerivativeTolerance));
  CHECK(jet != 0.0);
  // the value part is the double run's (to the solvers' tolerances: the beam's Newton iteration
  // stops at a relative residual, not at rounding)
  CHECK(tj.channels[static_cast<size_t>(c)].value[sample].a ==
        Approx(Channel(Run(e), channel)[sample]).epsilon(1e-9));
}

}  // namespace biofid::validation::testing
