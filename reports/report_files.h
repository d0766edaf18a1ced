// The report folder `biofid report` writes, all from one results file (and, for trends, the
// history):
//   index.html   the self-contained HTML report (reports/html_report.h)
//   report.md    the same as Markdown for a merge request (reports/markdown_report.h)
//   plots/*.svg  the Markdown's images
//   junit.xml    JUnit XML for CI (reports/junit_xml.h), unless another path is given
// Each file is written atomically; plots/ is built aside and swapped in, so a reader sees the
// previous set or the new one.
//
//   ReportFiles files = WriteReport(run, "out/report", {.trends = &trends});
#pragma once

#include <filesystem>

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

}  // namespace biofid::reports
