// The plots of one test case, as data for reports/svg_plot.h: one per corridor with the
// model's response over it (a time band or a force–deflection cross-plot with its mean,
// specimen curves in light lines, a peak target as a box), one per study sweep (model against
// the experiment across the study's conditions) and the trend of the test's score over past
// runs. The HTML report inlines them; the Markdown report links them as SVG files.
//
//   for (const Plot& p : MakeTestPlots(test)) html += RenderSvg(p);
//   if (auto trend = MakeTrendPlot(test, trends[test.id], run.run_id)) html += RenderSvg(*trend);
//
// Axes are in display units: time in ms, channels in the unit the catalog names for them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "reports/history.h"
#include "reports/svg_plot.h"
#include "validation/runner/case_result.h"

namespace biofid::reports {

// Display factor and label of an axis: "time" shows in ms, channels in their catalog unit.
struct Axis {
  double factor = 1;  // display = SI / factor
  std::string label;  // e.g. "chest_deflection [mm]"
};
Axis AxisFor(const validation::CaseResult& test, const std::string& name);

// Corridor plots (specimen sets on the same axes as a band join the band's plot), then sweeps.
// Plot ids are "<test id>-<n>"; kinds "corridor" and "sweep".
std::vector<Plot> MakeTestPlots(const validation::CaseResult& test);

// One model's line in the plots of several models side by side.
struct ModelLine {
  const validation::CaseResult* test = nullptr;  // this model's result of the test, or none
  std::string label;                             // e.g. "SAFER HBM 11.0"
  std::string color = kModelColor;
  std::string dash_array;  // "" solid
};
// The colour and dashes of the n-th model (Okabe-Ito colours the corridors do not use, each
// with its own dashes so that colour is not the only cue).
ModelLine ModelStyle(size_t n);

// The plots of `reference` (its corridors, specimens, sweeps' targets) with one line per model
// (a model without the test or its curves draws none). MakeTestPlots is this with one model.
std::vector<Plot> MakeComparisonPlots(const validation::CaseResult& reference,
                                      const std::vector<ModelLine>& models);

// The points of a test's trend: the history's, with this run's score appended when the
// history does not hold this run (matched by run id).
std::vector<TrendPoint> TrendWithCurrent(const validation::CaseResult& test,
                                         const std::vector<TrendPoint>& history,
                                         const std::string& run_id);

// Score against run number with the gate threshold; nothing without points. Kind "trend".
std::optional<Plot> MakeTrendPlot(const validation::CaseResult& test,
                                  const std::vector<TrendPoint>& points,
                                  const std::string& run_id);

}  // namespace biofid::reports
