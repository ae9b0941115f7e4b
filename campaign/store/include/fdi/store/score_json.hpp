#pragma once
// RunScore <-> the JSON text the results database stores. Every double round-trips exactly
// (non-finite values as the strings "nan", "inf", "-inf", which plain JSON cannot hold).
#include <string>

#include "fdi/analysis/run_score.hpp"
#include "fdi/store/results_store.hpp"

namespace fdi {

std::string score_to_json(const RunScore& score);
// Throws std::invalid_argument naming what is missing or malformed.
RunScore score_from_json(const std::string& text);
// The score of `run` x `score` read from the database at `db`: a malformed one (an altered or
// damaged file) throws StoreError naming the database, the run and the estimator.
RunScore stored_score(const std::string& db, const StoredRun& run, const StoredScore& score);

}  // namespace fdi
