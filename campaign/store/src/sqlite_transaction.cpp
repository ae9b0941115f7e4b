#include "fdi/store/sqlite_transaction.hpp"

#include <sqlite3.h>

#include <cstdio>

#include <fmt/format.h>

#include "fdi/store/results_store.hpp"

namespace fdi {
namespace {

std::string database_name(sqlite3* db) {
  const char* file = sqlite3_db_filename(db, "main");
  return file && *file ? file : "results database";
}

}  // namespace

void throw_sqlite(sqlite3* db, const std::string& what) {
  const std::string path = database_name(db);
  if (what.find("file is not a database") != std::string::npos) {
    throw StoreError(fmt::format("{}: not a results database (the file is not SQLite)", path));
  }
  if (what.find("database disk image is malformed") != std::string::npos) {
    throw StoreError(fmt::format(
        "{}: the results database is damaged (truncated, or overwritten in part; SQLite: {}): its results cannot "
        "be trusted; run the campaign again into a new --db",
        path, what));
  }
  if (what.find("disk I/O error") != std::string::npos || what.find("database or disk is full") != std::string::npos) {
    // SQLite keeps no reliable errno for these: both are a full disk, a file-size limit or a device error.
    throw StoreError(fmt::format(
        "{}: cannot write the results database: the disk is full, a file-size limit (ulimit -f) was reached, "
        "or the device failed (SQLite: {}); the runs committed before are kept: make room and complete the "
        "campaign with --resume",
        path, what));
  }
  throw StoreError(fmt::format("{}: {}", path, what));
}

void sqlite_exec(sqlite3* db, const std::string& sql) {
  char* err = nullptr;
  if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    std::string why = err ? err : sqlite3_errmsg(db);
    sqlite3_free(err);
    throw_sqlite(db, why);
  }
}

SqliteTransaction::SqliteTransaction(sqlite3* db, const char* begin) : db_(db) { sqlite_exec(db_, begin); }

void SqliteTransaction::commit() {
  sqlite_exec(db_, "COMMIT");
  open_ = false;
}

SqliteTransaction::~SqliteTransaction() {
  // Autocommit on: no transaction left to roll back (SQLite rolled it back itself).
  if (!open_ || sqlite3_get_autocommit(db_)) return;
  char* err = nullptr;
  if (sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, &err) != SQLITE_OK) {
    // Thrown, this would replace (or, during unwinding, terminate on) the error that brought us here.
    fmt::print(stderr, "warning: {}: ROLLBACK failed: {}\n", database_name(db_), err ? err : sqlite3_errmsg(db_));
  }
  sqlite3_free(err);
}

}  // namespace fdi
