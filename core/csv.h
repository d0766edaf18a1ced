// CSV reading with errors that name file, line and column.
//
// Published corridor data comes in many shapes: ',' or ';' separators, one to three header
// rows, ragged columns (a short curve ends with empty cells), '#' comment lines. ReadCsv keeps
// the cells as text with their line numbers; NumericColumn() turns one column into numbers and
// reports the exact cell that is not a finite number; NumericColumns() does so for every column
// with one message for a decimal comma or a wrong delimiter and at most kMaxCsvCellDiagnostics
// cell messages (then one that counts the rest), not thousands.
//
//   CsvTable t = ReadCsv("corridors/data/x.csv", {.header_rows = 2});
//   Diagnostics diag;
//   std::vector<double> x = NumericColumn(t, 0, &diag);
//   diag.ThrowIfAny();
//
// With `header_rows = kDetectHeader` the first line is a header unless every cell of it is a
// number: a file of numbers alone loses no sample.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/diagnostics.h"

namespace biofid {

// CsvOptions::header_rows: one header row when the first line is not all numbers, else none.
inline constexpr int kDetectHeader = -1;

// Cell diagnostics NumericColumns reports before it counts the rest.
inline constexpr size_t kMaxCsvCellDiagnostics = 20;

struct CsvOptions {
  char delimiter = 0;   // 0: detect from the first line (';' if present, else ',', else tab)
  int header_rows = 1;  // or kDetectHeader
  char comment = '#';   // lines starting with it are skipped (before and between rows)
};

struct CsvTable {
  std::string file;
  char delimiter = ',';
  std::vector<std::vector<std::string>> header;  // header_rows rows of trimmed cells
  std::vector<std::vector<std::string>> rows;    // data rows of trimmed cells
  std::vector<int> row_line;                     // 1-based file line of each data row

  size_t num_columns() const;
  // The cell or "" when the row is shorter.
  const std::string& cell(size_t row, size_t column) const;
  // Index of the first column whose header cell in `header_row` equals `name`, or -1.
  int FindColumn(const std::string& name, size_t header_row = 0) const;
};

// Reads a CSV file. A missing, unreadable or empty file throws InputError.
CsvTable ReadCsv(const std::filesystem::path& file, const CsvOptions& options = {});
CsvTable ParseCsv(const std::string& text, const std::string& name, const CsvOptions& options);

// The numbers of one column, top to bottom, ending at the first empty cell (ragged columns).
// A non-numeric, NaN or infinite cell, or a number after the column ended, is a diagnostic.
// A leading '+' is part of the number ("+1.5").
std::vector<double> NumericColumn(const CsvTable& table, size_t column, Diagnostics* diag);

// Every column's numbers (NumericColumn). When the cells look written with a decimal comma (in
// a ';' or tab file) or with another delimiter than ';', ',' or tab, one diagnostic says so
// instead; otherwise at most kMaxCsvCellDiagnostics cell diagnostics, then one "and N more cells
// like these". (A decimal comma in a ',' file splits every number in two: the readers of files
// whose first row names the columns check that, validation/readers/csv_columns.h.)
std::vector<std::vector<double>> NumericColumns(const CsvTable& table, Diagnostics* diag);

// A finite or infinite number filling the whole text, with an optional leading '+' ("+1.5");
// false for anything else ("1.5 kN", "0,5", "+-1", "").
bool ParseCsvNumber(std::string_view text, double* value);

}  // namespace biofid
