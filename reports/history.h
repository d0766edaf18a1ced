// The run history: every recorded `biofid run` — commit, parameter-set hash, rating-settings
// hash, every test's status, score, rating scores and timings — in one SQLite file, created on
// first use. The report's trends, `biofid history` and `biofid gate --history` read it.
//
// Writes are transactions, so the file is never half-written: a run is begun (one
// transaction), its finished tests are added as they come (one transaction per batch), and it
// is finished (one transaction) with its totals. A run that is killed keeps every test it had
// recorded and shows as "interrupted"; trends and baselines use finished runs only. A database
// that is locked (past the busy timeout), corrupt, not a biofid history or of another schema
// version is an InputError naming the file and the fix. Tables: docs/nightly.md.
//
//   History history("out/history.sqlite", History::kWrite);
//   int64_t id = history.BeginRun(header);        // header: a RunResult without tests
//   history.RecordTests(id, {&case_result});      // as tests finish
//   history.FinishRun(id, run);                   // totals; records any test not yet recorded
//   Trends trends = History("out/history.sqlite", History::kRead).LoadTrends(30);
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "reports/run_result.h"

namespace biofid::reports {

class SqliteDb;
class SqliteError;

// One run as `biofid history` lists it.
struct HistoryRun {
  int64_t id = 0;        // sequence number in this history file
  std::string uid;       // RunResult::run_id
  std::string created;   // ISO 8601 UTC
  std::string finished;  // ISO 8601 UTC; empty: interrupted (or still running)
  std::string commit;
  std::string biofid_version;
  std::string catalog;
  std::string parameter_set;
  std::string parameter_hash;
  std::string rating_hash;
  double wall_time = 0;  // s
  int tests = 0, passed = 0, failed = 0, not_rated = 0, errored = 0, not_run = 0;
  int recorded_tests = 0;           // test rows present (all of them for a finished run)
  validation::ModelIdentity model;  // which model's responses were rated
  std::string results_file;         // where its results.json was written; "" unknown
  std::optional<double> score;      // overall biofidelity score
  bool complete() const { return !finished.empty(); }
};

// One test's score in one past run.
struct TrendPoint {
  int64_t run = 0;  // HistoryRun::id
  std::string run_uid;
  std::string created;
  std::string commit;
  std::string status;  // passed / failed / not_rated / errored
  std::optional<double> score;
};
using Trends = std::map<std::string, std::vector<TrendPoint>>;  // per test id, oldest first

struct HistoryOptions {
  int busy_timeout_ms = 5000;  // how long to wait for another writer before "locked"
};
// HistoryOptions with busy_timeout_ms from BIOFID_HISTORY_TIMEOUT_MS when set (scripts, tests).
HistoryOptions HistoryOptionsFromEnvironment();

// Models are kept apart: every run records its model (name, version, description, source),
// and trends and the gate's baseline are per model, by name (a model's versions are one line
// of runs, so that a new version is compared with the last run of the one before).
class History {
 public:
  // 2: the model of each run, its results file, not run counts. A version 1 file is upgraded
  // in place (one transaction) when opened for writing, and read as it is otherwise.
  static constexpr int kSchemaVersion = 2;
  enum Mode { kRead, kWrite };  // kWrite creates the file (and its folder) when missing

  History(const std::filesystem::path& path, Mode mode, HistoryOptions options = {});
  ~History();
  History(History&&) noexcept;
  History& operator=(History&&) noexcept;

  // Starts recording `header` (a RunResult whose tests are ignored; its run_id must be set).
  // A run recorded before under the same run_id is replaced. Returns the run's id.
  int64_t BeginRun(const RunResult& header);
  // Adds (or replaces) finished tests of a begun run, in one transaction.
  void RecordTests(int64_t run, const std::vector<const validation::CaseResult*>& tests);
  // Records every test of `run` not yet recorded, the totals and the finish time.
  void FinishRun(int64_t run, const RunResult& result);
  // Begin, record and finish in one transaction (importing a results file). A run without a
  // run_id (older files) gets one derived from its creation time, commit and parameters.
  int64_t RecordRun(const RunResult& result);

  std::vector<HistoryRun> ListRuns(int limit) const;  // newest first; limit <= 0: all
  HistoryRun GetRun(int64_t id) const;                // InputError when there is no such run
  // One test's scores in the last `runs` finished runs of `model` (a name; "": every model),
  // oldest first.
  std::vector<TrendPoint> LoadTrend(const std::string& test_id,
                                    int runs,
                                    const std::string& model) const;
  // Scores of every test in the last `runs` finished runs of `model` ("": every model).
  Trends LoadTrends(int runs, const std::string& model) const;
  // The newest finished run of `model` ("": any) other than the one with uid `exclude_uid`.
  std::optional<int64_t> LatestFinishedRun(const std::string& exclude_uid,
                                           const std::string& model) const;
  // The newest finished run of each model, newest first.
  std::vector<int64_t> LatestRunPerModel() const;
  // Where a run's results.json was written (RunSession does, once it is written).
  void SetResultsFile(int64_t run, const std::string& path);
  // A recorded run as a RunResult holding what the history keeps: per test the status, score,
  // gate and the rating scores (no curves). InputError when there is no such run.
  RunResult LoadRun(int64_t id) const;

  const std::filesystem::path& path() const { return path_; }

 private:
  [[noreturn]] void Rethrow(const SqliteError& e, const std::string& what) const;
  std::string RunColumns() const;
  std::string FinishedRuns()
      const;  // SQL of the finished runs of a model; binds model, model, limit
  void CheckSchema(Mode mode);
  int64_t InsertRunRow(const RunResult& header);
  void InsertTests(int64_t run, const std::vector<const validation::CaseResult*>& tests);
  void UpdateTotals(int64_t run, const RunResult& result);

  std::filesystem::path path_;
  HistoryOptions options_;
  std::unique_ptr<SqliteDb> db_;
  int version_ = kSchemaVersion;  // of the file: 1 when a version 1 file is only read
};

}  // namespace biofid::reports
