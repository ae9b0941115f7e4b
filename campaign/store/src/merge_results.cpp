#include <filesystem>
#include <set>

#include <fmt/format.h>

#include "database_file.hpp"
#include "fdi/store/results_store.hpp"

namespace fdi {
namespace {
void merge_into(const std::string& out_path, const CampaignMeta& meta,
                const std::vector<std::unique_ptr<ResultsStore>>& in, const std::vector<std::string>& inputs);
}  // namespace

void merge_results(const std::string& out_path, const std::vector<std::string>& inputs) {
  if (inputs.empty()) throw StoreError("merge: no input databases");
  std::vector<std::unique_ptr<ResultsStore>> in;
  for (const auto& p : inputs) in.push_back(std::make_unique<ResultsStore>(p, ResultsStore::Mode::read));
  const CampaignMeta& first = in.front()->meta();
  std::set<std::string> shards;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const CampaignMeta& m = in[i]->meta();
    if (m.hash != first.hash)
      throw StoreError(fmt::format("{} holds another campaign (hash {}) than {} (hash {}): shards of one campaign only",
                                   inputs[i], m.hash, inputs[0], first.hash));
    if (!shards.insert(m.shard).second)
      throw StoreError(fmt::format("{}: shard '{}' is given twice", inputs[i], m.shard));
  }
  CampaignMeta meta = first;
  meta.shard.clear();
  // Written beside OUT and renamed to it once whole: a merge that is killed or fails leaves no OUT
  // that looks complete; its partial file, an fdibench database, is ours to remove on the next try.
  database_file::check_is_file_path(out_path);
  if (std::filesystem::exists(out_path))
    throw StoreError(fmt::format("{} already exists: merge creates a new database; remove it or name another", out_path));
  const std::string partial = out_path + ".partial";
  database_file::remove_results_database(partial);
  try {
    merge_into(partial, meta, in, inputs);
  } catch (...) {
    database_file::remove_database_files(partial);
    throw;
  }
  std::filesystem::rename(partial, out_path);
}

namespace {

void merge_into(const std::string& out_path, const CampaignMeta& meta,
                const std::vector<std::unique_ptr<ResultsStore>>& in, const std::vector<std::string>& inputs) {
  ResultsStore out(out_path, ResultsStore::Mode::create, meta);
  std::set<std::string> seen;
  bool all_finished = true;
  for (std::size_t i = 0; i < in.size(); ++i) {
    // In batches, one run read at a time: a shard's histories need not fit in memory at once.
    std::vector<StoredRun> batch;
    in[i]->for_each_run([&](const StoredRun& r) {
      if (!seen.insert(r.run_key).second)
        throw StoreError(fmt::format("{}: run {} is also in another input", inputs[i], r.run_key));
      batch.push_back(r);
      if (batch.size() == 256) {
        out.append(batch);
        batch.clear();
      }
    });
    out.append(batch);
    all_finished = all_finished && in[i]->finished_at().has_value();
  }
  if (all_finished) {
    std::string latest;
    for (const auto& s : in) latest = std::max(latest, *s->finished_at());
    out.mark_finished(latest);
  }
}  // closed: the WAL is checkpointed into the file before it is renamed

}  // namespace

}  // namespace fdi
