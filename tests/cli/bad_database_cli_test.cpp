// The results databases the fuzzer found (tests/fuzz/fuzz_results_db.cpp; tests/data/bad-databases/):
// each is refused by the commands that read it with its own message, exit 1, never a crash, an
// uncaught exception or a bare library message. One row per finding.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "cli/cli_runner.hpp"

namespace fdi::test {
namespace bad_database_cli_test {

namespace fs = std::filesystem;

struct Finding {
  const char* file;       // under tests/data/bad-databases/
  const char* command;    // the fdibench command that meets the defect first
  const char* message;    // the whole of stderr after "error: DB" (DB: the copy's path)
};

const std::vector<Finding> kFindings = {
    // A stored score whose JSON lacks a key: was std::invalid_argument without the database's name.
    {"score_key_missing.db", "report",
     ": run cruise/mc001/runaway, estimator voter: stored score is malformed: [json.exception.out_of_range.403] key "
     "'max_healthy_score_to_deadline' not found: the database was altered or damaged (rerun the campaign, or restore "
     "the file)\n"},
};

void PrintTo(const Finding& f, std::ostream* os) { *os << f.file; }

class BadDatabaseCli : public ::testing::TestWithParam<Finding> {};

TEST_P(BadDatabaseCli, IsRefusedWithItsMessage) {
  const Finding& f = GetParam();
  // A copy in a folder of its own: a reader may leave -wal/-shm files beside it, never in the source tree.
  const fs::path dir = fs::temp_directory_path() / ("fdibench-bad-db-" + std::to_string(::getpid()) + "-" + f.file);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path db = dir / f.file;
  fs::copy_file(data_path(std::string("bad-databases/") + f.file), db);
  const CliResult r = run_fdibench({f.command, db.string()}, dir / "stderr.txt");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "error: " + db.string() + f.message);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Fuzzed, BadDatabaseCli, ::testing::ValuesIn(kFindings), [](const auto& info) {
  std::string name = info.param.file;
  return name.substr(0, name.find('.'));
});

}  // namespace bad_database_cli_test
}  // namespace fdi::test
