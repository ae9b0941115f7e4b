#pragma once
// A campaign's results database, one SQLite file in WAL mode (docs/design-notes.md, "Results").
//  - campaign: the campaign text, its hash, seed, fdibench version, start and end times;
//  - runs: one row per run (key, flight, sample, fault case, resolved parameters, seed, status,
//    failure reason);
//  - scores: one row per run x estimator (the score as JSON, plus the columns a reader filters on);
//  - histories: optional time histories of selected runs (CSV text);
//  - timing: CPU time per run, apart from the results so that the result tables stay bitwise
//    identical whatever the machine or thread count.
// Runs are committed in batches as they finish; an interrupted campaign is resumed by skipping the
// runs already stored. A file is never overwritten silently: creating over an existing database
// needs `force`, which deletes only an fdibench results database, never a directory or another
// file; resuming a database of another campaign (other hash) is refused; and a second process
// writing the same file is refused while the first holds it.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

struct sqlite3;

namespace fdi {
namespace database_file {
class WriterLock;
}

class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CampaignMeta {
  std::string campaign_file;
  std::string campaign_text;  // the campaign as resolved (every included file), for the record
  std::string hash;           // of campaign_text: identifies the campaign
  std::uint64_t seed = 0;
  std::string version;        // fdibench version
  std::string shard;          // "K/N", or empty
  // Every file of the campaign apart, (path as the loaders name it, text), in the order read:
  // fdibench replay reads them from here, from any directory and after a file changed on disk.
  // Empty in a database written before they were stored (campaign_text holds them joined).
  std::vector<std::pair<std::string, std::string>> files;
};

struct StoredScore {
  std::string estimator;   // its name in the campaign (variants: "aekf[window=50]")
  bool detected = false, missed = false, late = false, false_alarm = false, isolation_ok = false;
  double dtp = 0.0;        // NaN when not detected
  std::string score_json;  // the whole score (analysis RunScore), JSON
};

struct StoredRun {
  std::string run_key;     // "flight/sample/fault_case", unique in the campaign
  std::string flight, sample, fault_case;
  std::string parameters_json;  // the resolved dispersed values
  std::uint64_t seed = 0;
  bool ok = true;
  std::string error;            // why the run failed (ok = false)
  double cpu_s = 0.0;
  std::vector<StoredScore> estimators;
  std::string history_csv;      // empty unless the run was selected for time histories
};

class ResultsStore {
 public:
  enum class Mode {
    create,  // a new file; refused if it exists
    resume,  // an existing file of the same campaign (hash); created if absent
    force,   // delete an existing results database and start again
    read,    // an existing file, read-only
  };
  // Throws StoreError with a clear message (exists, other campaign, unreadable, not a database, a
  // directory, in use by another writer).
  ResultsStore(const std::string& path, Mode mode, const CampaignMeta& meta = {});
  ~ResultsStore();
  ResultsStore(const ResultsStore&) = delete;
  ResultsStore& operator=(const ResultsStore&) = delete;

  const CampaignMeta& meta() const { return meta_; }
  std::set<std::string> stored_run_keys() const;
  // Which of the runs key(0) .. key(n - 1) are stored, a bit each (a resume of a large campaign
  // keeps no key set).
  std::vector<bool> stored_runs(std::size_t n, const std::function<std::string(std::size_t)>& key) const;
  // One transaction for the batch: either every run of it is stored or none.
  void append(const std::vector<StoredRun>& batch);
  void mark_finished(const std::string& end_time_utc);
  std::optional<std::string> finished_at() const;

  // Every run with its scores, in run-key order, handed over one at a time: memory stays flat
  // however many runs the database holds. Without `histories`, history_csv is left empty (a
  // history is megabytes; the tables never need one).
  void for_each_run(const std::function<void(const StoredRun&)>& visit, bool histories = true) const;
  std::size_t score_count() const;      // stored run x estimator rows
  // Every estimator name stored, variants apart, in the order first stored (run-key order).
  std::vector<std::string> estimator_names() const;
  std::vector<StoredRun> runs() const;  // every run with its scores, in run-key order
  std::optional<StoredRun> run(const std::string& run_key) const;
  const std::string& path() const { return path_; }
  // A digest of the results (runs, scores, histories; not the timing or the start time): equal
  // digests mean equal results, whatever the thread count, resume or sharding that produced them.
  std::string results_digest() const;

 private:
  void exec(const std::string& sql) const;
  // After the file is open: a new database gets the campaign record, an existing one is checked
  // (fdibench results, the schema, intact when resumed, the same campaign and shard) and read.
  void open_campaign(Mode mode, const CampaignMeta& meta);
  void read_campaign_record();                              // into meta_
  void check_resumable(const CampaignMeta& resumed) const;  // intact, same hash and shard
  void write_campaign_record(const CampaignMeta& meta);
  // A database of an older schema version, resumed: brought to this version in one transaction.
  void migrate_schema(const CampaignMeta& resumed);
  std::string path_;
  sqlite3* db_ = nullptr;
  std::unique_ptr<database_file::WriterLock> lock_;  // writer modes: no second writer
  CampaignMeta meta_;
  // Test hook (tests/soak/): FDIBENCH_TEST_COMMIT_DELAY_MS=N holds each batch's transaction open
  // N ms before its COMMIT and says so on stderr, so that a soak test's kills land inside commits
  // by design, not by chance. Unset in use: 0.
  int commit_delay_ms_ = 0;
};

// The campaign-text hash stored with the results: FNV-1a 64 of the text, as 16 hex digits.
std::string campaign_hash(const std::string& text);

}  // namespace fdi

namespace fdi {

// `fdibench merge OUT IN...`: the shards of one campaign (same hash, no run twice) into one new
// database, whose tables equal those of the campaign run unsharded. Throws StoreError naming the
// offending input.
void merge_results(const std::string& out_path, const std::vector<std::string>& inputs);

}  // namespace fdi
