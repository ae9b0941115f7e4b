// The results database's transactions: commit() keeps the work, leaving the scope otherwise rolls
// it back, and a ROLLBACK that fails (here refused by an authorizer) never replaces the error that
// made it necessary.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cstring>
#include <string>

#include "fdi/store/results_store.hpp"
#include "fdi/store/sqlite_transaction.hpp"

namespace fdi {
namespace sqlite_transaction_test {

class SqliteTransactionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(sqlite3_open(":memory:", &db_), SQLITE_OK);
    sqlite_exec(db_, "CREATE TABLE t (k INTEGER PRIMARY KEY); INSERT INTO t VALUES (1)");
  }
  void TearDown() override { sqlite3_close(db_); }

  std::int64_t rows() {
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(db_, "SELECT count(*) FROM t", -1, &s, nullptr);
    sqlite3_step(s);
    const std::int64_t n = sqlite3_column_int64(s, 0);
    sqlite3_finalize(s);
    return n;
  }

  // Inside a transaction: one good row, then the UNIQUE violation of row 1; the error's message.
  std::string failing_transaction(const char* insert = "INSERT INTO t VALUES (1)") {
    try {
      SqliteTransaction tx(db_);
      sqlite_exec(db_, "INSERT INTO t VALUES (2)");
      sqlite_exec(db_, insert);
      tx.commit();
    } catch (const StoreError& e) {
      return e.what();
    }
    return "no error";
  }

  sqlite3* db_ = nullptr;
};

constexpr const char* kUniqueViolation = "results database: UNIQUE constraint failed: t.k";

TEST_F(SqliteTransactionTest, CommitKeepsTheWorkAndLeavingTheScopeRollsItBack) {
  {
    SqliteTransaction tx(db_);
    sqlite_exec(db_, "INSERT INTO t VALUES (2)");
    tx.commit();
  }
  EXPECT_EQ(rows(), 2);
  {
    SqliteTransaction tx(db_, "BEGIN IMMEDIATE");
    sqlite_exec(db_, "INSERT INTO t VALUES (3)");
  }
  EXPECT_EQ(rows(), 2);
  EXPECT_TRUE(sqlite3_get_autocommit(db_));  // no transaction left open
}

TEST_F(SqliteTransactionTest, AFailureRollsBackAndKeepsItsMessage) {
  testing::internal::CaptureStderr();
  EXPECT_EQ(failing_transaction(), kUniqueViolation);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(rows(), 1);
  EXPECT_TRUE(sqlite3_get_autocommit(db_));
}

// ON CONFLICT ROLLBACK: SQLite ends the transaction itself, and a ROLLBACK after it would fail
// ("no transaction is active"): none is attempted, the first error stands alone.
TEST_F(SqliteTransactionTest, NoRollbackAfterSqliteRolledBackItself) {
  testing::internal::CaptureStderr();
  EXPECT_EQ(failing_transaction("INSERT OR ROLLBACK INTO t VALUES (1)"), kUniqueViolation);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(rows(), 1);
}

int refuse_rollback(void*, int action, const char* what, const char*, const char*, const char*) {
  return action == SQLITE_TRANSACTION && what && std::strcmp(what, "ROLLBACK") == 0 ? SQLITE_DENY : SQLITE_OK;
}

TEST_F(SqliteTransactionTest, AFailingRollbackKeepsTheFirstErrorAndIsReported) {
  sqlite3_set_authorizer(db_, refuse_rollback, nullptr);
  testing::internal::CaptureStderr();
  EXPECT_EQ(failing_transaction(), kUniqueViolation);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "warning: results database: ROLLBACK failed: not authorized\n");
  EXPECT_FALSE(sqlite3_get_autocommit(db_));  // the refused ROLLBACK left the transaction open
  sqlite3_set_authorizer(db_, nullptr, nullptr);
  sqlite_exec(db_, "ROLLBACK");
  EXPECT_EQ(rows(), 1);
}

}  // namespace sqlite_transaction_test
}  // namespace fdi
