// LoadDataFile: a published data file read through its sidecar, one step per part of the
// sidecar's format (data_file.h): the provenance, the units per column, the layout's curves,
// the joined files, the declared curves, the units every curve is stored in.
#include "corridors/data_file.h"

#include <algorithm>
#include <cmath>
#include <optional>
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

namespace biofid::corridors {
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

// The provenance of a data file, read from its sidecar and checked, with the sidecar's locator.
struct Sidecar {
  Provenance provenance;
  YamlLocator at;
  std::optional<std::regex> name_regex;  // format.name_regex, compiled
};

Sidecar ReadSidecar(const std::filesystem::path& file) {
  const std::string path = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    ThrowInputError(
        {.file = path, .rule = "the data file does not exist", .fix = "check the path"});
  }
  if (const auto missing = MissingProvenance(file)) ThrowInputError(*missing);
  Diagnostics diag;
  const std::string side = ProvenancePath(file).string();
  const YAML::Node root = LoadYamlFile(side, &diag);
  // a sidecar drafted by `biofid import` is reported field by field until it is filled in
  if (AddDraftFields(root, side, &diag) > 0) diag.ThrowIfAny();
  Sidecar out{.provenance = {}, .at = YamlLocator(root, side)};
  if (diag.empty()) out.provenance = ReadYaml<Provenance>(root, side, &diag);
  diag.ThrowIfAny();
  for (const auto& [key, rule] : CheckSource(out.provenance)) diag.Add(out.at.AtKey(key, "", rule));
  diag.ThrowIfAny();
  const DataFormat& f = out.provenance.format;
  if (f.header_rows > 0 && f.name_row > f.header_rows) {
    ThrowInputError(out.at.AtKey("format.name_row",
                                 std::to_string(f.name_row),
                                 fmt::format("must be at most header_rows = {}", f.header_rows)));
  }
  if (!f.name_regex.empty()) {
    try {
      out.name_regex.emplace(f.name_regex);
    } catch (const std::regex_error& e) {
      ThrowInputError(out.at.AtKey("format.name_regex",
                                   f.name_regex,
                                   fmt::format("is not a regular expression: {}", e.what()),
                                   "e.g. '^(.*)_force$' (group 1 is the curve name)"));
    }
  }
  if (f.layout == "explicit" && f.curves.empty()) {
    ThrowInputError(
        out.at.AtKey("format.curves",
                     "",
                     "layout explicit declares its curves under `curves:`, and there are none"));
  }
  return out;
}

}  // namespace

// Reads the curves of one data file (LoadDataFileAt): every problem goes to one Diagnostics,
// thrown at the end, each once and at its line.
class DataFileLoader {
 public:
  using Column = DataFile::Column;

  DataFileLoader(const std::filesystem::path& file, int depth, Sidecar sidecar)
      : file_(file),
        depth_(depth),
        at_(std::move(sidecar.at)),
        f_(sidecar.provenance.format),
        table_(ReadCsv(file,
                       {.delimiter = f_.delimiter == "auto" ? '\0' : f_.delimiter[0],
                        .header_rows = f_.header_rows})) {
    out_.path = file.string();
    out_.provenance = std::move(sidecar.provenance);
    name_regex_ = std::move(sidecar.name_regex);
  }

  DataFile Load() && {
    ReadColumnUnits();
    if (f_.layout != "explicit") ReadLayout();
    JoinFiles();
    const size_t source_curves = out_.columns_.size();
    for (size_t i = 0; i < f_.curves.size(); ++i) AddDeclaredCurve(i, source_curves);
    if (f_.sort_by_x.value_or(false)) {
      for (Column& c : out_.columns_) DataFile::SortByX(&c);
      out_.transformations.push_back(
          "every curve sorted by x (the sidecar's sort_by_x: the stored "
          "order runs backwards)");
    }
    CheckUnits();
    ThrowProblems();
    return std::move(out_);
  }

 private:
  // The raw header cell of a column in name_row ("columnN" without header rows).
  std::string Header(size_t column) const {
    if (f_.header_rows == 0) return fmt::format("column{}", column + 1);
    const auto& row = table_.header[static_cast<size_t>(f_.name_row - 1)];
    return column < row.size() ? row[column] : "";
  }

  // The curve name of a layout column: its header, through name_regex.
  std::string HeaderName(size_t column) const {
    std::string name = Header(column);
    if (name_regex_) {
      std::smatch m;
      if (std::regex_search(name, m, *name_regex_) && m.size() > 1) name = m[1];
    }
    return name;
  }

  std::vector<std::string> Headers() const {
    std::vector<std::string> headers;
    for (size_t c = 0; c < table_.num_columns(); ++c) headers.push_back(Header(c));
    return headers;
  }

  // The column whose header is `text`; -1 (and a diagnostic) when none or several are.
  int ColumnNamed(const std::string& text, const std::string& key) {
    std::vector<size_t> hits;
    const std::vector<std::string> headers = Headers();
    for (size_t c = 0; c < headers.size(); ++c) {
      if (headers[c] == text) hits.push_back(c + 1);
    }
    if (hits.size() == 1) return static_cast<int>(hits.front() - 1);
    if (hits.empty()) {
      const std::string guess = DidYouMean(text, headers);
      diag_.Add({.file = at_.file(),
                 .key = key,
                 .value = text,
                 .rule = fmt::format("no column has this header in row {}", f_.name_row),
                 .fix = guess.empty() ? "" : fmt::format("did you mean '{}'?", guess)});
    } else {
      diag_.Add({.file = at_.file(),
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

  // units per column, by header
  void ReadColumnUnits() {
    for (const auto& [header, unit] : f_.column_units) {
      const std::vector<std::string> headers = Headers();
      if (std::find(headers.begin(), headers.end(), header) == headers.end()) {
        const std::string guess = DidYouMean(header, headers);
        diag_.Add(at_.AtKey("format.column_units",
                            header,
                            fmt::format("no column has this header in row {}", f_.name_row),
                            guess.empty() ? "" : fmt::format("did you mean '{}'?", guess)));
        continue;
      }
      column_units_[header] = unit;
      out_.transformations.push_back(
          fmt::format("column '{}' read in {} (the sidecar's column_units)", header, unit));
    }
  }

  // The unit a column is stored in: its column_units entry, else the fallback; `key` is the
  // sidecar key that declares it.
  std::string UnitOf(size_t column,
                     const std::string& fallback,
                     const std::string& fallback_key,
                     std::string* key) const {
    const auto it = column_units_.find(Header(column));
    if (it == column_units_.end()) {
      *key = fallback_key;
      return fallback;
    }
    *key = "format.column_units";
    return it->second;
  }

  void SetUnits(size_t x, size_t y, Column* c) const {
    c->x_unit = UnitOf(x, f_.x_unit, "format.x_unit", &c->x_unit_key);
    c->y_unit = UnitOf(y, f_.y_unit, "format.y_unit", &c->y_unit_key);
  }

  Column LayoutCurve(const std::vector<std::vector<double>>& values,
                     std::string name,
                     size_t x,
                     size_t y) const {
    Column c{.name = std::move(name),
             .x = values[x],
             .y = values[y],
             .lines = {},
             .x_column = static_cast<int>(x + 1),
             .y_column = static_cast<int>(y + 1),
             .x_unit = {},
             .y_unit = {}};
    SetUnits(x, y, &c);
    c.lines.assign(table_.row_line.begin(),
                   table_.row_line.begin() +
                       static_cast<std::ptrdiff_t>(std::min(c.x.size(), table_.row_line.size())));
    return c;
  }

  // the layout's curves: every column numeric, ragged at the end only
  void ReadLayout() {
    const size_t n = table_.num_columns();
    std::vector<std::vector<double>> values = NumericColumns(table_, &diag_);
    values.resize(n);  // none when the cells cannot be read at all (one message says why)
    if (f_.layout == "pairs") {
      if (n % 2 != 0) {
        diag_.Add(
            {.file = out_.path,
             .rule = fmt::format("has {} columns; the pairs layout needs an even number", n)});
      }
      for (size_t c = 0; c + 1 < n; c += 2)
        out_.columns_.push_back(LayoutCurve(values, HeaderName(c), c, c + 1));
    } else {
      const int x = f_.x_column.empty()
                        ? 0
                        : table_.FindColumn(f_.x_column, static_cast<size_t>(f_.name_row - 1));
      if (x < 0) {
        diag_.Add(at_.AtKey("format.x_column", f_.x_column, "no column of that name in the file"));
      } else {
        for (size_t c = 0; c < n; ++c) {
          if (c == static_cast<size_t>(x)) continue;
          Column k = LayoutCurve(values, HeaderName(c), static_cast<size_t>(x), c);
          // a curve that ends early takes the shared x values of its rows (Ivarsson 2009)
          if (k.y.size() < k.x.size()) k.x.resize(k.y.size());
          k.lines.resize(std::min(k.lines.size(), k.x.size()));
          out_.columns_.push_back(std::move(k));
        }
      }
    }
    for (const auto& c : out_.columns_) {
      if (c.name.empty()) {
        diag_.Add({.file = out_.path,
                   .line = 1,
                   .column = c.x_column,
                   .rule = "a curve has no name in the header"});
      }
    }
  }

  // curves of joined files (each read by its own sidecar)
  void JoinFiles() {
    for (size_t j = 0; j < f_.join.size(); ++j) {
      const std::string key = fmt::format("format.join[{}]", j);
      const std::filesystem::path other = file_.parent_path() / f_.join[j];
      if (depth_ > 0) {
        diag_.Add(at_.AtKey(key, f_.join[j], "a joined file cannot join further files"));
        continue;
      }
      if (other.lexically_normal() == file_.lexically_normal()) {
        diag_.Add(at_.AtKey(key, f_.join[j], "names this file itself"));
        continue;
      }
      try {
        Join(LoadDataFileAt(other, depth_ + 1), j, key);
      } catch (const InputError& e) {
        for (const auto& d : e.diagnostics()) diag_.Add(d);
      }
    }
  }

  void Join(const DataFile& joined, size_t j, const std::string& key) {
    std::vector<std::string> names;
    for (Column c : joined.columns_) {
      if (Find(c.name, out_.columns_.size()) != nullptr) {
        diag_.Add(
            at_.AtKey(key,
                      f_.join[j],
                      fmt::format("its curve '{}' has the name of a curve of this file", c.name),
                      "rename one of them in a sidecar's curves: (with `of:`)"));
        continue;
      }
      if (c.file.empty()) c.file = joined.path;
      c.x_unit_key = c.y_unit_key = key;
      names.push_back(c.name);
      out_.columns_.push_back(std::move(c));
    }
    const Digitization& src = joined.provenance.source;
    out_.transformations.push_back(
        fmt::format("curves {} joined from {} (its own sidecar: numbers by {}{})",
                    fmt::join(names, ", "),
                    f_.join[j],
                    src.by,
                    src.repository.empty()
                        ? ""
                        : fmt::format(", {} @ {}", src.repository, src.commit.substr(0, 7))));
    for (const std::string& t : joined.transformations)
      out_.transformations.push_back(f_.join[j] + ": " + t);
  }

  // The curve `name` among the first `end` curves, or none.
  const Column* Find(const std::string& name, size_t end) const {
    for (size_t k = 0; k < end; ++k) {
      if (out_.columns_[k].name == name) return &out_.columns_[k];
    }
    return nullptr;
  }

  void Fail(const std::string& key,
            const std::string& value,
            const std::string& rule,
            const std::string& fix = "") {
    diag_.Add(at_.AtKey(key, value, rule, fix));
  }

  void Unknown(const std::string& key, const std::string& name, size_t end) {
    std::vector<std::string> names;
    for (size_t k = 0; k < end; ++k) names.push_back(out_.columns_[k].name);
    const std::string guess = DidYouMean(name, names);
    Fail(key,
         name,
         "no curve of that name to derive from",
         guess.empty() ? fmt::format("curves: {}", fmt::join(names, ", "))
                       : fmt::format("did you mean '{}'?", guess));
  }

  // A declared curve (format.curves[i]) from one of its three sources, then its options.
  void AddDeclaredCurve(size_t i, size_t source_curves) {
    const CurveSpec& s = f_.curves[i];
    const std::string key = fmt::format("format.curves[{}]", i);
    if (Find(s.name, out_.columns_.size()) != nullptr) {
      Fail(key + ".name", s.name, "a curve of this name exists already");
    }
    const bool by_index = s.x_index > 0 || s.y_index > 0;
    const bool by_columns = !s.x.empty() || !s.y.empty() || by_index;
    const bool by_sd = !s.mean.empty() || !s.sd.empty() || s.k_sd.has_value();
    if ((by_columns ? 1 : 0) + (s.of.empty() ? 0 : 1) + (by_sd ? 1 : 0) != 1) {
      Fail(key,
           s.name,
           "give one of `of:` (a curve of the layout or of a joined file), both `x:` and `y:` "
           "(column headers, or `x_index:` and `y_index:`), or `mean:`, `sd:` and `k_sd:`");
      return;
    }
    if (by_index && (!s.x.empty() || !s.y.empty())) {
      Fail(key, s.name, "give the columns by header (`x:`, `y:`) or by index, not both");
      return;
    }
    Column c;
    const bool made = !s.of.empty() ? CurveOf(s, key, source_curves, &c)
                      : by_sd       ? CurveFromMeanAndSd(s, key, &c)
                                    : CurveFromColumns(s, key, by_index, &c);
    if (made && ApplyCurveOptions(s, key, &c)) out_.columns_.push_back(std::move(c));
  }

  // `of:`: a copy of a curve of the layout or of a joined file
  bool CurveOf(const CurveSpec& s, const std::string& key, size_t source_curves, Column* c) {
    const Column* from = Find(s.of, source_curves);
    if (from == nullptr) {
      Unknown(key + ".of", s.of, source_curves);
      return false;
    }
    *c = *from;
    if (s.block != 0) {
      Fail(key + ".block",
           std::to_string(s.block),
           "applies to curves read from columns (`x:`, `y:`)");
    }
    return true;
  }

  // `mean:`, `sd:`, `k_sd:`: mean + k_sd * sd, the SD in the mean's units at the mean's x
  bool CurveFromMeanAndSd(const CurveSpec& s, const std::string& key, Column* c) {
    if (s.mean.empty() || s.sd.empty() || !s.k_sd) {
      Fail(key + (s.mean.empty() ? ".mean"
                  : s.sd.empty() ? ".sd"
                                 : ".k_sd"),
           "",
           "a mean + k_sd * sd curve needs mean, sd and k_sd");
      return false;
    }
    const Column* mean = Find(s.mean, out_.columns_.size());
    const Column* sd = Find(s.sd, out_.columns_.size());
    if (mean == nullptr || sd == nullptr) {
      if (mean == nullptr) Unknown(key + ".mean", s.mean, out_.columns_.size());
      if (sd == nullptr) Unknown(key + ".sd", s.sd, out_.columns_.size());
      return false;
    }
    const UnitParse mx = ParseUnit(mean->x_unit), my = ParseUnit(mean->y_unit);
    const UnitParse sx = ParseUnit(sd->x_unit), sy = ParseUnit(sd->y_unit);
    if (!mx.ok() || !my.ok() || !sx.ok() || !sy.ok() ||
        !(mx.unit->dimension == sx.unit->dimension) ||
        !(my.unit->dimension == sy.unit->dimension)) {
      Fail(key + ".sd",
           s.sd,
           fmt::format("its units ({}, {}) are not those of the mean '{}' ({}, {})",
                       sd->x_unit,
                       sd->y_unit,
                       s.mean,
                       mean->x_unit,
                       mean->y_unit));
      return false;
    }
    std::vector<double> sd_x = sd->x;
    for (double& v : sd_x) v *= sx.unit->factor / mx.unit->factor;
    bool increasing = sd_x.size() >= 2;
    for (size_t k = 1; increasing && k < sd_x.size(); ++k) increasing = sd_x[k] > sd_x[k - 1];
    if (!increasing || mean->x.empty() ||
        mean->x.front() < sd_x.front() - 1e-12 * std::abs(sd_x.front()) ||
        mean->x.back() > sd_x.back() + 1e-12 * std::abs(sd_x.back())) {
      Fail(key + ".sd",
           s.sd,
           fmt::format("must be a curve of increasing x that covers the mean's x from {} to {}",
                       mean->x.empty() ? 0.0 : mean->x.front(),
                       mean->x.empty() ? 0.0 : mean->x.back()),
           "join the SD file of the same specimens");
      return false;
    }
    *c = *mean;
    const double scale = *s.k_sd * sy.unit->factor / my.unit->factor;
    for (size_t k = 0; k < c->x.size(); ++k)
      c->y[k] += scale * InterpolateLinear(sd_x, sd->y, c->x[k]);
    out_.transformations.push_back(
        fmt::format("{} = {} {:+g} x {} (the sidecar's curves)", s.name, s.mean, *s.k_sd, s.sd));
    return true;
  }

  // The 0-based x and y columns of a curve read from columns, by index or by header; false
  // (with a diagnostic) when either is missing or not in the file.
  bool ColumnsOf(const CurveSpec& s, const std::string& key, bool by_index, int* xc, int* yc) {
    if (by_index) {
      if (s.x_index == 0 || s.y_index == 0) {
        Fail(key + (s.x_index == 0 ? ".x_index" : ".y_index"),
             "",
             "is required with the other column");
        return false;
      }
      const size_t n = table_.num_columns();
      for (const auto& [index, what, column] :
           {std::tuple{s.x_index, ".x_index", xc}, std::tuple{s.y_index, ".y_index", yc}}) {
        if (static_cast<size_t>(index) > n) {
          Fail(key + what, std::to_string(index), fmt::format("the file has {} columns", n));
        } else {
          *column = index - 1;
        }
      }
    } else {
      if (s.x.empty() || s.y.empty()) {
        Fail(key + (s.x.empty() ? ".x" : ".y"), "", "is required with the other column");
        return false;
      }
      *xc = ColumnNamed(s.x, key + ".x");
      *yc = ColumnNamed(s.y, key + ".y");
    }
    return *xc >= 0 && *yc >= 0;
  }

  // `x:` and `y:` (or their indices): one block of rows of two columns
  bool CurveFromColumns(const CurveSpec& s, const std::string& key, bool by_index, Column* c) {
    int xc = -1, yc = -1;
    if (!ColumnsOf(s, key, by_index, &xc, &yc)) return false;
    const std::string xname = by_index ? std::to_string(xc + 1) : "'" + s.x + "'";
    const std::string yname = by_index ? std::to_string(yc + 1) : "'" + s.y + "'";
    const size_t before = diag_.size();
    const auto xb = Blocks(table_, static_cast<size_t>(xc), &diag_);
    const auto yb = Blocks(table_, static_cast<size_t>(yc), &diag_);
    if (diag_.size() > before) return false;
    bool aligned = xb.size() == yb.size();
    for (size_t b = 0; aligned && b < xb.size(); ++b) {
      aligned = xb[b].first_row == yb[b].first_row && xb[b].values.size() == yb[b].values.size();
    }
    if (!aligned) {
      size_t row = 0;
      for (size_t r = 0; r < table_.rows.size(); ++r) {
        if (table_.cell(r, static_cast<size_t>(xc)).empty() !=
            table_.cell(r, static_cast<size_t>(yc)).empty()) {
          row = r;
          break;
        }
      }
      diag_.Add({.file = out_.path,
                 .line = table_.rows.empty() ? 0 : table_.row_line[row],
                 .key = s.name,
                 .rule = fmt::format(
                     "columns {} and {} do not have values on the same rows", xname, yname),
                 .fix = "a point needs both its x and its y"});
      return false;
    }
    if (xb.empty()) {
      Fail(key, s.name, fmt::format("columns {} and {} hold no values", xname, yname));
      return false;
    }
    if (s.block == 0 && xb.size() > 1) {
      std::vector<int> starts;
      for (const auto& b : xb) starts.push_back(table_.row_line[b.first_row]);
      Fail(key + ".block",
           "",
           fmt::format("the columns hold {} blocks separated by empty rows (starting at lines {})",
                       xb.size(),
                       fmt::join(starts, ", ")),
           "choose one with `block:`");
      return false;
    }
    if (static_cast<size_t>(s.block) > xb.size()) {
      Fail(key + ".block",
           std::to_string(s.block),
           fmt::format("the columns hold {} block(s)", xb.size()));
      return false;
    }
    const Block& bx = xb[s.block == 0 ? 0 : static_cast<size_t>(s.block - 1)];
    const Block& by = yb[s.block == 0 ? 0 : static_cast<size_t>(s.block - 1)];
    c->x = bx.values;
    c->y = by.values;
    for (size_t k = 0; k < bx.values.size(); ++k)
      c->lines.push_back(table_.row_line[bx.first_row + k]);
    c->x_column = xc + 1;
    c->y_column = yc + 1;
    SetUnits(static_cast<size_t>(xc), static_cast<size_t>(yc), c);
    return true;
  }

  // A declared curve's name, time order, units, polygon part and sorting; false (with a
  // diagnostic) when its part cannot be split off.
  bool ApplyCurveOptions(const CurveSpec& s, const std::string& key, Column* c) {
    c->name = s.name;
    c->sort_time = s.time_order == "sorted";
    if (c->sort_time) {
      out_.transformations.push_back(fmt::format(
          "curve '{}' read ordered by time, points of equal time merged to their mean (the "
          "sidecar's time_order: sorted)",
          s.name));
    }
    if (!s.x_unit.empty()) {
      c->x_unit = s.x_unit;
      c->x_unit_key = key + ".x_unit";
    }
    if (!s.y_unit.empty()) {
      c->y_unit = s.y_unit;
      c->y_unit_key = key + ".y_unit";
    }
    if (!s.part.empty()) {
      std::string why;
      const auto branches = SplitPolygonBranches(c->x, c->y, &why);
      if (!branches) {
        Fail(key + ".part",
             s.part,
             fmt::format("'{}' cannot be split into upper and lower branches: {}",
                         s.of.empty() ? s.name : s.of,
                         why));
        return false;
      }
      const PolygonBranch& b = s.part == "upper" ? branches->upper : branches->lower;
      std::vector<int> lines;
      for (size_t k : b.index) lines.push_back(k < c->lines.size() ? c->lines[k] : 0);
      c->x = b.x;
      c->y = b.y;
      c->lines = std::move(lines);
    }
    if (s.sort_by_x.value_or(false) && !f_.sort_by_x.value_or(false)) {
      DataFile::SortByX(c);
      out_.transformations.push_back(
          fmt::format("curve '{}' sorted by x (the sidecar's sort_by_x)", s.name));
    }
    return true;
  }

  // every unit a curve is stored in reads, at the line that declares it (once per key: the
  // format's unit is every layout curve's)
  void CheckUnits() {
    std::set<std::string> unit_keys_reported;
    for (const Column& c : out_.columns_) {
      for (const auto& [unit, key] :
           {std::pair{&c.x_unit, &c.x_unit_key}, std::pair{&c.y_unit, &c.y_unit_key}}) {
        const Diagnostic place = at_.AtKey(*key, *unit, "");
        out_.key_lines_[*key] = {place.line, place.column};
        if (!c.file.empty()) continue;  // a joined file's units were checked with it
        const UnitParse u = ParseUnit(*unit);
        if (!u.ok() && unit_keys_reported.insert(*key).second) {
          const bool shared = key->rfind("format.curves[", 0) != 0;
          diag_.Add(at_.AtKey(
              *key, *unit, shared ? u.error : fmt::format("curve '{}': {}", c.name, u.error)));
        }
      }
    }
  }

  // one message per problem: the same unit of several curves is reported once
  void ThrowProblems() const {
    Diagnostics unique;
    std::set<std::string> seen;
    for (const Diagnostic& d : diag_.items()) {
      const Diagnostic located = d.file == at_.file() && d.line == 0 ? at_.Locate(d) : d;
      if (seen.insert(located.Format()).second) unique.Add(located);
    }
    unique.ThrowIfAny();
  }

  const std::filesystem::path file_;
  const int depth_;
  const YamlLocator at_;
  const DataFormat f_;
  const CsvTable table_;
  DataFile out_;
  Diagnostics diag_;
  std::map<std::string, std::string> column_units_;  // header -> unit
  std::optional<std::regex> name_regex_;             // format.name_regex, compiled by ReadSidecar
};

DataFile LoadDataFile(const std::filesystem::path& file) { return LoadDataFileAt(file, 0); }

DataFile LoadDataFileAt(const std::filesystem::path& file, int depth) {
  return DataFileLoader(file, depth, ReadSidecar(file)).Load();
}

}  // namespace biofid::corridors
