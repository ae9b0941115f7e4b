#include "fdi/runner/replay.hpp"

#include "fdi/runner/campaign_runner.hpp"
#include "fdi/runner/loaded_campaign.hpp"
#include "fdi/runner/run_table.hpp"
#include "fdi/parsing/source_files.hpp"

namespace fdi {

namespace {

LoadedCampaign load_stored_campaign(const CampaignMeta& m) {
  const SourceFiles files(m.files.begin(), m.files.end());
  const StoredFilesScope from_the_database(files);
  return load_campaign(m.campaign_file);
}

}  // namespace

Replay replay_run(const ResultsStore& store, const std::string& run_key, ReplayFiles files) {
  Replay replay;
  const CampaignMeta& m = store.meta();
  replay.from_stored_files = files == ReplayFiles::stored && !m.files.empty();
  const LoadedCampaign c = replay.from_stored_files ? load_stored_campaign(m) : load_campaign(m.campaign_file);
  if (campaign_hash(c.resolved_text) != m.hash) {
    replay.status = Replay::Status::campaign_changed;
    replay.changed_files = changed_files(m, c);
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

std::vector<std::string> changed_files(const CampaignMeta& stored, const LoadedCampaign& on_disk) {
  std::vector<std::string> changed;
  if (stored.files.empty()) {
    // Only the joined text: a file is unchanged when its section is in it, whole.
    for (const auto& [path, text] : on_disk.files) {
      const std::string section = "--- " + path + "\n" + text;
      bool found = false;
      for (auto at = stored.campaign_text.find(section); at != std::string::npos && !found;
           at = stored.campaign_text.find(section, at + 1)) {
        const std::size_t end = at + section.size();
        found = (at == 0 || stored.campaign_text[at - 1] == '\n') &&
                (end == stored.campaign_text.size() || stored.campaign_text.compare(end, 5, "\n--- ") == 0);
      }
      if (!found) changed.push_back(path);
    }
    return changed;
  }
  const SourceFiles disk(on_disk.files.begin(), on_disk.files.end());
  const SourceFiles kept(stored.files.begin(), stored.files.end());
  for (const auto& [path, text] : stored.files) {
    const auto it = disk.find(path);
    if (it == disk.end()) changed.push_back(path + " (no longer read by the campaign)");
    else if (it->second != text) changed.push_back(path);
  }
  for (const auto& [path, text] : on_disk.files)
    if (!kept.count(path)) changed.push_back(path + " (new)");
  return changed;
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
