#include "reports/html_report.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "reports/overview.h"
#include "reports/report_text.h"
#include "reports/svg_plot.h"

namespace biofid::reports {
namespace {

using validation::CaseResult;
using validation::CaseStatus;

// Okabe-Ito colours; every count is also written as a number, so colour is never the only cue.
constexpr const char* kStyle = R"(
body{font-family:system-ui,-apple-system,"Segoe UI",sans-serif;margin:2em auto;max-width:1200px;color:#222;padding:0 1em}
h1{margin-bottom:.2em} h3{margin:1em 0 .3em} .meta{color:#555}
table{border-collapse:collapse;margin:.8em 0} td,th{border:1px solid #ccc;padding:3px 8px;text-align:left;vertical-align:top;font-size:.92em}
th{background:#f3f3f3} td.n{text-align:right;font-variant-numeric:tabular-nums}
table.subscores td{border:none;padding:0 6px 0 0;font-size:.9em}
.badge,.grade{font-size:.62em;padding:2px 8px;border-radius:8px;vertical-align:middle;white-space:nowrap}
.badge{color:#fff} .passed{background:#009E73}.failed{background:#D55E00}.not_rated{background:#777}.errored{background:#000}.not_run{background:#fff;color:#333;border:1px dashed #555}.known_failure{background:#E69F00}.known_failure_passes{background:#CC79A7}
.grade{font-size:.85em;border:1px solid #0003}
h2 .grade{font-size:.62em}
.g-excellent{background:#009E73;color:#fff}.g-good{background:#56B4E9;color:#000}.g-fair{background:#E69F00;color:#000}
.g-poor{background:#D55E00;color:#fff}.g-notrated{background:#ddd;color:#000}.g-errored{background:#000;color:#fff}.g-notrun{background:#fff;color:#333;border:1px dashed #777}
.bar{display:flex;width:260px;height:16px;border:1px solid #888}
.bar span{display:block;height:100%}
.headline{font-size:1.3em} .error{color:#a00;font-weight:bold;background:#fff4f4;border-left:4px solid #a00;padding:4px 8px}
section.test{border-top:2px solid #ddd;margin-top:1.5em}
.plots{display:flex;flex-wrap:wrap;gap:12px} svg.plot{background:#fff;border:1px solid #eee}
svg.spark{vertical-align:middle}
)";

std::string CountsCells(const GradeCounts& c) {
  std::string h;
  for (GradeClass g : kGradeClasses) {
    const int n = c.Of(g);
    h += fmt::format("<td class=\"n{}\">{}</td>", n ? std::string(" ") + GradeClassCss(g) : "", n);
  }
  h += fmt::format("<td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td>",
                   c.total(),
                   c.below_threshold,
                   ScoreText(c.score));
  // a stacked bar, with each part's count in its hover title
  h += "<td><div class=\"bar\">";
  for (GradeClass g : kGradeClasses) {
    const int n = c.Of(g);
    if (n == 0) continue;
    h += fmt::format("<span class=\"{}\" style=\"width:{:.1f}%\" title=\"{} {}\"></span>",
                     GradeClassCss(g),
                     100.0 * n / std::max(1, c.total()),
                     n,
                     GradeClassName(g));
  }
  return h + "</div></td>";
}

std::string OverviewHtml(const RunResult& run) {
  const Overview o = MakeOverview(run);
  std::string h = "<section id=\"overview\">\n<h2>Overview</h2>\n";
  h += fmt::format(
      "<p class=\"headline\">Overall biofidelity score: <b>{}</b>{} over {} rated of {} "
      "tests{}.</p>\n",
      ScoreText(o.all.counts.score),
      o.all.counts.score ? fmt::format(" ({})", validation::GradeOf(*o.all.counts.score)) : "",
      o.all.counts.rated(),
      o.all.counts.total(),
      o.all.counts.not_run > 0
          ? fmt::format(" ({} not run: the responses do not cover them)", o.all.counts.not_run)
          : "");
  h += "<table class=\"overview\"><tr><th>body region</th><th>subjects</th>";
  for (GradeClass g : kGradeClasses) h += fmt::format("<th>{}</th>", GradeClassName(g));
  h += "<th>tests</th><th>below threshold</th><th>mean score</th><th>grades</th></tr>\n";
  auto row = [&](const OverviewRow& r,
                 const std::string& region,
                 const std::string& subjects,
                 bool strong) {
    h += fmt::format("<tr{}><td>{}</td><td>{}</td>{}</tr>\n",
                     strong ? " style=\"font-weight:bold\"" : "",
                     EscapeXml(region),
                     EscapeXml(subjects),
                     CountsCells(r.counts));
  };
  for (const auto& r : o.rows) row(r, r.body_region, r.subject_type, false);
  if (o.rows.size() > 1) {
    for (const auto& r : o.by_region) row(r, r.body_region, "all", false);
    for (const auto& r : o.by_subject) row(r, "all", r.subject_type, false);
  }
  row(o.all, "all", "all", true);
  h += "</table>\n<p class=\"meta\">Grades are the ISO/TS 18571 bands for every method: excellent "
       "&gt; 0.94, good "
       "&gt; 0.80, fair &gt; 0.58, poor otherwise. The overall score is the mean score of the "
       "rated tests.</p>\n";
  std::string errors;
  for (const auto& t : run.tests) {
    if (t.status == CaseStatus::kErrored) {
      errors += fmt::format(
          "<li><a href=\"#test-{0}\">{0}</a>: {1}</li>\n", EscapeXml(t.id), EscapeXml(t.error));
    }
  }
  if (!errors.empty())
    h += "<p class=\"error\">Errored tests:</p><ul class=\"errors\">\n" + errors + "</ul>\n";
  return h + "</section>\n";
}

// A 90 x 18 px line of the scores (0 at the bottom, 1 at the top), the last point marked.
std::string SparkSvg(const std::vector<TrendPoint>& points) {
  std::vector<std::pair<double, double>> xy;
  for (size_t i = 0; i < points.size(); ++i) {
    if (points[i].score) {
      xy.emplace_back(2 + 86.0 * static_cast<double>(i) /
                              static_cast<double>(std::max<size_t>(1, points.size() - 1)),
                      16 - 14 * std::clamp(*points[i].score, 0.0, 1.0));
    }
  }
  std::string line;
  for (const auto& [x, y] : xy) line += fmt::format("{:.1f},{:.1f} ", x, y);
  std::string svg =
      "<svg class=\"spark\" width=\"90\" height=\"18\" viewBox=\"0 0 90 18\" role=\"img\" "
      "aria-label=\"score trend\">";
  if (!xy.empty()) {
    svg += fmt::format(
        "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\"/>"
        "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"2.5\" fill=\"{}\"/>",
        line,
        kMeanColor,
        xy.back().first,
        xy.back().second,
        kModelColor);
  }
  return svg + "</svg>";
}

std::string IndexHtml(const RunResult& run, const ReportOptions& options) {
  std::string h =
      "<h2>Tests</h2>\n<table class=\"index\"><tr><th>test</th><th>region</th><th>subjects</th>"
      "<th>status</th><th>score</th><th>grade</th><th>threshold</th>";
  if (options.trends) h += "<th>trend</th><th>change</th>";
  h += "</tr>\n";
  static const std::vector<TrendPoint> kNone;
  for (const auto& t : run.tests) {
    const GradeClass g = ClassOf(t);
    h += fmt::format(
        "<tr><td><a href=\"#test-{0}\">{0}</a></td><td>{1}</td><td>{2}</td><td>{3}</td>"
        "<td class=\"n\">{4}</td><td><span class=\"grade {5}\">{6}</span></td><td "
        "class=\"n\">{7:.2f}{8}</td>",
        EscapeXml(t.id),
        EscapeXml(t.body_region),
        EscapeXml(t.subject_type),
        EscapeXml(StatusText(t)),
        ScoreText(t.score),
        GradeClassCss(g),
        GradeClassName(g),
        t.gate.threshold,
        EscapeXml(GateNote(t)));
    if (options.trends) {
      const auto it = options.trends->find(t.id);
      const auto points =
          TrendWithCurrent(t, it == options.trends->end() ? kNone : it->second, run.run_id);
      const auto change = LastChange(points);
      h += fmt::format(
          "<td title=\"score over the last {} runs: {}\">{}</td><td class=\"n\">{}</td>",
          points.size(),
          Sparkline(points),
          SparkSvg(points),
          change ? DeltaText(*change) : "-");
    }
    h += "</tr>\n";
  }
  return h + "</table>\n";
}

}  // namespace

const char* HtmlReportStyle() { return kStyle; }

std::string RenderHtmlReport(const RunResult& run, const ReportOptions& options) {
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>biofid "
      "quality report</title>\n<style>";
  h += kStyle;
  h += "</style></head><body>\n<h1>biofid quality report</h1>\n";
  h += fmt::format(
      "<p class=\"meta\">model <b>{}</b> · {} · commit <code>{}</code> · biofid {} · parameter "
      "set {} (<code>{}</code>) · "
      "rating settings <code>{}</code> · catalog <code>{}</code> · {:.2f} s{}</p>\n",
      EscapeXml(ModelText(run.model)),
      EscapeXml(run.created),
      EscapeXml(run.commit),
      EscapeXml(run.biofid_version),
      EscapeXml(run.parameter_set),
      EscapeXml(run.parameter_hash),
      RatingHash(run),
      EscapeXml(run.catalog),
      run.wall_time,
      options.history_file.empty()
          ? ""
          : " · history <code>" + EscapeXml(options.history_file) + "</code>");
  h += OverviewHtml(run);
  h += IndexHtml(run, options);
  for (const auto& t : run.tests) h += RenderHtmlTestSection(t, options, run.run_id);
  h += "<p class=\"meta\">Written by <code>biofid report</code> from the results file alone; "
       "see docs/report.md.</p>\n</body></html>\n";
  return h;
}

void WriteHtmlReport(const RunResult& run,
                     const std::filesystem::path& out_dir,
                     const ReportOptions& options) {
  WriteFileAtomically(out_dir / "index.html", RenderHtmlReport(run, options));
}

}  // namespace biofid::reports
