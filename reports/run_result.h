// RunResult: one `biofid run` as data — what was run, with which code and parameters, and every
// test case's result. It is what results.json holds (reports/results_json.h); the report, the
// JUnit file, the history and the gate are all made from it, never from a re-run.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "validation/loader/catalog.h"
#include "validation/runner/case_result.h"
#include "validation/runner/runner.h"

namespace biofid::reports {

// 2: the model that produced the responses (`model`), the response set (`responses`), the
// status not_run, per test `warnings`. Version 1 files still read (docs/results-format.md).
inline constexpr int kResultsSchemaVersion = 2;
inline constexpr int kOldestResultsSchemaVersion = 1;

struct ParameterValue {
  std::string path;
  double value = 0;  // SI
  std::string unit;  // SI unit
};

struct RunResult {
  int schema_version = kResultsSchemaVersion;
  // unique per run (MakeRunId); empty in files written before it existed. The history and the
  // report's trends match runs by it.
  std::string run_id;
  // which model produced the responses; a version 1 file was written by biofid's own solver
  validation::ModelIdentity model;
  std::string responses;  // the response set folder (`biofid rate`); empty for the built-in
  std::string biofid_version;
  std::string commit;
  std::string created;        // ISO 8601 UTC
  std::string catalog;        // catalog folder
  std::string parameter_set;  // name, or "defaults"
  std::string parameter_set_file;
  std::string parameter_hash;
  std::map<std::string, std::vector<ParameterValue>> parameters;  // per body model
  double wall_time = 0;                                           // s
  std::vector<validation::CaseResult> tests;
};

struct StatusCounts {
  int passed = 0, failed = 0, not_rated = 0, errored = 0, not_run = 0;
  int total() const { return passed + failed + not_rated + errored + not_run; }
};
StatusCounts CountStatuses(const std::vector<validation::CaseResult>& tests);

// The record of a finished run: the outcome plus what identifies the code and the inputs.
RunResult MakeRunResult(validation::RunOutcome outcome,
                        const validation::Catalog& catalog,
                        const std::string& catalog_dir,
                        const std::string& parameter_set_file);

// What identifies a run before it has run (the history records it first): everything of
// MakeRunResult but the outcome. The parameter hash follows with the outcome.
RunResult MakeRunHeader(const std::string& run_id,
                        const std::string& catalog_dir,
                        const std::string& parameter_set,
                        const std::string& parameter_set_file);

// The current time as ISO 8601 UTC, e.g. "2026-12-13T05:19:43Z".
std::string NowUtc();

// A fresh random run id: 32 hex digits.
std::string MakeRunId();

// Mean score of the tests that have one, or nothing when none has: the overall biofidelity
// score of a run (or of any subset of its tests).
std::optional<double> MeanScore(const std::vector<const validation::CaseResult*>& tests);
std::optional<double> OverallScore(const RunResult& run);

// Hash of every rating's settings of one test (method, corridor, weight, and the canonical
// parameters of the rating, or its options where it could not rate): two scores are comparable
// when these agree. RatingHash(run) combines those of all tests.
std::string RatingHash(const validation::CaseResult& test);
std::string RatingHash(const RunResult& run);

}  // namespace biofid::reports
