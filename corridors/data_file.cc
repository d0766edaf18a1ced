#include "corridors/data_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <regex>
#include <set>
#include <tuple>

#include <fmt/format.h>

#include "core/csv.h"
#include "core/diagnostics.h"
#include "core/draft_fields.h"
#include "core/interpolate.h"
#include "core/yaml_archive.h"
#include "core/yaml_locator.h"
#include "corridors/polygon_branches.h"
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

namespace {

// A run of consecutive non-empty cells of one column.
struct Block {
  size_t first_row = 0;
  std::vector<double> values;
};

}  // namespace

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

namespace {

std::vector<Block> Blocks(const CsvTable& table, size_t column, Diagnostics* diag) {
  std::vector<Block> out;
  bool open = false;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const std::string& text = table.cell(r, column);
    if (text.empty()) {
      open = false;
      continue;
    }
    if (!open) out.push_back({r, {}});
    open = true;
    double v = 0.0;
    const bool number = ParseCsvNumber(text, &v);
    const Diagnostic where{.file = table.file,
                           .line = table.row_line[r],
                           .column = static_cast<int>(column + 1),
                           .key = fmt::format("column {}", column + 1),
                           .value = text};
    if (!number) {
      Diagnostic d = where;
      d.rule = "expected a number";
      diag->Add(d);
    } else if (!std::isfinite(v)) {
      Diagnostic d = where;
      d.rule = "must be a finite number (NaN and infinity are not data)";
      diag->Add(d);
    }
    out.back().values.push_back(v);
  }
  return out;
}

class Loader {
 public:
  Loader(const CsvTable& table, const DataFormat& f, std::string sidecar, Diagnostics* diag)
      : t_(table), f_(f), sidecar_(std::move(sidecar)), diag_(diag) {}

  // The curve name of a layout column: its header, through name_regex.
  std::string HeaderName(size_t column) const {
    std::string name = Header(column);
    if (!f_.name_regex.empty()) {
      std::smatch m;
      if (std::regex_search(name, m, std::regex(f_.name_regex)) && m.size() > 1) name = m[1];
    }
    return name;
  }

  // The raw header cell of a column in name_row ("columnN" without header rows).
  std::string Header(size_t column) const {
    if (f_.header_rows == 0) return fmt::format("column{}", column + 1);
    const auto& row = t_.header[static_cast<size_t>(f_.name_row - 1)];
    return column < row.size() ? row[column] : "";
  }

  // The column whose header is `text`; -1 (and a diagnostic) when none or several are.
  int ColumnNamed(const std::string& text, const std::string& key) const {
    std::vector<size_t> hits;
    std::vector<std::string> headers;
    for (size_t c = 0; c < t_.num_columns(); ++c) {
      headers.push_back(Header(c));
      if (headers.back() == text) hits.push_back(c + 1);
    }
    if (hits.size() == 1) return static_cast<int>(hits.front() - 1);
    if (hits.empty()) {
      const std::string guess = DidYouMean(text, headers);
      diag_->Add({.file = sidecar_,
                  .key = key,
                  .value = text,
                  .rule = fmt::format("no column has this header in row {}", f_.name_row),
                  .fix = guess.empty() ? "" : fmt::format("did you mean '{}'?", guess)});
    } else {
      diag_->Add({.file = sidecar_,
                  .key = key,
                  .value = text,
                  .rule = fmt::format("{} columns have this header in row {} (columns {})",
                                      hits.size(),
                                      f_.name_row,
                                      fmt::join(hits, ", ")),
                  .fix = "name a layout curve with `of:` instead"});
    }
    return -1;
  }

 private:
  const CsvTable& t_;
  const DataFormat& f_;
  std::string sidecar_;
  Diagnostics* diag_;
};

}  // namespace

DataFile LoadDataFile(const std::filesystem::path& file) { return LoadDataFileAt(file, 0); }

DataFile LoadDataFileAt(const std::filesystem::path& file, int depth) {
  DataFile out;
  out.path = file.string();
  const auto sidecar = ProvenancePath(file);
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    ThrowInputError(
        {.file = out.path, .rule = "the data file does not exist", .fix = "check the path"});
  }
  if (const auto missing = MissingProvenance(file)) ThrowInputError(*missing);
  Diagnostics diag;
  const std::string side = sidecar.string();
  const YAML::Node root = LoadYamlFile(sidecar, &diag);
  // a sidecar drafted by `biofid import` is reported field by field until it is filled in
  if (AddDraftFields(root, side, &diag) > 0) diag.ThrowIfAny();
  if (diag.empty()) out.provenance = ReadYaml<Provenance>(root, side, &diag);
  diag.ThrowIfAny();
  const YamlLocator at(root, side);
  for (const auto& [key, rule] : CheckSource(out.provenance)) diag.Add(at.AtKey(key, "", rule));
  diag.ThrowIfAny();
  const DataFormat& f = out.provenance.format;
  if (f.header_rows > 0 && f.name_row > f.header_rows) {
    ThrowInputError(at.AtKey("format.name_row",
                             std::to_string(f.name_row),
                             fmt::format("must be at most header_rows = {}", f.header_rows)));
  }
  if (f.layout == "explicit" && f.curves.empty()) {
    ThrowInputError(
        at.AtKey("format.curves",
                 "",
                 "layout explicit declares its curves under `curves:`, and there are none"));
  }

  const CsvTable table = ReadCsv(
      file,
      {.delimiter = f.delimiter == "auto" ? '\0' : f.delimiter[0], .header_rows = f.header_rows});
  const Loader loader(table, f, side, &diag);
  const size_t n = table.num_columns();

  // units per column, by header
  std::map<std::string, std::string> column_units;
  for (const auto& [header, unit] : f.column_units) {
    std::vector<std::string> headers;
    bool found = false;
    for (size_t c = 0; c < n; ++c) {
      headers.push_back(loader.Header(c));
      found = found || headers.back() == header;
    }
    if (!found) {
      const std::string guess = DidYouMean(header, headers);
      diag.Add(at.AtKey("format.column_units",
                        header,
                        fmt::format("no column has this header in row {}", f.name_row),
                        guess.empty() ? "" : fmt::format("did you mean '{}'?", guess)));
      continue;
    }
    column_units[header] = unit;
    out.transformations.push_back(
        fmt::format("column '{}' read in {} (the sidecar's column_units)", header, unit));
  }
  auto unit_of = [&](size_t column,
                     const std::string& fallback,
                     const std::string& fallback_key,
                     std::string* key) {
    const auto it = column_units.find(loader.Header(column));
    if (it == column_units.end()) {
      *key = fallback_key;
      return fallback;
    }
    *key = "format.column_units";
    return it->second;
  };

  // the layout's curves: every column numeric, ragged at the end only
  using Column = DataFile::Column;
  auto layout_curve =
      [&](const std::vector<std::vector<double>>& values, std::string name, size_t x, size_t y) {
        Column c{.name = std::move(name),
                 .x = values[x],
                 .y = values[y],
                 .lines = {},
                 .x_column = static_cast<int>(x + 1),
                 .y_column = static_cast<int>(y + 1),
                 .x_unit = {},
                 .y_unit = {}};
        c.x_unit = unit_of(x, f.x_unit, "format.x_unit", &c.x_unit_key);
        c.y_unit = unit_of(y, f.y_unit, "format.y_unit", &c.y_unit_key);
        c.lines.assign(table.row_line.begin(),
                       table.row_line.begin() + static_cast<std::ptrdiff_t>(
                                                    std::min(c.x.size(), table.row_line.size())));
        return c;
      };
  if (f.layout != "explicit") {
    std::vector<std::vector<double>> values = NumericColumns(table, &diag);
    values.resize(n);  // none when the cells cannot be read at all (one message says why)
    if (f.layout == "pairs") {
      if (n % 2 != 0) {
        diag.Add({.file = out.path,
                  .rule = fmt::format("has {} columns; the pairs layout needs an even number", n)});
      }
      for (size_t c = 0; c + 1 < n; c += 2)
        out.columns_.push_back(layout_curve(values, loader.HeaderName(c), c, c + 1));
    } else {
      const int x = f.x_column.empty()
                        ? 0
                        : table.FindColumn(f.x_column, static_cast<size_t>(f.name_row - 1));
      if (x < 0) {
        diag.Add(at.AtKey("format.x_column", f.x_column, "no column of that name in the file"));
      } else {
        for (size_t c = 0; c < n; ++c) {
          if (c == static_cast<size_t>(x)) continue;
          Column k = layout_curve(values, loader.HeaderName(c), static_cast<size_t>(x), c);
          // a curve that ends early takes the shared x values of its rows (Ivarsson 2009)
          if (k.y.size() < k.x.size()) k.x.resize(k.y.size());
          k.lines.resize(std::min(k.lines.size(), k.x.size()));
          out.columns_.push_back(std::move(k));
        }
      }
    }
    for (const auto& c : out.columns_) {
      if (c.name.empty()) {
        diag.Add({.file = out.path,
                  .line = 1,
                  .column = c.x_column,
                  .rule = "a curve has no name in the header"});
      }
    }
  }

  // curves of joined files (each read by its own sidecar)
  for (size_t j = 0; j < f.join.size(); ++j) {
    const std::string key = fmt::format("format.join[{}]", j);
    const std::filesystem::path other = file.parent_path() / f.join[j];
    if (depth > 0) {
      diag.Add(at.AtKey(key, f.join[j], "a joined file cannot join further files"));
      continue;
    }
    if (other.lexically_normal() == file.lexically_normal()) {
      diag.Add(at.AtKey(key, f.join[j], "names this file itself"));
      continue;
    }
    try {
      const DataFile joined = LoadDataFileAt(other, depth + 1);
      std::vector<std::string> names;
      for (Column c : joined.columns_) {
        if (std::any_of(out.columns_.begin(), out.columns_.end(), [&](const Column& k) {
              return k.name == c.name;
            })) {
          diag.Add(
              at.AtKey(key,
                       f.join[j],
                       fmt::format("its curve '{}' has the name of a curve of this file", c.name),
                       "rename one of them in a sidecar's curves: (with `of:`)"));
          continue;
        }
        if (c.file.empty()) c.file = joined.path;
        c.x_unit_key = c.y_unit_key = key;
        names.push_back(c.name);
        out.columns_.push_back(std::move(c));
      }
      const Digitization& src = joined.provenance.source;
      out.transformations.push_back(
          fmt::format("curves {} joined from {} (its own sidecar: numbers by {}{})",
                      fmt::join(names, ", "),
                      f.join[j],
                      src.by,
                      src.repository.empty()
                          ? ""
                          : fmt::format(", {} @ {}", src.repository, src.commit.substr(0, 7))));
      for (const std::string& t : joined.transformations)
        out.transformations.push_back(f.join[j] + ": " + t);
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics()) diag.Add(d);
    }
  }
  const size_t source_curves = out.columns_.size();

  // declared curves
  for (size_t i = 0; i < f.curves.size(); ++i) {
    const CurveSpec& s = f.curves[i];
    const std::string key = fmt::format("format.curves[{}]", i);
    auto fail = [&](const std::string& what,
                    const std::string& value,
                    const std::string& rule,
                    const std::string& fix = "") {
      diag.Add(at.AtKey(key + what, value, rule, fix));
    };
    for (const auto& c : out.columns_) {
      if (c.name == s.name) fail(".name", s.name, "a curve of this name exists already");
    }
    const bool by_index = s.x_index > 0 || s.y_index > 0;
    const bool by_columns = !s.x.empty() || !s.y.empty() || by_index;
    const bool by_sd = !s.mean.empty() || !s.sd.empty() || s.k_sd.has_value();
    if ((by_columns ? 1 : 0) + (s.of.empty() ? 0 : 1) + (by_sd ? 1 : 0) != 1) {
      fail("",
           s.name,
           "give one of `of:` (a curve of the layout or of a joined file), both `x:` and `y:` "
           "(column headers, or `x_index:` and `y_index:`), or `mean:`, `sd:` and `k_sd:`");
      continue;
    }
    if (by_index && (!s.x.empty() || !s.y.empty())) {
      fail("", s.name, "give the columns by header (`x:`, `y:`) or by index, not both");
      continue;
    }
    auto find_source = [&](const std::string& name, size_t end) -> const Column* {
      for (size_t k = 0; k < end; ++k) {
        if (out.columns_[k].name == name) return &out.columns_[k];
      }
      return nullptr;
    };
    auto unknown = [&](const std::string& what, const std::string& name, size_t end) {
      std::vector<std::string> names;
      for (size_t k = 0; k < end; ++k) names.push_back(out.columns_[k].name);
      const std::string guess = DidYouMean(name, names);
      fail(what,
           name,
           "no curve of that name to derive from",
           guess.empty() ? fmt::format("curves: {}", fmt::join(names, ", "))
                         : fmt::format("did you mean '{}'?", guess));
    };
    Column c;
    if (!s.of.empty()) {
      const Column* from = find_source(s.of, source_curves);
      if (from == nullptr) {
        unknown(".of", s.of, source_curves);
        continue;
      }
      c = *from;
      if (s.block != 0)
        fail(".block", std::to_string(s.block), "applies to curves read from columns (`x:`, `y:`)");
    } else if (by_sd) {
      if (s.mean.empty() || s.sd.empty() || !s.k_sd) {
        fail(s.mean.empty() ? ".mean"
             : s.sd.empty() ? ".sd"
                            : ".k_sd",
             "",
             "a mean + k_sd * sd curve needs mean, sd and k_sd");
        continue;
      }
      const Column* mean = find_source(s.mean, out.columns_.size());
      const Column* sd = find_source(s.sd, out.columns_.size());
      if (mean == nullptr || sd == nullptr) {
        if (mean == nullptr) unknown(".mean", s.mean, out.columns_.size());
        if (sd == nullptr) unknown(".sd", s.sd, out.columns_.size());
        continue;
      }
      // the SD in the mean's units, at the mean's x
      const UnitParse mx = ParseUnit(mean->x_unit), my = ParseUnit(mean->y_unit);
      const UnitParse sx = ParseUnit(sd->x_unit), sy = ParseUnit(sd->y_unit);
      if (!mx.ok() || !my.ok() || !sx.ok() || !sy.ok() ||
          !(mx.unit->dimension == sx.unit->dimension) ||
          !(my.unit->dimension == sy.unit->dimension)) {
        fail(".sd",
             s.sd,
             fmt::format("its units ({}, {}) are not those of the mean '{}' ({}, {})",
                         sd->x_unit,
                         sd->y_unit,
                         s.mean,
                         mean->x_unit,
                         mean->y_unit));
        continue;
      }
      std::vector<double> sd_x = sd->x;
      for (double& v : sd_x) v *= sx.unit->factor / mx.unit->factor;
      bool increasing = sd_x.size() >= 2;
      for (size_t k = 1; increasing && k < sd_x.size(); ++k) increasing = sd_x[k] > sd_x[k - 1];
      if (!increasing || mean->x.empty() ||
          mean->x.front() < sd_x.front() - 1e-12 * std::abs(sd_x.front()) ||
          mean->x.back() > sd_x.back() + 1e-12 * std::abs(sd_x.back())) {
        fail(".sd",
             s.sd,
             fmt::format("must be a curve of increasing x that covers the mean's x from {} to {}",
                         mean->x.empty() ? 0.0 : mean->x.front(),
                         mean->x.empty() ? 0.0 : mean->x.back()),
             "join the SD file of the same specimens");
        continue;
      }
      c = *mean;
      const double scale = *s.k_sd * sy.unit->factor / my.unit->factor;
      for (size_t k = 0; k < c.x.size(); ++k)
        c.y[k] += scale * InterpolateLinear(sd_x, sd->y, c.x[k]);
      out.transformations.push_back(
          fmt::format("{} = {} {:+g} x {} (the sidecar's curves)", s.name, s.mean, *s.k_sd, s.sd));
    } else {
      int xc = -1, yc = -1;
      if (by_index) {
        if (s.x_index == 0 || s.y_index == 0) {
          fail(s.x_index == 0 ? ".x_index" : ".y_index", "", "is required with the other column");
          continue;
        }
        for (const auto& [index, what, column] :
             {std::tuple{s.x_index, ".x_index", &xc}, std::tuple{s.y_index, ".y_index", &yc}}) {
          if (static_cast<size_t>(index) > n) {
            fail(what, std::to_string(index), fmt::format("the file has {} columns", n));
          } else {
            *column = index - 1;
          }
        }
      } else {
        if (s.x.empty() || s.y.empty()) {
          fail(s.x.empty() ? ".x" : ".y", "", "is required with the other column");
          continue;
        }
        xc = loader.ColumnNamed(s.x, key + ".x");
        yc = loader.ColumnNamed(s.y, key + ".y");
      }
      if (xc < 0 || yc < 0) continue;
      const std::string xname = by_index ? std::to_string(xc + 1) : "'" + s.x + "'";
      const std::string yname = by_index ? std::to_string(yc + 1) : "'" + s.y + "'";
      const size_t before = diag.size();
      const auto xb = Blocks(table, static_cast<size_t>(xc), &diag);
      const auto yb = Blocks(table, static_cast<size_t>(yc), &diag);
      if (diag.size() > before) continue;
      bool aligned = xb.size() == yb.size();
      for (size_t b = 0; aligned && b < xb.size(); ++b) {
        aligned = xb[b].first_row == yb[b].first_row && xb[b].values.size() == yb[b].values.size();
      }
      if (!aligned) {
        size_t row = 0;
        for (size_t r = 0; r < table.rows.size(); ++r) {
          if (table.cell(r, static_cast<size_t>(xc)).empty() !=
              table.cell(r, static_cast<size_t>(yc)).empty()) {
            row = r;
            break;
          }
        }
        diag.Add({.file = out.path,
                  .line = table.rows.empty() ? 0 : table.row_line[row],
                  .key = s.name,
                  .rule = fmt::format(
                      "columns {} and {} do not have values on the same rows", xname, yname),
                  .fix = "a point needs both its x and its y"});
        continue;
      }
      if (xb.empty()) {
        fail("", s.name, fmt::format("columns {} and {} hold no values", xname, yname));
        continue;
      }
      if (s.block == 0 && xb.size() > 1) {
        std::vector<int> starts;
        for (const auto& b : xb) starts.push_back(table.row_line[b.first_row]);
        fail(
            ".block",
            "",
            fmt::format("the columns hold {} blocks separated by empty rows (starting at lines {})",
                        xb.size(),
                        fmt::join(starts, ", ")),
            "choose one with `block:`");
        continue;
      }
      if (static_cast<size_t>(s.block) > xb.size()) {
        fail(".block",
             std::to_string(s.block),
             fmt::format("the columns hold {} block(s)", xb.size()));
        continue;
      }
      const Block& bx = xb[s.block == 0 ? 0 : static_cast<size_t>(s.block - 1)];
      const Block& by = yb[s.block == 0 ? 0 : static_cast<size_t>(s.block - 1)];
      c.x = bx.values;
      c.y = by.values;
      for (size_t k = 0; k < bx.values.size(); ++k)
        c.lines.push_back(table.row_line[bx.first_row + k]);
      c.x_column = xc + 1;
      c.y_column = yc + 1;
      c.x_unit = unit_of(static_cast<size_t>(xc), f.x_unit, "format.x_unit", &c.x_unit_key);
      c.y_unit = unit_of(static_cast<size_t>(yc), f.y_unit, "format.y_unit", &c.y_unit_key);
    }
    c.name = s.name;
    c.sort_time = s.time_order == "sorted";
    if (c.sort_time) {
      out.transformations.push_back(fmt::format(
          "curve '{}' read ordered by time, points of equal time merged to their mean (the "
          "sidecar's time_order: sorted)",
          s.name));
    }
    if (!s.x_unit.empty()) {
      c.x_unit = s.x_unit;
      c.x_unit_key = key + ".x_unit";
    }
    if (!s.y_unit.empty()) {
      c.y_unit = s.y_unit;
      c.y_unit_key = key + ".y_unit";
    }
    if (!s.part.empty()) {
      std::string why;
      const auto branches = SplitPolygonBranches(c.x, c.y, &why);
      if (!branches) {
        fail(".part",
             s.part,
             fmt::format("'{}' cannot be split into upper and lower branches: {}",
                         s.of.empty() ? s.name : s.of,
                         why));
        continue;
      }
      const PolygonBranch& b = s.part == "upper" ? branches->upper : branches->lower;
      std::vector<int> lines;
      for (size_t k : b.index) lines.push_back(k < c.lines.size() ? c.lines[k] : 0);
      c.x = b.x;
      c.y = b.y;
      c.lines = std::move(lines);
    }
    if (s.sort_by_x.value_or(false) && !f.sort_by_x.value_or(false)) {
      DataFile::SortByX(&c);
      out.transformations.push_back(
          fmt::format("curve '{}' sorted by x (the sidecar's sort_by_x)", s.name));
    }
    out.columns_.push_back(std::move(c));
  }
  if (f.sort_by_x.value_or(false)) {
    for (Column& c : out.columns_) DataFile::SortByX(&c);
    out.transformations.push_back(
        "every curve sorted by x (the sidecar's sort_by_x: the stored "
        "order runs backwards)");
  }

  // every unit a curve is stored in reads, at the line that declares it (once per key: the
  // format's unit is every layout curve's)
  std::set<std::string> unit_keys_reported;
  for (const Column& c : out.columns_) {
    for (const auto& [unit, key] :
         {std::pair{&c.x_unit, &c.x_unit_key}, std::pair{&c.y_unit, &c.y_unit_key}}) {
      const Diagnostic place = at.AtKey(*key, *unit, "");
      out.key_lines_[*key] = {place.line, place.column};
      if (!c.file.empty()) continue;  // a joined file's units were checked with it
      const UnitParse u = ParseUnit(*unit);
      if (!u.ok() && unit_keys_reported.insert(*key).second) {
        const bool shared = key->rfind("format.curves[", 0) != 0;
        diag.Add(at.AtKey(
            *key, *unit, shared ? u.error : fmt::format("curve '{}': {}", c.name, u.error)));
      }
    }
  }
  // one message per problem: the same unit of several curves is reported once
  Diagnostics unique;
  std::set<std::string> seen;
  for (const Diagnostic& d : diag.items()) {
    const Diagnostic located = d.file == side && d.line == 0 ? at.Locate(d) : d;
    if (seen.insert(located.Format()).second) unique.Add(located);
  }
  unique.ThrowIfAny();
  return out;
}

// The sidecar writer (data_file_writer.cc) walks the same fields.
template void Provenance::Serialize(YamlEmitArchive*);

}  // namespace biofid::corridors
