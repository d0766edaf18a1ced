// The report folder: HTML, Markdown with its plot files, JUnit; rewritten cleanly.
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>

#include <catch2/catch.hpp>

#include "core/atomic_file.h"
#include "core/diagnostics.h"
#include "reports/markdown_report.h"
#include "reports/report_files.h"
#include "tests/reports/sample_run.h"
#include "tests/test_dir.h"

namespace biofid::reports {
namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

fs::path FreshDir(const std::string& name) {
  const fs::path dir = biofid::testing::FreshTestPath("biofid_report_files_" + name);
  fs::remove_all(dir);
  return dir;
}

TEST_CASE("the Markdown report has the overview, every test and links to plot files that exist") {
  const RunResult run = testing::MakeSampleRun();
  const fs::path dir = FreshDir("md");
  const ReportFiles files = WriteReport(run, dir);
  const std::string md = ReadFile(files.markdown);
  CHECK_THAT(md, Contains("## Overview"));
  CHECK_THAT(md, Contains("**Overall biofidelity score: 0.690 (fair)** over 4 rated of 6 tests."));
  CHECK_THAT(
      md,
      Contains(
          "| body region | subjects | excellent | good | fair | poor | not rated | errored |"));
  CHECK_THAT(md, Contains("| neck | volunteer | 1 | 0 | 0 | 0 | 0 | 0 | 0 | 1 | 0 | 0.970 |"));
  CHECK_THAT(
      md,
      Contains("- `sample_errored_000`: simulation failed at t = 42 ms in element `knee_shear`"));
  for (const auto& t : run.tests) CHECK_THAT(md, Contains("<a id=\"" + t.id + "\"></a>"));
  CHECK_THAT(md, Contains("[doi:10.4271/710851](https://doi.org/10.4271/710851)"));
  CHECK_THAT(
      md, Contains("| iso18571 | force | 1 | 0.860 | good | Z 0.9 (good); EP 0.95 (excellent);"));
  CHECK_THAT(
      md, Contains("| VCmax | 0.62 m/s | 1 m/s | 0.62 | 12.0 % AIS3+ thorax | Viano & Lau 1988 |"));
  CHECK_THAT(md, Contains("Sample test sample_time_band_000 &lt;with & markup&gt;"));

  size_t links = 0;
  for (size_t at = md.find("](plots/"); at != std::string::npos; at = md.find("](plots/", at + 1)) {
    const std::string name = md.substr(at + 8, md.find(')', at) - at - 8);
    INFO(name);
    CHECK(fs::exists(dir / "plots" / name));
    ++links;
  }
  CHECK(links == files.plots);
  CHECK(links == 7);  // 1 + 1 + 2 + 1 + 1 + 1, no trends without a history
  CHECK(ReadFile(dir / "plots" / "sample_peak_sweep_000-2.svg").rfind("<svg xmlns=", 0) == 0);
  CHECK(fs::exists(files.junit));
  CHECK(fs::exists(files.html));
}

TEST_CASE("writing the report again replaces the plots and leaves no temporary folders") {
  const fs::path dir = FreshDir("again");
  WriteReport(testing::MakeSampleRun({.copies = 2}), dir);
  CHECK(fs::exists(dir / "plots" / "sample_time_band_001-1.svg"));
  WriteReport(testing::MakeSampleRun({.copies = 1}), dir, {}, dir / "ci" / "junit.xml");
  CHECK_FALSE(fs::exists(dir / "plots" / "sample_time_band_001-1.svg"));  // stale plots gone
  CHECK(fs::exists(dir / "plots" / "sample_time_band_000-1.svg"));
  CHECK(fs::exists(dir / "ci" / "junit.xml"));
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    INFO(name);
    CHECK(name.find(".plots-") == std::string::npos);
    CHECK(name.find(".tmp") == std::string::npos);
  }
}

// Every file of a folder (relative path -> content).
std::map<std::string, std::string> Snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = ReadFile(e.path());
  }
  return files;
}

TEST_CASE("a report that fails half-way leaves the old report whole") {
  // issue 13.7: plots, report.md and junit.xml were replaced before index.html failed
  const fs::path dir = FreshDir("half");
  WriteReport(testing::MakeSampleRun({.copies = 1}), dir);
  const auto before = Snapshot(dir);
  const RunResult bigger = testing::MakeSampleRun({.copies = 3});
  // in a child, writes beyond 64 kB fail (as on a full disk): the plots fit, index.html does not
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{.rlim_cur = 64 * 1024, .rlim_max = RLIM_INFINITY};
    setrlimit(RLIMIT_FSIZE, &limit);
    try {
      WriteReport(bigger, dir);
    } catch (const InputError& e) {
      _exit(std::string(e.what()).find("File too large") != std::string::npos ? 0 : 2);
    } catch (...) {
      _exit(3);
    }
    _exit(1);
  }
  int status = 0;
  waitpid(child, &status, 0);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  CHECK(Snapshot(dir) == before);
  for (const auto& e : fs::directory_iterator(dir.parent_path())) {
    CHECK(e.path().filename().string().find(".biofid_report_files_half.staging") ==
          std::string::npos);
  }
}

TEST_CASE("a report folder that holds other files is refused, not replaced") {
  const fs::path dir = FreshDir("foreign");
  fs::create_directories(dir);
  std::ofstream(dir / "results.json") << "{}";
  CHECK_THROWS_WITH(WriteReport(testing::MakeSampleRun(), dir),
                    Contains("results.json") && Contains("not part of a report"));
  CHECK(ReadFile(dir / "results.json") == "{}");
  CHECK_FALSE(fs::exists(dir / "index.html"));
}

TEST_CASE("plot file names are safe for any test id") {
  CHECK(PlotFileStem("lebarbe2012_hub_4.3ms") == "lebarbe2012_hub_4.3ms");
  CHECK(PlotFileStem("a/b c:d") == "a_b_c_d");
}

}  // namespace
}  // namespace biofid::reports
