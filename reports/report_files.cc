#include "reports/report_files.h"

#include <fstream>
#include <random>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "reports/junit_xml.h"
#include "reports/markdown_report.h"

namespace biofid::reports {
namespace {

namespace fs = std::filesystem;

// The Markdown's images: written to a fresh folder beside the old one, then swapped in. They
// are not flushed one by one (hundreds of fsyncs would dominate the report's time); a crash
// leaves at worst a stale folder named .plots-*, which the next report removes.
void WritePlots(const fs::path& out_dir,
                const std::vector<std::pair<std::string, std::string>>& plots) {
  std::random_device device;
  const fs::path fresh = out_dir / fmt::format(".plots-{:08x}", static_cast<uint32_t>(device()));
  fs::create_directories(fresh);
  for (const auto& [name, svg] : plots) {
    std::ofstream out(fresh / name, std::ios::binary);
    out << svg;
    if (!out) throw std::runtime_error(fmt::format("{}: write failed", (fresh / name).string()));
  }
  const fs::path target = out_dir / "plots";
  const fs::path old = out_dir / fmt::format(".plots-old-{:08x}", static_cast<uint32_t>(device()));
  std::error_code ec;
  if (fs::exists(target, ec)) fs::rename(target, old);
  fs::rename(fresh, target);
  for (const auto& e : fs::directory_iterator(out_dir)) {
    if (e.is_directory() && e.path().filename().string().rfind(".plots-", 0) == 0)
      fs::remove_all(e.path(), ec);
  }
}

}  // namespace

ReportFiles WriteReport(const RunResult& run,
                        const fs::path& out_dir,
                        const ReportOptions& options,
                        const fs::path& junit) {
  ReportFiles files{.html = out_dir / "index.html",
                    .markdown = out_dir / "report.md",
                    .junit = junit.empty() ? out_dir / "junit.xml" : junit,
                    .plots_dir = out_dir / "plots"};
  const std::string html = RenderHtmlReport(run, options);
  const MarkdownReport md = RenderMarkdownReport(run, options);
  const std::string xml = RenderJUnitXml(run);
  fs::create_directories(out_dir);
  WritePlots(out_dir, md.plots);
  WriteFileAtomically(files.markdown, md.text);
  WriteFileAtomically(files.junit, xml);
  WriteFileAtomically(files.html, html);
  files.plots = md.plots.size();
  files.html_bytes = html.size();
  return files;
}

}  // namespace biofid::reports
