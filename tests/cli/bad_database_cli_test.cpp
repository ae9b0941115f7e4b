// The results databases the fuzzer found (tests/fuzz/fuzz_results_db.cpp; tests/data/bad-databases/):
// each is refused by the commands that read it with its own message, exit 1, never a crash, an
// uncaught exception or a bare library message (one row per finding), or read as it should be.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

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
    // A stored score naming signal 65 (there are 40): was undefined behaviour in tune (a shift past
    // the mask's 64 bits), and would have read past a table elsewhere.
    {"signal_out_of_range.db", "tune",
     ": run cruise/mc000/runaway, estimator voter: stored score: signal 65 is not one (0 to 39): the database was "
     "altered or damaged (rerun the campaign, or restore the file)\n"},
};

void PrintTo(const Finding& f, std::ostream* os) { *os << f.file; }

// A copy of tests/data/bad-databases/FILE in a folder of its own (a reader may leave -wal/-shm
// files beside it, never in the source tree), removed at the end of the test.
class DatabaseCopy {
 public:
  explicit DatabaseCopy(const std::string& file)
      : dir_(fs::temp_directory_path() / ("fdibench-bad-db-" + std::to_string(::getpid()) + "-" + file)) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy_file(data_path("bad-databases/" + file), dir_ / file);
    path_ = (dir_ / file).string();
  }
  ~DatabaseCopy() { fs::remove_all(dir_); }
  const std::string& path() const { return path_; }
  fs::path scratch(const std::string& name) const { return dir_ / name; }

 private:
  fs::path dir_;
  std::string path_;
};

class BadDatabaseCli : public ::testing::TestWithParam<Finding> {};

TEST_P(BadDatabaseCli, IsRefusedWithItsMessage) {
  const Finding& f = GetParam();
  const DatabaseCopy db(f.file);
  const CliResult r = run_fdibench({f.command, db.path()}, db.scratch("stderr.txt"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "error: " + db.path() + f.message);
}

// A fault case whose name is not UTF-8 (byte 0x96: a Latin-1 file, or an altered database) ended
// `report --format json` with nlohmann's bare type_error 316. Its JSON is written with U+FFFD in
// the byte's place, and is valid JSON.
TEST(BadDatabaseCliJson, ANameThatIsNotUtf8IsWrittenWithTheReplacementCharacter) {
  const DatabaseCopy db("name_not_utf8.db");
  const CliResult r = run_fdibench({"report", db.path(), "--format", "json"}, db.scratch("stderr.txt"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json rows = nlohmann::json::parse(r.out);
  std::vector<std::string> cases;
  for (const auto& row : rows) cases.push_back(row.at("fault_case").get<std::string>());
  EXPECT_EQ(cases, (std::vector<std::string>{"runaway", "\xEF\xBF\xBD" "ault-free", "fault-free"}));
}

INSTANTIATE_TEST_SUITE_P(Fuzzed, BadDatabaseCli, ::testing::ValuesIn(kFindings), [](const auto& info) {
  std::string name = info.param.file;
  return name.substr(0, name.find('.'));
});

}  // namespace bad_database_cli_test
}  // namespace fdi::test
