#include "core/csv.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace biofid {
namespace {

std::string Trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  std::string out = s.substr(a, b - a);
  if (out.size() >= 2 && out.front() == '"' && out.back() == '"')
    out = out.substr(1, out.size() - 2);
  return out;
}

std::vector<std::string> SplitLine(const std::string& line, char delimiter) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (c == delimiter && !quoted) {
      cells.push_back(Trim(cell));
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(Trim(cell));
  // Trailing empty cells carry no data.
  while (!cells.empty() && cells.back().empty()) cells.pop_back();
  return cells;
}

// "0,5", "-12,25": a number written with a decimal comma.
bool LooksLikeDecimalComma(const std::string& cell) {
  size_t i = cell.size() > 0 && (cell[0] == '+' || cell[0] == '-') ? 1 : 0;
  const size_t digits = i;
  while (i < cell.size() && std::isdigit(static_cast<unsigned char>(cell[i]))) ++i;
  if (i == digits || i >= cell.size() || cell[i] != ',') return false;
  const size_t fraction = ++i;
  while (i < cell.size() && std::isdigit(static_cast<unsigned char>(cell[i]))) ++i;
  return i > fraction && i == cell.size();
}

// A cell of several numbers separated by blanks, '|' or ':' ("0.1 1.5").
bool LooksLikeSeveralValues(const std::string& cell) {
  double v = 0;
  if (ParseCsvNumber(cell, &v) || cell.find_first_of(" \t|:") == std::string::npos) return false;
  std::string token;
  size_t numbers = 0;
  for (size_t i = 0; i <= cell.size(); ++i) {
    if (i == cell.size() || std::string_view(" \t|:").find(cell[i]) != std::string_view::npos) {
      if (!token.empty()) {
        if (!ParseCsvNumber(token, &v)) return false;
        ++numbers;
      }
      token.clear();
    } else {
      token += cell[i];
    }
  }
  return numbers >= 2;
}

bool AllNumbers(const std::vector<std::string>& cells) {
  bool any = false;
  for (const std::string& c : cells) {
    double v = 0;
    if (c.empty()) continue;
    if (!ParseCsvNumber(c, &v)) return false;
    any = true;
  }
  return any;
}

bool IsBlank(const std::string& line) {
  for (char c : line) {
    if (!std::isspace(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

}  // namespace

size_t CsvTable::num_columns() const {
  size_t n = 0;
  for (const auto& r : header) n = std::max(n, r.size());
  for (const auto& r : rows) n = std::max(n, r.size());
  return n;
}

const std::string& CsvTable::cell(size_t row, size_t column) const {
  static const std::string empty;
  const auto& r = rows.at(row);
  return column < r.size() ? r[column] : empty;
}

int CsvTable::FindColumn(const std::string& name, size_t header_row) const {
  if (header_row >= header.size()) return -1;
  const auto& h = header[header_row];
  for (size_t i = 0; i < h.size(); ++i) {
    if (h[i] == name) return static_cast<int>(i);
  }
  return -1;
}

CsvTable ParseCsv(const std::string& text, const std::string& name, const CsvOptions& options) {
  CsvTable table;
  table.file = name;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  bool delimiter_known = options.delimiter != 0;
  int header_rows = options.header_rows;  // kDetectHeader: decided on the first line
  table.delimiter = delimiter_known ? options.delimiter : ',';
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_number == 1 && line.size() >= 3 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) {
      line.erase(0, 3);  // UTF-8 byte-order mark
    }
    if (IsBlank(line) || (options.comment != 0 && line[0] == options.comment)) continue;
    if (!delimiter_known) {
      table.delimiter = line.find(';') != std::string::npos    ? ';'
                        : line.find(',') != std::string::npos  ? ','
                        : line.find('\t') != std::string::npos ? '\t'
                                                               : ',';
      delimiter_known = true;
    }
    auto cells = SplitLine(line, table.delimiter);
    if (header_rows < 0) header_rows = AllNumbers(cells) ? 0 : 1;
    if (static_cast<int>(table.header.size()) < header_rows) {
      table.header.push_back(std::move(cells));
      continue;
    }
    // A row of only separators is an explicit gap inside ragged data: keep it as empty.
    table.rows.push_back(std::move(cells));
    table.row_line.push_back(line_number);
  }
  if (static_cast<int>(table.header.size()) < header_rows || table.rows.empty()) {
    ThrowInputError({.file = name,
                     .line = line_number,
                     .rule = fmt::format("the file holds no data rows (expected {} header row(s) "
                                         "followed by data)",
                                         std::max(header_rows, 0))});
  }
  return table;
}

CsvTable ReadCsv(const std::filesystem::path& file, const CsvOptions& options) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))  // it opens, and reads as an empty file
    ThrowInputError(
        {.file = file.string(), .rule = "is a folder, not a file", .fix = "name a file"});
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    ThrowInputError(
        {.file = file.string(), .rule = "cannot open the file", .fix = "check the path"});
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().empty()) ThrowInputError({.file = file.string(), .rule = "the file is empty"});
  return ParseCsv(text.str(), file.string(), options);
}

std::vector<double> NumericColumn(const CsvTable& table, size_t column, Diagnostics* diag) {
  std::vector<double> values;
  bool ended = false;
  int end_line = 0;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const std::string& text = table.cell(r, column);
    const int line = table.row_line[r];
    if (text.empty()) {
      if (!ended) end_line = line;
      ended = true;
      continue;
    }
    const std::string where = fmt::format("column {}", column + 1);
    if (ended) {
      diag->Add({.file = table.file,
                 .line = line,
                 .column = static_cast<int>(column + 1),
                 .key = where,
                 .value = text,
                 .rule = fmt::format("a value follows the empty cell at line {}", end_line),
                 .fix = "a column's data must not have gaps"});
      continue;
    }
    double v = 0.0;
    if (!ParseCsvNumber(text, &v)) {
      diag->Add({.file = table.file,
                 .line = line,
                 .column = static_cast<int>(column + 1),
                 .key = where,
                 .value = text,
                 .rule = "expected a number"});
      continue;
    }
    if (!std::isfinite(v)) {
      diag->Add({.file = table.file,
                 .line = line,
                 .column = static_cast<int>(column + 1),
                 .key = where,
                 .value = text,
                 .rule = "must be a finite number (NaN and infinity are not data)"});
      continue;
    }
    values.push_back(v);
  }
  return values;
}

bool ParseCsvNumber(std::string_view text, double* value) {
  // from_chars takes no '+'; "+1.5" is a number all the same (but "+-1" and "+" are not)
  if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const auto parsed = std::from_chars(text.data(), text.data() + text.size(), *value);
  return parsed.ec == std::errc() && parsed.ptr == text.data() + text.size();
}

std::vector<std::vector<double>> NumericColumns(const CsvTable& table, Diagnostics* diag) {
  // the whole file's way of writing numbers first: one message, not one per cell
  for (size_t r = 0; r < table.rows.size() && r < 50; ++r) {
    for (const std::string& cell : table.rows[r]) {
      if (table.delimiter != ',' && LooksLikeDecimalComma(cell)) {
        diag->Add({.file = table.file,
                   .line = table.row_line[r],
                   .value = cell,
                   .rule = "the numbers are written with a decimal comma",
                   .fix = "biofid reads '.' as the decimal mark: export the file with '.' (and ';' "
                          "or ',' between cells)"});
        return {};
      }
      if (table.rows[r].size() == 1 && LooksLikeSeveralValues(cell)) {
        diag->Add({.file = table.file,
                   .line = table.row_line[r],
                   .value = cell,
                   .rule = "the row is one cell that holds several values: the file uses another "
                           "delimiter",
                   .fix = "biofid reads ';', ',' or tab between cells"});
        return {};
      }
    }
  }
  std::vector<std::vector<double>> columns;
  size_t dropped = 0, kept = 0;
  for (size_t c = 0; c < table.num_columns(); ++c) {
    Diagnostics cells;
    columns.push_back(NumericColumn(table, c, &cells));
    for (const Diagnostic& d : cells.items()) {
      if (kept < kMaxCsvCellDiagnostics) {
        diag->Add(d);
        ++kept;
      } else {
        ++dropped;
      }
    }
  }
  if (dropped > 0) {
    diag->Add({.file = table.file, .rule = fmt::format("and {} more cells like these", dropped)});
  }
  return columns;
}

}  // namespace biofid
