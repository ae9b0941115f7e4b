#pragma once
// The databases of the test campaigns (tests/data/campaigns/), written by `fdibench run` as a user
// runs it, for the tests of the commands that read databases; among them the small campaign's
// (small.yaml: 6 cruise samples x Van Eykeren & Chu case 3 and fault-free x aekf, ekf, voter, one
// stored history per fault case), which several suites share.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/cli_runner.hpp"

namespace fdi::test {

// Runs tests/data/campaigns/NAME.yaml into dir/NAME.db as a user does; returns the database's
// path ("" and a test failure if the run fails).
inline std::string campaign_db(const std::filesystem::path& dir, const std::string& name) {
  const std::string db = (dir / (name + ".db")).string();
  const CliResult r = run_fdibench({"run", data_path("campaigns/" + name + ".yaml"), "--db", db, "--quiet", "--force"},
                                   dir / "run-stderr.txt");
  if (r.exit_code != 0) {
    ADD_FAILURE() << "fdibench run " << name << ".yaml failed: " << r.err;
    return "";
  }
  return db;
}

// The small campaign's database, in dir/small.db.
inline std::string small_campaign_db(const std::filesystem::path& dir) { return campaign_db(dir, "small"); }

// The same database written once per test process (the suites that only read it share it), in
// its own temporary folder, removed when the process ends.
inline const std::string& shared_small_campaign_db() {
  struct Db {
    std::filesystem::path dir;
    std::string path;
    Db() : dir(std::filesystem::temp_directory_path() / ("fdibench-small-db-" + std::to_string(::getpid()))) {
      std::filesystem::remove_all(dir);
      std::filesystem::create_directories(dir);
      path = small_campaign_db(dir);
    }
    ~Db() { std::filesystem::remove_all(dir); }
  };
  static const Db db;
  return db.path;
}

// A suite that reads one test campaign's database (Suite::kCampaign, a name in
// tests/data/campaigns/), written once for the suite in a temporary folder of its own, removed
// after the suite: class X : public CampaignDbSuite<X> { ... static constexpr const char*
// kCampaign = "two-flights"; }.
template <class Suite>
class CampaignDbSuite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string suite = ::testing::UnitTest::GetInstance()->current_test_suite()->name();
    dir_ = new std::filesystem::path(std::filesystem::temp_directory_path() /
                                     ("fdibench-" + suite + "-" + std::to_string(::getpid())));
    std::filesystem::remove_all(*dir_);
    std::filesystem::create_directories(*dir_);
    db_ = new std::string(campaign_db(*dir_, Suite::kCampaign));
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete dir_;
    delete db_;
  }
  CliResult run(const std::vector<std::string>& args) { return run_fdibench(args, *dir_ / "stderr.txt"); }

  static inline std::filesystem::path* dir_ = nullptr;
  static inline std::string* db_ = nullptr;
};

}  // namespace fdi::test
