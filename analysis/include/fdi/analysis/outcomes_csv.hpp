#pragma once
// The per-run outcomes the report's tables are made of (aggregate.hpp), as the CSV that
// dtp_distribution.py draws: one line per run and estimator.
#include <string>
#include <vector>

#include "fdi/analysis/aggregate.hpp"

namespace fdi {

// Header fault_case,estimator,failed,detected,missed,late,exact,dtp, then the records of the
// estimators `estimator` selects; a failed run is neither detected, missed nor late, and has no DTP.
std::string outcomes_csv(const std::vector<RunRecord>& records, const std::string& estimator);

}  // namespace fdi
