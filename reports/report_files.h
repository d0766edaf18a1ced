// The report folder `biofid report` writes, all from one results file (and, for trends, the
// history):
//   index.html   the self-contained HTML report (reports/html_report.h)
//   report.md    the same as Markdown for a merge request (reports/markdown_report.h)
//   plots/*.svg  the Markdown's images
//   junit.xml    JUnit XML for CI (reports/junit_xml.h), unless another path is given
// The folder is written as one unit: built in a fresh sibling folder and swapped in
// (core/atomic_file.h AtomicFolder), so a reader — or a failure half-way — sees the previous
// report whole or the new one whole, never half of each. A JUnit file given outside the folder
// is written atomically after it. Because the folder is replaced whole, one that holds anything a
// report does not write (e.g. a results.json) is refused as bad input, naming the entry.
//
//   ReportFiles files = WriteReport(run, "out/report", {.trends = &trends});
#pragma once

#include <filesystem>
#include <vector>

#include "reports/html_report.h"

namespace biofid::reports {

struct ReportFiles {
  std::filesystem::path html, markdown, junit, plots_dir;
  size_t plots = 0;
  size_t html_bytes = 0;
};

// `junit` empty: out_dir / "junit.xml".
ReportFiles WriteReport(const RunResult& run,
                        const std::filesystem::path& out_dir,
                        const ReportOptions& options = {},
                        const std::filesystem::path& junit = {});

struct ComparedRun;
// Several models side by side (reports/model_comparison.h), in the same files; the JUnit file
// is the first run's.
ReportFiles WriteComparisonReport(const std::vector<ComparedRun>& runs,
                                  const std::filesystem::path& out_dir,
                                  const std::filesystem::path& junit = {});

}  // namespace biofid::reports
