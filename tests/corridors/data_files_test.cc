// The published data under corridors/data: every file is the verbatim copy its folder's
// SHA256SUMS lists, has a provenance sidecar, loads, and every curve it declares reads; spot
// checks against the values the reference READMEs tabulate (peaks computed there from the same
// files) pin the units and the curve assignment.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include <catch2/catch.hpp>

#include "core/atomic_file.h"
#include "core/interpolate.h"
#include "corridors/construction/build_corridor.h"
#include "corridors/construction/mean_sd.h"
#include "corridors/data_file.h"
#include "tests/corridors/sha256.h"

namespace biofid::corridors {
namespace {

namespace fs = std::filesystem;
const fs::path kData = BIOFID_CORRIDOR_DATA_DIR;

// The READMEs print peaks to 3 significant digits (kN to 0.01, mm and ms to 0.1).
constexpr double kPrinted = 0.5;  // half a unit of the last printed digit, in those units

bool IsDataFile(const fs::path& p) {
  const auto ext = p.extension();
  const std::string name = p.filename().string();
  return (ext == ".csv" || ext == ".txt" || ext == ".dat") &&
         name.find("Citation") == std::string::npos;
}

std::vector<fs::path> DataFiles() {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(kData)) {
    if (e.is_regular_file() && IsDataFile(e.path())) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

Curve Read(const std::string& file, const std::string& curve) {
  return LoadDataFile(kData / file).ReadCurveAsStored(curve);
}

struct PeakAt {
  double value, at;
};
PeakAt MaxY(const Curve& c) {
  const auto it = std::max_element(c.y.begin(), c.y.end());
  return {*it, c.x[static_cast<size_t>(it - c.y.begin())]};
}

TEST_CASE("every data file is the verbatim copy its folder's SHA256SUMS lists") {
  size_t checked = 0;
  for (const auto& folder : fs::directory_iterator(kData)) {
    if (!folder.is_directory()) continue;
    const fs::path sums = folder.path() / "SHA256SUMS";
    INFO(folder.path().string());
    REQUIRE(fs::exists(sums));
    std::ifstream in(sums);
    std::string line;
    std::map<std::string, std::string> listed;
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      listed[line.substr(66)] = line.substr(0, 64);
    }
    for (const auto& [file, sum] : listed) {
      INFO(file);
      CHECK(testing::Sha256Hex(ReadFile(folder.path() / file)) == sum);
      ++checked;
    }
    // and every data file of the folder is listed (corridors built by biofid are not copies)
    for (const auto& e : fs::recursive_directory_iterator(folder.path())) {
      if (!e.is_regular_file() || !IsDataFile(e.path())) continue;
      if (LoadDataFile(e.path()).provenance.construction) continue;
      const std::string rel = fs::relative(e.path(), folder.path()).string();
      INFO(rel);
      CHECK(listed.count(rel) == 1);
    }
  }
  CHECK(checked >= 39);
}

TEST_CASE("every data file has provenance, loads, and every curve it declares reads") {
  const auto files = DataFiles();
  CHECK(files.size() >=
        33);  // 4 Kroell/Lobdell/Lebarbé, 3 Kent, 4 long bone, 10 Viano, 11 NBDL, 1 Shaw
  size_t curves = 0;
  for (const auto& file : files) {
    INFO(file.string());
    REQUIRE(fs::exists(ProvenancePath(file)));
    const DataFile data = LoadDataFile(file);
    CHECK(!data.provenance.original.empty());
    CHECK(!data.provenance.licence.empty());
    // where the numbers come from, by the loader's (and lint's) own rule: a copy of the team's
    // reference folder is one valid source among repositories, supplements and digitisations
    CHECK(CheckSource(data.provenance).empty());
    if (!data.provenance.copied_from.empty()) {
      CHECK(fs::path(data.provenance.copied_from).filename() == file.filename());
    }
    const auto names = data.CurveNames();
    CHECK(!names.empty());
    for (const auto& name : names) {
      INFO(name);
      const DataFile::Units u = data.UnitsOf(name);
      const Curve c = data.ReadCurveAsStored(name);
      CHECK(c.size() >= 2);
      for (size_t i = 0; i < c.size(); ++i)
        REQUIRE((std::isfinite(c.x[i]) && std::isfinite(c.y[i])));
      CHECK(c.x_dimension == ParseUnit(u.x).unit->dimension);
      // every curve of time is a time history except the force-time polygons, stored closed
      const bool polygon = name.find("polygon") != std::string::npos || name == "corr";
      if (c.x_dimension == Dimension::Time() && !polygon) {
        CHECK_NOTHROW(data.ReadCurve(name, c.x_dimension, c.y_dimension));
      }
      if (polygon)
        CHECK_THROWS_WITH(data.ReadCurve(name, c.x_dimension, c.y_dimension),
                          Catch::Matchers::Contains("time does not increase"));
      ++curves;
    }
  }
  CHECK(curves > 400);
}

TEST_CASE("Kent 2004 table-top: 15, 15 and 13 PMHS in mm and N") {
  const auto hub =
      LoadDataFile(kData / "thorax_tabletop_kent2004/kent2004_Hub_individual_PMHS_mm_N.csv");
  const auto belt =
      LoadDataFile(kData / "thorax_tabletop_kent2004/kent2004_Belt_individual_PMHS_mm_N.csv");
  const auto xbelt =
      LoadDataFile(kData / "thorax_tabletop_kent2004/kent2004_Xbelt_individual_PMHS_mm_N.csv");
  CHECK(hub.CurveNames().size() == 15);
  CHECK(belt.CurveNames().size() == 15);
  CHECK(xbelt.CurveNames().size() == 13);
  const auto xnames = xbelt.CurveNames();
  CHECK(std::count(xnames.begin(), xnames.end(), "Cad145") == 0);
  CHECK(std::count(xnames.begin(), xnames.end(), "Cad147") == 0);
  CHECK(std::count(xnames.begin(), xnames.end(), "Cad157") == 1);
  // README: hub, PMHS 157 F: 51.0 mm / 1428 N; double diagonal belt, 170 M: 35.6 mm / 3180 N. The
  // README heads the columns "max deflection; force at that point", but its forces are the
  // largest forces (157: 1427.97 N at 50.84 mm; at the largest deflection, 50.99 mm, 1422.88 N)
  for (const auto& [data, id, defl_mm, force_n] :
       {std::tuple{&hub, "Cad157", 51.0, 1428.0}, std::tuple{&xbelt, "Cad170", 35.6, 3180.0}}) {
    INFO(id);
    const Curve c = data->ReadCurve(id, Dimension::Length(), Dimension::Force());
    CHECK(*std::max_element(c.x.begin(), c.x.end()) * 1e3 == Approx(defl_mm).margin(0.05));
    CHECK(*std::max_element(c.y.begin(), c.y.end()) == Approx(force_n).margin(kPrinted));
  }
}

TEST_CASE("Viano 1989: run curves in ms and kN, corridors split into upper and lower boundaries") {
  // README peak table: TX_4.4 run 17 2.81 kN @ 24.1 ms; PL_9.8 run 27 12.73 kN @ 7.3 ms
  const PeakAt r17 = MaxY(Read("lateral_hub_viano1989/TX_4.4.csv", "17"));
  CHECK(r17.value / 1e3 == Approx(2.81).margin(0.005));
  CHECK(r17.at * 1e3 == Approx(24.1).margin(0.05));
  const PeakAt r27 = MaxY(Read("lateral_hub_viano1989/PL_9.8.csv", "27"));
  CHECK(r27.value / 1e3 == Approx(12.73).margin(0.005));
  CHECK(r27.at * 1e3 == Approx(7.3).margin(0.05));
  size_t runs = 0;
  for (const char* f :
       {"TX_4.4", "TX_6.5", "TX_9.5", "AB_4.8", "AB_6.8", "AB_9.4", "PL_5.2", "PL_9.8"}) {
    for (const auto& name :
         LoadDataFile(kData / "lateral_hub_viano1989" / (std::string(f) + ".csv")).CurveNames()) {
      runs += name.find_first_not_of("0123456789") == std::string::npos;
    }
  }
  CHECK(runs == 32);

  SECTION("the PL_5.2 corr polygon: its two branches, as the README lists the vertices") {
    const Curve up = Read("lateral_hub_viano1989/PL_5.2.csv", "corr_upper");
    const Curve lo = Read("lateral_hub_viano1989/PL_5.2.csv", "corr_lower");
    CHECK_THAT(up.x, Catch::Matchers::Approx(std::vector<double>{0, 9e-3, 11e-3, 20e-3, 30e-3}));
    CHECK_THAT(up.y, Catch::Matchers::Approx(std::vector<double>{0, 8e3, 8e3, 3e3, 1.5e3}));
    CHECK_THAT(
        lo.x,
        Catch::Matchers::Approx(std::vector<double>{0, 2.5e-3, 9e-3, 11e-3, 16e-3, 25e-3, 30e-3}));
    CHECK_THAT(lo.y, Catch::Matchers::Approx(std::vector<double>{0, 0, 5e3, 5e3, 2e3, 0, 1.5e3}));
  }

  SECTION("thorax and abdomen corridors: upper above lower, deflection read in cm") {
    for (const char* file : {"Thorax.csv", "abdomen.csv"}) {
      const auto data = LoadDataFile(kData / "lateral_hub_viano1989" / file);
      CHECK(data.CurveNames().size() == 15);
      for (const char* speed : {"LS", "MS", "HS"}) {
        INFO(file << " " << speed);
        for (const char* kind : {"force_deflection", "force_time"}) {
          const Curve up = data.ReadCurveAsStored(std::string(speed) + "_" + kind + "_upper");
          const Curve lo = data.ReadCurveAsStored(std::string(speed) + "_" + kind + "_lower");
          CHECK(up.x.front() == 0);
          CHECK(lo.x.front() == 0);
          // upper at least lower wherever both are defined (sampled on the lower's points)
          const auto u = InterpolateLinear(up.x, up.y, lo.x);
          for (size_t i = 0; i < lo.size(); ++i) {
            if (lo.x[i] <= up.x.back()) CHECK(u[i] >= lo.y[i]);
          }
        }
      }
      // the first force-deflection vertex after the origin, README table (cm, kN)
      const Curve ls = data.ReadCurveAsStored("LS_force_deflection_upper");
      if (std::string(file) == "Thorax.csv") {
        CHECK_THAT(ls.x, Catch::Matchers::Approx(std::vector<double>{0, 0.05, 0.10}));
        CHECK_THAT(ls.y, Catch::Matchers::Approx(std::vector<double>{0, 3.2e3, 3.2e3}));
      }
    }
  }
}

TEST_CASE("Ivarsson 2009 and Harden: peaks as the README tabulates them") {
  const auto force =
      LoadDataFile(kData / "long_bone_bending/ivarsson2009_femur_shaft_impactor_force.csv");
  CHECK(force.CurveNames().size() == 39);
  const PeakAt t134 = MaxY(force.ReadCurve("1_34", Dimension::Time(), Dimension::Force()));
  CHECK(t134.value / 1e3 == Approx(5.92).margin(0.005));
  CHECK(t134.at * 1e3 == Approx(28.8).margin(0.05));
  const PeakAt d134 =
      MaxY(Read("long_bone_bending/ivarsson2009_femur_shaft_impactor_displacement.csv", "1_34"));
  CHECK(d134.value * 1e3 == Approx(35.7).margin(0.05));
  const PeakAt a101 =
      MaxY(Read("long_bone_bending/ivarsson2009_femur_shaft_axial_force.csv", "1_01"));
  CHECK(a101.value / 1e3 == Approx(14.91).margin(0.005));
  const auto harden =
      LoadDataFile(kData / "long_bone_bending/harden2021_tibia_shaft_lateral_force_time_ms_kN.csv");
  CHECK(harden.CurveNames().size() == 10);
  const PeakAt tib1 = MaxY(harden.ReadCurve("Tib-001", Dimension::Time(), Dimension::Force()));
  CHECK(tib1.value / 1e3 == Approx(12.8).margin(0.05));
  CHECK(tib1.at * 1e3 == Approx(1.12).margin(0.005));
}

// The seven NBDL 15 g volunteers and the data file of one of their channels.
constexpr const char* kNbdlVolunteers[] = {
    "PID1635", "PID1636", "PID1637", "PID1638", "PID1639", "PID1641", "PID1644"};

DataFile NbdlChannel(const std::string& channel) {
  return LoadDataFile(kData / "sled_volunteer_pmhs/nbdl_15g_frontal" / (channel + ".csv"));
}

TEST_CASE("NBDL 15 g: biofid's pointwise mean -+ 1 sample SD reproduces the published statistics") {
  const char* channels[] = {"Head_XDisp",
                            "Head_ZDisp",
                            "Head_YrotDisp",
                            "Head_XAccel",
                            "Head_ZAccel",
                            "Head_YrotAccel",
                            "T1_XDisp",
                            "T1_ZDisp",
                            "T1_YrotDisp",
                            "T1_XAccel",
                            "T1_ZAccel"};
  for (const char* ch : channels) {
    INFO(ch);
    const auto data = NbdlChannel(ch);
    std::vector<Curve> set;
    for (const char* v : kNbdlVolunteers) set.push_back(data.ReadCurveAsStored(v));
    const Curve mean = data.ReadCurveAsStored("pointwise_mean");
    const Curve upper = data.ReadCurveAsStored("mean_plus_1sd");
    const Curve lower = data.ReadCurveAsStored("mean_minus_1sd");
    REQUIRE(mean.size() == 599);
    const MeanSdBand sample =
        ComputeMeanSd(set, {.points = mean.size(), .sd = SdConvention::kSample});
    const MeanSdBand population =
        ComputeMeanSd(set, {.points = mean.size(), .sd = SdConvention::kPopulation});
    // the files print 12 significant digits: compare to 1e-9 of the channel's range
    double range = 0;
    for (double y : upper.y) range = std::max(range, std::abs(y));
    double worst = 0, worst_population = 0;
    for (size_t k = 0; k < mean.size(); ++k) {
      REQUIRE(sample.time[k] == Approx(mean.x[k]).margin(1e-12));
      worst = std::max({worst,
                        std::abs(sample.mean[k] - mean.y[k]),
                        std::abs(sample.upper[k] - upper.y[k]),
                        std::abs(sample.lower[k] - lower.y[k])});
      worst_population = std::max(worst_population, std::abs(population.upper[k] - upper.y[k]));
    }
    CHECK(worst <= 1e-9 * range);
    CHECK(worst_population > 1e-3 * range);  // the population SD does not match
  }
}

TEST_CASE("NBDL 15 g: an ARCGen time band of every channel is finite to its last section") {
  // the grid of vertical sections ends on the region's last time; computed as t0 + (t1 - t0)
  // it missed it by an ulp for the head's x displacement, and the band ended in NaN
  const char* channels[] = {"Head_XDisp", "Head_ZDisp", "Head_YrotDisp", "T1_XDisp"};
  for (const char* ch : channels) {
    INFO(ch);
    const auto data = NbdlChannel(ch);
    SpecimenSet set{.curves = {}, .time_history = true};
    for (const char* v : kNbdlVolunteers) set.curves.push_back(data.ReadCurveAsStored(v));
    const ConstructedBand built = BuildCorridor(set, {.method = "arcgen"});
    const auto& band = std::get<TimeBand>(built.band);
    for (const Curve* c : {&band.lower, &band.upper}) {
      REQUIRE(c->size() == 250);
      for (size_t k = 0; k < c->size(); ++k) {
        INFO(c->name << " point " << k);
        REQUIRE(std::isfinite(c->x[k]));
        REQUIRE(std::isfinite(c->y[k]));
      }
    }
  }
}

TEST_CASE("Shaw 2009 kinematics: lower, mean and upper of 8 regions in 3 axes, 0 to 200 ms") {
  const auto data =
      LoadDataFile(kData / "sled_volunteer_pmhs/shaw2009_gs1_pmhs_frontal_sled/kinematics.csv");
  const auto names = data.CurveNames();
  REQUIRE(names.size() == 72);
  const Curve hx = data.ReadCurve("hXm", Dimension::Time(), Dimension::Length());
  CHECK(hx.x.front() == 0);
  CHECK(hx.x.back() == Approx(0.2));
  // lower <= mean <= upper at every sample but four near the end, as published (sidecar notes)
  std::vector<std::string> out_of_order;
  for (size_t i = 0; i + 2 < names.size(); i += 3) {
    const Curve lo = data.ReadCurveAsStored(names[i]), mid = data.ReadCurveAsStored(names[i + 1]),
                up = data.ReadCurveAsStored(names[i + 2]);
    for (size_t k = 0; k < mid.size(); ++k) {
      if (!(lo.y[k] <= mid.y[k] && mid.y[k] <= up.y[k])) {
        out_of_order.push_back(names[i + 1] + "@" +
                               std::to_string(static_cast<int>(std::lround(mid.x[k] * 1e3))));
      }
    }
  }
  CHECK(out_of_order == std::vector<std::string>{"hXm@199", "l2Xm@189", "t1Ym@200", "t8Xm@200"});
}

}  // namespace
}  // namespace biofid::corridors
