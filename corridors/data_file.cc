#include "corridors/data_file.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "core/yaml_archive.h"
#include "corridors/yaml_emit_archive.h"

namespace biofid::corridors {

template <class A>
void Supplement::Serialize(A* a) {
  a->Visit("of", &of, {.doc = "the publication it supplements", .non_empty = true});
  a->Visit("url", &url, {.doc = "where the supplement is published", .optional = true});
  a->Visit(
      "doi",
      &doi,
      {.doc = "its DOI (instead of url)", .optional = true, .pattern = "10\\.[0-9]{4,9}/\\S+"});
  a->Visit("file", &file, {.doc = "the supplement's file or table", .non_empty = true});
}

template <class A>
void Digitisation::Serialize(A* a) {
  a->Visit("tool", &tool, {.doc = "the digitising tool and its version", .non_empty = true});
  a->Visit(
      "figure", &figure, {.doc = "the figure digitised (publication, number)", .non_empty = true});
}

template <class A>
void Digitization::Serialize(A* a) {
  a->Visit("by", &by, {.doc = "who digitised or processed the numbers", .non_empty = true});
  a->Visit("repository", &repository, {.doc = "source repository (owner/name)", .optional = true});
  a->Visit(
      "commit", &commit, {.doc = "full commit hash", .optional = true, .pattern = "[0-9a-f]{40}"});
  a->Visit("path", &path, {.doc = "path of the file in the repository", .optional = true});
  a->Visit(
      "page",
      &page,
      {.doc = "web page or printed table the numbers were transcribed from", .optional = true});
  a->Visit("supplement", &supplement, {.doc = "a paper's supplement the numbers come from"});
  a->Visit("digitised", &digitised, {.doc = "a digitisation of a figure: tool and figure"});
}

template <class A>
void CurveSpec::Serialize(A* a) {
  a->Visit("name", &name, {.doc = "name of the curve", .non_empty = true});
  a->Visit("of", &of, {.doc = "a curve of the layout this one is derived from", .optional = true});
  a->Visit("x", &x, {.doc = "header of the x column (in name_row)", .optional = true});
  a->Visit("y", &y, {.doc = "header of the y column (in name_row)", .optional = true});
  a->Visit("x_index",
           &x_index,
           {.doc = "1-based file column of x, instead of `x:` (for headers that repeat)",
            .optional = true,
            .ge = 1});
  a->Visit("y_index",
           &y_index,
           {.doc = "1-based file column of y, instead of `y:` (for headers that repeat)",
            .optional = true,
            .ge = 1});
  a->Visit(
      "x_unit",
      &x_unit,
      {.doc = "unit of this curve's stored x values (default: format.x_unit)", .optional = true});
  a->Visit(
      "y_unit",
      &y_unit,
      {.doc = "unit of this curve's stored y values (default: format.y_unit)", .optional = true});
  a->Visit("block",
           &block,
           {.doc = "1-based run of non-empty rows when empty rows split the columns",
            .optional = true,
            .ge = 1});
  a->Visit(
      "part",
      &part,
      {.doc =
           "upper or lower branch of a closed polygon, split at its leftmost and rightmost points",
       .optional = true,
       .one_of = {"upper", "lower"}});
  a->Visit("time_order",
           &time_order,
           {.doc = "sorted: a digitised time history read ordered by time (points of equal time "
                   "merged to their mean); as_stored (default): time must increase",
            .optional = true,
            .one_of = {"as_stored", "sorted"}});
  a->Visit("mean",
           &mean,
           {.doc = "with sd and k_sd: the curve mean + k_sd * sd (e.g. mean and SD in two files)",
            .optional = true});
  a->Visit("sd", &sd, {.doc = "the SD curve of mean + k_sd * sd", .optional = true});
  a->Visit("k_sd", &k_sd, {.doc = "the SDs added to the mean (negative: below)"});
  a->Visit("sort_by_x", &sort_by_x, {.doc = "sort this curve's points by x"});
}

template <class A>
void DataFormat::Serialize(A* a) {
  a->Visit("delimiter",
           &delimiter,
           {.doc = "cell separator", .optional = true, .one_of = {"auto", ";", ","}});
  a->Visit(
      "header_rows", &header_rows, {.doc = "number of header rows", .optional = true, .ge = 0});
  a->Visit("layout",
           &layout,
           {.doc = "pairs: (x, y) column pairs; columns: shared x column; explicit: only `curves`",
            .optional = true,
            .one_of = {"pairs", "columns", "explicit"}});
  a->Visit("name_row",
           &name_row,
           {.doc = "1-based header row with curve names", .optional = true, .ge = 1});
  a->Visit("name_regex",
           &name_regex,
           {.doc = "regex whose group 1 is the curve name", .optional = true});
  a->Visit(
      "x_column", &x_column, {.doc = "columns layout: name of the x column", .optional = true});
  a->Visit("x_unit", &x_unit, {.doc = "unit of the stored x values", .non_empty = true});
  a->Visit("y_unit", &y_unit, {.doc = "unit of the stored y values", .non_empty = true});
  a->Visit(
      "column_units",
      &column_units,
      {.doc = "units of columns that differ from x_unit / y_unit, by header", .optional = true});
  a->Visit("sort_by_x",
           &sort_by_x,
           {.doc = "sort every curve's points by x (a stored time that runs backwards)"});
  a->Visit("join",
           &join,
           {.doc = "data files of this folder (each with its own sidecar) whose curves join this "
                   "file's",
            .optional = true});
  a->Visit("curves",
           &curves,
           {.doc = "curves declared one by one (see docs/corridor-data.md)", .optional = true});
}

template <class A>
void ConstructionProvenance::Serialize(A* a) {
  a->Visit("options", &options, {.doc = "construction options (method, k_sd, points, sd, ...)"});
  a->Visit("inputs", &inputs, {.doc = "specimen curves as file:curve", .non_empty = true});
  a->Visit("description",
           &description,
           {.doc = "how the corridor was built, in words", .optional = true});
}

template <class A>
void Provenance::Serialize(A* a) {
  a->Visit(
      "original", &original, {.doc = "citation of the original experiment", .non_empty = true});
  a->Visit("doi", &doi, {.doc = "DOI of the original publication"});
  a->Visit("url", &url, {.doc = "address of the original publication"});
  a->Visit("source", &source, {.doc = "where the numbers were taken from"});
  a->Visit("licence",
           &licence,
           {.doc = "licence of the source and copyright of the figures", .non_empty = true});
  a->Visit("copied_from",
           &copied_from,
           {.doc = "the local file this is a verbatim copy of (e.g. a reference folder's)",
            .optional = true});
  a->Visit(
      "notes", &notes, {.doc = "caveats: units, conventions, what is uncertain", .optional = true});
  a->Visit("format", &format, {.doc = "how to read the file"});
  a->Visit("construction", &construction, {.doc = "for corridors built by biofid: how"});
}

std::vector<std::pair<std::string, std::string>> CheckSource(const Provenance& p) {
  std::vector<std::pair<std::string, std::string>> out;
  const Digitization& s = p.source;
  const bool repository = !s.repository.empty() || !s.commit.empty() || !s.path.empty();
  const int kinds = (repository ? 1 : 0) + (s.supplement ? 1 : 0) + (s.digitised ? 1 : 0) +
                    (s.page.empty() ? 0 : 1) + (p.construction ? 1 : 0);
  if (kinds == 0) {
    out.push_back({"source",
                   "says who made the numbers but not where they come from: give a public "
                   "repository (repository, commit, path), a paper's supplement (supplement: {of, "
                   "url or doi, file}), a digitisation (digitised: {tool, figure}) or a page"});
  } else if (kinds > 1 && !p.construction) {
    out.push_back({"source",
                   "names more than one origin of the numbers (repository, supplement, "
                   "digitised, page): give the one they were taken from"});
  }
  if (repository && (s.repository.empty() || s.commit.empty() || s.path.empty())) {
    out.push_back({s.repository.empty() ? "source.repository"
                   : s.commit.empty()   ? "source.commit"
                                        : "source.path",
                   "a repository source needs the repository (owner/name), the full commit hash "
                   "and the file's path in it"});
  }
  if (s.supplement && s.supplement->url.empty() && s.supplement->doi.empty()) {
    out.push_back({"source.supplement", "needs the supplement's url or doi"});
  }
  return out;
}

Diagnostic DataFile::UnitProblem(const std::string& key,
                                 const std::string& unit,
                                 std::string rule) const {
  Diagnostic d{.file = ProvenancePath(path).string(), .key = key, .value = unit, .rule = rule};
  if (const auto it = key_lines_.find(key); it != key_lines_.end()) {
    d.line = it->second.first;
    d.column = it->second.second;
  }
  return d;
}

std::filesystem::path ProvenancePath(const std::filesystem::path& data_file) {
  return data_file.string() + ".provenance.yaml";
}

std::optional<Diagnostic> MissingProvenance(const std::filesystem::path& data_file) {
  std::error_code ec;
  if (std::filesystem::exists(ProvenancePath(data_file), ec)) return std::nullopt;
  return Diagnostic{.file = data_file.string(),
                    .rule = fmt::format("has no provenance file {}",
                                        ProvenancePath(data_file).filename().string()),
                    .fix = "every data file needs one: see docs/corridor-data.md"};
}

std::vector<std::string> DataFile::CurveNames() const {
  std::vector<std::string> out;
  for (const auto& c : columns_) out.push_back(c.name);
  return out;
}

const DataFile::Column& DataFile::Find(const std::string& name) const {
  for (const auto& c : columns_) {
    if (c.name == name) return c;
  }
  const std::string guess = DidYouMean(name, CurveNames());
  ThrowInputError({.file = path,
                   .key = "curve",
                   .value = name,
                   .rule = "no curve of that name in the file",
                   .fix = guess.empty() ? fmt::format("curves: {}", fmt::join(CurveNames(), ", "))
                                        : fmt::format("did you mean '{}'?", guess)});
}

DataFile::Units DataFile::UnitsOf(const std::string& name) const {
  const Column& c = Find(name);
  return {c.x_unit, c.y_unit};
}

Curve DataFile::ReadCurveAsStored(const std::string& name) const {
  const Column& c = Find(name);
  Diagnostics diag;
  const UnitParse xu = ParseUnit(c.x_unit), yu = ParseUnit(c.y_unit);
  if (!xu.ok()) diag.Add(UnitProblem(c.x_unit_key, c.x_unit, xu.error));
  if (!yu.ok()) diag.Add(UnitProblem(c.y_unit_key, c.y_unit, yu.error));
  diag.ThrowIfAny();
  return Convert(c, xu.unit->dimension, yu.unit->dimension, false);
}

Curve DataFile::ReadCurve(const std::string& name, Dimension x_dim, Dimension y_dim) const {
  const Column& column = Find(name);
  Diagnostics diag;
  const UnitParse xu = ParseUnit(column.x_unit, x_dim);
  const UnitParse yu = ParseUnit(column.y_unit, y_dim);
  if (!xu.ok()) {
    diag.Add(UnitProblem(
        column.x_unit_key, column.x_unit, fmt::format("curve '{}': {}", name, xu.error)));
  }
  if (!yu.ok()) {
    diag.Add(UnitProblem(
        column.y_unit_key, column.y_unit, fmt::format("curve '{}': {}", name, yu.error)));
  }
  diag.ThrowIfAny();
  return Convert(column, x_dim, y_dim, x_dim == Dimension::Time());
}

namespace {

// Orders a digitised time history by time (stable), merging points of equal time to their mean.
void SortByTime(Curve* c, std::vector<int>* lines) {
  std::vector<size_t> order(c->x.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(
      order.begin(), order.end(), [&](size_t a, size_t b) { return c->x[a] < c->x[b]; });
  std::vector<double> x, y;
  std::vector<int> l;
  size_t merged = 1;
  for (size_t k : order) {
    const int line = k < lines->size() ? (*lines)[k] : 0;
    if (!x.empty() && c->x[k] == x.back()) {
      ++merged;
      y.back() += (c->y[k] - y.back()) / static_cast<double>(merged);
      continue;
    }
    merged = 1;
    x.push_back(c->x[k]);
    y.push_back(c->y[k]);
    l.push_back(line);
  }
  c->x = std::move(x);
  c->y = std::move(y);
  *lines = std::move(l);
}

}  // namespace

Curve DataFile::Convert(const Column& column,
                        Dimension x_dim,
                        Dimension y_dim,
                        bool time_history) const {
  const std::string& name = column.name;
  const double fx = SiFactor(column.x_unit, x_dim), fy = SiFactor(column.y_unit, y_dim);
  const auto& xs = column.x;
  const auto& ys = column.y;
  const std::string& where = column.file.empty() ? path : column.file;
  if (xs.size() != ys.size()) {
    ThrowInputError({.file = where,
                     .line = column.lines.empty() ? 0 : column.lines.front(),
                     .column = column.y_column,
                     .key = name,
                     .rule = fmt::format("x has {} values but y has {}", xs.size(), ys.size())});
  }
  if (xs.size() < 2) {
    ThrowInputError({.file = where,
                     .key = name,
                     .rule = fmt::format("has {} points, at least 2 are needed", xs.size())});
  }
  Curve c{.name = name, .x_dimension = x_dim, .y_dimension = y_dim, .x = {}, .y = {}};
  c.x.reserve(xs.size());
  c.y.reserve(ys.size());
  for (size_t i = 0; i < xs.size(); ++i) {
    c.x.push_back(xs[i] * fx);
    c.y.push_back(ys[i] * fy);
  }
  std::vector<int> lines = column.lines;
  if (time_history && column.sort_time) SortByTime(&c, &lines);
  if (time_history) {
    for (size_t i = 1; i < c.x.size(); ++i) {
      if (!(c.x[i] > c.x[i - 1])) {
        ThrowInputError(
            {.file = where,
             .line = i < lines.size() ? lines[i] : 0,
             .column = column.x_column,
             .key = name,
             .value = fmt::format("{}", c.x[i] / fx),
             .rule = fmt::format("time does not increase (previous value {})", c.x[i - 1] / fx),
             .fix = "a time history needs strictly increasing time"});
      }
    }
  }
  return c;
}

void DataFile::SortByX(Column* c) {
  std::vector<size_t> order(c->x.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(
      order.begin(), order.end(), [&](size_t a, size_t b) { return c->x[a] < c->x[b]; });
  DataFile::Column sorted = *c;
  for (size_t i = 0; i < order.size(); ++i) {
    sorted.x[i] = c->x[order[i]];
    sorted.y[i] = c->y[order[i]];
    if (order[i] < c->lines.size() && i < sorted.lines.size()) sorted.lines[i] = c->lines[order[i]];
  }
  *c = std::move(sorted);
}

// The loader (data_file_loader.cc) reads the sidecar; the writer (data_file_writer.cc) walks
// the same fields.
template void Provenance::Serialize(YamlReadArchive*);
template void Provenance::Serialize(YamlEmitArchive*);

}  // namespace biofid::corridors
