#include "fdi/store/tuning_runs.hpp"

#include <algorithm>

#include "fdi/analysis/tuning.hpp"
#include "fdi/analysis/tuning_thresholds.hpp"
#include "fdi/parsing/yaml_decoder.hpp"
#include "fdi/store/score_json.hpp"

namespace fdi {
namespace {

void add_unique(std::vector<std::string>& v, const std::string& s) {
  if (std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
}

}  // namespace

std::vector<std::string> stored_estimators(const std::vector<StoredRun>& runs) {
  std::vector<std::string> names;
  for (const StoredRun& r : runs)
    for (const StoredScore& s : r.estimators) add_unique(names, s.estimator);
  return names;
}

std::vector<TuningRun> tuning_runs(const std::vector<StoredRun>& runs, const std::string& estimator,
                                   const std::string& db) {
  std::vector<std::string> variants;
  for (const std::string& n : stored_estimators(runs))
    if (selects_estimator(estimator, n)) variants.push_back(n);
  std::vector<TuningRun> out;
  for (const StoredRun& r : runs) {
    if (!r.ok) {
      for (const std::string& v : variants) out.push_back({r.run_key, r.fault_case, v, true, {}});
      continue;
    }
    for (const StoredScore& s : r.estimators)
      if (selects_estimator(estimator, s.estimator))
        out.push_back({r.run_key, r.fault_case, s.estimator, false, stored_score(db, r, s)});
  }
  return out;
}

std::vector<EstimatorTuning> tune_store(const ResultsStore& store, const TuneRequest& request,
                                        std::vector<std::string>* notes) {
  std::optional<std::vector<double>> grid;
  if (!request.thresholds.empty()) {
    std::string why;
    grid = parse_thresholds(request.thresholds, &why);
    if (!grid) throw TuneError("--thresholds: " + why);
  }
  std::vector<StoredRun> runs;  // without their time histories: megabytes each, never needed here
  store.for_each_run([&](const StoredRun& r) { runs.push_back(r); }, false);
  const std::vector<std::string> names = stored_estimators(runs);
  std::vector<std::string> requested;  // estimator names as the campaign gives them
  if (request.estimator.empty()) {
    for (const std::string& n : names) add_unique(requested, estimator_base_name(n));
  } else {
    const auto selected = [&](const std::string& n) { return selects_estimator(request.estimator, n); };
    if (std::none_of(names.begin(), names.end(), selected)) {
      std::vector<std::string> candidates;
      for (const std::string& n : names) add_unique(candidates, estimator_base_name(n));
      for (const std::string& n : names) add_unique(candidates, n);
      throw TuneError("no estimator '" + request.estimator + "' in " + store.path() +
                      did_you_mean(request.estimator, candidates, "estimators"));
    }
    requested.push_back(request.estimator);
  }
  std::vector<EstimatorTuning> out;
  for (const std::string& name : requested) {
    const std::vector<TuningRun> selected = tuning_runs(runs, name, store.path());
    if (!has_health_scores(selected)) {
      const std::string why = "estimator '" + name + "' stored no health score in " + store.path() +
                              " (its sensor statuses carry no score): there is nothing to sweep";
      if (!request.estimator.empty()) throw TuneError(why);
      if (notes) notes->push_back(why + "; skipped");
      continue;
    }
    const std::vector<double> thresholds = grid ? *grid : default_thresholds(selected);
    out.push_back(tune_estimator(name, selected, thresholds));
  }
  if (out.empty()) throw TuneError("no estimator in " + store.path() + " stored a health score: there is nothing to sweep");
  return out;
}

}  // namespace fdi
