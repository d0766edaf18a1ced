// Synthetic runs for the report, history, gate and JUnit tests, the browser check and the
// report benchmark: every kind of test section the report knows (a time band with an ISO/TS
// 18571 rating and sub-scores, a force–deflection cross-plot with specimen curves, a peak
// target, a study sweep, injury criteria, a test below its threshold, one not gated, one
// without corridor data, one errored with the solver's reason), over two body regions and
// both subject types. The numbers are made up; only their shapes matter.
//
//   RunResult run = MakeSampleRun({.copies = 60, .samples = 2001});  // 360 tests
#pragma once

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "reports/run_result.h"

namespace biofid::reports::testing {

struct SampleOptions {
  int copies = 1;        // each of the six kinds of test this many times
  size_t samples = 801;  // samples per channel (0.1 ms apart)
};

inline Signal HalfSine(
    const std::string& name, Dimension d, double peak, double duration, size_t n) {
  Signal s{.name = name, .dimension = d, .time = {}, .value = {}};
  for (size_t i = 0; i < n; ++i) {
    const double t = 1e-4 * static_cast<double>(i);
    s.time.push_back(t);
    s.value.push_back(t < duration ? peak * std::sin(M_PI * t / duration) : 0.0);
  }
  return s;
}

inline Curve CurveOf(const std::string& name,
                     Dimension dx,
                     Dimension dy,
                     const std::vector<double>& x,
                     const std::vector<double>& y) {
  return Curve{.name = name, .x_dimension = dx, .y_dimension = dy, .x = x, .y = y};
}

inline validation::RatingOutcome Rated(const std::string& method,
                                       const std::string& corridor,
                                       double score,
                                       std::vector<validation::SubScore> subscores = {}) {
  validation::RatingOutcome o;
  o.spec.method = method;
  o.spec.corridor = corridor;
  o.spec.weight = 1;
  validation::RatingResult r;
  r.method = method;
  r.score = score;
  r.subscores = std::move(subscores);
  r.parameters = "method=" + method + "\n";
  r.parameters_hash = "00000000" + method.substr(0, 4);
  r.summary = fmt::format("{} rated {:.3f}", method, score);
  o.result = std::move(r);
  return o;
}

inline validation::CaseResult BaseCase(const std::string& id,
                                       const std::string& region,
                                       const std::string& subjects) {
  validation::CaseResult c;
  c.id = id;
  c.title = "Sample test " + id + " <with & markup>";
  c.body_region = region;
  c.subject_type = subjects;
  c.file = "validation/catalog/" + region + "/" + id + ".yaml";
  c.citation = {.authors = {"Kroell C.K.", "Schneider D.C."},
                .year = 1971,
                .title = "Impact tolerance of the thorax",
                .venue = "Stapp Car Crash Conference, SAE 710851",
                .doi = "10.4271/710851",
                .url = {}};
  c.setup = "Hub impact: 23.4 kg rigid disk at 4.3 m/s.";
  c.model_part = "thorax_frontal";
  c.model_state = subjects == "PMHS" ? "passive" : "active";
  c.gate = {.threshold = 0.5, .enabled = true};
  c.processing = {
      {"cfc", "SAE J211 CFC 180 (4-pole Butterworth, zero phase)", "cfc=180"},
      {"resample", "linear interpolation onto a 0.1 ms grid", "sample_interval_s=0.0001"}};
  c.wall_time = 0.01;
  c.simulation_samples = 801;
  return c;
}

inline validation::ChannelResult Channel(
    const std::string& name, Dimension d, const std::string& unit, double peak, size_t n) {
  validation::ChannelResult ch{.name = name,
                               .dimension = d,
                               .unit = unit,
                               .description = name,
                               .response = HalfSine(name, d, peak, 0.05, n),
                               .peak = {}};
  ch.peak = MaxAbsOf(ch.response);
  return ch;
}

// Kind 0: time band, ISO/TS 18571, injury criteria. 1: x–y band with specimens, below the
// threshold. 2: peak target, not gated, with a sweep. 3: no corridor data (not rated).
// 4: errored. 5: volunteer neck test (time band), excellent.
inline validation::CaseResult SampleCase(int kind, int copy, size_t n) {
  using validation::CaseStatus;
  const Dimension F = Dimension::Force(), L = Dimension::Length(), T = Dimension::Time();
  const std::string suffix = fmt::format("_{:03d}", copy);
  validation::CaseResult c;
  std::vector<double> t_band, lo, hi;
  for (int i = 0; i <= 60; ++i) {
    const double t = 1e-3 * i;
    t_band.push_back(t);
    lo.push_back(t < 0.05 ? 3000 * std::sin(M_PI * t / 0.05) : 0.0);
    hi.push_back(t < 0.05 ? 5000 * std::sin(M_PI * t / 0.05) : 0.0);
  }
  switch (kind) {
    case 0: {
      c = BaseCase("sample_time_band" + suffix, "thorax", "PMHS");
      c.channels = {Channel("impactor_force", F, "kN", 4200, n)};
      corridors::Corridor k{.id = "force",
                            .x_dimension = T,
                            .y_dimension = F,
                            .shape = corridors::TimeBand{CurveOf("lower", T, F, t_band, lo),
                                                         CurveOf("upper", T, F, t_band, hi),
                                                         std::nullopt}};
      c.corridors = {{.id = "force",
                      .kind = "time_band",
                      .x = "time",
                      .y = "impactor_force",
                      .description = "impactor force corridor",
                      .corridor = k,
                      .unavailable = {},
                      .provenance = {},
                      .data_file = "corridors/data/sample.csv"}};
      c.ratings = {Rated("iso18571",
                         "force",
                         0.86,
                         {{"Z", 0.9},
                          {"EP", 0.95},
                          {"EM", 0.8},
                          {"ES", 0.7},
                          {"shift_s", 0.0012},
                          {"samples", 601}})};
      c.injury_criteria = {{.name = "VCmax",
                            .value = 0.62,
                            .unit = "m/s",
                            .limit = 1.0,
                            .risk = 0.12,
                            .risk_of = "AIS3+ thorax",
                            .source = "Viano & Lau 1988"},
                           {.name = "HIC15",
                            .value = 312,
                            .unit = "",
                            .limit = 700,
                            .risk = {},
                            .risk_of = {},
                            .source = "FMVSS 208"}};
      c.status = CaseStatus::kPassed;
      c.score = 0.86;
      break;
    }
    case 1: {
      c = BaseCase("sample_xy_specimens" + suffix, "thorax", "PMHS");
      c.channels = {Channel("impactor_force", F, "N", 3800, n),
                    Channel("chest_deflection", L, "mm", 0.06, n)};
      corridors::SpecimenSet set;
      for (int s = 0; s < 6; ++s) {
        std::vector<double> x, y;
        for (int i = 0; i <= 150; ++i) {
          const double u = i / 150.0;
          x.push_back(0.07 * std::sin(M_PI * u / 1.2) * (1 + 0.05 * s));
          y.push_back(4000 * std::sin(M_PI * u) * (1 - 0.04 * s));
        }
        set.curves.push_back(CurveOf(fmt::format("S{}", s), L, F, x, y));
      }
      std::vector<double> bx = {0, 0.02, 0.05, 0.08}, bl = {0, 1000, 2500, 3000},
                          bh = {500, 3000, 4500, 5000};
      corridors::Corridor band{
          .id = "fd",
          .x_dimension = L,
          .y_dimension = F,
          .shape = corridors::XyBand{CurveOf("lower", L, F, bx, bl),
                                     CurveOf("upper", L, F, bx, bh),
                                     CurveOf("mean", L, F, bx, {250, 2000, 3500, 4000})}};
      c.corridors = {{.id = "fd",
                      .kind = "xy_band",
                      .x = "chest_deflection",
                      .y = "impactor_force",
                      .description = "force-deflection corridor",
                      .corridor = band},
                     {.id = "specimens",
                      .kind = "specimens",
                      .x = "chest_deflection",
                      .y = "impactor_force",
                      .description = "specimen loops",
                      .corridor = corridors::Corridor{
                          .id = "specimens", .x_dimension = L, .y_dimension = F, .shape = set}}};
      c.ratings = {
          Rated("containment", "fd", 0.31, {{"inside_fraction", 0.31}}),
          Rated("peak", "fd", 0.45, {{"peak_y", 0.5}, {"peak_x", 0.4}, {"value_deviation", -0.2}})};
      c.status = CaseStatus::kFailed;
      c.score = 0.38;
      break;
    }
    case 2: {
      c = BaseCase("sample_peak_sweep" + suffix, "abdomen", "PMHS");
      c.gate.enabled = false;
      c.channels = {Channel("belt_force", F, "kN", 6100, n)};
      corridors::Corridor k{
          .id = "peak",
          .x_dimension = T,
          .y_dimension = F,
          .shape = corridors::PeakTarget{
              .dimension = F, .mean = 6500, .sd = 800, .time_mean = 0.025, .time_sd = 0.004}};
      c.corridors = {{.id = "peak",
                      .kind = "peak",
                      .x = "time",
                      .y = "belt_force",
                      .description = "peak belt force target",
                      .corridor = k}};
      c.ratings = {Rated(
          "peak", "peak", 0.55, {{"peak_value", 0.6}, {"peak_time", 0.5}, {"peak_time_s", 0.026}})};
      validation::SweepResult sweep{.id = "speed",
                                    .description = "peak belt force against belt speed",
                                    .x_name = "belt speed",
                                    .y_name = "peak belt force",
                                    .x_dimension = Dimension::Velocity(),
                                    .y_dimension = F,
                                    .x_unit = "m/s",
                                    .y_unit = "kN",
                                    .points = {}};
      for (int i = 0; i < 4; ++i) {
        const double v = 2.0 + 1.5 * i;
        sweep.points.push_back({.x = v,
                                .model = 1000 * v,
                                .target = 1100 * v,
                                .target_low = 900 * v,
                                .target_high = 1300 * v,
                                .label = fmt::format("{} m/s", v)});
      }
      c.sweeps = {sweep};
      c.status = CaseStatus::kPassed;
      c.score = 0.55;
      break;
    }
    case 3: {
      c = BaseCase("sample_no_data" + suffix, "abdomen", "PMHS");
      c.channels = {Channel("belt_force", F, "kN", 5000, n)};
      c.corridors = {{.id = "band",
                      .kind = "time_band",
                      .x = "time",
                      .y = "belt_force",
                      .description = "belt force corridor",
                      .corridor = {},
                      .unavailable = "the data file is not in corridors/data yet"}};
      validation::RatingOutcome o;
      o.spec.method = "iso18571";
      o.spec.corridor = "band";
      o.spec.weight = 1;
      o.not_rated = "no corridor data";
      c.ratings = {o};
      c.status = CaseStatus::kNotRated;
      break;
    }
    case 4: {
      c = BaseCase("sample_errored" + suffix, "lower_extremity", "PMHS");
      corridors::Corridor k{
          .id = "moment",
          .x_dimension = T,
          .y_dimension = Dimension::Moment(),
          .shape = corridors::TimeBand{CurveOf("lower", T, Dimension::Moment(), t_band, lo),
                                       CurveOf("upper", T, Dimension::Moment(), t_band, hi),
                                       std::nullopt}};
      c.corridors = {{.id = "moment",
                      .kind = "time_band",
                      .x = "time",
                      .y = "knee_moment",
                      .description = "knee moment corridor",
                      .corridor = k}};
      c.status = CaseStatus::kErrored;
      c.error =
          "simulation failed at t = 42 ms in element `knee_shear`: the contact penetration exceeds "
          "50 mm";
      break;
    }
    default: {
      c = BaseCase("sample_volunteer_neck" + suffix, "neck", "volunteer");
      c.channels = {Channel("head_rotation", Dimension::Angle(), "deg", 0.6, n)};
      std::vector<double> a_lo, a_hi;
      for (size_t i = 0; i < t_band.size(); ++i) {
        a_lo.push_back(lo[i] / 5000 * 0.5);
        a_hi.push_back(hi[i] / 5000 * 0.7);
      }
      corridors::Corridor k{
          .id = "rot",
          .x_dimension = T,
          .y_dimension = Dimension::Angle(),
          .shape = corridors::TimeBand{CurveOf("lower", T, Dimension::Angle(), t_band, a_lo),
                                       CurveOf("upper", T, Dimension::Angle(), t_band, a_hi),
                                       std::nullopt}};
      c.corridors = {{.id = "rot",
                      .kind = "time_band",
                      .x = "time",
                      .y = "head_rotation",
                      .description = "head rotation corridor",
                      .corridor = k}};
      c.ratings = {Rated("cora", "rot", 0.97, {{"Z", 0.99}, {"EP", 0.96}})};
      c.status = CaseStatus::kPassed;
      c.score = 0.97;
      break;
    }
  }
  return c;
}

inline RunResult MakeSampleRun(const SampleOptions& o = {}) {
  RunResult run;
  run.run_id = "sample-run-0001";
  run.biofid_version = "0.1.0";
  run.commit = "0123456789abcdef0123456789abcdef01234567";
  run.created = "2026-12-13T05:00:00Z";
  run.catalog = "validation/catalog";
  run.parameter_set = "defaults";
  run.parameter_hash = "8f674b549e150256";
  run.wall_time = 1.5;
  for (int copy = 0; copy < o.copies; ++copy) {
    for (int kind = 0; kind < 6; ++kind) run.tests.push_back(SampleCase(kind, copy, o.samples));
  }
  return run;
}

}  // namespace biofid::reports::testing
