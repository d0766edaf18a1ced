// CSV: core/csv.h, the reader of every corridor data file and of `biofid score`'s inputs.
#include "core/csv.h"
#include "fuzz/harness.h"

BIOFID_FUZZ_HARNESS(csv) {
  using namespace biofid;
  const CsvTable t = ParseCsv(std::string(text), "input.csv", {});
  Diagnostics diag;
  size_t columns = 0;
  for (const auto& row : t.rows) columns = std::max(columns, row.size());
  for (size_t c = 0; c < columns; ++c) NumericColumn(t, c, &diag);
}
