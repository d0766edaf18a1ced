// WriteDataFile is the inverse of LoadDataFile: what it writes reads back as the same curves and
// the same provenance, and what would not read back is refused with nothing written.
#include "corridors/data_file_writer.h"

#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "core/atomic_file.h"
#include "core/diagnostics.h"
#include "corridors/data_file.h"
#include "tests/test_dir.h"

namespace biofid::corridors {
namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

// 17 significant digits and one multiplication each way: the values come back within a few ulp
constexpr double kRoundTrip = 1e-15;

fs::path FreshDir(const std::string& name) {
  const auto dir = biofid::testing::FreshTestPath("biofid_data_file_writer_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Curve Make(const std::string& name, std::vector<double> x, std::vector<double> y) {
  return Curve{.name = name,
               .x_dimension = Dimension::Length(),
               .y_dimension = Dimension::Force(),
               .x = std::move(x),
               .y = std::move(y)};
}

// Every field of the sidecar set, with text YAML must quote.
Provenance FullProvenance() {
  Provenance p;
  p.original = "Kroell C.K. et al. (1971): Impact tolerance and response of the human thorax";
  p.doi = "10.4271/710851";
  p.url = "https://example.org/paper?a=1&b=2";
  p.source = {.by = "the test",
              .repository = "owner/name",
              .commit = "0123456789abcdef0123456789abcdef01234567",
              .path = "data/x.csv",
              .page = "Fig. 4: 'loops'"};
  p.licence = "CC BY 4.0 # not a comment";
  p.copied_from = "not a copy: written by the test";
  p.notes = "two lines:\nkey: value, and a - dash";
  p.format.x_unit = "mm";
  p.format.y_unit = "kN";
  ConstructionOptions o{.method = "meansd", .k_sd = 1.5, .points = 40, .sd = "population"};
  o.step = 5e-4;
  p.construction = ConstructionProvenance{
      .options = o, .inputs = {"a.csv:S1", "b.csv:S2"}, .description = "mean -+ 1.5 SD"};
  return p;
}

void CheckSameCurve(const Curve& a, const Curve& b) {
  INFO(a.name);
  REQUIRE(a.size() == b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    CHECK(b.x[i] == Approx(a.x[i]).epsilon(kRoundTrip).margin(1e-300));
    CHECK(b.y[i] == Approx(a.y[i]).epsilon(kRoundTrip).margin(1e-300));
  }
}

TEST_CASE("a written data file reads back: the same curves and the same provenance") {
  const fs::path dir = FreshDir("round_trip");
  // curves of different lengths (shorter ones end in empty cells), values that do not fit a
  // short decimal
  const std::vector<Curve> curves = {
      Make("lower", {0, 0.01, 0.02, 1.0 / 3}, {0, 1234.5678901234567, 2e3, M_PI * 1e3}),
      Make("upper", {0, 0.05}, {500, 1e-7}),
      Make("mean", {0, 0.01, 0.03}, {250, 1000.0 / 7, 3000})};
  const Provenance p = FullProvenance();
  const fs::path file = dir / "sub" / "corridor.csv";
  WriteDataFile(file, curves, p);

  const DataFile back = LoadDataFile(file);
  REQUIRE(back.CurveNames() == std::vector<std::string>{"lower", "upper", "mean"});
  for (const Curve& c : curves)
    CheckSameCurve(c, back.ReadCurve(c.name, Dimension::Length(), Dimension::Force()));
  CHECK(back.UnitsOf("mean").x == "mm");
  CHECK(back.UnitsOf("mean").y == "kN");

  const Provenance& q = back.provenance;
  CHECK(q.original == p.original);
  CHECK(q.doi == p.doi);
  CHECK(q.url == p.url);
  CHECK(q.source.by == p.source.by);
  CHECK(q.source.repository == p.source.repository);
  CHECK(q.source.commit == p.source.commit);
  CHECK(q.source.path == p.source.path);
  CHECK(q.source.page == p.source.page);
  CHECK(q.licence == p.licence);
  CHECK(q.copied_from == p.copied_from);
  CHECK(q.notes == p.notes);
  REQUIRE(q.construction.has_value());
  const ConstructionOptions& o = q.construction->options;
  const ConstructionOptions& po = p.construction->options;
  CHECK(o.method == po.method);
  CHECK(o.k_sd == po.k_sd);
  CHECK(o.points == po.points);
  CHECK(o.sd == po.sd);
  REQUIRE(o.step.has_value());
  CHECK(*o.step == *po.step);
  CHECK(o.grid == po.grid);
  CHECK(o.min_width == po.min_width);
  CHECK(o.normalize == po.normalize);
  CHECK(o.warp_points == po.warp_points);
  CHECK(o.warp_penalty == po.warp_penalty);
  CHECK(q.construction->inputs == p.construction->inputs);
  CHECK(q.construction->description == p.construction->description);
  // the writer's layout, and nothing left under temporary names
  CHECK(q.format.layout == "pairs");
  CHECK(q.format.header_rows == 2);
  size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir / "sub")) ++entries;
  CHECK(entries == 2);
}

TEST_CASE("a provenance without what the loader needs is refused, nothing is written") {
  const fs::path dir = FreshDir("refused");
  Provenance p = FullProvenance();
  p.original.clear();
  const fs::path file = dir / "corridor.csv";
  CHECK_THROWS_WITH(WriteDataFile(file, {Make("mean", {0, 1}, {0, 1})}, p),
                    Contains("corridor.csv.provenance.yaml") && Contains("original"));
  CHECK(fs::is_empty(dir));
}

TEST_CASE("curve names, lengths, dimensions and units that cannot be written are refused") {
  const fs::path dir = FreshDir("bad_curves");
  const Provenance p = FullProvenance();
  const fs::path file = dir / "c.csv";
  CHECK_THROWS_WITH(WriteDataFile(file, {Make("a,b", {0, 1}, {0, 1})}, p), Contains("a,b"));
  CHECK_THROWS_WITH(WriteDataFile(file, {Make("a", {0, 1}, {0})}, p), Contains("differ in length"));
  Curve time = Make("t", {0, 1}, {0, 1});
  time.x_dimension = Dimension::Time();
  CHECK_THROWS_WITH(WriteDataFile(file, {Make("a", {0, 1}, {0, 1}), time}, p),
                    Contains("same dimensions"));
  Provenance seconds = p;
  seconds.format.x_unit = "s";
  CHECK_THROWS_WITH(WriteDataFile(file, {Make("a", {0, 1}, {0, 1})}, seconds),
                    Contains("format.x_unit"));
  CHECK_THROWS_AS(WriteDataFile(file, {}, p), InputError);
  CHECK(fs::is_empty(dir));
  // an existing file is replaced only by a good one
  WriteDataFile(file, {Make("a", {0, 1}, {0, 1})}, p);
  const std::string before = ReadFile(file);
  CHECK_THROWS(WriteDataFile(file, {Make("a;b", {0, 2}, {0, 2})}, p));
  CHECK(ReadFile(file) == before);
}

}  // namespace
}  // namespace biofid::corridors
