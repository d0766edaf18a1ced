#include "reports/model_comparison.h"

#include <algorithm>
#include <map>
#include <set>

#include <fmt/format.h>

#include "reports/html_report.h"
#include "reports/overview.h"
#include "reports/report_text.h"
#include "reports/svg_plot.h"
#include "reports/test_plots.h"

namespace biofid::reports {
namespace {

using validation::CaseResult;
using validation::CaseStatus;

// A plot's legend has room for this many characters of a model's label.
constexpr size_t kLegendLabel = 24;

// One test across the runs.
struct Row {
  std::string id;
  std::vector<const CaseResult*> cases;   // per run; null where the run lacks the test
  const CaseResult* reference = nullptr;  // title, citation, corridors
  std::vector<std::string> ratings;       // "method/corridor" over all runs, in order
};

// "method/corridor", numbered where a test rates one corridor twice with one method.
std::vector<std::string> RatingKeys(const CaseResult& t) {
  std::vector<std::string> keys;
  std::map<std::string, int> seen;
  for (const auto& r : t.ratings) {
    const std::string key = r.spec.method + "/" + r.spec.corridor;
    const int n = ++seen[key];
    keys.push_back(n == 1 ? key : fmt::format("{} #{}", key, n));
  }
  return keys;
}

std::optional<double> RatingScore(const CaseResult& t, const std::string& key) {
  const auto keys = RatingKeys(t);
  for (size_t i = 0; i < keys.size(); ++i) {
    if (keys[i] == key && t.ratings[i].result) return t.ratings[i].result->score;
  }
  return std::nullopt;
}

bool HasCorridorData(const CaseResult& t) {
  return std::any_of(
      t.corridors.begin(), t.corridors.end(), [](const auto& c) { return c.corridor.has_value(); });
}

std::vector<Row> MakeRows(const std::vector<ComparedRun>& runs) {
  std::vector<Row> rows;
  std::map<std::string, size_t> index;
  for (size_t k = 0; k < runs.size(); ++k) {
    for (const CaseResult& t : runs[k].run.tests) {
      auto it = index.find(t.id);
      if (it == index.end()) {
        it = index.emplace(t.id, rows.size()).first;
        rows.push_back({.id = t.id, .cases = std::vector<const CaseResult*>(runs.size())});
      }
      Row& row = rows[it->second];
      row.cases[k] = &t;
      for (const std::string& key : RatingKeys(t)) {
        if (std::find(row.ratings.begin(), row.ratings.end(), key) == row.ratings.end())
          row.ratings.push_back(key);
      }
    }
  }
  for (Row& row : rows) {
    // the reference: the first run with curves and corridor data, else the first that has it
    for (size_t k = 0; k < runs.size() && !row.reference; ++k) {
      if (row.cases[k] && runs[k].curves && HasCorridorData(*row.cases[k]))
        row.reference = row.cases[k];
    }
    for (size_t k = 0; k < runs.size() && !row.reference; ++k) row.reference = row.cases[k];
  }
  return rows;
}

// Mean score per run over the tests every run scored.
std::vector<std::optional<double>> CommonScores(const std::vector<Row>& rows,
                                                size_t runs,
                                                int* common) {
  std::vector<double> sum(runs, 0.0);
  *common = 0;
  for (const Row& row : rows) {
    const bool all = std::all_of(row.cases.begin(), row.cases.end(), [](const CaseResult* c) {
      return c != nullptr && c->score.has_value();
    });
    if (!all) continue;
    ++*common;
    for (size_t k = 0; k < runs; ++k) sum[k] += *row.cases[k]->score;
  }
  std::vector<std::optional<double>> out(runs);
  if (*common > 0) {
    for (size_t k = 0; k < runs; ++k) out[k] = sum[k] / *common;
  }
  return out;
}

std::string Short(const std::string& label) {
  return label.size() <= kLegendLabel ? label : label.substr(0, kLegendLabel - 1) + "…";
}

std::vector<ModelLine> Lines(const std::vector<ComparedRun>& runs,
                             const std::vector<std::string>& labels,
                             const Row& row) {
  std::vector<ModelLine> lines;
  for (size_t k = 0; k < runs.size(); ++k) {
    ModelLine m = ModelStyle(k);
    m.test = runs[k].curves ? row.cases[k] : nullptr;
    m.label = Short(labels[k]);
    lines.push_back(std::move(m));
  }
  return lines;
}

// What differs between the runs that makes their scores not comparable, one line each.
std::vector<std::string> Caveats(const std::vector<ComparedRun>& runs,
                                 const std::vector<std::string>& labels,
                                 const std::vector<Row>& rows) {
  std::vector<std::string> out;
  std::set<std::string> catalogs;
  for (const auto& r : runs) catalogs.insert(r.run.catalog);
  // a test rated with other settings by one run than by another (results files only: the
  // history keeps the settings' hashes, not the settings)
  std::vector<std::string> differing;
  for (const Row& row : rows) {
    std::set<std::string> hashes;
    for (size_t k = 0; k < runs.size(); ++k) {
      if (runs[k].curves && row.cases[k] && !row.cases[k]->ratings.empty())
        hashes.insert(RatingHash(*row.cases[k]));
    }
    if (hashes.size() > 1) differing.push_back(row.id);
  }
  if (!differing.empty()) {
    out.push_back(
        fmt::format("rated with different rating settings by the runs, so their scores "
                    "may not compare: {}",
                    fmt::join(differing, ", ")));
  }
  if (catalogs.size() > 1) out.push_back("the runs come from different catalog folders");
  for (size_t k = 0; k < runs.size(); ++k) {
    if (!runs[k].curves) {
      out.push_back(fmt::format("{}: scores only ({}), no curves", labels[k], runs[k].origin));
    }
  }
  return out;
}

std::string StatusCell(const CaseResult* c) {
  if (c == nullptr) return "<td class=\"n\">—</td>";
  const GradeClass g = ClassOf(*c);
  return fmt::format("<td class=\"n\" title=\"{}\"><span class=\"grade {}\">{}</span></td>",
                     validation::StatusName(c->status),
                     GradeClassCss(g),
                     c->score ? fmt::format("{:.3f}", *c->score) : GradeClassName(g));
}

std::string Swatch(const ModelLine& m) {
  return fmt::format(
      "<svg width=\"26\" height=\"10\" aria-hidden=\"true\"><line x1=\"1\" y1=\"5\" x2=\"25\" "
      "y2=\"5\" stroke=\"{}\" stroke-width=\"2\"{}/></svg>",
      m.color,
      m.dash_array.empty() ? "" : fmt::format(" stroke-dasharray=\"{}\"", m.dash_array));
}

std::string CitationLine(const validation::Citation& c) {
  const std::string url = CitationLink(c);
  return fmt::format(
      "{} ({}). {}. <i>{}</i>.{}",
      EscapeXml(AuthorsText(c)),
      c.year,
      EscapeXml(c.title),
      EscapeXml(c.venue),
      url.empty()
          ? ""
          : fmt::format(" <a href=\"{}\">{}</a>", EscapeXml(url), EscapeXml(CitationLinkText(c))));
}

std::string ModelsTable(const std::vector<ComparedRun>& runs,
                        const std::vector<std::string>& labels,
                        const std::vector<Row>& rows) {
  int common = 0;
  const auto common_scores = CommonScores(rows, runs.size(), &common);
  std::string h =
      "<table class=\"models\"><tr><th>model</th><th>description</th><th>source</th><th>from</th>"
      "<th>created</th><th>biofid</th><th>rating settings</th><th>overall score</th>";
  h += fmt::format("<th>score on the {} tests all rated</th>", common);
  h += "<th>passed</th><th>failed</th><th>not rated</th><th>errored</th><th>not run</th></tr>\n";
  for (size_t k = 0; k < runs.size(); ++k) {
    const RunResult& r = runs[k].run;
    const StatusCounts n = CountStatuses(r.tests);
    h += fmt::format(
        "<tr><td>{} <b>{}</b></td><td class=\"meta\">{}</td><td>{}</td><td><code>{}</code>"
        "</td><td>{}</td><td>{} <code>{}</code></td><td><code>{}</code></td><td class=\"n\">{}</td>"
        "<td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}"
        "</td><td class=\"n\">{}</td><td class=\"n\">{}</td></tr>\n",
        Swatch(ModelStyle(k)),
        EscapeXml(labels[k]),
        EscapeXml(r.model.description),
        EscapeXml(r.model.source),
        EscapeXml(runs[k].origin),
        EscapeXml(r.created),
        EscapeXml(r.biofid_version),
        EscapeXml(r.commit.substr(0, 12)),
        runs[k].curves ? RatingHash(r) : "-",
        ScoreText(OverallScore(r)),
        ScoreText(common_scores[k]),
        n.passed,
        n.failed,
        n.not_rated,
        n.errored,
        n.not_run);
  }
  h += "</table>\n";
  h += "<p class=\"meta\">The overall score is a model's mean over the tests it rated; the next "
       "column is the mean over the tests every model rated, which compares like with like.</p>\n";
  return h;
}

std::string IndexTable(const std::vector<std::string>& labels, const std::vector<Row>& rows) {
  std::string h =
      "<h2>Tests</h2>\n<table class=\"index\"><tr><th>test</th><th>region</th>"
      "<th>subjects</th>";
  for (size_t k = 0; k < labels.size(); ++k) {
    h += fmt::format("<th>{} {}</th>", Swatch(ModelStyle(k)), EscapeXml(labels[k]));
  }
  h += "</tr>\n";
  for (const Row& row : rows) {
    h += fmt::format("<tr><td><a href=\"#test-{0}\">{0}</a></td><td>{1}</td><td>{2}</td>",
                     EscapeXml(row.id),
                     EscapeXml(row.reference->body_region),
                     EscapeXml(row.reference->subject_type));
    for (const CaseResult* c : row.cases) h += StatusCell(c);
    h += "</tr>\n";
  }
  return h + "</table>\n";
}

std::string Section(const std::vector<ComparedRun>& runs,
                    const std::vector<std::string>& labels,
                    const Row& row) {
  const CaseResult& t = *row.reference;
  std::string h = fmt::format(
      "<section class=\"test\" id=\"test-{0}\">\n<h2>{1}</h2>\n<p class=\"meta\"><code>{0}</code> "
      "· {2} · {3} · gate threshold {4:.2f}{5} · <code>{6}</code></p>\n",
      EscapeXml(t.id),
      EscapeXml(t.title.empty() ? t.id : t.title),
      EscapeXml(t.body_region),
      EscapeXml(t.subject_type),
      t.gate.threshold,
      GateNote(t),
      EscapeXml(t.file));
  if (!t.citation.title.empty()) {
    h += fmt::format("<p><b>Citation.</b> {}</p>\n", CitationLine(t.citation));
  }
  h += "<table class=\"compare\"><tr><th></th>";
  for (size_t k = 0; k < labels.size(); ++k) {
    h += fmt::format("<th>{} {}</th>", Swatch(ModelStyle(k)), EscapeXml(labels[k]));
  }
  h += "</tr>\n<tr><td>status</td>";
  for (const CaseResult* c : row.cases) {
    h += fmt::format("<td>{}</td>", c ? validation::StatusName(c->status) : "—");
  }
  h += "</tr>\n<tr><td><b>score</b></td>";
  for (const CaseResult* c : row.cases) h += StatusCell(c);
  h += "</tr>\n";
  for (const std::string& key : row.ratings) {
    h += fmt::format("<tr><td>{}</td>", EscapeXml(key));
    for (const CaseResult* c : row.cases) {
      const auto score = c ? RatingScore(*c, key) : std::nullopt;
      h += fmt::format("<td class=\"n\">{}</td>", ScoreText(score));
    }
    h += "</tr>\n";
  }
  h += "</table>\n";
  for (size_t k = 0; k < runs.size(); ++k) {
    const CaseResult* c = row.cases[k];
    if (c == nullptr) continue;
    if (c->status == CaseStatus::kErrored) {
      h += fmt::format(
          "<p class=\"error\">{}: errored: {}</p>\n", EscapeXml(labels[k]), EscapeXml(c->error));
    } else if (c->status == CaseStatus::kNotRun) {
      h += fmt::format(
          "<p class=\"meta\">{}: not run: {}</p>\n", EscapeXml(labels[k]), EscapeXml(c->error));
    }
  }
  h += "<div class=\"plots\">\n";
  for (const Plot& p : MakeComparisonPlots(t, Lines(runs, labels, row))) h += RenderSvg(p);
  return h + "</div>\n</section>\n";
}

// Text in a Markdown table cell.
std::string Cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> ModelLabels(const std::vector<ComparedRun>& runs) {
  std::vector<std::string> labels;
  std::map<std::string, int> count;
  for (const auto& r : runs) {
    std::string label = r.run.model.name.empty() ? "unknown model" : r.run.model.name;
    if (!r.run.model.version.empty()) label += " " + r.run.model.version;
    labels.push_back(label);
    ++count[label];
  }
  for (size_t k = 0; k < runs.size(); ++k) {
    if (count[labels[k]] > 1) labels[k] += " @ " + runs[k].run.created;
  }
  return labels;
}

std::string RenderComparisonHtml(const std::vector<ComparedRun>& runs) {
  const std::vector<std::string> labels = ModelLabels(runs);
  const std::vector<Row> rows = MakeRows(runs);
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>biofid "
      "model comparison</title>\n<style>";
  h += HtmlReportStyle();
  h += "table.compare td.n{min-width:5em} table.models td.meta{max-width:28em}</style></head>"
       "<body>\n<h1>biofid model comparison</h1>\n";
  h += fmt::format(
      "<p class=\"meta\">{} models · {} tests · one column and one line per model</p>\n",
      runs.size(),
      rows.size());
  h += "<section id=\"overview\">\n<h2>Models</h2>\n" + ModelsTable(runs, labels, rows);
  for (const std::string& c : Caveats(runs, labels, rows)) {
    h += fmt::format("<p class=\"error\">{}</p>\n", EscapeXml(c));
  }
  h += "</section>\n";
  h += IndexTable(labels, rows);
  for (const Row& row : rows) h += Section(runs, labels, row);
  h += "<p class=\"meta\">Written by <code>biofid report</code> from results files (and the "
       "history) alone; see docs/report.md.</p>\n</body></html>\n";
  return h;
}

MarkdownReport RenderComparisonMarkdown(const std::vector<ComparedRun>& runs) {
  const std::vector<std::string> labels = ModelLabels(runs);
  const std::vector<Row> rows = MakeRows(runs);
  MarkdownReport report;
  std::string& md = report.text;
  int common = 0;
  const auto common_scores = CommonScores(rows, runs.size(), &common);
  md = fmt::format(
      "# biofid model comparison\n\n{} models · {} tests. The same report as one page: "
      "`index.html` beside this file.\n\n## Models\n\n| model | source | created | overall score | "
      "score on the {} tests all rated | passed | failed | not rated | errored | not run |\n"
      "|---|---|---|--:|--:|--:|--:|--:|--:|--:|\n",
      runs.size(),
      rows.size(),
      common);
  for (size_t k = 0; k < runs.size(); ++k) {
    const StatusCounts n = CountStatuses(runs[k].run.tests);
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                      Cell(labels[k]),
                      Cell(runs[k].run.model.source),
                      Cell(runs[k].run.created),
                      ScoreText(OverallScore(runs[k].run)),
                      ScoreText(common_scores[k]),
                      n.passed,
                      n.failed,
                      n.not_rated,
                      n.errored,
                      n.not_run);
  }
  md += "\n";
  for (const std::string& c : Caveats(runs, labels, rows)) md += fmt::format("> {}\n\n", Cell(c));
  md += "## Tests\n\n| test |";
  for (const auto& l : labels) md += fmt::format(" {} |", Cell(l));
  md += "\n|---|";
  for (size_t k = 0; k < labels.size(); ++k) md += "--:|";
  md += "\n";
  for (const Row& row : rows) {
    md += fmt::format("| [{}](#{}) |", row.id, PlotFileStem(row.id));
    for (const CaseResult* c : row.cases) {
      md += fmt::format(" {} |",
                        c == nullptr ? "—"
                        : c->score   ? fmt::format("{:.3f}", *c->score)
                                     : validation::StatusName(c->status));
    }
    md += "\n";
  }
  md += "\n## Test details\n\n";
  for (const Row& row : rows) {
    const std::string stem = PlotFileStem(row.id);
    md += fmt::format("<a id=\"{}\"></a>\n\n### {}\n\n| |", stem, Cell(row.reference->title));
    for (const auto& l : labels) md += fmt::format(" {} |", Cell(l));
    md += "\n|---|";
    for (size_t k = 0; k < labels.size(); ++k) md += "--:|";
    md += "\n| **score** |";
    for (const CaseResult* c : row.cases) {
      md += fmt::format(" {} |",
                        c == nullptr ? "—"
                        : c->score   ? fmt::format("{:.3f}", *c->score)
                                     : validation::StatusName(c->status));
    }
    md += "\n";
    for (const std::string& key : row.ratings) {
      md += fmt::format("| {} |", Cell(key));
      for (const CaseResult* c : row.cases) {
        md += fmt::format(" {} |", ScoreText(c ? RatingScore(*c, key) : std::nullopt));
      }
      md += "\n";
    }
    md += "\n";
    int n = 0;
    for (const Plot& p : MakeComparisonPlots(*row.reference, Lines(runs, labels, row))) {
      const std::string file = fmt::format("{}-{}.svg", stem, ++n);
      md += fmt::format("![{}](plots/{})\n", Cell(p.title), file);
      report.plots.emplace_back(file, RenderSvg(p));
    }
    if (n > 0) md += "\n";
  }
  return report;
}

}  // namespace biofid::reports
