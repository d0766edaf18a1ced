// `biofid report` end to end, as the nightly runs it: parse results.json, load the trends of
// the last 30 runs from the history, write index.html, report.md with its plots, junit.xml.
// Counters: html_MB (size of index.html), tests. The shipped catalog is run once in set-up
// (its report is what the nightly writes today); the synthetic catalogs (sample_run.h, 300 ms
// channels at 10 kHz) stand in for the catalog as it grows.
#include <algorithm>
#include <filesystem>

#include <benchmark/benchmark.h>

#include "core/atomic_file.h"
#include "core/source_tree.h"
#include "reports/history.h"
#include "reports/junit_xml.h"
#include "reports/markdown_report.h"
#include "reports/report_files.h"
#include "reports/results_json.h"
#include "tests/reports/sample_run.h"
#include "validation/loader/catalog.h"
#include "validation/runner/runner.h"

namespace biofid::reports {
namespace {

namespace fs = std::filesystem;

RunResult ShippedCatalog() {
  const auto catalog =
      validation::LoadCatalog({.catalog_dir = ResolveDataPath("validation/catalog").string(),
                               .models_dir = ResolveDataPath("solver/models").string()});
  validation::RunOptions options;
  return MakeRunResult(validation::Runner(catalog).Run(options), catalog, "validation/catalog", "");
}

// results.json and a history of 30 earlier runs of every test, in a folder of their own.
fs::path Prepare(const RunResult& run, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("biofid_bench_reports_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  WriteFileAtomically(dir / "results.json", ResultsToJson(run));
  History history(dir / "history.sqlite", History::kWrite);
  for (int i = 0; i < 30; ++i) {
    RunResult past = run;
    past.run_id = fmt::format("past-{}", i);
    for (auto& t : past.tests) {
      if (t.score) t.score = std::clamp(*t.score - 0.003 * (30 - i), 0.0, 1.0);
    }
    history.RecordRun(past);
  }
  return dir;
}

void Report(benchmark::State& state, const RunResult& source, const std::string& name) {
  const fs::path dir = Prepare(source, name);
  size_t bytes = 0;
  for (auto _ : state) {
    const RunResult run = ReadResults(dir / "results.json");
    const Trends trends = History(dir / "history.sqlite", History::kRead).LoadTrends(30, "");
    const ReportFiles files =
        WriteReport(run, dir / "report", {.trends = &trends, .history_file = "history.sqlite"});
    bytes = files.html_bytes;
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["html_MB"] = static_cast<double>(bytes) / 1e6;
  state.counters["tests"] = static_cast<double>(source.tests.size());
}

void BM_ReportShippedCatalog(benchmark::State& state) {
  static const RunResult run = ShippedCatalog();
  Report(state, run, "shipped");
}

void BM_ReportSynthetic(benchmark::State& state) {
  const RunResult run =
      testing::MakeSampleRun({.copies = static_cast<int>(state.range(0)) / 6, .samples = 3001});
  Report(state, run, fmt::format("synthetic{}", state.range(0)));
}

// The HTML alone, in memory: what decimation and string building cost.
void BM_RenderHtml(benchmark::State& state) {
  const RunResult run =
      testing::MakeSampleRun({.copies = static_cast<int>(state.range(0)) / 6, .samples = 3001});
  size_t bytes = 0;
  for (auto _ : state) {
    bytes = RenderHtmlReport(run).size();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["html_MB"] = static_cast<double>(bytes) / 1e6;
}

// The parts of BM_ReportSynthetic, to see where the time goes.
void BM_Part(benchmark::State& state) {
  const RunResult source = testing::MakeSampleRun({.copies = 60, .samples = 3001});
  const fs::path dir = Prepare(source, "parts");
  const RunResult run = ReadResults(dir / "results.json");
  const Trends trends = History(dir / "history.sqlite", History::kRead).LoadTrends(30, "");
  const ReportOptions options{.trends = &trends, .history_file = "history.sqlite"};
  const std::string text = ReadFile(dir / "results.json");
  for (auto _ : state) {
    switch (state.range(0)) {
      case 0:
        benchmark::DoNotOptimize(ReadResults(dir / "results.json"));
        break;
      case 1:
        benchmark::DoNotOptimize(
            History(dir / "history.sqlite", History::kRead).LoadTrends(30, ""));
        break;
      case 2:
        benchmark::DoNotOptimize(RenderHtmlReport(run, options));
        break;
      case 3:
        benchmark::DoNotOptimize(RenderMarkdownReport(run, options));
        break;
      case 4:
        benchmark::DoNotOptimize(RenderJUnitXml(run));
        break;
      case 6:
        benchmark::DoNotOptimize(ReadFile(dir / "results.json"));
        break;
      case 7:
        benchmark::DoNotOptimize(ParseResults(text, "results.json"));
        break;
      default:
        benchmark::DoNotOptimize(WriteReport(run, dir / "report", options));
        break;
    }
  }
  state.SetLabel(
      std::vector<std::string>{"read results.json",
                               "load trends",
                               "render HTML",
                               "render Markdown + SVGs",
                               "render JUnit",
                               "write all files",
                               "read the file",
                               "parse results (in memory)"}[static_cast<size_t>(state.range(0))]);
}
BENCHMARK(BM_Part)->DenseRange(0, 7)->Unit(benchmark::kMillisecond);

BENCHMARK(BM_ReportShippedCatalog)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReportSynthetic)->Arg(120)->Arg(360)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderHtml)->Arg(360)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace biofid::reports

BENCHMARK_MAIN();
