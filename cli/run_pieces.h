// What `biofid run` and `biofid rate` share — one runner, two sources of responses: the
// options of the run's selection, outputs and progress, the session around the runner (outputs
// checked first, progress, the history as tests finish, results.json at the end) and the
// summary line. The commands differ only in where the responses come from.
//
//   RunPieces pieces;  AddRunPieces(sub, &pieces);
//   ... on the command: validation::RunOptions options = pieces.Options();
//   return RunAndRecord(runner, source, options, pieces, header, where.catalog_dir.string(),
//                       [](reports::RunResult*) {});
#pragma once

#include <functional>
#include <string>

#include "reports/run_result.h"
#include "validation/runner/runner.h"

namespace CLI {
class App;
}  // namespace CLI

namespace biofid::cli {

struct RunPieces {
  std::string only;
  std::string out;
  std::string history;
  std::string progress = "auto";
  int threads = 0;
  bool quiet = false;

  validation::RunOptions Options() const;
};

// --only, --threads, --history, --progress, --quiet, --out (required).
void AddRunPieces(CLI::App* sub, RunPieces* pieces);

// InputError when --only matches no test of the catalog.
void CheckSelection(const validation::Catalog& catalog, const std::string& only);

// Runs `source` through `runner` inside a run session: `header` (MakeRunHeader, with the
// model) is what the history records first; `amend` completes the run's record before it is
// written (the response set's hash, ...). Prints the summary line; returns the exit code
// (0, or 1 when a test errored). `after` runs once results.json is written (an export).
int RunAndRecord(const validation::Runner& runner,
                 const validation::ResponseSource& source,
                 validation::RunOptions options,
                 const RunPieces& pieces,
                 reports::RunResult header,
                 const validation::Catalog& catalog,
                 const std::function<void(reports::RunResult*)>& amend,
                 const std::function<void()>& after = {});

}  // namespace biofid::cli
