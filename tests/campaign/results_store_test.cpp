// The results database: nothing overwritten silently, --force deleting fdibench results only, a
// second writer refused, another campaign refused, a batch stored whole or not at all, unreadable
// files named; a truncated, overwritten or newer-schema database, or another program's SQLite
// file, refused with its own message and left unchanged.
#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>

#include <sqlite3.h>

#include <fmt/format.h>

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

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const StoreError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST_F(ResultsStoreTest, ForceDeletesOnlyAResultsDatabase) {
  // A user's file, a directory (empty or not) and another program's SQLite database given as --db:
  // each refused with its reason, and left as it was.
  std::ofstream(db("precious.csv")) << "t,alpha\n0,1\n";
  fs::create_directories(dir_ / "empty");
  fs::create_directories(dir_ / "full");
  std::ofstream(dir_ / "full" / "x") << "x";
  sqlite3* other = nullptr;
  ASSERT_EQ(sqlite3_open(db("other.sqlite").c_str(), &other), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(other, "CREATE TABLE t (x); INSERT INTO t VALUES (1);", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(other);
  const auto force = [&](const std::string& p) { return [p, this] { ResultsStore s(p, ResultsStore::Mode::force, meta_); }; };
  EXPECT_EQ(error_of(force(db("precious.csv"))),
            db("precious.csv") + " is not an fdibench results database (the file is not SQLite): --force deletes only "
                                 "those; nothing was removed. Choose another --db");
  EXPECT_EQ(error_of(force(db("other.sqlite"))),
            db("other.sqlite") + " is not an fdibench results database (a SQLite database without fdibench's "
                                 "campaign record): --force deletes only those; nothing was removed. Choose another --db");
  for (const char* d : {"empty", "full"}) {
    EXPECT_EQ(error_of(force(db(d))), db(d) + " is a directory, not a results database: name the database file (e.g. " +
                                          db(d) + "/NAME.db)");
  }
  std::ifstream csv(db("precious.csv"));
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(csv), {}), "t,alpha\n0,1\n");
  EXPECT_TRUE(fs::is_directory(dir_ / "empty"));
  EXPECT_TRUE(fs::exists(dir_ / "full" / "x"));
  EXPECT_GT(fs::file_size(db("other.sqlite")), 0u);
  // Without --force, the same files are named as what they are, not as a campaign to resume.
  EXPECT_EQ(error_of([&] { ResultsStore s(db("precious.csv"), ResultsStore::Mode::create, meta_); }),
            db("precious.csv") + " already exists and is not an fdibench results database (the file is not SQLite): "
                                 "choose another --db");
  EXPECT_EQ(error_of([&] { ResultsStore s(db("empty"), ResultsStore::Mode::resume, meta_); }),
            db("empty") + " is a directory, not a results database: name the database file (e.g. " + db("empty") +
                "/NAME.db)");
}

TEST_F(ResultsStoreTest, ASecondWriterIsRefusedWhileTheFirstHoldsTheDatabase) {
  ResultsStore first(db(), ResultsStore::Mode::create, meta_);
  first.append({record("a", 0.1)});
  const std::string in_use = db() + " is being written by another fdibench process (a run, --resume or merge): wait "
                                    "for it to end, or use another --db";
  EXPECT_EQ(error_of([&] { ResultsStore s(db(), ResultsStore::Mode::resume, meta_); }), in_use);
  EXPECT_EQ(error_of([&] { ResultsStore s(db(), ResultsStore::Mode::force, meta_); }), in_use);
  // Readers are not writers: a report while the campaign runs reads what is committed.
  EXPECT_EQ(ResultsStore(db(), ResultsStore::Mode::read).stored_run_keys(), std::set<std::string>{"a"});
  first.append({record("b", 0.2)});  // the refused ones changed nothing
  EXPECT_EQ(first.stored_run_keys().size(), 2u);
}

TEST_F(ResultsStoreTest, TheLockGoesWithTheStore) {
  { ResultsStore first(db(), ResultsStore::Mode::create, meta_); first.append({record("a", 0.1)}); }
  ResultsStore resumed(db(), ResultsStore::Mode::resume, meta_);
  EXPECT_EQ(resumed.stored_run_keys(), std::set<std::string>{"a"});
}

TEST_F(ResultsStoreTest, AnUnwritableDirectoryIsNamed) {
  // /sys takes no new files, not even root's (the tests run as root in CI, for whom a chmod'ed
  // directory would be writable).
  if (!fs::is_directory("/sys")) GTEST_SKIP() << "no /sys on this machine";
  const std::string e = error_of([] { ResultsStore s("/sys/fdibench-results.db", ResultsStore::Mode::create, {}); });
  const std::string prefix = "/sys/fdibench-results.db: cannot create or open the results database for writing: ";
  ASSERT_EQ(e.substr(0, prefix.size()), prefix);
  // sysfs refuses the file itself (EACCES); mounted read-only in a container, the mount does (EROFS).
  EXPECT_TRUE(e.substr(prefix.size()) == std::strerror(EACCES) || e.substr(prefix.size()) == std::strerror(EROFS)) << e;
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

TEST_F(ResultsStoreTest, ADamagedDatabaseIsRefusedNeverResumed) {
  {
    ResultsStore store(db(), ResultsStore::Mode::create, meta_);
    std::vector<StoredRun> batch;
    for (int i = 0; i < 400; ++i) {
      StoredRun r = record(fmt::format("cruise/p{:03d}/case-1", i), 0.1 * i);
      r.history_csv = std::string(500, 'h');  // pages enough that the middle of the file is data
      batch.push_back(r);
    }
    store.append(batch);
  }  // closed: the WAL is checkpointed into the file
  const std::string good = bytes_of(db());
  ASSERT_GT(good.size(), 64u * 4096u);
  const std::string damaged_prefix = ": the results database is damaged (truncated, or overwritten in part; SQLite: database disk "
                                     "image is malformed";
  const std::string damaged_suffix = "): its results cannot be trusted; run the campaign again into a new --db";
  const auto is_damaged = [&](const std::string& path, const std::string& e) {
    return e.rfind(path + damaged_prefix, 0) == 0 && e.size() > damaged_suffix.size() &&
           e.compare(e.size() - damaged_suffix.size(), damaged_suffix.size(), damaged_suffix) == 0;
  };
  // Truncated, as by a full disk or a copy cut short.
  write_bytes(db("truncated.db"), good.substr(0, good.size() / 2));
  for (const auto mode : {ResultsStore::Mode::read, ResultsStore::Mode::resume}) {
    const std::string e = error_of([&] {
      ResultsStore s(db("truncated.db"), mode, meta_);
      s.runs();
    });
    EXPECT_TRUE(is_damaged(db("truncated.db"), e)) << e;
  }
  // One page in the middle overwritten: resuming checks the file whole first and adds nothing; a
  // reader finds it on the damaged page, as an error.
  std::string overwritten = good;
  const std::size_t page = overwritten.size() / 2 / 4096 * 4096;
  overwritten.replace(page, 4096, std::string(4096, '\xff'));
  write_bytes(db("overwritten.db"), overwritten);
  const std::string on_resume = error_of([&] { ResultsStore s(db("overwritten.db"), ResultsStore::Mode::resume, meta_); });
  EXPECT_TRUE(is_damaged(db("overwritten.db"), on_resume)) << on_resume;
  EXPECT_NE(on_resume.find("quick_check: "), std::string::npos) << on_resume;
  EXPECT_EQ(bytes_of(db("overwritten.db")), overwritten);
  const std::string on_read = error_of([&] { ResultsStore(db("overwritten.db"), ResultsStore::Mode::read).runs(); });
  EXPECT_TRUE(is_damaged(db("overwritten.db"), on_read)) << on_read;
  // The header overwritten with garbage: not SQLite any more.
  std::string header = good;
  header.replace(0, 100, std::string(100, 'x'));
  write_bytes(db("header.db"), header);
  EXPECT_EQ(error_of([&] { ResultsStore s(db("header.db"), ResultsStore::Mode::read); }),
            db("header.db") + ": not a results database (the file is not SQLite)");
}

TEST_F(ResultsStoreTest, ANewerSchemaIsRefusedUnchanged) {
  { ResultsStore store(db(), ResultsStore::Mode::create, meta_); store.append({record("a", 0.1)}); }
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(db().c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, "PRAGMA journal_mode=DELETE; UPDATE campaign SET value = '7' WHERE key = 'schema_version'",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(raw);
  const std::string before = bytes_of(db());
  const std::string newer = db() + " was written by a newer fdibench (results schema version 7; this one reads versions 1 "
                                   "to 2): read or resume it with that version; nothing was changed";
  EXPECT_EQ(error_of([&] { ResultsStore s(db(), ResultsStore::Mode::read); }), newer);
  EXPECT_EQ(error_of([&] { ResultsStore s(db(), ResultsStore::Mode::resume, meta_); }), newer);
  EXPECT_EQ(bytes_of(db()), before);
  ASSERT_EQ(sqlite3_open(db().c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, "UPDATE campaign SET value = 'two' WHERE key = 'schema_version'", nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(raw);
  EXPECT_EQ(error_of([&] { ResultsStore s(db(), ResultsStore::Mode::read); }),
            db() + ": results schema version 'two' is not one this fdibench knows (it reads versions 1 to 2)");
}

TEST_F(ResultsStoreTest, AStoredSeedThatIsNotAWholeNumberIsNamed) {
  { ResultsStore store(db(), ResultsStore::Mode::create, meta_); store.append({record("a", 0.1)}); }
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(db().c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, "UPDATE runs SET seed = '12x'", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(raw);
  const ResultsStore store(db(), ResultsStore::Mode::read);
  EXPECT_EQ(error_of([&] { (void)store.runs(); }),
            db() + ": the stored run seed '12x' is not a whole number: the database was altered or damaged");
  ASSERT_EQ(sqlite3_open(db().c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, "UPDATE campaign SET value = '' WHERE key = 'seed'", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(raw);
  EXPECT_EQ(error_of([&] { ResultsStore s(db(), ResultsStore::Mode::read); }),
            db() + ": the stored campaign seed '' is not a whole number: the database was altered or damaged");
}

TEST_F(ResultsStoreTest, ResumingAnotherProgramsDatabaseChangesNothing) {
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(db("other.sqlite").c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, "CREATE TABLE t (x); INSERT INTO t VALUES (1);", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(raw);
  const std::string before = bytes_of(db("other.sqlite"));
  EXPECT_EQ(error_of([&] { ResultsStore s(db("other.sqlite"), ResultsStore::Mode::resume, meta_); }),
            db("other.sqlite") + ": a SQLite database, but not fdibench results (no campaign record)");
  EXPECT_EQ(bytes_of(db("other.sqlite")), before);  // no campaign table added, no WAL mode set
}

TEST_F(ResultsStoreTest, TheCampaignFilesAreStoredByteForByte) {
  meta_.files = {{"c.yaml", "seed: 1\n"}, {"data/recorded.csv", std::string("t,x\n0,\xe9\xff\x00z\n", 11)}};
  { ResultsStore store(db(), ResultsStore::Mode::create, meta_); }
  EXPECT_EQ(ResultsStore(db(), ResultsStore::Mode::read).meta().files, meta_.files);  // not UTF-8, a NUL: kept
}

TEST_F(ResultsStoreTest, AVersionOneDatabaseIsReadAndMigratedWhenResumed) {
  // Version 1 had no files table: made here from a version-2 database, as a version-1 fdibench left it.
  { ResultsStore store(db(), ResultsStore::Mode::create, meta_); store.append({record("a", 0.1)}); }
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(db().c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, "DROP TABLE files; UPDATE campaign SET value = '1' WHERE key = 'schema_version'", nullptr,
                         nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(raw);
  {
    ResultsStore old(db(), ResultsStore::Mode::read);
    EXPECT_TRUE(old.meta().files.empty());
    EXPECT_EQ(old.stored_run_keys(), std::set<std::string>{"a"});
  }
  meta_.files = {{"c.yaml", "seed: 1\n"}};
  {
    ResultsStore resumed(db(), ResultsStore::Mode::resume, meta_);
    resumed.append({record("b", 0.2)});
  }
  ResultsStore migrated(db(), ResultsStore::Mode::read);
  EXPECT_EQ(migrated.meta().files, meta_.files);  // the resumed campaign's files: the same hash
  EXPECT_EQ(migrated.stored_run_keys().size(), 2u);
  ASSERT_EQ(sqlite3_open(db().c_str(), &raw), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(raw, "SELECT value FROM campaign WHERE key = 'schema_version'", -1, &s, nullptr), SQLITE_OK);
  ASSERT_EQ(sqlite3_step(s), SQLITE_ROW);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(sqlite3_column_text(s, 0))), "2");
  sqlite3_finalize(s);
  sqlite3_close(raw);
}

TEST_F(ResultsStoreTest, AFailedMergeLeavesNoOutputAndAnExistingOneIsRefused) {
  CampaignMeta shard1 = meta_, shard2 = meta_;
  shard1.shard = "1/2";
  shard2.shard = "2/2";
  { ResultsStore s(db("s1.db"), ResultsStore::Mode::create, shard1); s.append({record("a", 0.1)}); }
  { ResultsStore s(db("s2.db"), ResultsStore::Mode::create, shard2); s.append({record("a", 0.2)}); }
  // The same run in both shards: refused after the first was copied, and nothing is left.
  EXPECT_EQ(error_of([&] { merge_results(db("out.db"), {db("s1.db"), db("s2.db")}); }),
            db("s2.db") + ": run a is also in another input");
  for (const char* f : {"out.db", "out.db.partial", "out.db.partial-wal", "out.db.partial-shm"})
    EXPECT_FALSE(fs::exists(db(f))) << f;
  std::ofstream(db("out.db")) << "mine";
  EXPECT_EQ(error_of([&] { merge_results(db("out.db"), {db("s1.db")}); }),
            db("out.db") + " already exists: merge creates a new database; remove it or name another");
  EXPECT_EQ(bytes_of(db("out.db")), "mine");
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
