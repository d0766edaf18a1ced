// Provenance from any public source and recorded transformations (docs/corridor-data.md): a
// repository (name, commit, path), a paper's supplement or a user's digitisation are as valid as
// a copy of the team's reference folder; a time that runs backwards, columns in different units
// and mean and SD in two files are read through the sidecar, never by editing the numbers; and
// a sidecar mistake is one message at its file:line.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>

#include "core/diagnostics.h"
#include "corridors/data_file.h"
#include "tests/test_dir.h"

namespace biofid::corridors {
namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

// data + sidecar in `dir`; `sidecar` is the whole provenance file.
fs::path Write(const testing::TestDir& dir,
               const std::string& name,
               const std::string& csv,
               const std::string& sidecar) {
  const fs::path file = dir / (name + ".csv");
  std::ofstream(file) << csv;
  std::ofstream(file.string() + ".provenance.yaml") << sidecar;
  return file;
}

std::string Sidecar(const std::string& source, const std::string& format) {
  return "original: test fixture written by the test itself, not experimental data\n"
         "source: " +
         source +
         "\nlicence: none (fixture)\n"
         "format:\n" +
         format;
}

const char* kPairs = "  delimiter: \";\"\n  x_unit: ms\n  y_unit: kN\n";

std::string LoadError(const fs::path& file) {
  try {
    LoadDataFile(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST_CASE("a repository, a supplement or a digitisation is a source, without copied_from") {
  const testing::TestDir dir("data_file_sources");
  const std::string csv = "a;a\n0;0\n1;2\n";
  const std::vector<std::string> sources = {
      "{by: A. Author, repository: someone/data, commit: "
      "0123456789abcdef0123456789abcdef01234567, path: curves/a.csv}",
      "{by: A. Author, supplement: {of: \"Author 2020, J. Biomech.\", doi: 10.1016/j.jb.2020.1, "
      "file: Table S2}}",
      "{by: A. Author, digitised: {tool: WebPlotDigitizer 4.6, figure: \"Author 2020, Fig. 3\"}}",
      "{by: A. Author, page: \"Author 2020, Table 2 (transcribed)\"}"};
  for (size_t i = 0; i < sources.size(); ++i) {
    INFO(sources[i]);
    const fs::path f = Write(dir, "ok" + std::to_string(i), csv, Sidecar(sources[i], kPairs));
    const DataFile d = LoadDataFile(f);
    CHECK(d.provenance.copied_from.empty());
    CHECK(CheckSource(d.provenance).empty());
    CHECK(d.ReadCurveAsStored("a").y.back() == 2000.0);
  }
  // no origin, two origins, an incomplete repository, a supplement nobody can find
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"{by: A. Author}", "says who made the numbers but not where they come from"},
      {"{by: A. Author, page: p, digitised: {tool: t, figure: f}}", "more than one origin"},
      {"{by: A. Author, repository: someone/data, path: a.csv}", "source.commit"},
      {"{by: A. Author, supplement: {of: x, file: y}}", "needs the supplement's url or doi"}};
  for (size_t i = 0; i < bad.size(); ++i) {
    INFO(bad[i].first);
    const std::string e =
        LoadError(Write(dir, "bad" + std::to_string(i), csv, Sidecar(bad[i].first, kPairs)));
    CHECK_THAT(e, Contains(".provenance.yaml:2:") && Contains(bad[i].second));
  }
}

TEST_CASE("a time that runs backwards is sorted by the sidecar, the numbers stay as stored") {
  const testing::TestDir dir("data_file_sort");
  const std::string csv = "a;a\n2;20\n1;10\n0;0\n";
  const fs::path f =
      Write(dir,
            "backwards",
            csv,
            Sidecar("{by: t, page: p}", std::string(kPairs) + "  sort_by_x: true\n"));
  const DataFile d = LoadDataFile(f);
  const Curve c = d.ReadCurve("a", Dimension::Time(), Dimension::Force());
  CHECK(c.x == std::vector<double>{0, 1e-3, 2e-3});
  CHECK(c.y == std::vector<double>{0, 1e4, 2e4});
  REQUIRE(d.transformations.size() == 1);
  CHECK_THAT(d.transformations[0], Contains("sorted by x"));
  // the file itself is untouched
  std::ifstream in(f);
  const std::string kept((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(kept == csv);
  // without the declaration it is an error at the line that goes back
  const fs::path g = Write(dir, "undeclared", csv, Sidecar("{by: t, page: p}", kPairs));
  CHECK_THROWS_WITH(LoadDataFile(g).ReadCurve("a", Dimension::Time(), Dimension::Force()),
                    Contains("undeclared.csv:3"));
}

TEST_CASE("columns in their own units, and mean and SD from two joined files") {
  const testing::TestDir dir("data_file_join");
  // force in kN, deflection in mm, one time column in ms
  const fs::path units =
      Write(dir,
            "units",
            "t;F;D\n0;0;0\n1;2;5\n",
            Sidecar("{by: t, page: p}",
                    "  delimiter: \";\"\n  layout: columns\n  x_column: t\n  x_unit: ms\n"
                    "  y_unit: kN\n  column_units: {D: mm}\n"));
  const DataFile u = LoadDataFile(units);
  CHECK(u.ReadCurve("F", Dimension::Time(), Dimension::Force()).y.back() == 2000.0);
  CHECK_THAT(u.ReadCurve("D", Dimension::Time(), Dimension::Length()).y.back(),
             Catch::Matchers::WithinRel(0.005, 1e-12));
  // mean in one file, SD (in N) in another: lower and upper built on load
  Write(dir,
        "sd",
        "sd;sd\n0;100\n2;300\n",
        Sidecar("{by: t, page: p}", "  delimiter: \";\"\n  x_unit: ms\n  y_unit: N\n"));
  const fs::path mean =
      Write(dir,
            "mean",
            "mean;mean\n0;1\n1;2\n2;3\n",
            Sidecar("{by: t, page: p}",
                    std::string(kPairs) + "  join: [sd.csv]\n  curves:\n"
                                          "    - {name: upper, mean: mean, sd: sd, k_sd: 1}\n"
                                          "    - {name: lower, mean: mean, sd: sd, k_sd: -1}\n"));
  const DataFile m = LoadDataFile(mean);
  const Curve up = m.ReadCurve("upper", Dimension::Time(), Dimension::Force());
  const Curve lo = m.ReadCurve("lower", Dimension::Time(), Dimension::Force());
  CHECK_THAT(up.y, Catch::Matchers::Approx(std::vector<double>{1100, 2200, 3300}));
  CHECK_THAT(lo.y, Catch::Matchers::Approx(std::vector<double>{900, 1800, 2700}));
  CHECK(std::any_of(m.transformations.begin(), m.transformations.end(), [](const std::string& t) {
    return t.find("joined from sd.csv") != std::string::npos;
  }));
  // an SD curve of another unit dimension is named at its sidecar line
  Write(dir,
        "sd_bad",
        "sd;sd\n0;1\n2;3\n",
        Sidecar("{by: t, page: p}", "  delimiter: \";\"\n  x_unit: ms\n  y_unit: mm\n"));
  const std::string e = LoadError(
      Write(dir,
            "mean_bad",
            "mean;mean\n0;1\n2;3\n",
            Sidecar("{by: t, page: p}",
                    std::string(kPairs) + "  join: [sd_bad.csv]\n"
                                          "  curves:\n"
                                          "    - {name: up, mean: mean, sd: sd, k_sd: 1}\n")));
  CHECK_THAT(e, Contains("mean_bad.csv.provenance.yaml:") && Contains("curves[0].sd"));
}

TEST_CASE("an unknown unit in a sidecar is one message at its line") {
  const testing::TestDir dir("data_file_unit_line");
  const std::string e = LoadError(
      Write(dir,
            "unit",
            "a;a;b;b\n0;0;0;0\n1;1;1;1\n",
            Sidecar("{by: t, page: p}", "  delimiter: \";\"\n  x_unit: ms\n  y_unit: kNN\n")));
  CHECK_THAT(e,
             Contains("unit.csv.provenance.yaml:7:11: format.y_unit = \"kNN\"") &&
                 Contains("format.y_unit"));
  // the unit of both curves is wrong once: one message
  CHECK(std::count(e.begin(), e.end(), '\n') == 0);
}

}  // namespace
}  // namespace biofid::corridors
