// The sidecar's read format (docs/corridor-data.md): explicit curves from named columns in either
// order with their own units, blocks of rows, polygon branches, derived curves, and a clear
// message (file:line:column, key, value, rule, fix) for every way a format can be wrong.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "core/diagnostics.h"
#include "corridors/data_file.h"
#include "tests/test_dir.h"

namespace biofid::corridors {
namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

const char* kProvenanceHead =
    R"(original: test fixture written by the test itself, not experimental data
source: {by: the test, page: none (written by the test)}
licence: none (fixture)
copied_from: nowhere (fixture)
)";

// Writes data + sidecar into a fresh folder and returns the data path.
fs::path Write(const std::string& name, const std::string& csv, const std::string& format) {
  const fs::path dir = biofid::testing::FreshTestPath("biofid_data_file_format_test");
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".csv");
  std::ofstream(file) << csv;
  std::ofstream(file.string() + ".provenance.yaml") << kProvenanceHead << "format:\n" << format;
  return file;
}

std::string LoadError(const fs::path& file) {
  try {
    LoadDataFile(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// Like Viano 1989's Thorax.csv: (force, deflection) pairs in two blocks, a force-time polygon.
const char* kCorridors =
    "F_D [kN];D [cm];F [kN];T [ms]\n"
    "0;0;0;0\n"
    "3;5;3;10\n"
    "3;10;3;30\n"
    ";;1;60\n"
    "0;0;0;60\n"
    "1;7;1;35\n"
    ";;0;0\n";

const char* kCorridorFormat = R"(  delimiter: ";"
  layout: explicit
  x_unit: cm
  y_unit: kN
  curves:
    - {name: fd_upper, x: "D [cm]", y: "F_D [kN]", block: 1}
    - {name: fd_lower, x: "D [cm]", y: "F_D [kN]", block: 2}
    - {name: ft_upper, x: "T [ms]", y: "F [kN]", x_unit: ms, part: upper}
    - {name: ft_lower, x: "T [ms]", y: "F [kN]", x_unit: ms, part: lower}
    - {name: ft_polygon, x: "T [ms]", y: "F [kN]", x_unit: ms}
)";

TEST_CASE("explicit curves: (y, x) columns, blocks, per-curve units, polygon branches") {
  const DataFile f = LoadDataFile(Write("corridors", kCorridors, kCorridorFormat));
  CHECK(f.CurveNames() ==
        std::vector<std::string>{"fd_upper", "fd_lower", "ft_upper", "ft_lower", "ft_polygon"});
  const Curve up = f.ReadCurve("fd_upper", Dimension::Length(), Dimension::Force());
  CHECK_THAT(up.x, Catch::Matchers::Approx(std::vector<double>{0, 0.05, 0.10}));  // cm
  CHECK_THAT(up.y,
             Catch::Matchers::Approx(std::vector<double>{0, 3e3, 3e3}));  // kN, the first column
  const Curve lo = f.ReadCurve("fd_lower", Dimension::Length(), Dimension::Force());
  CHECK_THAT(lo.x, Catch::Matchers::Approx(std::vector<double>{0, 0.07}));
  // the polygon (0,0) (10,3) (30,3) (60,1) (60,0) (35,1) (0,0) runs clockwise: the branch out is
  // upper
  const Curve tu = f.ReadCurve("ft_upper", Dimension::Time(), Dimension::Force());
  const Curve tl = f.ReadCurve("ft_lower", Dimension::Time(), Dimension::Force());
  CHECK_THAT(tu.x, Catch::Matchers::Approx(std::vector<double>{0, 0.010, 0.030, 0.060}));
  CHECK_THAT(tu.y, Catch::Matchers::Approx(std::vector<double>{0, 3e3, 3e3, 1e3}));
  CHECK_THAT(tl.x, Catch::Matchers::Approx(std::vector<double>{0, 0.035, 0.060}));
  CHECK_THAT(tl.y, Catch::Matchers::Approx(std::vector<double>{0, 1e3, 0}));
  CHECK(f.UnitsOf("ft_upper").x == "ms");
  CHECK(f.UnitsOf("fd_upper").x == "cm");
  // the polygon as stored is a curve of time, but no time history
  CHECK(f.ReadCurveAsStored("ft_polygon").size() == 7);
  CHECK_THROWS_WITH(
      f.ReadCurve("ft_polygon", Dimension::Time(), Dimension::Force()),
      Contains(
          "corridors.csv:6:4: ft_polygon = \"60\": time does not increase (previous value 60)"));
}

TEST_CASE("a counter-clockwise polygon and one closed implicitly split the same way") {
  // (0,0) (2.5,0) (9,5) (30,1.5) (9,8): counter-clockwise, not repeated at the end
  const fs::path file = Write(
      "ccw",
      "t;f\n0;0\n2.5;0\n9;5\n30;1.5\n9;8\n",
      "  delimiter: \";\"\n  layout: explicit\n  x_unit: ms\n  y_unit: kN\n  curves:\n"
      "    - {name: up, x: t, y: f, part: upper}\n    - {name: lo, x: t, y: f, part: lower}\n");
  const DataFile f = LoadDataFile(file);
  CHECK_THAT(f.ReadCurveAsStored("up").y,
             Catch::Matchers::Approx(std::vector<double>{0, 8e3, 1.5e3}));
  CHECK_THAT(f.ReadCurveAsStored("lo").y,
             Catch::Matchers::Approx(std::vector<double>{0, 0, 5e3, 1.5e3}));
}

TEST_CASE("curves derived from layout curves, and a columns layout with ragged columns") {
  const DataFile pairs =
      LoadDataFile(Write("derived",
                         "a;a;p;p\n0;0;0;0\n1;1;9;8\n2;4;30;1.5\n;;25;0\n",
                         "  delimiter: \";\"\n  x_unit: ms\n  y_unit: kN\n  curves:\n"
                         "    - {name: p_upper, of: p, part: upper}\n"
                         "    - {name: a_in_s, of: a, x_unit: s}\n"));
  CHECK(pairs.CurveNames() == std::vector<std::string>{"a", "p", "p_upper", "a_in_s"});
  CHECK(pairs.ReadCurveAsStored("a_in_s").x.back() == 2.0);
  CHECK(pairs.ReadCurveAsStored("p_upper").size() == 3);

  // a curve that ends early takes the shared x values of its rows
  const DataFile columns =
      LoadDataFile(Write("ragged_columns",
                         "Time;long;short\n0;0;0\n0.1;1;2\n0.2;2;\n",
                         "  delimiter: \";\"\n  layout: columns\n  x_column: Time\n"
                         "  x_unit: ms\n  y_unit: kN\n"));
  CHECK(columns.ReadCurve("short", Dimension::Time(), Dimension::Force()).size() == 2);
  CHECK(columns.ReadCurve("long", Dimension::Time(), Dimension::Force()).size() == 3);
}

TEST_CASE("a leading '+' is a number in every layout, and a decimal comma is one message") {
  const DataFile f =
      LoadDataFile(Write("plus_signs",
                         "X;Y;T;F\n+0;0;0;+0\n+1.5;+2;1;+2.5\n",
                         "  delimiter: \";\"\n  layout: explicit\n  x_unit: mm\n  y_unit: N\n"
                         "  curves:\n    - {name: xy, x: X, y: Y}\n"));
  CHECK_THAT(f.ReadCurveAsStored("xy").x, Catch::Matchers::Approx(std::vector<double>{0, 1.5e-3}));
  const DataFile pairs = LoadDataFile(Write(
      "plus_pairs", "a;a\n+0;+0\n+1;+2.5\n", "  delimiter: \";\"\n  x_unit: ms\n  y_unit: kN\n"));
  CHECK(pairs.ReadCurveAsStored("a").y.back() == 2500.0);
  std::string comma = "a;a\n";
  for (int i = 0; i < 400; ++i) comma += std::to_string(i) + ",5;" + std::to_string(i) + ",25\n";
  const std::string error =
      LoadError(Write("decimal_comma", comma, "  delimiter: \";\"\n  x_unit: ms\n  y_unit: kN\n"));
  CHECK_THAT(error, Contains("decimal comma"));
  CHECK(std::count(error.begin(), error.end(), '\n') <= 1);
}

TEST_CASE("every mistake in a read format is named") {
  auto format_with = [](const std::string& curves) {
    return std::string(
               "  delimiter: \";\"\n  layout: explicit\n  x_unit: cm\n  y_unit: kN\n  curves:\n") +
           curves;
  };
  SECTION("two blocks and no block chosen") {
    const auto e = LoadError(Write(
        "no_block", kCorridors, format_with("    - {name: fd, x: \"D [cm]\", y: \"F_D [kN]\"}\n")));
    CHECK_THAT(e,
               Contains("format.curves[0].block: the columns hold 2 blocks separated by empty rows "
                        "(starting at lines 2, 6)"));
    CHECK_THAT(e, Contains("choose one with `block:`"));
  }
  SECTION("a block that does not exist") {
    const auto e = LoadError(
        Write("block3",
              kCorridors,
              format_with("    - {name: fd, x: \"D [cm]\", y: \"F_D [kN]\", block: 3}\n")));
    CHECK_THAT(e, Contains("format.curves[0].block = \"3\": the columns hold 2 block(s)"));
  }
  SECTION("an unknown column, with a suggestion") {
    const auto e = LoadError(
        Write("unknown_col",
              kCorridors,
              format_with("    - {name: fd, x: \"D [mm]\", y: \"F_D [kN]\", block: 1}\n")));
    CHECK_THAT(e,
               Contains("format.curves[0].x = \"D [mm]\": no column has this header in row 1 (did "
                        "you mean 'D [cm]'?)"));
  }
  SECTION("an ambiguous column") {
    const auto e = LoadError(
        Write("ambiguous", "x;x;y\n0;0;0\n1;1;1\n", format_with("    - {name: c, x: x, y: y}\n")));
    CHECK_THAT(
        e,
        Contains("format.curves[0].x = \"x\": 2 columns have this header in row 1 (columns 1, 2)"));
  }
  SECTION("x and y columns with values on different rows") {
    const auto e = LoadError(
        Write("misaligned", "t;f\n0;0\n1;\n2;3\n", format_with("    - {name: c, x: t, y: f}\n")));
    CHECK_THAT(
        e,
        Contains("misaligned.csv:3: c: columns 't' and 'f' do not have values on the same rows"));
  }
  SECTION("a name_regex that is not a regular expression (found by fuzzing: it aborted)") {
    const auto e = LoadError(Write("bad_regex",
                                   "t;R_6_f\n0;0\n1;1\n",
                                   "  delimiter: \";\"\n  layout: columns\n  x_unit: ms\n"
                                   "  y_unit: kN\n  name_regex: \"R_[0-9\"\n"));
    CHECK_THAT(e, Contains("format.name_regex = \"R_[0-9\": is not a regular expression"));
    CHECK_THAT(e, Contains("bad_regex.csv.provenance.yaml:"));
  }
  SECTION("a cell that is not a number") {
    const auto e = LoadError(
        Write("nan_cell", "t;f\n0;0\n1;nan\n", format_with("    - {name: c, x: t, y: f}\n")));
    CHECK_THAT(e, Contains("nan_cell.csv:3:2: column 2 = \"nan\""));
  }
  SECTION("a polygon that cannot be split") {
    const auto e = LoadError(Write(
        "line", "t;f\n0;0\n1;1\n2;2\n", format_with("    - {name: c, x: t, y: f, part: upper}\n")));
    CHECK_THAT(e,
               Contains("format.curves[0].part = \"upper\": 'c' cannot be split into upper and "
                        "lower branches: the polygon has no area"));
  }
  SECTION("neither of nor columns, both, an unknown layout curve, a duplicate name") {
    const fs::path f = Write("specs",
                             "a;a\n0;0\n1;1\n",
                             "  delimiter: \";\"\n  x_unit: ms\n  y_unit: kN\n  curves:\n"
                             "    - {name: c1}\n"
                             "    - {name: c2, of: a, x: a, y: a}\n"
                             "    - {name: c3, of: b}\n"
                             "    - {name: a, of: a}\n");
    const auto e = LoadError(f);
    CHECK_THAT(
        e,
        Contains(
            "format.curves[0] = \"c1\": give one of `of:` (a curve of the layout or of a joined "
            "file), both `x:` and `y:`"));
    CHECK_THAT(e, Contains("format.curves[1] = \"c2\": give one of"));
    CHECK_THAT(
        e,
        Contains("format.curves[2].of = \"b\": no curve of that name to derive from (did you mean "
                 "'a'?)"));
    CHECK_THAT(e, Contains("format.curves[3].name = \"a\": a curve of this name exists already"));
  }
  SECTION("an explicit layout without curves, an unknown part, an unknown key") {
    CHECK_THAT(
        LoadError(Write(
            "empty_explicit", "t;f\n0;0\n", "  layout: explicit\n  x_unit: ms\n  y_unit: N\n")),
        Contains("layout explicit declares its curves under `curves:`, and there are none"));
    CHECK_THAT(LoadError(Write(
                   "bad_part",
                   kCorridors,
                   format_with("    - {name: c, x: \"T [ms]\", y: \"F [kN]\", part: middle}\n"))),
               Contains("part = \"middle\""));
    CHECK_THAT(
        LoadError(Write("bad_key",
                        kCorridors,
                        format_with("    - {name: c, x: \"T [ms]\", y: \"F [kN]\", blok: 1}\n"))),
        Contains("blok: unknown key (did you mean 'block'?)"));
  }
  SECTION("an unknown curve and wrong units when reading") {
    const DataFile f = LoadDataFile(Write("read_errors", kCorridors, kCorridorFormat));
    CHECK_THROWS_WITH(
        f.ReadCurve("fd_uper", Dimension::Length(), Dimension::Force()),
        Contains(
            "curve = \"fd_uper\": no curve of that name in the file (did you mean 'fd_upper'?)"));
    CHECK_THROWS_WITH(f.ReadCurve("ft_upper", Dimension::Length(), Dimension::Force()),
                      Contains("read_errors.csv.provenance.yaml:13:58: format.curves[2].x_unit = "
                               "\"ms\": curve 'ft_upper': unit 'ms' is a time, expected a length"));
  }
}

}  // namespace
}  // namespace biofid::corridors
