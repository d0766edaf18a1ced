#include "core/csv.h"

#include <catch2/catch.hpp>

namespace biofid {
namespace {

using Catch::Matchers::Contains;

TEST_CASE("semicolon files with two header rows and ragged columns") {
  const std::string text =
      "a;a;b;b\n"
      "X;Y;X;Y\n"
      "1;10;5;50\n"
      "2;20;;\n"
      "3;30\n";
  const CsvTable t = ParseCsv(text, "t.csv", {.header_rows = 2});
  CHECK(t.delimiter == ';');
  CHECK(t.num_columns() == 4);
  CHECK(t.FindColumn("b") == 2);
  Diagnostics diag;
  CHECK(NumericColumn(t, 1, &diag) == std::vector<double>{10, 20, 30});
  CHECK(NumericColumn(t, 2, &diag) == std::vector<double>{5});
  CHECK(diag.empty());
}

TEST_CASE("comment lines, CRLF endings and spaces around cells are tolerated") {
  const CsvTable t =
      ParseCsv("# channel: force\r\ntime, value\r\n0, 1.5\r\n1e-3, -2\r\n", "t.csv", {});
  Diagnostics diag;
  CHECK(NumericColumn(t, 0, &diag) == std::vector<double>{0, 1e-3});
  CHECK(NumericColumn(t, 1, &diag) == std::vector<double>{1.5, -2});
  CHECK(diag.empty());
}

TEST_CASE("a bad cell is reported with file, line and column") {
  const CsvTable t = ParseCsv("t,v\n0,1\n1,abc\n2,nan\n", "bad.csv", {});
  Diagnostics diag;
  NumericColumn(t, 1, &diag);
  REQUIRE(diag.size() == 2);
  CHECK_THAT(diag.items()[0].Format(), Contains("bad.csv:3:2"));
  CHECK_THAT(diag.items()[0].Format(), Contains("expected a number"));
  CHECK_THAT(diag.items()[1].Format(), Contains("bad.csv:4:2"));
  CHECK_THAT(diag.items()[1].Format(), Contains("finite"));
}

TEST_CASE("a value after a column ended is a gap, not silently dropped") {
  const CsvTable t = ParseCsv("t\n1\n\n", "g.csv", {});
  Diagnostics d0;
  CHECK(NumericColumn(t, 0, &d0) == std::vector<double>{1});
  const CsvTable g = ParseCsv("t;u\n1;1\n;2\n3;3\n", "g.csv", {});
  Diagnostics diag;
  NumericColumn(g, 0, &diag);
  REQUIRE(diag.size() == 1);
  CHECK_THAT(diag.items()[0].Format(), Contains("g.csv:4:1"));
}

TEST_CASE("empty and missing files are input errors") {
  CHECK_THROWS_WITH(ParseCsv("t,v\n", "e.csv", {}), Contains("no data rows"));
  CHECK_THROWS_WITH(ReadCsv("/nonexistent/x.csv"), Contains("cannot open"));
}

}  // namespace
}  // namespace biofid
