// Several models side by side: the report of `biofid report --results A --results B ...` (or
// of the history's latest run of each model). One page shows, per test, one column per model
// (status, score, every rating's score) and one line per model in every plot — the built-in
// model, a user's model, its previous version — over the same corridors.
//
//   std::vector<ComparedRun> runs = {{.run = ReadResults("biofid/results.json")},
//                                    {.run = ReadResults("safer/results.json")}};
//   std::string html = RenderComparisonHtml(runs);
//
// The first run is the reference: its tests come first, its corridors are drawn (a test only
// another run has is drawn from that run). A run from the history holds scores but no curves
// (`curves = false`): it has its column and no line. The overview compares the models on the
// tests every one of them rated, so that a model is not ranked up for leaving out hard tests;
// rating settings that differ between the runs are named, since such scores do not compare.
// Layout: docs/report.md.
#pragma once

#include <string>
#include <vector>

#include "reports/markdown_report.h"
#include "reports/run_result.h"

namespace biofid::reports {

struct ComparedRun {
  RunResult run;
  bool curves = true;  // false: scores only (a run loaded from the history)
  std::string origin;  // where it came from: a results file, "history.sqlite run 12"
};

// One label per run: "<name> <version>"; the same label twice gets the run's date and time.
std::vector<std::string> ModelLabels(const std::vector<ComparedRun>& runs);

std::string RenderComparisonHtml(const std::vector<ComparedRun>& runs);
MarkdownReport RenderComparisonMarkdown(const std::vector<ComparedRun>& runs);

}  // namespace biofid::reports
