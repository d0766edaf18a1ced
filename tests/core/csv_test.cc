#include "core/csv.h"

#include <fmt/format.h>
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

TEST_CASE("with a detected header, a first line of numbers is data, not a header") {
  const CsvTable data = ParseCsv("0,1.5\n0.001,2.5\n", "d.csv", {.header_rows = kDetectHeader});
  CHECK(data.header.empty());
  REQUIRE(data.rows.size() == 2);
  CHECK(data.row_line.front() == 1);
  Diagnostics diag;
  CHECK(NumericColumn(data, 1, &diag) == std::vector<double>{1.5, 2.5});
  const CsvTable named =
      ParseCsv("# a comment\ntime,value\n0,1.5\n", "n.csv", {.header_rows = kDetectHeader});
  REQUIRE(named.header.size() == 1);
  CHECK(named.header[0] == std::vector<std::string>{"time", "value"});
  CHECK(named.rows.size() == 1);
  // a header of numbers and one word is a header
  CHECK(ParseCsv("t,1\n0,1\n", "w.csv", {.header_rows = kDetectHeader}).header.size() == 1);
}

TEST_CASE("a number may carry a leading '+', nothing else around it") {
  double v = 0;
  CHECK(ParseCsvNumber("+1.5", &v));
  CHECK(v == 1.5);
  CHECK(ParseCsvNumber("-2e-3", &v));
  CHECK(v == -2e-3);
  CHECK_FALSE(ParseCsvNumber("+-1", &v));
  CHECK_FALSE(ParseCsvNumber("1.5 kN", &v));
  CHECK_FALSE(ParseCsvNumber("", &v));
  CHECK_FALSE(ParseCsvNumber("0,5", &v));
}

TEST_CASE("a decimal comma gets one message, not one per cell") {
  std::string text = "t;v\n";
  for (int i = 0; i < 1000; ++i)
    text += "0," + std::to_string(i) + ";1," + std::to_string(i) + "\n";
  const CsvTable t = ParseCsv(text, "dc.csv", {});
  Diagnostics diag;
  NumericColumns(t, &diag);
  REQUIRE(diag.size() == 1);
  CHECK_THAT(diag.items()[0].Format(), Contains("dc.csv:2"));
  CHECK_THAT(diag.items()[0].Format(), Contains("decimal comma"));
}

TEST_CASE("a wrong delimiter gets one message naming the separators biofid reads") {
  std::string text = "t v\n";
  for (int i = 0; i < 500; ++i) text += std::to_string(i) + " " + std::to_string(2 * i) + "\n";
  const CsvTable t = ParseCsv(text, "sp.csv", {});
  Diagnostics diag;
  NumericColumns(t, &diag);
  REQUIRE(diag.size() == 1);
  CHECK_THAT(diag.items()[0].Format(), Contains("sp.csv:2"));
  CHECK_THAT(diag.items()[0].Format(), Contains("another delimiter"));
}

TEST_CASE("many bad cells are reported up to a limit, then counted") {
  std::string text = "t,v\n";
  for (int i = 0; i < 300; ++i) text += std::to_string(i) + ",x" + std::to_string(i) + "\n";
  const CsvTable t = ParseCsv(text, "many.csv", {});
  Diagnostics diag;
  NumericColumns(t, &diag);
  REQUIRE(diag.size() == kMaxCsvCellDiagnostics + 1);
  CHECK_THAT(diag.items().front().Format(), Contains("many.csv:2:2"));
  CHECK_THAT(diag.items().back().Format(),
             Contains(fmt::format("and {} more", 300 - kMaxCsvCellDiagnostics)));
}

}  // namespace
}  // namespace biofid
