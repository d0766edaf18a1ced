#include "reports/report_files.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/diagnostics.h"
#include "reports/junit_xml.h"
#include "reports/markdown_report.h"
#include "reports/model_comparison.h"

namespace biofid::reports {
namespace {

namespace fs = std::filesystem;

// `path` relative to `dir` when it lies inside it, else empty.
fs::path Inside(const fs::path& path, const fs::path& dir) {
  const fs::path a = fs::weakly_canonical(fs::absolute(path));
  const fs::path b = fs::weakly_canonical(fs::absolute(dir));
  const fs::path rel = a.lexically_relative(b);
  if (rel.empty() || *rel.begin() == "..") return {};
  return rel;
}

// The folder is replaced whole: refuse one that holds anything a report did not write (a
// results.json beside the report would go with the old folder).
void RefuseForeignContent(const fs::path& out_dir, const fs::path& junit_inside) {
  std::error_code ec;
  if (!fs::is_directory(out_dir, ec)) return;
  std::set<std::string> ours = {"index.html", "report.md", "junit.xml", "plots"};
  if (!junit_inside.empty()) ours.insert(junit_inside.begin()->string());
  for (const auto& e : fs::directory_iterator(out_dir)) {
    const std::string name = e.path().filename().string();
    if (ours.count(name) || name.rfind(".plots-", 0) == 0) continue;  // .plots-*: an older biofid
    ThrowInputError({.file = e.path().string(),
                     .rule = "is not part of a report, and `biofid report` replaces its folder "
                             "whole",
                     .fix = fmt::format("give --out a folder of its own, e.g. {}",
                                        (out_dir / "report").string())});
  }
}

// The Markdown's images. They are not flushed one by one (hundreds of fsyncs would dominate the
// report's time): the folder they are in is swapped in only when all are written.
void WritePlots(const fs::path& dir,
                const std::vector<std::pair<std::string, std::string>>& plots) {
  fs::create_directories(dir);
  for (const auto& [name, svg] : plots) {
    std::ofstream out(dir / name, std::ios::binary);
    out << svg;
    out.close();
    if (!out) {
      ThrowInputError({.file = (dir / name).string(),
                       .rule = fmt::format("cannot write the file: {}", std::strerror(errno))});
    }
  }
}

// The report's files written as one unit, whatever page they hold.
template <class Render>
ReportFiles WriteFolder(const fs::path& out_dir, const fs::path& junit, Render render) {
  ReportFiles files{.html = out_dir / "index.html",
                    .markdown = out_dir / "report.md",
                    .junit = junit.empty() ? out_dir / "junit.xml" : junit,
                    .plots_dir = out_dir / "plots"};
  const fs::path junit_inside = Inside(files.junit, out_dir);
  RefuseForeignContent(out_dir, junit_inside);
  if (junit_inside.empty()) CheckWritable(files.junit);  // fails before the folder changes
  std::string html, xml;
  MarkdownReport md;
  render(&html, &md, &xml);

  AtomicFolder folder(out_dir);
  const fs::path& staged = folder.staging();
  try {
    WritePlots(staged / "plots", md.plots);
    WriteFileAtomically(staged / "report.md", md.text);
    WriteFileAtomically(staged / "index.html", html);
    // a JUnit file elsewhere is written on its own, after the folder
    if (!junit_inside.empty()) WriteFileAtomically(staged / junit_inside, xml);
  } catch (const InputError& e) {
    // name the file as it would have been, not its place in the staging folder
    std::vector<Diagnostic> d = e.diagnostics();
    for (auto& x : d) {
      if (x.file.rfind(staged.string(), 0) == 0)
        x.file = (out_dir / fs::path(x.file).lexically_relative(staged)).string();
    }
    throw InputError(std::move(d));
  }
  folder.Commit();
  if (junit_inside.empty()) WriteFileAtomically(files.junit, xml);
  files.plots = md.plots.size();
  files.html_bytes = html.size();
  return files;
}

}  // namespace

ReportFiles WriteReport(const RunResult& run,
                        const fs::path& out_dir,
                        const ReportOptions& options,
                        const fs::path& junit) {
  return WriteFolder(out_dir, junit, [&](std::string* html, MarkdownReport* md, std::string* xml) {
    *html = RenderHtmlReport(run, options);
    *md = RenderMarkdownReport(run, options);
    *xml = RenderJUnitXml(run);
  });
}

ReportFiles WriteComparisonReport(const std::vector<ComparedRun>& runs,
                                  const fs::path& out_dir,
                                  const fs::path& junit) {
  return WriteFolder(out_dir, junit, [&](std::string* html, MarkdownReport* md, std::string* xml) {
    *html = RenderComparisonHtml(runs);
    *md = RenderComparisonMarkdown(runs);
    *xml = RenderJUnitXml(runs.front().run);
  });
}

}  // namespace biofid::reports
