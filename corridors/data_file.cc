#include "corridors/data_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <regex>
#include <tuple>

#include <fmt/format.h>

#include "core/csv.h"
#include "core/diagnostics.h"
#include "core/draft_fields.h"
#include "core/yaml_archive.h"
#include "corridors/polygon_branches.h"
#include "corridors/yaml_emit_archive.h"

namespace biofid::corridors {

template <class A>
void Digitization::Serialize(A* a) {
  a->Visit("by", &by, {.doc = "who digitised or processed the numbers", .non_empty = true});
  a->Visit("repository", &repository, {.doc = "source repository (owner/name)", .optional = true});
  a->Visit(
      "commit", &commit, {.doc = "full commit hash", .optional = true, .pattern = "[0-9a-f]{40}"});
  a->Visit("path", &path, {.doc = "path of the file in the repository", .optional = true});
  a->Visit("page", &page, {.doc = "web page or figure the numbers come from", .optional = true});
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
  a->Visit(
      "copied_from", &copied_from, {.doc = "file this is a verbatim copy of", .non_empty = true});
  a->Visit(
      "notes", &notes, {.doc = "caveats: units, conventions, what is uncertain", .optional = true});
  a->Visit("format", &format, {.doc = "how to read the file"});
  a->Visit("construction", &construction, {.doc = "for corridors built by biofid: how"});
}

std::filesystem::path ProvenancePath(const std::filesystem::path& data_file) {
  return data_file.string() + ".provenance.yaml";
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
  const std::string sidecar = ProvenancePath(path).string();
  const UnitParse xu = ParseUnit(c.x_unit), yu = ParseUnit(c.y_unit);
  if (!xu.ok())
    diag.Add({.file = sidecar, .key = "format.x_unit", .value = c.x_unit, .rule = xu.error});
  if (!yu.ok())
    diag.Add({.file = sidecar, .key = "format.y_unit", .value = c.y_unit, .rule = yu.error});
  diag.ThrowIfAny();
  return Convert(c, xu.unit->dimension, yu.unit->dimension, false);
}

Curve DataFile::ReadCurve(const std::string& name, Dimension x_dim, Dimension y_dim) const {
  const Column& column = Find(name);
  Diagnostics diag;
  const std::string sidecar = ProvenancePath(path).string();
  const UnitParse xu = ParseUnit(column.x_unit, x_dim);
  const UnitParse yu = ParseUnit(column.y_unit, y_dim);
  if (!xu.ok())
    diag.Add({.file = sidecar, .key = "format.x_unit", .value = column.x_unit, .rule = xu.error});
  if (!yu.ok())
    diag.Add({.file = sidecar, .key = "format.y_unit", .value = column.y_unit, .rule = yu.error});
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
  if (xs.size() != ys.size()) {
    ThrowInputError({.file = path,
                     .line = column.lines.empty() ? 0 : column.lines.front(),
                     .column = column.y_column,
                     .key = name,
                     .rule = fmt::format("x has {} values but y has {}", xs.size(), ys.size())});
  }
  if (xs.size() < 2) {
    ThrowInputError({.file = path,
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
            {.file = path,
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
    const auto parsed = std::from_chars(text.data(), text.data() + text.size(), v);
    const Diagnostic where{.file = table.file,
                           .line = table.row_line[r],
                           .column = static_cast<int>(column + 1),
                           .key = fmt::format("column {}", column + 1),
                           .value = text};
    if (parsed.ec != std::errc() || parsed.ptr != text.data() + text.size()) {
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

DataFile LoadDataFile(const std::filesystem::path& file) {
  DataFile out;
  out.path = file.string();
  const auto sidecar = ProvenancePath(file);
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    ThrowInputError(
        {.file = out.path, .rule = "the data file does not exist", .fix = "check the path"});
  }
  if (!std::filesystem::exists(sidecar, ec)) {
    ThrowInputError({.file = out.path,
                     .rule = fmt::format("has no provenance file {}", sidecar.filename().string()),
                     .fix = "every data file needs one: see docs/corridor-data.md"});
  }
  Diagnostics diag;
  const YAML::Node root = LoadYamlFile(sidecar, &diag);
  // a sidecar drafted by `biofid import` is reported field by field until it is filled in
  if (AddDraftFields(root, sidecar.string(), &diag) > 0) diag.ThrowIfAny();
  out.provenance = ReadYaml<Provenance>(root, sidecar.string(), &diag);
  diag.ThrowIfAny();
  const DataFormat& f = out.provenance.format;
  const std::string side = sidecar.string();
  if (f.header_rows > 0 && f.name_row > f.header_rows) {
    ThrowInputError({.file = side,
                     .key = "format.name_row",
                     .value = std::to_string(f.name_row),
                     .rule = fmt::format("must be at most header_rows = {}", f.header_rows)});
  }
  if (f.layout == "explicit" && f.curves.empty()) {
    ThrowInputError(
        {.file = side,
         .key = "format.curves",
         .rule = "layout explicit declares its curves under `curves:`, and there are none"});
  }

  const CsvTable table = ReadCsv(
      file,
      {.delimiter = f.delimiter == "auto" ? '\0' : f.delimiter[0], .header_rows = f.header_rows});
  const Loader loader(table, f, side, &diag);
  const size_t n = table.num_columns();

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
                 .x_unit = f.x_unit,
                 .y_unit = f.y_unit};
        c.lines.assign(table.row_line.begin(),
                       table.row_line.begin() + static_cast<std::ptrdiff_t>(
                                                    std::min(c.x.size(), table.row_line.size())));
        return c;
      };
  if (f.layout != "explicit") {
    std::vector<std::vector<double>> values;
    for (size_t c = 0; c < n; ++c) values.push_back(NumericColumn(table, c, &diag));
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
        diag.Add({.file = side,
                  .key = "format.x_column",
                  .value = f.x_column,
                  .rule = "no column of that name in the file"});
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
  const size_t layout_curves = out.columns_.size();

  // declared curves
  for (size_t i = 0; i < f.curves.size(); ++i) {
    const CurveSpec& s = f.curves[i];
    const std::string key = fmt::format("format.curves[{}]", i);
    auto fail = [&](const std::string& what,
                    const std::string& value,
                    const std::string& rule,
                    const std::string& fix = "") {
      diag.Add({.file = side, .key = key + what, .value = value, .rule = rule, .fix = fix});
    };
    for (const auto& c : out.columns_) {
      if (c.name == s.name) fail(".name", s.name, "a curve of this name exists already");
    }
    const bool by_index = s.x_index > 0 || s.y_index > 0;
    const bool by_columns = !s.x.empty() || !s.y.empty() || by_index;
    if (by_columns == !s.of.empty()) {
      fail("",
           s.name,
           "give either `of:` (a layout curve) or both `x:` and `y:` (column headers, or "
           "`x_index:` and `y_index:`)");
      continue;
    }
    if (by_index && (!s.x.empty() || !s.y.empty())) {
      fail("", s.name, "give the columns by header (`x:`, `y:`) or by index, not both");
      continue;
    }
    Column c;
    if (!s.of.empty()) {
      const auto it =
          std::find_if(out.columns_.begin(),
                       out.columns_.begin() + static_cast<std::ptrdiff_t>(layout_curves),
                       [&](const Column& k) { return k.name == s.of; });
      if (it == out.columns_.begin() + static_cast<std::ptrdiff_t>(layout_curves)) {
        std::vector<std::string> names;
        for (size_t k = 0; k < layout_curves; ++k) names.push_back(out.columns_[k].name);
        const std::string guess = DidYouMean(s.of, names);
        fail(".of",
             s.of,
             "no layout curve of that name",
             guess.empty() ? "" : fmt::format("did you mean '{}'?", guess));
        continue;
      }
      c = *it;
      if (s.block != 0)
        fail(".block", std::to_string(s.block), "applies to curves read from columns (`x:`, `y:`)");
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
      c.x_unit = f.x_unit;
      c.y_unit = f.y_unit;
    }
    c.name = s.name;
    c.sort_time = s.time_order == "sorted";
    if (!s.x_unit.empty()) c.x_unit = s.x_unit;
    if (!s.y_unit.empty()) c.y_unit = s.y_unit;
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
    out.columns_.push_back(std::move(c));
  }
  diag.ThrowIfAny();
  return out;
}

// The sidecar writer (data_file_writer.cc) walks the same fields.
template void Provenance::Serialize(YamlEmitArchive*);

}  // namespace biofid::corridors
