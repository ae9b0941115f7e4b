#include "fdi/analysis/outcomes_csv.hpp"

#include <fmt/format.h>

#include <cmath>

#include "fdi/analysis/csv_field.hpp"
#include "fdi/analysis/tuning.hpp"

namespace fdi {

std::string outcomes_csv(const std::vector<RunRecord>& records, const std::string& estimator) {
  std::string out = "fault_case,estimator,failed,detected,missed,late,exact,dtp\n";
  for (const RunRecord& r : records) {
    if (!selects_estimator(estimator, r.estimator)) continue;
    const RunOutcome& o = r.outcome;
    out += fmt::format("{},{},{},{},{},{},{},{}\n", csv_field(r.fault_case), csv_field(r.estimator), r.failed ? 1 : 0,
                       !r.failed && o.detected ? 1 : 0, !r.failed && o.missed ? 1 : 0, !r.failed && o.late ? 1 : 0,
                       o.exact ? 1 : 0, !r.failed && std::isfinite(o.dtp) ? fmt::format("{}", o.dtp) : "");
  }
  return out;
}

}  // namespace fdi
