// The results database: nothing overwritten silently, another campaign refused, a batch stored
// whole or not at all, unreadable files named.
#include <gtest/gtest.h>

#include <cmath>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "fdi/store/results_store.hpp"

namespace fdi {
namespace results_store_test {

namespace fs = std::filesystem;

class ResultsStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / fs::path("fdi-store-" + std::to_string(getpid()) +
                                                 "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    meta_.campaign_file = "c.yaml";
    meta_.campaign_text = "seed: 1\n";
    meta_.hash = campaign_hash(meta_.campaign_text);
    meta_.seed = 1;
    meta_.version = "test";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string db(const std::string& name = "r.db") const { return (dir_ / name).string(); }

  static StoredRun record(const std::string& key, double dtp) {
    StoredRun r;
    r.run_key = key;
    r.flight = "cruise";
    r.sample = "p000";
    r.fault_case = "case-1";
    r.parameters_json = R"({"mass_kg":290000})";
    r.seed = 0xFFFFFFFFFFFFFFFFULL;  // the whole 64-bit range survives
    StoredScore e;
    e.estimator = "aekf";
    e.detected = !std::isnan(dtp);
    e.dtp = dtp;
    e.score_json = R"({"t_detect":31.5})";
    r.estimators = {e};
    r.cpu_s = 0.25;
    return r;
  }

  fs::path dir_;
  CampaignMeta meta_;
};

TEST_F(ResultsStoreTest, StoresAndReadsBackEveryField) {
  {
    ResultsStore store(db(), ResultsStore::Mode::create, meta_);
    store.append({record("cruise/p000/case-1", 0.41), record("cruise/p001/case-1", std::nan(""))});
  }
  ResultsStore store(db(), ResultsStore::Mode::read);
  EXPECT_EQ(store.meta().hash, meta_.hash);
  EXPECT_EQ(store.meta().campaign_text, meta_.campaign_text);
  const auto runs = store.runs();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].run_key, "cruise/p000/case-1");
  EXPECT_EQ(runs[0].seed, 0xFFFFFFFFFFFFFFFFULL);
  EXPECT_EQ(runs[0].parameters_json, R"({"mass_kg":290000})");
  ASSERT_EQ(runs[0].estimators.size(), 1u);
  EXPECT_EQ(runs[0].estimators[0].dtp, 0.41);
  EXPECT_TRUE(runs[0].estimators[0].detected);
  EXPECT_TRUE(std::isnan(runs[1].estimators[0].dtp));
  EXPECT_EQ(runs[1].cpu_s, 0.25);
  EXPECT_EQ(store.stored_run_keys().size(), 2u);
  EXPECT_FALSE(store.finished_at().has_value());
}

TEST_F(ResultsStoreTest, AnExistingDatabaseIsNeverOverwrittenSilently) {
  { ResultsStore store(db(), ResultsStore::Mode::create, meta_); store.append({record("a", 0.1)}); }
  try {
    ResultsStore again(db(), ResultsStore::Mode::create, meta_);
    FAIL() << "created over an existing database";
  } catch (const StoreError& e) {
    EXPECT_EQ(std::string(e.what()), db() + " already exists: pass --resume to complete that campaign, or "
                                            "--force to delete it and start again");
  }
  {
    ResultsStore resumed(db(), ResultsStore::Mode::resume, meta_);
    EXPECT_EQ(resumed.stored_run_keys(), std::set<std::string>{"a"});
  }
  ResultsStore forced(db(), ResultsStore::Mode::force, meta_);
  EXPECT_TRUE(forced.stored_run_keys().empty());
}

TEST_F(ResultsStoreTest, ResumingAnotherCampaignIsRefused) {
  { ResultsStore store(db(), ResultsStore::Mode::create, meta_); }
  CampaignMeta other = meta_;
  other.campaign_text = "seed: 2\n";
  other.hash = campaign_hash(other.campaign_text);
  try {
    ResultsStore store(db(), ResultsStore::Mode::resume, other);
    FAIL();
  } catch (const StoreError& e) {
    EXPECT_EQ(std::string(e.what()), db() + " holds another campaign (hash " + meta_.hash + ", this one " + other.hash +
                                         "): it cannot be resumed; use another --db, or --force to delete it");
  }
}

TEST_F(ResultsStoreTest, ABatchIsStoredWholeOrNotAtAll) {
  ResultsStore store(db(), ResultsStore::Mode::create, meta_);
  store.append({record("a", 0.1)});
  // The second run of this batch repeats a stored key: the first must not be kept either.
  EXPECT_THROW(store.append({record("b", 0.2), record("a", 0.3)}), StoreError);
  EXPECT_EQ(store.stored_run_keys(), std::set<std::string>{"a"});
  store.append({record("b", 0.2)});
  EXPECT_EQ(store.stored_run_keys().size(), 2u);
}

TEST_F(ResultsStoreTest, UnreadableFilesAreNamed) {
  {
    std::ofstream(db("junk.db")) << "this is not a database, just some text that is long enough to have a header";
  }
  try {
    ResultsStore store(db("junk.db"), ResultsStore::Mode::read);
    FAIL();
  } catch (const StoreError& e) {
    EXPECT_EQ(std::string(e.what()), db("junk.db") + ": not a results database (the file is not SQLite)");
  }
  try {
    ResultsStore store(db("missing.db"), ResultsStore::Mode::read);
    FAIL();
  } catch (const StoreError& e) {
    EXPECT_EQ(std::string(e.what()), db("missing.db") + ": no such results database");
  }
}

TEST_F(ResultsStoreTest, FinishedCampaignsAreMarked) {
  ResultsStore store(db(), ResultsStore::Mode::create, meta_);
  store.mark_finished("2026-12-13T10:00:00Z");
  EXPECT_EQ(store.finished_at().value_or(""), "2026-12-13T10:00:00Z");
}

}  // namespace results_store_test
}  // namespace fdi
