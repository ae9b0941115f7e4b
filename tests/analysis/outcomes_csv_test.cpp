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
            "fault_case,estimator,failed,detected,missed,late,exact,dtp\n"
            "case-1,aekf,0,1,0,0,1,0.25\n"
            "case-1,aekf,1,0,0,0,1,\n"
            "\"case,2\",voter,0,0,1,0,1,\n");
}

TEST(OutcomesCsv, SelectsAnEstimatorByNameOrByTheNameOfItsVariants) {
  const std::vector<RunRecord> records = {record("case-1", "aekf[window=50]", false, true, 1.0),
                                          record("case-1", "aekf", false, true, 2.0),
                                          record("case-1", "voter", false, true, 3.0)};
  const std::string header = "fault_case,estimator,failed,detected,missed,late,exact,dtp\n";
  EXPECT_EQ(outcomes_csv(records, "aekf"), header + "case-1,aekf[window=50],0,1,0,0,1,1\ncase-1,aekf,0,1,0,0,1,2\n");
  EXPECT_EQ(outcomes_csv(records, "aekf[window=50]"), header + "case-1,aekf[window=50],0,1,0,0,1,1\n");
  EXPECT_FALSE(selects_estimator("voter", "aekf"));
  EXPECT_TRUE(selects_estimator("", "aekf"));
}

}  // namespace outcomes_csv_test
}  // namespace fdi
