#include "reports/history.h"

#include <cstdlib>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/diagnostics.h"
#include "core/hash.h"
#include "reports/sqlite_db.h"
#include "validation/runner/built_in_solver.h"

namespace biofid::reports {
namespace {

using validation::CaseResult;

// Schema version 2. Rows of an interrupted run stay; `runs.finished` is NULL for it. Version 2
// added the model of each run (trends and baselines are per model), where its results file was
// written, and the count of tests not run (kMigrations upgrades a version 1 file).
constexpr const char* kSchema = R"sql(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE runs(
  id INTEGER PRIMARY KEY,
  uid TEXT NOT NULL UNIQUE,
  created TEXT NOT NULL,
  finished TEXT,
  commit_sha TEXT NOT NULL,
  biofid_version TEXT NOT NULL,
  catalog TEXT NOT NULL,
  parameter_set TEXT NOT NULL,
  parameter_hash TEXT NOT NULL,
  rating_hash TEXT NOT NULL,
  wall_time_s REAL,
  tests INTEGER, passed INTEGER, failed INTEGER, not_rated INTEGER, errored INTEGER,
  score REAL,
  model_name TEXT NOT NULL DEFAULT 'biofid',
  model_version TEXT NOT NULL DEFAULT '',
  model_description TEXT NOT NULL DEFAULT '',
  model_source TEXT NOT NULL DEFAULT 'built-in',
  results_file TEXT NOT NULL DEFAULT '',
  not_run INTEGER NOT NULL DEFAULT 0);
CREATE INDEX runs_by_model ON runs(model_name, id);
CREATE TABLE test_results(
  run_id INTEGER NOT NULL REFERENCES runs(id),
  test_id TEXT NOT NULL,
  body_region TEXT NOT NULL,
  subject_type TEXT NOT NULL,
  status TEXT NOT NULL,
  score REAL,
  threshold REAL NOT NULL,
  gated INTEGER NOT NULL,
  rating_hash TEXT NOT NULL,
  wall_time_s REAL NOT NULL,
  error TEXT NOT NULL,
  PRIMARY KEY(run_id, test_id));
CREATE TABLE rating_results(
  run_id INTEGER NOT NULL,
  test_id TEXT NOT NULL,
  position INTEGER NOT NULL,
  method TEXT NOT NULL,
  corridor TEXT NOT NULL,
  weight REAL NOT NULL,
  score REAL,
  parameters_hash TEXT NOT NULL,
  subscores TEXT NOT NULL,
  not_rated TEXT NOT NULL,
  PRIMARY KEY(run_id, test_id, position));
CREATE INDEX test_results_by_test ON test_results(test_id, run_id);
)sql";

// Version 1 to 2, in one transaction: the model columns (every version 1 run was biofid's own
// solver, of the biofid version that recorded it), the results file (unknown), not run (none).
constexpr const char* kMigrations = R"sql(
ALTER TABLE runs ADD COLUMN model_name TEXT NOT NULL DEFAULT 'biofid';
ALTER TABLE runs ADD COLUMN model_version TEXT NOT NULL DEFAULT '';
ALTER TABLE runs ADD COLUMN model_description TEXT NOT NULL DEFAULT '';
ALTER TABLE runs ADD COLUMN model_source TEXT NOT NULL DEFAULT 'built-in';
ALTER TABLE runs ADD COLUMN results_file TEXT NOT NULL DEFAULT '';
ALTER TABLE runs ADD COLUMN not_run INTEGER NOT NULL DEFAULT 0;
UPDATE runs SET model_version = biofid_version,
  model_description = 'biofid''s reduced-order human body model (built-in solver)';
CREATE INDEX runs_by_model ON runs(model_name, id);
UPDATE meta SET value = '2' WHERE key = 'schema_version';
)sql";

constexpr const char* kRunColumns =
    "id, uid, created, finished, commit_sha, biofid_version, catalog, parameter_set, "
    "parameter_hash, "
    "rating_hash, wall_time_s, tests, passed, failed, not_rated, errored, score, "
    "(SELECT COUNT(*) FROM test_results t WHERE t.run_id = runs.id), "
    "model_name, model_version, model_description, model_source, results_file, not_run";
// What a version 1 file (read, not migrated) gives for them.
constexpr const char* kRunColumnsV1 =
    "id, uid, created, finished, commit_sha, biofid_version, catalog, parameter_set, "
    "parameter_hash, "
    "rating_hash, wall_time_s, tests, passed, failed, not_rated, errored, score, "
    "(SELECT COUNT(*) FROM test_results t WHERE t.run_id = runs.id), "
    "'biofid', biofid_version, 'biofid''s reduced-order human body model (built-in solver)', "
    "'built-in', '', 0";
// The model of a run, in SQL: its column, or (version 1) every run's.
constexpr const char* kModelColumn = "model_name";
constexpr const char* kModelColumnV1 = "'biofid'";

HistoryRun RunFrom(const SqliteStatement& s) {
  HistoryRun r;
  r.id = s.Int(0);
  r.uid = s.Text(1);
  r.created = s.Text(2);
  r.finished = s.Text(3);
  r.commit = s.Text(4);
  r.biofid_version = s.Text(5);
  r.catalog = s.Text(6);
  r.parameter_set = s.Text(7);
  r.parameter_hash = s.Text(8);
  r.rating_hash = s.Text(9);
  r.wall_time = s.Double(10);
  r.tests = static_cast<int>(s.Int(11));
  r.passed = static_cast<int>(s.Int(12));
  r.failed = static_cast<int>(s.Int(13));
  r.not_rated = static_cast<int>(s.Int(14));
  r.errored = static_cast<int>(s.Int(15));
  r.score = s.OptionalDouble(16);
  r.recorded_tests = static_cast<int>(s.Int(17));
  r.model = {
      .name = s.Text(18), .version = s.Text(19), .description = s.Text(20), .source = s.Text(21)};
  r.results_file = s.Text(22);
  r.not_run = static_cast<int>(s.Int(23));
  return r;
}

validation::CaseStatus StatusFrom(const std::string& s) {
  using validation::CaseStatus;
  if (s == "passed") return CaseStatus::kPassed;
  if (s == "failed") return CaseStatus::kFailed;
  if (s == "errored") return CaseStatus::kErrored;
  if (s == "not_run") return CaseStatus::kNotRun;
  return CaseStatus::kNotRated;
}

std::string UidOf(const RunResult& run) {
  if (!run.run_id.empty()) return run.run_id;
  return "derived-" +
         HashHex(run.created + "|" + run.commit + "|" + run.parameter_hash + "|" + run.catalog);
}

}  // namespace

HistoryOptions HistoryOptionsFromEnvironment() {
  HistoryOptions o;
  if (const char* v = std::getenv("BIOFID_HISTORY_TIMEOUT_MS")) {
    char* end = nullptr;
    const long ms = std::strtol(v, &end, 10);
    if (end == v || *end != '\0' || ms < 0) {
      ThrowInputError({.key = "BIOFID_HISTORY_TIMEOUT_MS",
                       .value = v,
                       .rule = "must be a whole number of milliseconds >= 0"});
    }
    o.busy_timeout_ms = static_cast<int>(ms);
  }
  return o;
}

History::History(const std::filesystem::path& path, Mode mode, HistoryOptions options)
    : path_(path), options_(options) {
  std::error_code ec;
  if (mode == kRead && !std::filesystem::exists(path, ec)) {
    ThrowInputError({.file = path.string(),
                     .rule = "no such history file",
                     .fix = "record runs first with `biofid run --history FILE`"});
  }
  if (std::filesystem::is_directory(path, ec)) {
    ThrowInputError({.file = path.string(),
                     .rule = "is a folder, not a history file",
                     .fix = "name a file, e.g. out/history.sqlite"});
  }
  if (mode == kWrite && path.has_parent_path())
    std::filesystem::create_directories(path.parent_path(), ec);
  try {
    db_ =
        std::make_unique<SqliteDb>(path,
                                   mode == kRead ? SqliteDb::kReadOnly : SqliteDb::kReadWriteCreate,
                                   options.busy_timeout_ms);
    // One file on disk: the rollback journal exists only while a transaction is open, and
    // FULL sync makes a committed run survive a power cut as well as a kill.
    if (mode == kWrite) db_->Exec("PRAGMA journal_mode=DELETE; PRAGMA synchronous=FULL;");
  } catch (const SqliteError& e) {
    Rethrow(e, "open");
  }
  CheckSchema(mode);
}

History::~History() = default;
History::History(History&&) noexcept = default;
History& History::operator=(History&&) noexcept = default;

void History::Rethrow(const SqliteError& e, const std::string& what) const {
  if (e.busy()) {
    ThrowInputError(
        {.file = path_.string(),
         .rule =
             fmt::format("the history database is locked by another process (waited {} ms to {})",
                         options_.busy_timeout_ms,
                         what),
         .fix = "wait for the other biofid or sqlite3 to finish, or use another --history file"});
  }
  if (e.corrupt()) {
    ThrowInputError({.file = path_.string(),
                     .rule = fmt::format(
                         "the history database is corrupt or not an SQLite file ({})", e.what()),
                     .fix = "restore it from a backup, or move it away to start a new history"});
  }
  ThrowInputError({.file = path_.string(),
                   .rule = fmt::format("cannot {} the history database: {}", what, e.what())});
}

void History::CheckSchema(Mode mode) {
  try {
    auto count_tables = [&] {
      SqliteStatement s(*db_, "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table'");
      s.Step();
      return s.Int(0);
    };
    if (count_tables() == 0) {
      if (mode == kRead) {
        ThrowInputError({.file = path_.string(),
                         .rule = "is empty, not a biofid history",
                         .fix = "record runs first with `biofid run --history FILE`"});
      }
      SqliteTransaction tx(db_.get());
      if (count_tables() == 0) {  // nobody created it while we waited for the lock
        db_->Exec(kSchema);
        SqliteStatement meta(*db_, "INSERT INTO meta(key, value) VALUES (?, ?)");
        meta.Bind(1, "schema").Bind(2, "biofid-history").Run();
        meta.Bind(1, "schema_version").Bind(2, std::to_string(kSchemaVersion)).Run();
      }
      tx.Commit();
    }
    std::map<std::string, std::string> meta;
    {
      SqliteStatement has(
          *db_, "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = 'meta'");
      has.Step();
      if (has.Int(0) == 0) {
        ThrowInputError(
            {.file = path_.string(),
             .key = "meta",
             .rule = "is an SQLite database but not a biofid history (it has no table 'meta')",
             .fix = "name a new file, or the history that `biofid run --history` wrote"});
      }
      SqliteStatement s(*db_, "SELECT key, value FROM meta");
      while (s.Step()) meta[s.Text(0)] = s.Text(1);
    }
    if (meta["schema"] != "biofid-history") {
      ThrowInputError({.file = path_.string(),
                       .key = "meta.schema",
                       .value = meta["schema"],
                       .rule = "is not a biofid history (expected 'biofid-history')"});
    }
    if (meta["schema_version"] == "1" && mode == kWrite) {
      // upgraded in place, in one transaction: a failure leaves the version 1 file as it was
      SqliteTransaction tx(db_.get());
      db_->Exec(kMigrations);
      tx.Commit();
      meta["schema_version"] = std::to_string(kSchemaVersion);
    }
    if (meta["schema_version"] == "1") {
      version_ = 1;  // read as it is: every run of a version 1 file is biofid's own solver
    } else if (meta["schema_version"] != std::to_string(kSchemaVersion)) {
      ThrowInputError(
          {.file = path_.string(),
           .key = "meta.schema_version",
           .value = meta["schema_version"],
           .rule =
               fmt::format("this biofid reads history schema versions 1 and {}", kSchemaVersion),
           .fix = "use the biofid that wrote this history, or start a new history file"});
    }
    if (mode == kWrite) {
      // Appending to a damaged file would bury the damage: check every page once per run.
      SqliteStatement check(*db_, "PRAGMA quick_check");
      if (check.Step() && check.Text(0) != "ok") {
        ThrowInputError(
            {.file = path_.string(),
             .rule =
                 fmt::format("the history database is corrupt (quick_check: {})", check.Text(0)),
             .fix = "restore it from a backup, or move it away to start a new history"});
      }
    }
  } catch (const SqliteError& e) {
    Rethrow(e, "read");
  }
}

void History::InsertTests(int64_t run, const std::vector<const CaseResult*>& tests) {
  SqliteStatement drop_ratings(*db_, "DELETE FROM rating_results WHERE run_id = ? AND test_id = ?");
  SqliteStatement insert_test(
      *db_,
      "INSERT OR REPLACE INTO test_results(run_id, test_id, body_region, subject_type, status, "
      "score, threshold, gated, rating_hash, wall_time_s, error) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  SqliteStatement insert_rating(
      *db_,
      "INSERT INTO rating_results(run_id, test_id, position, method, corridor, weight, score, "
      "parameters_hash, subscores, not_rated) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  for (const CaseResult* t : tests) {
    drop_ratings.Bind(1, run).Bind(2, t->id).Run();
    insert_test.Bind(1, run)
        .Bind(2, t->id)
        .Bind(3, t->body_region)
        .Bind(4, t->subject_type)
        .Bind(5, validation::StatusName(t->status))
        .Bind(6, t->score)
        .Bind(7, t->gate.threshold)
        .Bind(8, int64_t{t->gate.enabled ? 1 : 0})
        .Bind(9, RatingHash(*t))
        .Bind(10, t->wall_time)
        .Bind(11, t->error)
        .Run();
    for (size_t i = 0; i < t->ratings.size(); ++i) {
      const auto& r = t->ratings[i];
      nlohmann::json subscores =
          nlohmann::json::array();  // [[name, value], ...] in the rating's order
      std::optional<double> score;
      std::string hash;
      if (r.result) {
        for (const auto& s : r.result->subscores)
          subscores.push_back(nlohmann::json::array({s.name, s.value}));
        score = r.result->score;
        hash = r.result->parameters_hash;
      }
      insert_rating.Bind(1, run)
          .Bind(2, t->id)
          .Bind(3, static_cast<int64_t>(i))
          .Bind(4, r.spec.method)
          .Bind(5, r.spec.corridor)
          .Bind(6, r.spec.weight)
          .Bind(7, score)
          .Bind(8, hash)
          .Bind(9, subscores.dump())
          .Bind(10, r.not_rated)
          .Run();
    }
  }
}

void History::UpdateTotals(int64_t run, const RunResult& result) {
  const StatusCounts n = CountStatuses(result.tests);
  SqliteStatement s(*db_,
                    "UPDATE runs SET finished = ?, parameter_hash = ?, rating_hash = ?, "
                    "wall_time_s = ?, tests = ?, "
                    "passed = ?, failed = ?, not_rated = ?, errored = ?, score = ?, not_run = ? "
                    "WHERE id = ?");
  s.Bind(1, NowUtc())
      .Bind(2, result.parameter_hash)
      .Bind(3, RatingHash(result))
      .Bind(4, result.wall_time)
      .Bind(5, int64_t{n.total()})
      .Bind(6, int64_t{n.passed})
      .Bind(7, int64_t{n.failed})
      .Bind(8, int64_t{n.not_rated})
      .Bind(9, int64_t{n.errored})
      .Bind(10, OverallScore(result))
      .Bind(11, int64_t{n.not_run})
      .Bind(12, run)
      .Run();
}

// A fresh runs row for the run (an earlier copy of the same run, by uid, and its tests removed),
// inside the caller's transaction; its totals are filled by UpdateTotals.
int64_t History::InsertRunRow(const RunResult& header) {
  const std::string uid = UidOf(header);
  SqliteStatement find(*db_, "SELECT id FROM runs WHERE uid = ?");
  find.Bind(1, uid);
  if (find.Step()) {
    const int64_t old = find.Int(0);
    for (const char* sql : {"DELETE FROM rating_results WHERE run_id = ?",
                            "DELETE FROM test_results WHERE run_id = ?",
                            "DELETE FROM runs WHERE id = ?"}) {
      SqliteStatement drop(*db_, sql);
      drop.Bind(1, old).Run();
    }
  }
  SqliteStatement insert(
      *db_,
      "INSERT INTO runs(uid, created, commit_sha, biofid_version, catalog, parameter_set, "
      "parameter_hash, rating_hash, wall_time_s, tests, passed, failed, not_rated, errored, "
      "model_name, model_version, model_description, model_source) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, '', 0, 0, 0, 0, 0, 0, ?, ?, ?, ?)");
  // a header without a model (a caller before models were recorded) is biofid's own
  const validation::ModelIdentity model =
      header.model.name.empty() ? validation::BuiltInModel() : header.model;
  insert.Bind(1, uid)
      .Bind(2, header.created)
      .Bind(3, header.commit)
      .Bind(4, header.biofid_version)
      .Bind(5, header.catalog)
      .Bind(6, header.parameter_set)
      .Bind(7, header.parameter_hash)
      .Bind(8, model.name)
      .Bind(9, model.version)
      .Bind(10, model.description)
      .Bind(11, model.source)
      .Run();
  return db_->LastInsertRowId();
}

int64_t History::BeginRun(const RunResult& header) {
  try {
    SqliteTransaction tx(db_.get());
    const int64_t id = InsertRunRow(header);
    tx.Commit();
    return id;
  } catch (const SqliteError& e) {
    Rethrow(e, "begin recording a run in");
  }
}

void History::RecordTests(int64_t run, const std::vector<const CaseResult*>& tests) {
  try {
    SqliteTransaction tx(db_.get());
    InsertTests(run, tests);
    tx.Commit();
  } catch (const SqliteError& e) {
    Rethrow(e, "record tests in");
  }
}

void History::FinishRun(int64_t run, const RunResult& result) {
  try {
    SqliteTransaction tx(db_.get());
    std::set<std::string> recorded;
    {
      SqliteStatement s(*db_, "SELECT test_id FROM test_results WHERE run_id = ?");
      s.Bind(1, run);
      while (s.Step()) recorded.insert(s.Text(0));
    }
    std::vector<const CaseResult*> missing;
    for (const auto& t : result.tests) {
      if (!recorded.count(t.id)) missing.push_back(&t);
    }
    InsertTests(run, missing);
    UpdateTotals(run, result);
    tx.Commit();
  } catch (const SqliteError& e) {
    Rethrow(e, "finish recording a run in");
  }
}

int64_t History::RecordRun(const RunResult& result) {
  // One transaction for the whole import, the replacement of an earlier copy included.
  try {
    SqliteTransaction tx(db_.get());
    const int64_t id = InsertRunRow(result);
    std::vector<const CaseResult*> all;
    for (const auto& t : result.tests) all.push_back(&t);
    InsertTests(id, all);
    UpdateTotals(id, result);
    tx.Commit();
    return id;
  } catch (const SqliteError& e) {
    Rethrow(e, "record a run in");
  }
}

std::vector<HistoryRun> History::ListRuns(int limit) const {
  try {
    SqliteStatement s(*db_,
                      fmt::format("SELECT {} FROM runs ORDER BY id DESC LIMIT ?", RunColumns()));
    s.Bind(1, int64_t{limit > 0 ? limit : -1});
    std::vector<HistoryRun> out;
    while (s.Step()) out.push_back(RunFrom(s));
    return out;
  } catch (const SqliteError& e) {
    Rethrow(e, "read");
  }
}

HistoryRun History::GetRun(int64_t id) const {
  try {
    SqliteStatement s(*db_, fmt::format("SELECT {} FROM runs WHERE id = ?", RunColumns()));
    s.Bind(1, id);
    if (!s.Step()) {
      ThrowInputError({.file = path_.string(),
                       .key = "run",
                       .value = std::to_string(id),
                       .rule = "no run with this number in the history",
                       .fix = fmt::format("see `biofid history --db {}`", path_.string())});
    }
    return RunFrom(s);
  } catch (const SqliteError& e) {
    Rethrow(e, "read");
  }
}

std::string History::RunColumns() const { return version_ == 1 ? kRunColumnsV1 : kRunColumns; }

std::string History::FinishedRuns() const {
  return fmt::format(
      "SELECT id FROM runs WHERE finished IS NOT NULL AND (? = '' OR {} = ?) "
      "ORDER BY id DESC LIMIT ?",
      version_ == 1 ? kModelColumnV1 : kModelColumn);
}

std::vector<TrendPoint> History::LoadTrend(const std::string& test_id,
                                           int runs,
                                           const std::string& model) const {
  try {
    SqliteStatement s(*db_,
                      fmt::format("SELECT r.id, r.uid, r.created, r.commit_sha, t.status, t.score "
                                  "FROM test_results t JOIN runs r ON r.id = t.run_id "
                                  "WHERE t.test_id = ? AND r.id IN ({}) ORDER BY r.id",
                                  FinishedRuns()));
    s.Bind(1, test_id).Bind(2, model).Bind(3, model).Bind(4, int64_t{runs > 0 ? runs : -1});
    std::vector<TrendPoint> points;
    while (s.Step()) {
      points.push_back({.run = s.Int(0),
                        .run_uid = s.Text(1),
                        .created = s.Text(2),
                        .commit = s.Text(3),
                        .status = s.Text(4),
                        .score = s.OptionalDouble(5)});
    }
    return points;
  } catch (const SqliteError& e) {
    Rethrow(e, "read");
  }
}

Trends History::LoadTrends(int runs, const std::string& model) const {
  try {
    SqliteStatement s(*db_,
                      fmt::format("SELECT t.test_id, r.id, r.uid, r.created, r.commit_sha, "
                                  "t.status, t.score "
                                  "FROM test_results t JOIN runs r ON r.id = t.run_id "
                                  "WHERE r.id IN ({}) ORDER BY t.test_id, r.id",
                                  FinishedRuns()));
    s.Bind(1, model).Bind(2, model).Bind(3, int64_t{runs > 0 ? runs : -1});
    Trends trends;
    while (s.Step()) {
      trends[s.Text(0)].push_back({.run = s.Int(1),
                                   .run_uid = s.Text(2),
                                   .created = s.Text(3),
                                   .commit = s.Text(4),
                                   .status = s.Text(5),
                                   .score = s.OptionalDouble(6)});
    }
    return trends;
  } catch (const SqliteError& e) {
    Rethrow(e, "read");
  }
}

std::optional<int64_t> History::LatestFinishedRun(const std::string& exclude_uid,
                                                  const std::string& model) const {
  try {
    SqliteStatement s(*db_,
                      fmt::format("SELECT id FROM runs WHERE finished IS NOT NULL AND uid <> ? AND "
                                  "(? = '' OR {} = ?) ORDER BY id DESC LIMIT 1",
                                  version_ == 1 ? kModelColumnV1 : kModelColumn));
    s.Bind(1, exclude_uid).Bind(2, model).Bind(3, model);
    if (s.Step()) return s.Int(0);
    return std::nullopt;
  } catch (const SqliteError& e) {
    Rethrow(e, "read");
  }
}

std::vector<int64_t> History::LatestRunPerModel() const {
  try {
    SqliteStatement s(*db_,
                      fmt::format("SELECT MAX(id) FROM runs WHERE finished IS NOT NULL GROUP BY {} "
                                  "ORDER BY MAX(id) DESC",
                                  version_ == 1 ? kModelColumnV1 : kModelColumn));
    std::vector<int64_t> ids;
    while (s.Step()) ids.push_back(s.Int(0));
    return ids;
  } catch (const SqliteError& e) {
    Rethrow(e, "read");
  }
}

void History::SetResultsFile(int64_t run, const std::string& path) {
  try {
    SqliteTransaction tx(db_.get());
    SqliteStatement s(*db_, "UPDATE runs SET results_file = ? WHERE id = ?");
    s.Bind(1, path).Bind(2, run).Run();
    tx.Commit();
  } catch (const SqliteError& e) {
    Rethrow(e, "record the results file in");
  }
}

RunResult History::LoadRun(int64_t id) const {
  try {
    RunResult run;
    {
      const HistoryRun r = GetRun(id);
      run.run_id = r.uid;
      run.created = r.created;
      run.commit = r.commit;
      run.biofid_version = r.biofid_version;
      run.catalog = r.catalog;
      run.parameter_set = r.parameter_set;
      run.parameter_hash = r.parameter_hash;
      run.wall_time = r.wall_time;
      run.model = r.model;
    }
    std::map<std::string, size_t> index;
    {
      SqliteStatement s(*db_,
                        "SELECT test_id, body_region, subject_type, status, score, threshold, "
                        "gated, wall_time_s, error "
                        "FROM test_results WHERE run_id = ? ORDER BY rowid");
      s.Bind(1, id);
      while (s.Step()) {
        CaseResult c;
        c.id = s.Text(0);
        c.body_region = s.Text(1);
        c.subject_type = s.Text(2);
        c.status = StatusFrom(s.Text(3));
        c.score = s.OptionalDouble(4);
        c.gate.threshold = s.Double(5);
        c.gate.enabled = s.Int(6) != 0;
        c.wall_time = s.Double(7);
        c.error = s.Text(8);
        index[c.id] = run.tests.size();
        run.tests.push_back(std::move(c));
      }
    }
    SqliteStatement s(
        *db_,
        "SELECT test_id, method, corridor, weight, score, parameters_hash, subscores, not_rated "
        "FROM rating_results WHERE run_id = ? ORDER BY test_id, position");
    s.Bind(1, id);
    while (s.Step()) {
      const auto it = index.find(s.Text(0));
      if (it == index.end()) continue;
      validation::RatingOutcome o;
      o.spec.method = s.Text(1);
      o.spec.corridor = s.Text(2);
      o.spec.weight = s.Double(3);
      o.not_rated = s.Text(7);
      if (const auto score = s.OptionalDouble(4)) {
        validation::RatingResult r;
        r.method = o.spec.method;
        r.score = *score;
        r.parameters_hash = s.Text(5);
        for (const auto& pair : nlohmann::json::parse(s.Text(6))) {
          r.subscores.push_back({pair.at(0).get<std::string>(), pair.at(1).get<double>()});
        }
        o.result = std::move(r);
      }
      run.tests[it->second].ratings.push_back(std::move(o));
    }
    return run;
  } catch (const SqliteError& e) {
    Rethrow(e, "read");
  }
}

}  // namespace biofid::reports
