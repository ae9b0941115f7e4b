// The per-run outcomes that `fdibench plot dtp` hands to dtp_distribution.py: one line per run and
// selected estimator; a failed run is neither detected, missed nor late and has no DTP; a field
// with a comma is quoted; an estimator is selected by its name or by the name its variants share.
#include <gtest/gtest.h>

#include <limits>

#include "fdi/analysis/outcomes_csv.hpp"
#include "fdi/analysis/tuning.hpp"

namespace fdi {
namespace outcomes_csv_test {

RunRecord record(const std::string& fault_case, const std::string& estimator, bool failed, bool detected, double dtp) {
  RunRecord r;
  r.fault_case = fault_case;
  r.estimator = estimator;
  r.failed = failed;
  r.outcome.detected = detected;
  r.outcome.missed = !detected;
  r.outcome.exact = true;
  r.outcome.dtp = dtp;
  return r;
}

TEST(OutcomesCsv, OneLinePerRunWithFailedRunsLeftWithoutOutcome) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<RunRecord> records = {record("case-1", "aekf", false, true, 0.25),
                                          record("case-1", "aekf", true, true, 0.5),
                                          record("case,2", "voter", false, false, nan)};
  EXPECT_EQ(outcomes_csv(records, ""),
            "fault_case,estimator,failed,detected,missed,late,exact,dtp,flight,false_alarm,model_failure\n"
            "case-1,aekf,0,1,0,0,1,0.25,,0,0\n"
            "case-1,aekf,1,0,0,0,1,,,0,\n"
            "\"case,2\",voter,0,0,1,0,1,,,0,0\n");
}

// The flight, a false alarm and the estimator's model-failure status of each run (issue 15: the
// model failure is its own outcome); a database written before model failures were scored leaves
// the column empty, as the tables show "—".
TEST(OutcomesCsv, CarriesTheFlightTheFalseAlarmAndTheModelFailure) {
  RunRecord fa = record("fault-free", "wind", false, false, std::numeric_limits<double>::quiet_NaN());
  fa.flight = "takeoff-climb";
  fa.outcome.missed = false;
  fa.outcome.false_alarm = true;
  RunRecord mf = fa;
  mf.outcome.false_alarm = false;
  mf.outcome.model_failure = true;
  RunRecord old = mf;
  old.outcome.model_failure_recorded = false;
  const std::string csv = outcomes_csv({fa, mf, old}, "");
  EXPECT_EQ(csv.substr(csv.find('\n') + 1),
            "fault-free,wind,0,0,0,0,1,,takeoff-climb,1,0\n"
            "fault-free,wind,0,0,0,0,1,,takeoff-climb,0,1\n"
            "fault-free,wind,0,0,0,0,1,,takeoff-climb,0,\n");
}

TEST(OutcomesCsv, SelectsAnEstimatorByNameOrByTheNameOfItsVariants) {
  const std::vector<RunRecord> records = {record("case-1", "aekf[window=50]", false, true, 1.0),
                                          record("case-1", "aekf", false, true, 2.0),
                                          record("case-1", "voter", false, true, 3.0)};
  const std::string header = "fault_case,estimator,failed,detected,missed,late,exact,dtp,flight,false_alarm,model_failure\n";
  EXPECT_EQ(outcomes_csv(records, "aekf"),
            header + "case-1,aekf[window=50],0,1,0,0,1,1,,0,0\ncase-1,aekf,0,1,0,0,1,2,,0,0\n");
  EXPECT_EQ(outcomes_csv(records, "aekf[window=50]"), header + "case-1,aekf[window=50],0,1,0,0,1,1,,0,0\n");
  EXPECT_FALSE(selects_estimator("voter", "aekf"));
  EXPECT_TRUE(selects_estimator("", "aekf"));
}

}  // namespace outcomes_csv_test
}  // namespace fdi
