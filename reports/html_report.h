// The quality report: one self-contained HTML file (inline SVG and CSS, no script, no network,
// opens from disk) made from a results file alone, so that it can be rebuilt without
// re-running. It opens with an overview (per body region and subject type: how many tests are
// excellent / good / fair / poor / not rated / errored, and the overall biofidelity score), then
// an index of the tests, then one section per test: citation with DOI, setup, processing
// chain, plots, score table with sub-scores and grades, injury criteria, the trend of its
// score over past runs, and the reason where it errored. Layout: docs/report.md.
//
//   RunResult run = ReadResults("out/results.json");
//   Trends trends = History("out/history.sqlite", History::kRead).LoadTrends(30, run.model.name);
//   WriteHtmlReport(run, "out/report", {.trends = &trends});   // out/report/index.html
#pragma once

#include <filesystem>
#include <string>

#include "reports/history.h"
#include "reports/run_result.h"
#include "reports/test_plots.h"

namespace biofid::reports {

struct ReportOptions {
  const Trends* trends = nullptr;  // scores of past runs per test; none: no trend section
  std::string history_file;        // where the trends come from, for the header
};

std::string RenderHtmlReport(const RunResult& run, const ReportOptions& options = {});
void WriteHtmlReport(const RunResult& run,
                     const std::filesystem::path& out_dir,
                     const ReportOptions& options = {});

// The report's style sheet (shared by the single-run and the model comparison pages).
const char* HtmlReportStyle();

// One test's <section class="test" id="test-ID"> (reports/html_test_section.cc).
std::string RenderHtmlTestSection(const validation::CaseResult& test,
                                  const ReportOptions& options,
                                  const std::string& run_id);

}  // namespace biofid::reports
