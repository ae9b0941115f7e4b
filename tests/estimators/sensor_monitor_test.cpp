// SensorMonitor on scripted score sequences: confirmation over M consecutive samples, re-admission
// after N consecutive samples below a lower (hysteresis) threshold, NaN scores that change
// nothing, and the time of the first flag kept across re-admissions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "fdi/estimators/sensor_monitor.hpp"

namespace fdi {
namespace sensor_monitor_test {

constexpr double kN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDt = 0.01;  // 100 Hz, a step that is not exact in binary on purpose

// Feeds scores[k] at t0 + k * dt (times formed as a product, as frame times are); returns the flag
// after each.
std::vector<int> run(SensorMonitor& m, const std::vector<double>& scores, double t0 = 0.0) {
  std::vector<int> flags;
  for (std::size_t k = 0; k < scores.size(); ++k)
    flags.push_back(m.update(t0 + static_cast<double>(k) * kDt, scores[k]) ? 1 : 0);
  return flags;
}

MonitorParams params(int confirm, bool readmit = false, int hold = 6) {
  MonitorParams p;
  p.threshold = 10.0;
  p.confirm_samples = confirm;
  p.readmit = readmit;
  p.recovery_threshold = 2.0;
  p.recovery_hold_samples = hold;
  return p;
}

TEST(SensorMonitor, FlagsAfterMConsecutiveSamplesAboveTheThreshold) {
  SensorMonitor m(params(3));
  // A run of two above is broken by one below; the next run of three confirms on its third.
  EXPECT_EQ(run(m, {0, 11, 11, 0, 11, 11, 11, 11}), (std::vector<int>{0, 0, 0, 0, 0, 0, 1, 1}));
  EXPECT_DOUBLE_EQ(m.t_first_fault(), 6 * kDt);
  EXPECT_TRUE(m.faulty());
}

TEST(SensorMonitor, ScoreEqualToTheThresholdIsNotAbove) {
  SensorMonitor m(params(1));
  EXPECT_EQ(run(m, {10, 10, 10, 10.000001}), (std::vector<int>{0, 0, 0, 1}));
}

TEST(SensorMonitor, InfiniteScoreCountsAsAbove) {
  SensorMonitor m(params(2));
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(run(m, {inf, inf}), (std::vector<int>{0, 1}));
}

TEST(SensorMonitor, WithoutReadmissionAFlagStaysForTheRun) {
  SensorMonitor m(params(1, false));
  std::vector<double> s(1000, 0.0);
  s[0] = 50.0;
  const auto f = run(m, s);
  for (int x : f) ASSERT_EQ(x, 1);
}

TEST(SensorMonitor, ReadmitsAfterNConsecutiveSamplesBelowTheRecoveryThreshold) {
  // N = 6: below from sample 1, readmitted at sample 6, the sixth sample below.
  SensorMonitor m(params(1, true, 6));
  EXPECT_EQ(run(m, {20, 1, 1, 1, 1, 1, 1, 1}), (std::vector<int>{1, 1, 1, 1, 1, 1, 0, 0}));
}

TEST(SensorMonitor, HoldIsExactlyNSamplesFromEveryStart) {
  // A count, so the frame times' rounding (0.06 - 0.01 reads 0.049999999999999996) plays no part.
  for (const int hold : {1, 5, 30, 500}) {
    for (int start = 1; start < 120; ++start) {
      SensorMonitor m(params(1, true, hold));
      std::vector<double> s(start + hold + 10, 1.0);
      for (int k = 0; k < start; ++k) s[k] = 20.0;
      const auto f = run(m, s);
      const auto first_clear = std::find(f.begin(), f.end(), 0);
      ASSERT_EQ(first_clear - f.begin(), start + hold - 1)
          << "hold " << hold << " samples, flag raised until sample " << start - 1;
    }
  }
}

TEST(SensorMonitor, HoldOfOneReadmitsOnTheFirstSampleBelow) {
  SensorMonitor m(params(1, true, 1));
  EXPECT_EQ(run(m, {20, 5, 1, 20}), (std::vector<int>{1, 1, 0, 1}));
}

TEST(SensorMonitor, HysteresisBandKeepsTheFlagAndRestartsTheHold) {
  // 5 is below the threshold (10) but above the recovery threshold (2): it keeps the flag and
  // breaks the run below, so the hold counts again from the sample after it.
  SensorMonitor m(params(1, true, 4));
  EXPECT_EQ(run(m, {20, 1, 1, 5, 1, 1, 1, 1, 1}), (std::vector<int>{1, 1, 1, 1, 1, 1, 1, 0, 0}));
  // Scores anywhere in the band never re-admit.
  SensorMonitor band(params(1, true, 1));
  std::vector<double> s(500, 2.0);  // equal to the recovery threshold: not below it
  s[0] = 20.0;
  for (int x : run(band, s)) ASSERT_EQ(x, 1);
}

TEST(SensorMonitor, AfterReadmissionANewFlagNeedsMNewSamplesAndKeepsTheFirstFaultTime) {
  SensorMonitor m(params(2, true, 1));
  // Flagged at sample 1, readmitted at 2, one above (3) is not enough, flagged again at 5.
  EXPECT_EQ(run(m, {11, 11, 0, 11, 0, 11, 11}), (std::vector<int>{0, 1, 0, 0, 0, 0, 1}));
  EXPECT_DOUBLE_EQ(m.t_first_fault(), 1 * kDt);
}

TEST(SensorMonitor, NaNScoresChangeNothing) {
  // Before any flag: no flag from NaN alone.
  SensorMonitor quiet(params(1));
  EXPECT_EQ(run(quiet, {kN, kN, kN}), (std::vector<int>{0, 0, 0}));
  EXPECT_TRUE(std::isnan(quiet.t_first_fault()));
  // During confirmation: NaN neither counts toward M nor breaks the run.
  SensorMonitor confirm(params(3));
  EXPECT_EQ(run(confirm, {11, kN, 11, kN, kN, 11}), (std::vector<int>{0, 0, 0, 0, 0, 1}));
  EXPECT_DOUBLE_EQ(confirm.t_first_fault(), 5 * kDt);
  // While flagged without readmission, and during a hold (the gap of samples 2-4 neither counts
  // nor breaks the run below: with N = 3 the sensor is readmitted at its third sample below).
  SensorMonitor flagged(params(1));
  EXPECT_EQ(run(flagged, {20, kN, kN}), (std::vector<int>{1, 1, 1}));
  SensorMonitor hold(params(1, true, 3));
  EXPECT_EQ(run(hold, {20, 1, kN, kN, kN, 1, 1, 1}), (std::vector<int>{1, 1, 1, 1, 1, 1, 0, 0}));
}

TEST(SensorMonitor, RunsBelowMayStartAtNegativeTimes) {
  // A run below the recovery threshold starting before t = 0 is a run like any other (the
  // monitor once marked "no run" with a negative time, which made such a hold never end; the
  // hold is a count now, and the first fault's time is still kept from a negative start).
  SensorMonitor m(params(1, true, 6));
  EXPECT_EQ(run(m, {20, 1, 1, 1, 1, 1, 1}, -1.0), (std::vector<int>{1, 1, 1, 1, 1, 1, 0}));
}

TEST(SensorMonitor, ResetClearsFlagCountsAndFirstFaultTime) {
  SensorMonitor m(params(2));
  run(m, {11, 11});
  ASSERT_TRUE(m.faulty());
  m.reset();
  EXPECT_FALSE(m.faulty());
  EXPECT_TRUE(std::isnan(m.t_first_fault()));
  // The count above restarted too: one more sample above is not a confirmation.
  EXPECT_EQ(run(m, {11, 11}), (std::vector<int>{0, 1}));
}

TEST(SensorMonitor, ParamsValidationSaysWhatIsWrong) {
  std::string why;
  EXPECT_TRUE(MonitorParams{}.is_valid(&why));
  MonitorParams p;
  p.threshold = 0.0;
  EXPECT_FALSE(p.is_valid(&why));
  EXPECT_EQ(why, "threshold must be a positive number, got 0");
  p = MonitorParams{};
  p.confirm_samples = 0;
  EXPECT_FALSE(p.is_valid(&why));
  EXPECT_EQ(why, "confirm_samples must be at least 1, got 0");
  p = MonitorParams{};
  p.readmit = true;
  p.recovery_threshold = 12.0;
  EXPECT_FALSE(p.is_valid(&why));
  EXPECT_EQ(why, "recovery_threshold must be in (0, threshold = 10], got 12");
  p.recovery_threshold = 2.0;
  p.recovery_hold_samples = 0;
  EXPECT_FALSE(p.is_valid(&why));
  EXPECT_EQ(why, "recovery_hold_samples must be at least 1, got 0");
  // Recovery settings are not checked when re-admission is off.
  p.readmit = false;
  EXPECT_TRUE(p.is_valid(nullptr));
}

}  // namespace sensor_monitor_test
}  // namespace fdi
