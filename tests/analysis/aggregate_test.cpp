// Aggregation of run outcomes into table rows: counts, percentages, interval, DTP statistics,
// false alarms per flight hour, failed runs.
#include <gtest/gtest.h>

#include <cmath>

#include "fdi/analysis/aggregate.hpp"
#include "fdi/analysis/proportion_interval.hpp"

namespace fdi {
namespace aggregate_test {

RunOutcome detected_at(double dtp, bool isolated = true) {
  RunOutcome o;
  o.fault_free = false;
  o.detected = true;
  o.dtp = dtp;
  o.t_detect_s = 10.0 + 4.0 * dtp;
  o.late = dtp > 1.0;
  o.isolation_correct = isolated;
  return o;
}

RunOutcome missed() {
  RunOutcome o;
  o.fault_free = false;
  o.missed = true;
  return o;
}

RunOutcome false_alarm(RunOutcome o, int sensors) {
  o.false_alarm = true;
  o.false_alarm_sensors = sensors;
  o.t_false_alarm_s = 1.0;
  return o;
}

// Runs with a model failure are counted in their own column; a row with a run whose database did
// not record them cannot say how many (the table prints no number).
TEST(Aggregate, CountsModelFailuresAndKnowsWhenTheyWereNotRecorded) {
  RunOutcome failure;
  failure.model_failure = true;
  failure.t_model_failure_s = 12.0;
  RunOutcome unrecorded;
  unrecorded.model_failure_recorded = false;
  const std::vector<RunRecord> runs = {{"fault-free", "wind", false, failure, 60.0},
                                       {"fault-free", "wind", false, RunOutcome{}, 60.0},
                                       {"fault-free", "wind", false, failure, 60.0},
                                       {"fault-free", "aekf", false, unrecorded, 60.0}};
  const std::vector<TableRow> rows = aggregate(runs);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].model_failures, 2);
  EXPECT_EQ(rows[0].model_failures_unrecorded, 0);
  EXPECT_EQ(rows[0].false_alarms, 0);  // a model failure is not a false alarm
  EXPECT_EQ(rows[1].model_failures_unrecorded, 1);
}

TEST(Aggregate, CountsEveryColumnOfAFaultCase) {
  std::vector<RunRecord> runs;
  const std::vector<double> dtps = {0.10, 0.30, 0.20, 1.40, 0.25};  // one late
  for (double d : dtps) runs.push_back({"runaway-slow-2", "aekf", false, detected_at(d, d < 1.0), 60.0});
  runs.push_back({"runaway-slow-2", "aekf", false, missed(), 60.0});
  runs.push_back({"runaway-slow-2", "aekf", false, false_alarm(detected_at(0.05), 1), 60.0});
  runs.push_back({"runaway-slow-2", "aekf", true, RunOutcome{}, 0.0});  // failed
  runs.push_back({"runaway-slow-2", "voter", false, missed(), 60.0});

  const std::vector<TableRow> rows = aggregate(runs);
  ASSERT_EQ(rows.size(), 2u);
  const TableRow& r = rows[0];
  EXPECT_EQ(r.fault_case, "runaway-slow-2");
  EXPECT_EQ(r.estimator, "aekf");
  EXPECT_FALSE(r.fault_free);
  EXPECT_EQ(r.runs, 7);
  EXPECT_EQ(r.failed, 1);
  EXPECT_EQ(r.detected, 5);  // six detections, one of them late
  EXPECT_EQ(r.late, 1);
  EXPECT_EQ(r.missed, 1);
  EXPECT_EQ(r.false_alarms, 1);
  EXPECT_EQ(r.isolated, 5);
  EXPECT_DOUBLE_EQ(r.detection_pct, 100.0 * 5 / 7);
  const ProportionInterval ci = wilson_interval(5, 7);
  EXPECT_DOUBLE_EQ(r.detection_ci_low, 100.0 * ci.low);
  EXPECT_DOUBLE_EQ(r.detection_ci_high, 100.0 * ci.high);
  EXPECT_DOUBLE_EQ(r.isolation_pct, 100.0 * 5 / 7);
  // DTP over the six detected runs, the late one included.
  EXPECT_EQ(r.dtp.count, 6);
  EXPECT_DOUBLE_EQ(r.dtp.mean, (0.10 + 0.30 + 0.20 + 1.40 + 0.25 + 0.05) / 6);
  EXPECT_EQ(r.dtp.max, 1.40);
  EXPECT_EQ(r.dtp.min, 0.05);
  EXPECT_DOUBLE_EQ(r.dtp.median, (0.20 + 0.25) / 2);
  EXPECT_TRUE(std::isnan(r.false_alarms_per_flight_hour));  // fault rows: not applicable

  EXPECT_EQ(rows[1].estimator, "voter");
  EXPECT_EQ(rows[1].detection_pct, 0.0);
  EXPECT_EQ(rows[1].dtp.count, 0);
  EXPECT_TRUE(std::isnan(rows[1].dtp.mean));
}

TEST(Aggregate, FaultFreeSetGivesFalseAlarmsPerFlightHour) {
  std::vector<RunRecord> runs;
  for (int i = 0; i < 10; ++i) {
    const RunOutcome quiet;  // fault-free, nothing flagged
    runs.push_back({"fault-free-pitch-up", "ekf", false, i < 3 ? false_alarm(quiet, i + 1) : quiet, 720.0});
  }
  const std::vector<TableRow> rows = aggregate(runs);
  ASSERT_EQ(rows.size(), 1u);
  const TableRow& r = rows[0];
  EXPECT_TRUE(r.fault_free);
  EXPECT_EQ(r.runs, 10);
  EXPECT_EQ(r.false_alarms, 3);
  EXPECT_EQ(r.false_alarm_sensors, 1 + 2 + 3);
  EXPECT_DOUBLE_EQ(r.flight_hours, 10 * 720.0 / 3600.0);
  EXPECT_DOUBLE_EQ(r.false_alarms_per_flight_hour, 6 / 2.0);
  EXPECT_TRUE(std::isnan(r.detection_pct));
  EXPECT_TRUE(std::isnan(r.detection_ci_low));
  EXPECT_TRUE(std::isnan(r.isolation_pct));
  EXPECT_EQ(r.missed, 0);
}

TEST(Aggregate, RowsFollowTheFirstAppearanceOfEachPair) {
  std::vector<RunRecord> runs = {{"b", "x", false, missed(), 1.0}, {"a", "y", false, missed(), 1.0},
                                 {"b", "y", false, missed(), 1.0}, {"a", "y", false, missed(), 1.0},
                                 {"b", "x", false, missed(), 1.0}};
  const std::vector<TableRow> rows = aggregate(runs);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].fault_case + rows[0].estimator, "bx");
  EXPECT_EQ(rows[1].fault_case + rows[1].estimator, "ay");
  EXPECT_EQ(rows[2].fault_case + rows[2].estimator, "by");
  EXPECT_EQ(rows[0].runs, 2);
  EXPECT_EQ(rows[1].runs, 2);
}

// fdibench report --by flight: the same records, one row per flight as well; the rows of a pair
// add up to its row over every flight.
TEST(Aggregate, ByFlightSplitsEachPairAndItsRowsAddUpToTheWholeRow) {
  std::vector<RunRecord> runs;
  for (const char* flight : {"cruise", "takeoff-climb", "cruise"}) {
    RunRecord r{"case-3", "aekf", false, detected_at(0.2), 60.0, flight};
    runs.push_back(r);
    r.outcome = missed();
    runs.push_back(r);
  }
  runs.push_back({"case-3", "aekf", false, false_alarm(detected_at(0.4, false), 1), 60.0, "takeoff-climb"});
  const std::vector<TableRow> whole = aggregate(runs);
  const std::vector<TableRow> split = aggregate(runs, true);
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_EQ(whole[0].flight, "");
  EXPECT_FALSE(has_flight_rows(whole));
  ASSERT_EQ(split.size(), 2u);
  EXPECT_TRUE(has_flight_rows(split));
  EXPECT_EQ(split[0].flight, "cruise");
  EXPECT_EQ(split[1].flight, "takeoff-climb");
  EXPECT_EQ(split[0].runs, 4);
  EXPECT_EQ(split[1].runs, 3);
  EXPECT_EQ(split[0].missed, 2);
  EXPECT_EQ(split[1].false_alarms, 1);
  EXPECT_EQ(split[1].isolated, 1);
  EXPECT_EQ(split[0].runs + split[1].runs, whole[0].runs);
  EXPECT_EQ(split[0].detected + split[1].detected, whole[0].detected);
  EXPECT_EQ(split[0].isolated + split[1].isolated, whole[0].isolated);
  EXPECT_DOUBLE_EQ(split[0].detection_pct, 50.0);
  EXPECT_DOUBLE_EQ(split[1].detection_pct, 100.0 * 2 / 3);
}

TEST(Aggregate, OnlyFailedRunsLeaveNoPercentage) {
  const std::vector<RunRecord> runs = {{"osc-1", "aekf", true, RunOutcome{}, 0.0}};
  const TableRow r = aggregate(runs).front();
  EXPECT_EQ(r.runs, 0);
  EXPECT_EQ(r.failed, 1);
  EXPECT_TRUE(std::isnan(r.detection_pct));
  EXPECT_TRUE(std::isnan(r.detection_ci_high));
}

TEST(Aggregate, InexactSweepOutcomesAreCountedAndLeftOutOfDtp) {
  RunOutcome bounded = detected_at(0.7);
  bounded.exact = false;
  const std::vector<RunRecord> runs = {{"c", "e", false, detected_at(0.2), 1.0}, {"c", "e", false, bounded, 1.0}};
  const TableRow r = aggregate(runs).front();
  EXPECT_EQ(r.inexact, 1);
  EXPECT_EQ(r.detected, 2);
  EXPECT_EQ(r.dtp.count, 1);
  EXPECT_EQ(r.dtp.max, 0.2);
}

TEST(Aggregate, FaultFreeSetIsNamedByItsPrefix) {
  EXPECT_TRUE(is_fault_free_case("fault-free"));
  EXPECT_TRUE(is_fault_free_case("fault-free-turbulence"));
  EXPECT_FALSE(is_fault_free_case("oscillation-1"));
  EXPECT_FALSE(is_fault_free_case("no-fault-free"));
}

}  // namespace aggregate_test
}  // namespace fdi
