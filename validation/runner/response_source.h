// ResponseSource: where a run's responses come from. The runner rates every source alike —
// the same processing, ratings, injury criteria, results file, history and gate — so a user's
// FE model is scored exactly as biofid's own:
//
//   BuiltInSolver          biofid's solver on the body model's parts (built_in_solver.h)
//   a response set         another model's outputs in the field's formats (issue: rate any model)
//   an external run        an FE solver run through a deck template (issue: run any model)
//
//   BuiltInSolver solver(catalog, parameters);
//   RunOutcome out = Runner(catalog).Run(options, solver);
#pragma once

#include <string>
#include <vector>

#include "core/signal.h"
#include "validation/loader/catalog.h"

namespace biofid::validation {

// Which model produced the responses, as results.json and the history record it.
struct ModelIdentity {
  std::string name;         // e.g. "biofid am50", "SAFER HBM"
  std::string version;      // e.g. "0.1.0", "11.0"
  std::string description;  // one line
  std::string source;       // "built-in", "responses", "external"
};

// A test's raw responses (SI, one Signal per channel of the test, named as the test names
// them), or why there are none.
struct Responses {
  enum class Status { kOk, kNotRun, kErrored };
  Status status = Status::kOk;
  std::string reason;  // kNotRun, kErrored: why
  // One per channel of the test; a channel that no corridor, rating or injury criterion uses
  // may be left empty (no samples): the runner then leaves it out of the results.
  std::vector<Signal> channels;
  long samples = 0;  // samples the source produced (simulation output, file records)
  std::vector<std::string> warnings;  // what the user must see (a reader's note), kept in results
};

class ResponseSource {
 public:
  virtual ~ResponseSource() = default;
  virtual const ModelIdentity& model() const = 0;
  // Called once with the selected tests before any Get() (a source that runs external jobs
  // submits them here). Default: nothing to prepare.
  virtual void Prepare(const std::vector<const LoadedTestCase*>& tests) const;
  // The responses of one test. Thread-safe; a test the source does not cover is kNotRun, one
  // whose responses cannot be had (a failed simulation, an unreadable file) kErrored.
  virtual Responses Get(const LoadedTestCase& test) const = 0;
};

}  // namespace biofid::validation
