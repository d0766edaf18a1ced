// A thin RAII layer over the SQLite C API for the run history (reports/history.h): a
// connection, prepared statements with typed binds and columns, and transactions that roll
// back unless committed. Every failure throws SqliteError carrying SQLite's result code, so the
// history can turn "locked" and "corrupt" into clear messages for the user.
//
//   SqliteDb db(path, SqliteDb::kReadWriteCreate, /*busy_timeout_ms=*/5000);
//   SqliteTransaction tx(&db);                       // BEGIN IMMEDIATE
//   SqliteStatement insert(db, "INSERT INTO runs(uid) VALUES (?)");
//   insert.Bind(1, uid).Run();
//   tx.Commit();                                     // otherwise ROLLBACK in the destructor
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace biofid::reports {

class SqliteError : public std::runtime_error {
 public:
  SqliteError(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  int code() const { return code_; }  // extended result code
  int primary_code() const { return code_ & 0xff; }
  bool busy() const;     // locked by another connection (SQLITE_BUSY / SQLITE_LOCKED)
  bool corrupt() const;  // SQLITE_CORRUPT or SQLITE_NOTADB

 private:
  int code_;
};

class SqliteDb {
 public:
  enum Mode { kReadOnly, kReadWriteCreate };
  SqliteDb(const std::filesystem::path& path, Mode mode, int busy_timeout_ms);
  ~SqliteDb();
  SqliteDb(const SqliteDb&) = delete;
  SqliteDb& operator=(const SqliteDb&) = delete;

  // Runs one or more statements without results.
  void Exec(std::string_view sql);
  int64_t LastInsertRowId() const;
  sqlite3* handle() const { return db_; }

 private:
  sqlite3* db_ = nullptr;
};

class SqliteStatement {
 public:
  SqliteStatement(const SqliteDb& db, std::string_view sql);
  ~SqliteStatement();
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;

  // Binds are 1-based, as in SQLite. An empty optional binds NULL.
  SqliteStatement& Bind(int index, int64_t value);
  SqliteStatement& Bind(int index, double value);
  SqliteStatement& Bind(int index, std::string_view value);
  SqliteStatement& Bind(int index, const std::optional<double>& value);

  // Steps once: true while a row is available.
  bool Step();
  // Steps to completion and resets, for statements without results.
  void Run();
  void Reset();

  // Columns are 0-based, as in SQLite.
  bool IsNull(int column) const;
  int64_t Int(int column) const;
  double Double(int column) const;
  std::optional<double> OptionalDouble(int column) const;
  std::string Text(int column) const;

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

// BEGIN IMMEDIATE on construction (takes the write lock at once, so a busy database fails
// here and not half-way through); ROLLBACK in the destructor unless Commit() was called.
class SqliteTransaction {
 public:
  explicit SqliteTransaction(SqliteDb* db);
  ~SqliteTransaction();
  SqliteTransaction(const SqliteTransaction&) = delete;
  SqliteTransaction& operator=(const SqliteTransaction&) = delete;
  void Commit();

 private:
  SqliteDb* db_;
  bool done_ = false;
};

}  // namespace biofid::reports
