#include "fdi/store/results_store.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <cmath>
#include <filesystem>
#include <limits>

#include <fmt/format.h>

#include "database_file.hpp"
#include "fdi/store/sqlite_transaction.hpp"
#include "fdi/store/utc_time.hpp"
#include "fdi/models/fnv1a.hpp"

namespace fdi {
namespace {

// 1: campaign, runs, scores, histories, timing. 2: + files (the campaign's files apart, for
// replay). A version-1 database is read as it is and migrated when resumed (migrate_schema).
constexpr int kSchemaVersion = 2;
constexpr int kOldestSchemaVersion = 1;

// A whole number the database stores as text (a seed, which SQLite's integers could not hold
// above 2^63): an altered or damaged record is refused by name, never read as 0 or thrown as a
// bare std::invalid_argument.
std::uint64_t stored_whole_number(sqlite3* db, const char* what, const std::string& text) {
  std::uint64_t v = 0;
  const char* end = text.data() + text.size();
  const auto [stop, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || stop != end) {
    const char* file = sqlite3_db_filename(db, "main");
    throw StoreError(fmt::format("{}: the stored {} '{}' is not a whole number: the database was altered or damaged",
                                 file && *file ? file : "results database", what, text));
  }
  return v;
}

// RAII prepared statement.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK) {
      throw_sqlite(db, sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, const std::string& s) {
    sqlite3_bind_text(stmt_, i, s.data(), static_cast<int>(s.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int i, double v) {
    sqlite3_bind_double(stmt_, i, v);
    return *this;
  }
  Statement& bind_blob(int i, const std::string& s) {  // bytes as they are, UTF-8 or not
    sqlite3_bind_blob(stmt_, i, s.data(), static_cast<int>(s.size()), SQLITE_TRANSIENT);
    return *this;
  }
  std::string blob(int col) const {
    const void* p = sqlite3_column_blob(stmt_, col);
    return p ? std::string(static_cast<const char*>(p), static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col)))
             : std::string();
  }
  Statement& bind_int(int i, std::int64_t v) {
    sqlite3_bind_int64(stmt_, i, v);
    return *this;
  }
  bool step() {  // true: a row is available
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw_sqlite(db_, sqlite3_errmsg(db_));
  }
  void reset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  std::string text(int col) const {
    const unsigned char* p = sqlite3_column_text(stmt_, col);
    return p ? std::string(reinterpret_cast<const char*>(p), static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col)))
             : std::string();
  }
  double real(int col) const { return sqlite3_column_double(stmt_, col); }
  std::int64_t integer(int col) const { return sqlite3_column_int64(stmt_, col); }
  std::uint64_t whole_number(int col, const char* what) const { return stored_whole_number(db_, what, text(col)); }
  bool is_null(int col) const { return sqlite3_column_type(stmt_, col) == SQLITE_NULL; }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS campaign (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS runs (
  run_key TEXT PRIMARY KEY, flight TEXT NOT NULL, sample TEXT NOT NULL, fault_case TEXT NOT NULL,
  parameters TEXT NOT NULL, seed TEXT NOT NULL, ok INTEGER NOT NULL, error TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS scores (
  run_key TEXT NOT NULL, estimator TEXT NOT NULL, detected INTEGER NOT NULL, missed INTEGER NOT NULL,
  late INTEGER NOT NULL, false_alarm INTEGER NOT NULL, isolation_ok INTEGER NOT NULL, dtp REAL,
  score TEXT NOT NULL, PRIMARY KEY (run_key, estimator));
CREATE TABLE IF NOT EXISTS histories (run_key TEXT PRIMARY KEY, csv TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS timing (run_key TEXT PRIMARY KEY, cpu_s REAL NOT NULL);
CREATE TABLE IF NOT EXISTS files (ordinal INTEGER PRIMARY KEY, path TEXT NOT NULL, text BLOB NOT NULL);
)sql";

}  // namespace

std::string campaign_hash(const std::string& text) { return fmt::format("{:016x}", fnv1a64(text)); }

namespace {

std::optional<std::string> campaign_value(sqlite3* db, const std::string& key) {
  Statement s(db, "SELECT value FROM campaign WHERE key = ?1");
  s.bind(1, key);
  if (s.step()) return s.text(0);
  return std::nullopt;
}

std::int64_t count_of(sqlite3* db, const char* sql) {
  Statement s(db, sql);
  s.step();
  return s.integer(0);
}  // finalized: an open statement would hold a read transaction

bool has_table(sqlite3* db, const std::string& name) {
  Statement s(db, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = ?1");
  s.bind(1, name);
  s.step();
  return s.integer(0) > 0;
}

std::vector<std::pair<std::string, std::string>> stored_files(sqlite3* db) {
  std::vector<std::pair<std::string, std::string>> files;
  if (!has_table(db, "files")) return files;  // schema version 1
  Statement s(db, "SELECT path, text FROM files ORDER BY ordinal");
  while (s.step()) files.emplace_back(s.text(0), s.blob(1));
  return files;
}

void store_files(sqlite3* db, const std::vector<std::pair<std::string, std::string>>& files) {
  Statement put(db, "INSERT INTO files (ordinal, path, text) VALUES (?1, ?2, ?3)");
  for (std::size_t i = 0; i < files.size(); ++i) {
    put.bind_int(1, static_cast<std::int64_t>(i)).bind(2, files[i].first).bind_blob(3, files[i].second);
    put.step();
    put.reset();
  }
}

// Refuses a database this fdibench cannot read, before anything is written to it.
void check_schema_version(const std::string& path, const std::optional<std::string>& stored) {
  int version = 0;
  try {
    version = stored ? std::stoi(*stored) : 0;
  } catch (const std::exception&) {
  }
  if (version >= kOldestSchemaVersion && version <= kSchemaVersion && stored == std::to_string(version)) return;
  if (version > kSchemaVersion) {
    throw StoreError(fmt::format(
        "{} was written by a newer fdibench (results schema version {}; this one reads versions 1 to {}): read "
        "or resume it with that version; nothing was changed",
        path, version, kSchemaVersion));
  }
  throw StoreError(fmt::format(
      "{}: results schema version '{}' is not one this fdibench knows (it reads versions 1 to {})", path,
      stored.value_or("none"), kSchemaVersion));
}

// A resumed database is checked whole before runs are added to it: a damaged one (truncated,
// overwritten in part) would otherwise be found only when the report reads the damaged pages.
void check_intact(sqlite3* db) {
  Statement s(db, "PRAGMA quick_check(1)");  // the first problem is enough to refuse it
  if (!s.step() || s.text(0) == "ok") return;
  std::string first = s.text(0);
  std::replace(first.begin(), first.end(), '\n', ' ');
  throw_sqlite(db, "database disk image is malformed; quick_check: " + first);
}

}  // namespace

ResultsStore::ResultsStore(const std::string& path, Mode mode, const CampaignMeta& meta)
    : path_(path), meta_(meta) {
  namespace fs = std::filesystem;
  database_file::check_is_file_path(path);
  const bool exists = fs::exists(path);
  if (mode == Mode::create && exists) {
    std::string why;
    if (!database_file::is_results_database(path, why)) {
      throw StoreError(fmt::format("{} already exists and is not an fdibench results database ({}): choose another --db",
                                   path, why));
    }
    throw StoreError(fmt::format(
        "{} already exists: pass --resume to complete that campaign, or --force to delete it and start again",
        path));
  }
  if (mode == Mode::read && !exists) throw StoreError(fmt::format("{}: no such results database", path));
  if (mode == Mode::force) database_file::remove_results_database(path);
  if (mode != Mode::read) lock_ = std::make_unique<database_file::WriterLock>(path);
  const int flags = mode == Mode::read ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw StoreError(fmt::format("{}: cannot open the results database: {}", path, why));
  }
  sqlite3_busy_timeout(db_, 5000);
  if (const char* delay = std::getenv("FDIBENCH_TEST_COMMIT_DELAY_MS"); delay && mode != Mode::read)
    commit_delay_ms_ = std::max(0, std::atoi(delay));
  try {
    // Runs are appended and read in key order: 1 MB of page cache (half the default) keeps the
    // memory of a large campaign flat at no measurable cost (bench/README.md, peak_rss). Inside
    // the try: on a file that is not a database this already fails, and the connection is closed.
    exec("PRAGMA cache_size=-1024");
    open_campaign(mode, meta);
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

void ResultsStore::open_campaign(Mode mode, const CampaignMeta& meta) {
  // A file that is not a database fails here, on the first read of its header.
  const bool fresh = count_of(db_, "SELECT count(*) FROM sqlite_master") == 0;
  if (fresh && mode == Mode::read) throw StoreError(fmt::format("{}: an empty database, not fdibench results", path_));
  if (!fresh) {
    // Every check before anything is written: another program's SQLite file, a newer fdibench's
    // database, a damaged one, another campaign or shard are refused unchanged.
    read_campaign_record();
    if (mode == Mode::resume) check_resumable(meta);
  }
  if (mode == Mode::read) return;
  exec("PRAGMA journal_mode=WAL");
  exec("PRAGMA synchronous=NORMAL");
  exec(kSchema);
  if (fresh) {
    write_campaign_record(meta);
  } else {
    migrate_schema(meta);
  }
}

void ResultsStore::read_campaign_record() {
  if (!has_table(db_, "campaign") || !campaign_value(db_, "hash")) {
    throw StoreError(fmt::format("{}: a SQLite database, but not fdibench results (no campaign record)", path_));
  }
  check_schema_version(path_, campaign_value(db_, "schema_version"));
  meta_.campaign_file = campaign_value(db_, "campaign_file").value_or("");
  meta_.campaign_text = campaign_value(db_, "campaign_text").value_or("");
  meta_.hash = *campaign_value(db_, "hash");
  meta_.seed = stored_whole_number(db_, "campaign seed", campaign_value(db_, "seed").value_or("0"));
  meta_.version = campaign_value(db_, "version").value_or("");
  meta_.shard = campaign_value(db_, "shard").value_or("");
  meta_.files = stored_files(db_);
}

void ResultsStore::check_resumable(const CampaignMeta& resumed) const {
  check_intact(db_);
  if (meta_.hash != resumed.hash) {
    throw StoreError(fmt::format(
        "{} holds another campaign (hash {}, this one {}): it cannot be resumed; use another --db, or "
        "--force to delete it",
        path_, meta_.hash, resumed.hash));
  }
  if (meta_.shard != resumed.shard) {
    throw StoreError(fmt::format("{} holds shard '{}', not '{}'", path_, meta_.shard, resumed.shard));
  }
}

void ResultsStore::write_campaign_record(const CampaignMeta& meta) {
  SqliteTransaction transaction(db_);
  Statement put(db_, "INSERT INTO campaign (key, value) VALUES (?1, ?2)");
  const std::pair<const char*, std::string> rows[] = {
      {"schema_version", std::to_string(kSchemaVersion)},
      {"campaign_file", meta.campaign_file},
      {"campaign_text", meta.campaign_text},
      {"hash", meta.hash},
      {"seed", std::to_string(meta.seed)},
      {"version", meta.version},
      {"shard", meta.shard},
      {"started_utc", utc_now()}};
  for (const auto& [k, v] : rows) {
    put.bind(1, std::string(k)).bind(2, v);
    put.step();
    put.reset();
  }
  store_files(db_, meta.files);
  transaction.commit();
}

void ResultsStore::migrate_schema(const CampaignMeta& resumed) {
  if (campaign_value(db_, "schema_version") == std::to_string(kSchemaVersion)) return;
  // 1 -> 2: the files table exists now (kSchema). Its texts are those of the campaign being
  // resumed: the hashes are equal, so the files are the ones the stored runs were made with.
  SqliteTransaction transaction(db_);
  if (meta_.files.empty()) {
    store_files(db_, resumed.files);
    meta_.files = resumed.files;
  }
  Statement s(db_, "UPDATE campaign SET value = ?1 WHERE key = 'schema_version'");
  s.bind(1, std::to_string(kSchemaVersion));
  s.step();
  transaction.commit();
}

ResultsStore::~ResultsStore() { sqlite3_close(db_); }

void ResultsStore::exec(const std::string& sql) const { sqlite_exec(db_, sql); }

std::set<std::string> ResultsStore::stored_run_keys() const {
  std::set<std::string> keys;
  Statement s(db_, "SELECT run_key FROM runs");
  while (s.step()) keys.insert(s.text(0));
  return keys;
}

std::vector<bool> ResultsStore::stored_runs(std::size_t n, const std::function<std::string(std::size_t)>& key) const {
  std::vector<bool> out(n, false);
  {
    Statement any(db_, "SELECT 1 FROM runs LIMIT 1");
    if (!any.step()) return out;  // a new database: nothing to look up
  }
  Statement s(db_, "SELECT 1 FROM runs WHERE run_key = ?1");
  for (std::size_t i = 0; i < n; ++i) {
    s.bind(1, key(i));
    out[i] = s.step();
    s.reset();
  }
  return out;
}

void ResultsStore::append(const std::vector<StoredRun>& batch) {
  if (batch.empty()) return;
  SqliteTransaction transaction(db_, "BEGIN IMMEDIATE");
  {
    Statement run(db_,
                  "INSERT INTO runs (run_key, flight, sample, fault_case, parameters, seed, ok, error) "
                  "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
    Statement score(db_,
                    "INSERT INTO scores (run_key, estimator, detected, missed, late, false_alarm, isolation_ok, "
                    "dtp, score) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)");
    Statement hist(db_, "INSERT INTO histories (run_key, csv) VALUES (?1, ?2)");
    Statement time(db_, "INSERT INTO timing (run_key, cpu_s) VALUES (?1, ?2)");
    for (const StoredRun& r : batch) {
      run.bind(1, r.run_key).bind(2, r.flight).bind(3, r.sample).bind(4, r.fault_case).bind(5, r.parameters_json);
      run.bind(6, std::to_string(r.seed)).bind_int(7, r.ok ? 1 : 0).bind(8, r.error);
      run.step();
      run.reset();
      for (const StoredScore& e : r.estimators) {
        score.bind(1, r.run_key).bind(2, e.estimator).bind_int(3, e.detected).bind_int(4, e.missed);
        score.bind_int(5, e.late).bind_int(6, e.false_alarm).bind_int(7, e.isolation_ok);
        if (!std::isnan(e.dtp)) score.bind(8, e.dtp);  // else NULL (bindings are cleared by reset)
        score.bind(9, e.score_json);
        score.step();
        score.reset();
      }
      if (!r.history_csv.empty()) {
        hist.bind(1, r.run_key).bind(2, r.history_csv);
        hist.step();
        hist.reset();
      }
      time.bind(1, r.run_key).bind(2, r.cpu_s);
      time.step();
      time.reset();
    }
  }
  if (commit_delay_ms_ > 0) {
    std::fprintf(stderr, "fdibench-test: committing %zu runs\n", batch.size());
    std::this_thread::sleep_for(std::chrono::milliseconds(commit_delay_ms_));
  }
  transaction.commit();
  if (commit_delay_ms_ > 0) std::fprintf(stderr, "fdibench-test: committed\n");
}

void ResultsStore::mark_finished(const std::string& end_time_utc) {
  Statement s(db_, "INSERT OR REPLACE INTO campaign (key, value) VALUES ('finished_utc', ?1)");
  s.bind(1, end_time_utc);
  s.step();
}

std::optional<std::string> ResultsStore::finished_at() const {
  Statement s(db_, "SELECT value FROM campaign WHERE key = 'finished_utc'");
  if (s.step()) return s.text(0);
  return std::nullopt;
}

namespace {

// The run columns of `runs`, joined with its timing and (optionally) history.
std::string run_query(bool histories, const std::string& where) {
  return std::string("SELECT runs.run_key, flight, sample, fault_case, parameters, seed, ok, error, "
                     "coalesce(timing.cpu_s, 0), ") +
         (histories ? "coalesce(histories.csv, '')" : "''") +
         " FROM runs LEFT JOIN timing ON timing.run_key = runs.run_key" +
         (histories ? " LEFT JOIN histories ON histories.run_key = runs.run_key" : "") + where +
         " ORDER BY runs.run_key";
}

StoredRun run_of(const Statement& r) {
  StoredRun rec;
  rec.run_key = r.text(0);
  rec.flight = r.text(1);
  rec.sample = r.text(2);
  rec.fault_case = r.text(3);
  rec.parameters_json = r.text(4);
  rec.seed = r.whole_number(5, "run seed");
  rec.ok = r.integer(6) != 0;
  rec.error = r.text(7);
  rec.cpu_s = r.real(8);
  rec.history_csv = r.text(9);
  return rec;
}

const char* kScoreColumns = "SELECT run_key, estimator, detected, missed, late, false_alarm, isolation_ok, dtp, score FROM scores";

StoredScore score_of(const Statement& s) {
  StoredScore e;
  e.estimator = s.text(1);
  e.detected = s.integer(2) != 0;
  e.missed = s.integer(3) != 0;
  e.late = s.integer(4) != 0;
  e.false_alarm = s.integer(5) != 0;
  e.isolation_ok = s.integer(6) != 0;
  e.dtp = s.is_null(7) ? std::numeric_limits<double>::quiet_NaN() : s.real(7);
  e.score_json = s.text(8);
  return e;
}

}  // namespace

void ResultsStore::for_each_run(const std::function<void(const StoredRun&)>& visit, bool histories) const {
  // Two cursors in run-key order, walked together: each run takes the scores of its key.
  Statement r(db_, run_query(histories, ""));
  Statement s(db_, std::string(kScoreColumns) + " ORDER BY run_key, rowid");
  bool score_row = s.step();
  while (r.step()) {
    StoredRun rec = run_of(r);
    while (score_row && s.text(0) < rec.run_key) score_row = s.step();
    while (score_row && s.text(0) == rec.run_key) {
      rec.estimators.push_back(score_of(s));
      score_row = s.step();
    }
    visit(rec);
  }
}

std::size_t ResultsStore::score_count() const {
  Statement s(db_, "SELECT count(*) FROM scores");
  s.step();
  return static_cast<std::size_t>(s.integer(0));
}

std::vector<std::string> ResultsStore::estimator_names() const {
  std::vector<std::string> names;
  Statement s(db_, "SELECT estimator FROM scores ORDER BY run_key, rowid");
  while (s.step()) {
    std::string name = s.text(0);
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(std::move(name));
  }
  return names;
}

std::vector<StoredRun> ResultsStore::runs() const {
  std::vector<StoredRun> out;
  for_each_run([&](const StoredRun& r) { out.push_back(r); });
  return out;
}

std::optional<StoredRun> ResultsStore::run(const std::string& run_key) const {
  Statement r(db_, run_query(true, " WHERE runs.run_key = ?1"));
  r.bind(1, run_key);
  if (!r.step()) return std::nullopt;
  StoredRun rec = run_of(r);
  Statement s(db_, std::string(kScoreColumns) + " WHERE run_key = ?1 ORDER BY rowid");
  s.bind(1, run_key);
  while (s.step()) rec.estimators.push_back(score_of(s));
  return rec;
}

std::string ResultsStore::results_digest() const {
  // campaign_hash of the runs' text, one run at a time (the same FNV-1a over the same bytes).
  std::uint64_t h = kFnv1a64OffsetBasis;
  const auto add = [&h](const std::string& text) { h = fnv1a64_continue(h, text); };
  std::string text;
  for_each_run([&](const StoredRun& r) {
    text = r.run_key + '\x1f' + r.flight + '\x1f' + r.sample + '\x1f' + r.fault_case + '\x1f' + r.parameters_json +
           '\x1f' + std::to_string(r.seed) + '\x1f' + (r.ok ? "1" : "0") + '\x1f' + r.error + '\x1f';
    add(text);
    add(r.history_csv);
    text.clear();
    for (const StoredScore& e : r.estimators) text += '\x1e' + e.estimator + '\x1f' + e.score_json;
    text += '\n';
    add(text);
  });
  return fmt::format("{:016x}", h);
}

}  // namespace fdi
