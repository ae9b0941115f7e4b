// The campaign engine's promises, on a small campaign (6 cruise samples x 2 fault cases x 3
// estimators): results independent of the thread count, of an interruption and resume, and of
// sharding and merging; failures stored with their reason; stored scores that read back exactly.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "fdi/runner/campaign_runner.hpp"
#include "fdi/runner/loaded_campaign.hpp"
#include "fdi/store/report.hpp"
#include "fdi/store/score_json.hpp"
#include "test_support.hpp"

namespace fdi {
namespace campaign_runner_test {

namespace fs = std::filesystem;

class CampaignRunnerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    campaign_ = new LoadedCampaign(load_campaign(test::data_path("campaigns/small.yaml")));
    table_ = new RunTable(build_run_table(campaign_->spec));
  }
  static void TearDownTestSuite() {
    delete campaign_;
    delete table_;
  }
  void SetUp() override {
    // Unique per process: two test runs on one machine must not share it.
    dir_ = fs::temp_directory_path() / ("fdi-runner-" + std::to_string(getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { if (!::testing::Test::HasFailure()) fs::remove_all(dir_); }

  CampaignMeta meta(const std::string& shard = "") const {
    CampaignMeta m;
    m.campaign_file = campaign_->spec.file;
    m.campaign_text = campaign_->resolved_text;
    m.hash = campaign_hash(m.campaign_text);
    m.seed = campaign_->spec.seed;
    m.shard = shard;
    return m;
  }
  // Runs `table` into a new or resumed database; returns its results digest.
  std::string run(const std::string& name, const RunTable& table, int threads, ResultsStore::Mode mode,
                  const std::string& shard = "") {
    ResultsStore store((dir_ / name).string(), mode, meta(shard));
    RunnerOptions o;
    o.threads = threads;
    o.batch_runs = 3;
    const CampaignSummary s = run_campaign(*campaign_, table, store, o);
    EXPECT_EQ(s.failed, 0u);
    return store.results_digest();
  }

  static LoadedCampaign* campaign_;
  static RunTable* table_;
  fs::path dir_;
};
LoadedCampaign* CampaignRunnerTest::campaign_ = nullptr;
RunTable* CampaignRunnerTest::table_ = nullptr;

TEST_F(CampaignRunnerTest, ResultsDoNotDependOnThreadsResumeOrShards) {
  const std::string one = run("one.db", *table_, 1, ResultsStore::Mode::create);
  EXPECT_EQ(run("two.db", *table_, 2, ResultsStore::Mode::create), one);
  // An interrupted campaign: half of its flight samples stored, then resumed.
  run("resumed.db", shard_of(*table_, 1, 2), 2, ResultsStore::Mode::create);
  {
    ResultsStore partial((dir_ / "resumed.db").string(), ResultsStore::Mode::read);
    EXPECT_EQ(partial.stored_run_keys().size(), table_->runs.size() / 2);
  }
  EXPECT_EQ(run("resumed.db", *table_, 2, ResultsStore::Mode::resume), one);
  // Shards into their own databases, merged.
  run("s1.db", shard_of(*table_, 1, 2), 1, ResultsStore::Mode::create, "1/2");
  run("s2.db", shard_of(*table_, 2, 2), 1, ResultsStore::Mode::create, "2/2");
  merge_results((dir_ / "merged.db").string(), {(dir_ / "s1.db").string(), (dir_ / "s2.db").string()});
  const ResultsStore merged((dir_ / "merged.db").string(), ResultsStore::Mode::read);
  EXPECT_EQ(merged.results_digest(), one);
  EXPECT_EQ(merged.runs().size(), table_->runs.size());
}

TEST_F(CampaignRunnerTest, EveryRunIsStoredWithItsScoresAndOneHistoryPerFaultCase) {
  run("r.db", *table_, 2, ResultsStore::Mode::create);
  const ResultsStore store((dir_ / "r.db").string(), ResultsStore::Mode::read);
  const auto runs = store.runs();
  ASSERT_EQ(runs.size(), 12u);
  int histories = 0;
  for (const auto& r : runs) {
    EXPECT_TRUE(r.ok) << r.run_key << ": " << r.error;
    ASSERT_EQ(r.estimators.size(), campaign_->estimators.size());
    for (const auto& e : r.estimators) {
      // The stored JSON reads back to a score that writes the same text: nothing lost.
      EXPECT_EQ(score_to_json(score_from_json(e.score_json)), e.score_json);
    }
    if (!r.history_csv.empty()) ++histories;
  }
  EXPECT_EQ(histories, 2);  // histories: {per_fault_case: 1}
  // The fault case's runs are scored against its fault; the fault-free ones as fault-free.
  const auto records = analysis_records(store);
  for (const auto& rec : records) EXPECT_EQ(rec.outcome.fault_free, rec.fault_case == "fault-free") << rec.fault_case;
}

TEST_F(CampaignRunnerTest, AFailedFlightIsStoredWithItsReasonAndTheCampaignGoesOn) {
  // A sample whose dispersed speed cannot be trimmed: its runs fail, the others run.
  RunTable t = *table_;
  t.samples.set_values(0, {{"mach", 0.05}});
  ResultsStore store((dir_ / "f.db").string(), ResultsStore::Mode::create, meta());
  RunnerOptions o;
  o.threads = 2;
  const CampaignSummary s = run_campaign(*campaign_, t, store, o);
  EXPECT_EQ(s.failed, 2u);
  EXPECT_EQ(s.ran, 12u);
  const auto r = store.run("cruise/p000/fault-free");
  ASSERT_TRUE(r.has_value());
  EXPECT_FALSE(r->ok);
  EXPECT_FALSE(r->error.empty());
  const auto rows = report_rows(store);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.front().failed, 1);
}

}  // namespace campaign_runner_test
}  // namespace fdi
