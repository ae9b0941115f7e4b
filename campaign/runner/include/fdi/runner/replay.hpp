#pragma once
// fdibench replay's engine: one stored run flown again from the campaign's files, and what of it
// differs from the stored run, so that a replay is the stored run or says it is not.
#include <string>
#include <vector>

#include "fdi/runner/loaded_campaign.hpp"
#include "fdi/store/results_store.hpp"

namespace fdi {

// Where the campaign's files are read from: the texts the database stored with its runs (from any
// directory, whatever changed on disk since), or the files on disk (to check them against the
// stored ones). A database written before the texts were stored has only the disk.
enum class ReplayFiles { stored, disk };

struct Replay {
  enum class Status { replayed, campaign_changed, no_such_run };
  Status status = Status::replayed;
  StoredRun run;  // the run flown again (status replayed); run.ok false: it failed, run.error says why
  bool from_stored_files = false;
  std::vector<std::string> changed_files;  // campaign_changed: each file that differs, as changed_files says
};

// Reads the campaign (ConfigError when a file cannot be read), refuses one whose files are not the
// stored run's (another hash: the replay would not be the stored run), finds the run by its key
// and flies it alone.
Replay replay_run(const ResultsStore& store, const std::string& run_key, ReplayFiles files = ReplayFiles::stored);

// The files of `stored` whose text on disk (`on_disk`, loaded from the disk) is not the stored one:
// "PATH", "PATH (no longer read by the campaign)", "PATH (new)". For a database without stored
// file texts, the files on disk whose text is not in its joined campaign text.
std::vector<std::string> changed_files(const CampaignMeta& stored, const LoadedCampaign& on_disk);

// What of a replayed run differs from the stored one, compared bit for bit: "estimators" (another
// list), "score of NAME", or "history" when the stored run kept one; empty when nothing does.
std::string replay_difference(const StoredRun& stored, const StoredRun& replayed);

}  // namespace fdi
