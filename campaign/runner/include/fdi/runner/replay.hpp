#pragma once
// fdibench replay's engine: one stored run flown again from the campaign file its store names, and
// what of it differs from the stored run, so that a replay is the stored run or says it is not.
#include <string>

#include "fdi/store/results_store.hpp"

namespace fdi {

struct Replay {
  enum class Status { replayed, campaign_changed, no_such_run };
  Status status = Status::replayed;
  StoredRun run;  // the run flown again (status replayed); run.ok false: it failed, run.error says why
};

// Reads the campaign the store names (ConfigError when its files cannot be read), refuses one whose
// files changed since the store was written (another hash: the replay would not be the stored
// run), finds the run by its key and flies it alone.
Replay replay_run(const ResultsStore& store, const std::string& run_key);

// What of a replayed run differs from the stored one, compared bit for bit: "estimators" (another
// list), "score of NAME", or "history" when the stored run kept one; empty when nothing does.
std::string replay_difference(const StoredRun& stored, const StoredRun& replayed);

}  // namespace fdi
