// End-to-end: `biofid corridor build` as a user runs it, on the published data and on plain CSVs,
// and every way its input can be wrong (exit code 2, the file and the rule named, nothing written).

#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "core/atomic_file.h"
#include "core/interpolate.h"
#include "corridors/data_file.h"
#include "tests/biofid_command.h"
#include "tests/test_dir.h"

namespace biofid::corridors {
namespace {

using Catch::Matchers::Contains;
using testing::CommandRun;
using testing::RunBiofid;
namespace fs = std::filesystem;

const std::string kData = BIOFID_CORRIDOR_DATA_DIR;

fs::path FreshDir(const std::string& name) {
  const auto dir = biofid::testing::FreshTestPath("biofid_corridor_cli_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string Q(const fs::path& p) { return "'" + p.string() + "'"; }

TEST_CASE("corridor build: ARCGen of the eight Kroell loops, with sidecar and plot") {
  const fs::path dir = FreshDir("kroell");
  const fs::path kroell =
      kData +
      "/thorax_hub_kroell_lobdell_lebarbe/"
      "kroell1971_16mph_50lb_individual_force_deflection_in_lb_dense_ARCGen-Python.csv";
  const CommandRun r = RunBiofid("corridor build --method arcgen " + Q(kroell) + " --out " +
                                 Q(dir / "kroell.csv") + " --plot " + Q(dir / "kroell.svg"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, Contains("ARCGen") && Contains("of 8 specimens"));
  const DataFile out = LoadDataFile(dir / "kroell.csv");
  CHECK(out.CurveNames() == std::vector<std::string>{"lower", "upper", "mean"});
  CHECK(out.UnitsOf("mean").x == "in");  // written in the inputs' units
  CHECK(out.UnitsOf("mean").y == "lbf");
  REQUIRE(out.provenance.construction.has_value());
  CHECK(out.provenance.construction->options.method == "arcgen");
  CHECK(out.provenance.construction->options.sd == "sample");
  CHECK(out.provenance.construction->inputs.size() == 8);
  CHECK_THAT(out.provenance.original, Contains("Kroell C.K."));
  CHECK_THAT(out.provenance.licence, Contains("GPL-3.0"));
  CHECK_THAT(out.provenance.copied_from,
             Contains("(curves 12FF, 13FM, 14FF, 15FM, 18FM, 19FM, 20FM, 22FM)"));
  const Curve mean = out.ReadCurve("mean", Dimension::Length(), Dimension::Force());
  CHECK(mean.size() == 250);
  // the average's peak force lies within the specimens' peaks (903-1040 lbf, reference README)
  const double peak_lbf = *std::max_element(mean.y.begin(), mean.y.end()) / 4.4482216152605;
  CHECK(peak_lbf > 850);
  CHECK(peak_lbf < 1040);
  CHECK_THAT(ReadFile(dir / "kroell.svg"), Contains("<svg") && Contains("force [lbf]"));
  for (const auto& e : fs::directory_iterator(dir))
    CHECK(e.path().filename().string().find(".tmp") == std::string::npos);
}

TEST_CASE(
    "corridor build: mean -+ 1 SD of the NBDL volunteers reproduces the published statistics") {
  const fs::path dir = FreshDir("nbdl");
  const std::string f = kData + "/sled_volunteer_pmhs/nbdl_15g_frontal/T1_XDisp.csv";
  std::string args = "corridor build --method meansd --step '0.5 ms' --out " + Q(dir / "t1x.csv");
  for (const char* v :
       {"PID1635", "PID1636", "PID1637", "PID1638", "PID1639", "PID1641", "PID1644"}) {
    args += " '" + f + ":" + v + "'";
  }
  const CommandRun r = RunBiofid(args);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const DataFile published = LoadDataFile(f);
  const DataFile built = LoadDataFile(dir / "t1x.csv");
  const Curve want = published.ReadCurve("mean_plus_1sd", Dimension::Time(), Dimension::Length());
  const Curve got = built.ReadCurve("upper", Dimension::Time(), Dimension::Length());
  REQUIRE(got.size() == want.size());
  for (size_t i = 0; i < got.size(); ++i)
    CHECK(got.y[i] == Approx(want.y[i]).margin(1e-9));  // m; 12 digits in the file
  CHECK_THAT(built.provenance.construction->description,
             Contains("sample SD") && Contains("step 0.0005 s"));
}

TEST_CASE("corridor build: plain two-column CSVs with units on the command line") {
  const fs::path dir = FreshDir("plain");
  std::ofstream(dir / "a.csv") << "t,F\n0,0\n10,1.0\n20,2.5\n30,1.0\n40,0\n";
  std::ofstream(dir / "b.csv") << "t,F\n0,0\n10,1.4\n20,3.1\n30,1.6\n40,0.2\n";
  std::ofstream(dir / "c.csv") << "t,F\n0,0\n10,0.8\n20,2.0\n30,0.7\n40,0\n";
  const std::string in = Q(dir / "a.csv") + " " + Q(dir / "b.csv") + " " + Q(dir / "c.csv");
  const CommandRun r =
      RunBiofid("corridor build --method meansd " + in +
                " --x-unit ms --y-unit kN --points 5 --sd population --out " + Q(dir / "band.csv"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const DataFile band = LoadDataFile(dir / "band.csv");
  const Curve mean = band.ReadCurve("mean", Dimension::Time(), Dimension::Force());
  CHECK_THAT(mean.y,
             Catch::Matchers::Approx(std::vector<double>{
                 0, 1066.6666666666667, 2533.3333333333335, 1100, 66.666666666666671}));
  CHECK(band.UnitsOf("mean").y == "kN");
  CHECK_THAT(band.provenance.licence, Contains("unknown (plain CSV without provenance)"));
}

TEST_CASE("corridor build refuses bad input by file, line and rule, and writes nothing") {
  const fs::path dir = FreshDir("bad");
  std::ofstream(dir / "a.csv") << "t,F\n0,0\n10,1.0\n20,2.5\n";
  std::ofstream(dir / "nan.csv") << "t,F\n0,0\n10,nan\n20,2.5\n";
  std::ofstream(dir / "back.csv") << "t,F\n0,0\n10,1\n5,2.5\n";
  std::ofstream(dir / "three.csv") << "t,F,G\n0,0,0\n10,1,1\n";
  std::ofstream(dir / "empty.csv") << "";
  const std::string out = " --out " + Q(dir / "out.csv");
  const std::string units = " --x-unit ms --y-unit kN";
  struct Case {
    std::string args, message;
  } cases[] = {
      {Q(dir / "a.csv") + " " + Q(dir / "a.csv"),
       "has no provenance sidecar, so it is read as a plain two-column CSV"},
      {Q(dir / "a.csv") + " " + Q(dir / "nan.csv") + units,
       "nan.csv:3:2: column 2 = \"nan\": must be a finite number"},
      {Q(dir / "a.csv") + " " + Q(dir / "back.csv") + units,
       "back.csv:4:1: back = \"5\": time does not increase (previous value 10)"},
      {Q(dir / "three.csv") + " " + Q(dir / "a.csv") + units,
       "a plain CSV must have exactly two columns"},
      {Q(dir / "empty.csv") + " " + Q(dir / "a.csv") + units, "empty.csv: the file is empty"},
      {Q(dir / "missing.csv") + units, "missing.csv: the input file does not exist"},
      {Q(dir / "a.csv") + " --x-unit ms --y-unit furlong",
       "--y-unit = \"furlong\": unknown unit 'furlong'"},
      {"'" + kData + "/thorax_tabletop_kent2004/kent2004_Hub_individual_PMHS_mm_N.csv:Cad15'",
       "curve = \"Cad15\": no curve of that name in the file"},
      {Q(dir / "a.csv") + units, "a corridor needs at least 2 specimen curves"},
  };
  for (const Case& c : cases) {
    const CommandRun r = RunBiofid("corridor build --method meansd " + c.args + out);
    INFO(c.args << "\n" << r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Contains(c.message));
    CHECK(!fs::exists(dir / "out.csv"));
  }
  const CommandRun xy =
      RunBiofid("corridor build --method meansd '" + kData +
                "/thorax_tabletop_kent2004/kent2004_Hub_individual_PMHS_mm_N.csv'" + out);
  CHECK(xy.exit_code == 2);
  CHECK_THAT(xy.output, Contains("averages at equal times, but the specimens are x-y curves"));
  const CommandRun method = RunBiofid("corridor build --method median " + Q(dir / "a.csv") + out);
  CHECK(method.exit_code == 2);
  CHECK(!fs::exists(dir / "out.csv"));
}

}  // namespace
}  // namespace biofid::corridors
