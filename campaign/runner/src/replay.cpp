#include "fdi/runner/replay.hpp"

#include "fdi/runner/campaign_runner.hpp"
#include "fdi/runner/loaded_campaign.hpp"
#include "fdi/runner/run_table.hpp"

namespace fdi {

Replay replay_run(const ResultsStore& store, const std::string& run_key) {
  Replay replay;
  const LoadedCampaign c = load_campaign(store.meta().campaign_file);
  if (campaign_hash(c.resolved_text) != store.meta().hash) {
    replay.status = Replay::Status::campaign_changed;
    return replay;
  }
  const RunTable t = build_run_table(c.spec);
  int index = -1;
  for (int i = 0; i < static_cast<int>(t.runs.size()); ++i)
    if (t.run_key(static_cast<std::size_t>(i)) == run_key) index = i;
  if (index < 0) {
    replay.status = Replay::Status::no_such_run;
    return replay;
  }
  auto records = run_flight_sample(c, t, t.runs[index].sample, {index}, [](const RunEntry&) { return true; });
  replay.run = std::move(records.front());
  return replay;
}

std::string replay_difference(const StoredRun& stored, const StoredRun& replayed) {
  if (stored.estimators.size() != replayed.estimators.size()) return "estimators";
  for (std::size_t i = 0; i < replayed.estimators.size(); ++i)
    if (stored.estimators[i].estimator != replayed.estimators[i].estimator ||
        stored.estimators[i].score_json != replayed.estimators[i].score_json)
      return "score of " + replayed.estimators[i].estimator;
  if (!stored.history_csv.empty() && stored.history_csv != replayed.history_csv) return "history";
  return "";
}

}  // namespace fdi
