#pragma once
// A results database as the input of the threshold tuning (fdibench tune, fdibench plot tuning):
// computed from the stored scores only, never by rerunning.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "fdi/analysis/tuning.hpp"
#include "fdi/store/results_store.hpp"

namespace fdi {

// A request the database cannot answer (unknown estimator, no score to sweep, bad grid): a usage
// error of the command.
class TuneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TuneRequest {
  std::string estimator;   // a name as the campaign gives it ("aekf": every variant) or one variant; empty: all
  std::string thresholds;  // --thresholds text (tuning_thresholds.hpp); empty: default_thresholds()
};

// Every estimator name stored, variants included, in the order first stored.
std::vector<std::string> stored_estimators(const std::vector<StoredRun>& runs);

// The runs of `estimator`: a name without brackets selects all its variants; a failed run counts
// once per variant. `db` names the database in the message of a malformed score (StoreError).
std::vector<TuningRun> tuning_runs(const std::vector<StoredRun>& runs, const std::string& estimator,
                                   const std::string& db);

// One EstimatorTuning per estimator requested (all: each that stored a health score). Throws
// TuneError with the message the command prints; `notes` receives what was skipped.
std::vector<EstimatorTuning> tune_store(const ResultsStore& store, const TuneRequest& request,
                                        std::vector<std::string>* notes = nullptr);

}  // namespace fdi
