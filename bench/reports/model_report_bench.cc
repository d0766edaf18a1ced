// `biofid report` with several models side by side (issue 14 target: 5 models x 50 tests in
// under 1 s, index.html under 10 MB): five synthetic runs of the same 54 tests (at least 50)
// (sample_run.h: 300 ms channels at 10 kHz), each from another model with its own scores and
// curves, read from results files and written as one comparison report (HTML, Markdown with its
// plots, JUnit). Counters: html_MB (index.html), plots_MB (the Markdown's SVGs), tests, models.
#include <filesystem>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "core/atomic_file.h"
#include "reports/model_comparison.h"
#include "reports/report_files.h"
#include "reports/results_json.h"
#include "tests/reports/sample_run.h"

namespace biofid::reports {
namespace {

namespace fs = std::filesystem;

// `models` results files of the same tests, in a folder of their own.
std::vector<fs::path> Prepare(int models, int tests) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("biofid_bench_models_{}", models);
  fs::remove_all(dir);
  std::vector<fs::path> files;
  for (int m = 0; m < models; ++m) {
    // at least `tests` tests: the six kinds of sample_run.h, each as often as needed
    RunResult run = testing::MakeSampleRun({.copies = (tests + 5) / 6, .samples = 3001});
    run.model = {.name = fmt::format("model {}", m),
                 .version = fmt::format("{}.0", m + 1),
                 .description = "synthetic",
                 .source = "responses"};
    run.run_id = fmt::format("run-{}", m);
    const double f = 1.0 + 0.05 * m;  // another model: other curves, other scores
    for (auto& t : run.tests) {
      if (t.score) t.score = *t.score / f;
      for (auto& c : t.channels) {
        for (double& v : c.response.value) v *= f;
      }
    }
    files.push_back(dir / fmt::format("model{}.json", m));
    WriteFileAtomically(files.back(), ResultsToJson(run));
  }
  return files;
}

void BM_ReportModels(benchmark::State& state) {
  const int models = static_cast<int>(state.range(0));
  const std::vector<fs::path> files = Prepare(models, 50);
  const fs::path out = files.front().parent_path() / "report";
  ReportFiles written;
  size_t tests = 0;
  for (auto _ : state) {
    std::vector<ComparedRun> runs;
    for (const auto& f : files) runs.push_back({.run = ReadResults(f), .origin = f.string()});
    tests = runs.front().run.tests.size();
    written = WriteComparisonReport(runs, out);
    benchmark::DoNotOptimize(written);
  }
  double plots = 0;
  for (const auto& f : fs::directory_iterator(written.plots_dir)) {
    plots += static_cast<double>(f.file_size());
  }
  state.counters["html_MB"] = static_cast<double>(written.html_bytes) / 1e6;
  state.counters["plots_MB"] = plots / 1e6;
  state.counters["tests"] = static_cast<double>(tests);
  state.counters["models"] = models;
}
BENCHMARK(BM_ReportModels)->Arg(1)->Arg(5)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace biofid::reports

BENCHMARK_MAIN();
