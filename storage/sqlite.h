// Thin RAII over the SQLite C API: a connection and prepared statements, with errors as
// absl::Status. Every query with data goes through Stmt (bound parameters, never string
// formatting); Db::Exec is only for fixed schema and pragma text.
#ifndef FOOTHOLD_STORAGE_SQLITE_H_
#define FOOTHOLD_STORAGE_SQLITE_H_

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

struct sqlite3;
struct sqlite3_stmt;

namespace foothold::storage {

class Db;

class Stmt {
 public:
  Stmt() = default;
  Stmt(Stmt&& other) noexcept;
  Stmt& operator=(Stmt&& other) noexcept;
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;
  ~Stmt();

  // Parameters are 1-based, as in SQLite.
  Stmt& Bind(int index, int64_t value);
  Stmt& Bind(int index, double value);
  Stmt& Bind(int index, std::string_view text);
  Stmt& BindBlob(int index, std::string_view bytes);
  Stmt& BindNull(int index);

  // One step: true when a row is available, false when done.
  absl::StatusOr<bool> Step();
  // Step to completion, ignoring rows (INSERT/UPDATE/DELETE).
  absl::Status Run();
  // Clears bindings and resets, so a cached statement can be reused.
  void Reset();

  int64_t ColumnInt(int col) const;
  double ColumnDouble(int col) const;
  std::string ColumnText(int col) const;
  std::string ColumnBlob(int col) const;
  bool ColumnIsNull(int col) const;

 private:
  friend class Db;
  Stmt(sqlite3* db, sqlite3_stmt* stmt) : db_(db), stmt_(stmt) {}
  sqlite3* db_ = nullptr;
  sqlite3_stmt* stmt_ = nullptr;
  absl::Status bind_error_;
};

class Db {
 public:
  static absl::StatusOr<Db> Open(const std::string& path);
  // Read-only and immutable (SQLite URI `immutable=1`): the file must exist and must not change
  // while open.
  static absl::StatusOr<Db> OpenImmutable(const std::string& path);
  Db(Db&& other) noexcept;
  Db& operator=(Db&& other) noexcept;
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;
  ~Db();

  absl::StatusOr<Stmt> Prepare(std::string_view sql);
  // Fixed SQL only (schema, pragmas); may hold several statements.
  absl::Status Exec(std::string_view sql);
  // Runs a fixed single-value query such as "PRAGMA user_version".
  absl::StatusOr<std::string> QueryText(std::string_view sql);
  int64_t LastInsertId() const;
  int Changes() const;

  sqlite3* raw() const { return db_; }

 private:
  explicit Db(sqlite3* db) : db_(db) {}
  sqlite3* db_ = nullptr;
};

// The status for a failed SQLite call, with SQLite's own message.
absl::Status SqliteError(sqlite3* db, int rc, std::string_view what);

// BEGIN IMMEDIATE ... COMMIT, rolled back unless Commit() succeeds.
class Transaction {
 public:
  static absl::StatusOr<Transaction> Begin(Db& db);
  Transaction(Transaction&& other) noexcept;
  Transaction& operator=(Transaction&&) = delete;
  Transaction(const Transaction&) = delete;
  ~Transaction();
  absl::Status Commit();

 private:
  explicit Transaction(Db* db) : db_(db) {}
  Db* db_ = nullptr;
};

}  // namespace foothold::storage

#endif  // FOOTHOLD_STORAGE_SQLITE_H_
