#include "fdi/analysis/outcomes_csv.hpp"

#include <fmt/format.h>

#include <cmath>

#include "fdi/analysis/csv_field.hpp"
#include "fdi/analysis/tuning.hpp"

namespace fdi {

std::string outcomes_csv(const std::vector<RunRecord>& records, const std::string& estimator) {
  std::string out = "fault_case,estimator,failed,detected,missed,late,exact,dtp,flight,false_alarm,model_failure\n";
  for (const RunRecord& r : records) {
    if (!selects_estimator(estimator, r.estimator)) continue;
    const RunOutcome& o = r.outcome;
    // model_failure is empty where the database predates it (RunOutcome::model_failure_recorded),
    // as the tables show "—" there, and for a failed run.
    const std::string model_failure = r.failed || !o.model_failure_recorded ? "" : (o.model_failure ? "1" : "0");
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", csv_field(r.fault_case), csv_field(r.estimator),
                       r.failed ? 1 : 0, !r.failed && o.detected ? 1 : 0, !r.failed && o.missed ? 1 : 0,
                       !r.failed && o.late ? 1 : 0, o.exact ? 1 : 0,
                       !r.failed && std::isfinite(o.dtp) ? fmt::format("{}", o.dtp) : "", csv_field(r.flight),
                       !r.failed && o.false_alarm ? 1 : 0, model_failure);
  }
  return out;
}

}  // namespace fdi
