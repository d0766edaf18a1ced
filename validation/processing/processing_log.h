// ProcessingLog: the record of every step applied to a signal before it is rated.
//
// Each processing function (CFC filter, resampling, evaluation interval, alignment) appends one
// ProcessingStep saying what it did, with its exact parameters, so that a result file states
// exactly how the rated signal came about and a reviewer can reproduce it:
//
//   ProcessingLog log;
//   Signal f = ApplyCfc(raw, {.cfc = 600}, &log);
//   Signal g = Resample(f, {.dt = 1e-4}, &log);
//   std::string text = FormatProcessingLog(log);  // "cfc_filter: ...\nresample: ..."
//
// `parameters` is canonical "key=value" text (one per line, fixed order, shortest round-trip
// number format), so it can be hashed together with the rating parameters.
#pragma once

#include <string>
#include <vector>

namespace biofid::validation {

struct ProcessingStep {
  std::string name;  // "cfc_filter", "resample", "interval", "align"
  std::string
      description;  // one human sentence, e.g. "SAE J211/1 CFC 600 (...), odd reflection ..."
  std::string parameters;  // canonical "key=value" lines
};

using ProcessingLog = std::vector<ProcessingStep>;

// Appends a step when `log` is not null.
void AppendStep(ProcessingLog* log, ProcessingStep step);

// All steps as text: "name: description\n  key=value\n..." in order.
std::string FormatProcessingLog(const ProcessingLog& log);

}  // namespace biofid::validation
