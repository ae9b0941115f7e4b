// A threshold sweep from the stored RunScore equals a rerun at that threshold: random scripted
// score histories go through SensorMonitor at a reference threshold once (the stored run), and
// again at every swept threshold (the reruns); the sweep of the stored run must give each rerun's
// verdict exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fdi/analysis/threshold_sweep.hpp"
#include "fdi/estimators/moving_mean.hpp"
#include "fdi/models/random.hpp"
#include "scripted_run.hpp"

namespace fdi {
namespace threshold_sweep_test {

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

::testing::AssertionResult same_outcome(const RunOutcome& a, const RunOutcome& b) {
  std::string diff;
  const auto field = [&](const char* name, bool equal) {
    if (!equal) diff += std::string(" ") + name;
  };
  field("fault_free", a.fault_free == b.fault_free);
  field("detected", a.detected == b.detected);
  field("t_detect_s", same(a.t_detect_s, b.t_detect_s));
  field("dtp", same(a.dtp, b.dtp));
  field("missed", a.missed == b.missed);
  field("late", a.late == b.late);
  field("false_alarm", a.false_alarm == b.false_alarm);
  field("t_false_alarm_s", same(a.t_false_alarm_s, b.t_false_alarm_s));
  field("false_alarm_sensors", a.false_alarm_sensors == b.false_alarm_sensors);
  field("isolated_signals", a.isolated_signals == b.isolated_signals);
  field("isolation_correct", a.isolation_correct == b.isolation_correct);
  field("exact", a.exact == b.exact);
  if (diff.empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "differ in:" << diff;
}

const std::vector<int> kSignals = {signal_index(Channel::alpha, 0), signal_index(Channel::alpha, 1),
                                   signal_index(Channel::alpha, 2), signal_index(Channel::vtas, 0)};
constexpr int kSteps = 240;     // 60 s at 4 Hz
constexpr int kOnsetStep = 80;  // 20 s
constexpr double kTmax = 5.0;

struct ScriptedRun {
  FaultTruth truth;
  std::vector<std::vector<double>> scores;
};

// Scores shaped like Van Eykeren & Chu's S factor: a windowed mean of squared normalised innovations, ~1
// while healthy, with an occasional manoeuvre bump; after the onset a faulty sensor adds a ramp,
// an oscillation or a step of random size (some too small to be detected at high thresholds).
// 3 % of the samples are missing (NaN).
ScriptedRun scripted_run(std::uint64_t seed) {
  Rng rng(derive_seed(seed, "sweep-run"));
  ScriptedRun run;
  const bool fault_free = rng.uniform01() < 0.25;
  const int n_faulty = fault_free ? 0 : 1 + static_cast<int>(rng.uniform01() * 2.0);
  for (int i = 0; i < n_faulty; ++i) run.truth.onset_s[kSignals[static_cast<std::size_t>(i)]] = test::script_time(kOnsetStep);
  run.truth.max_detection_time_s = kTmax;
  const int fault_type = static_cast<int>(rng.uniform01() * 3.0);
  const double size = std::exp(4.0 * rng.uniform01() - 1.0);  // e^-1 .. e^3
  const double bump_at = 10.0 + 40.0 * rng.uniform01(), bump = 3.0 * rng.uniform01();
  for (std::size_t i = 0; i < kSignals.size(); ++i) {
    MovingMean window(6);
    std::vector<double> s(kSteps);
    for (int k = 0; k < kSteps; ++k) {
      const double t = test::script_time(k);
      double nu = rng.normal();
      nu += bump * std::exp(-0.5 * (t - bump_at) * (t - bump_at));
      if (run.truth.faulty(kSignals[i]) && k >= kOnsetStep) {
        const double tau = t - test::script_time(kOnsetStep);
        nu += fault_type == 0 ? 0.3 * size * tau : fault_type == 1 ? size * std::sin(2.0 * tau) : size;
      }
      window.push(nu * nu);
      s[static_cast<std::size_t>(k)] = rng.uniform01() < 0.03 ? kNaN : window.mean();
    }
    run.scores.push_back(std::move(s));
  }
  return run;
}

MonitorParams monitor_at(double threshold, int confirm) {
  MonitorParams m;
  m.threshold = threshold;
  m.confirm_samples = confirm;
  return m;
}

// Thresholds to sweep: a fixed grid plus every stored record score (the boundary of strict ">").
std::vector<double> thresholds_for(const RunScore& stored) {
  std::vector<double> t = {0.3, 0.8, 1.2, 1.7, 2.5, 3.5, 5.0, 8.0, 13.0, 25.0, 60.0, 150.0};
  for (const SensorScoreTrace& tr : stored.sensors) {
    for (const RecordPoint& p : tr.healthy_records) t.push_back(p.score);
    for (const RecordPoint& p : tr.fault_records) t.push_back(p.score);
  }
  return t;
}

// How many reruns showed each kind of verdict: the random scripts must reach every rule.
struct Coverage {
  int detected = 0, missed = 0, late = 0, false_alarm = 0, flagged_before_onset = 0, isolated = 0,
      wrongly_isolated = 0, fault_free = 0;
  void add(const RunOutcome& o, double t_onset) {
    detected += o.detected;
    missed += o.missed;
    late += o.late;
    false_alarm += o.false_alarm;
    flagged_before_onset += o.detected && o.false_alarm && o.t_detect_s == t_onset;
    isolated += !o.fault_free && o.isolation_correct;
    wrongly_isolated += !o.fault_free && !o.isolation_correct;
    fault_free += o.fault_free;
  }
  void expect_every_kind() const {
    EXPECT_GT(detected, 0);
    EXPECT_GT(missed, 0);
    EXPECT_GT(late, 0);
    EXPECT_GT(false_alarm, 0);
    EXPECT_GT(flagged_before_onset, 0);
    EXPECT_GT(isolated, 0);
    EXPECT_GT(wrongly_isolated, 0);
    EXPECT_GT(fault_free, 0);
  }
};

void expect_sweep_equals_rerun(int confirm, const RunScorerParams& params, int* exact_count, int* total,
                               Coverage* coverage) {
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const ScriptedRun run = scripted_run(seed * 31 + static_cast<std::uint64_t>(confirm));
    const RunScore stored =
        test::score_with_monitor(run.truth, kSignals, run.scores, monitor_at(3.0, confirm), params);
    for (double T : thresholds_for(stored)) {
      const RunScore rerun = test::score_with_monitor(run.truth, kSignals, run.scores, monitor_at(T, confirm), params);
      const RunOutcome swept = outcome_at_threshold(stored, T);
      coverage->add(rerun.outcome, test::script_time(kOnsetStep));
      ++*total;
      if (swept.exact) {
        ++*exact_count;
        EXPECT_TRUE(same_outcome(swept, rerun.outcome)) << "seed " << seed << " M " << confirm << " T " << T;
        continue;
      }
      // Outside the stored records: every yes/no and count is still the rerun's, the times are
      // lower bounds of the rerun's.
      RunOutcome bounded = swept;
      bounded.exact = true;
      bounded.t_detect_s = rerun.outcome.t_detect_s;
      bounded.dtp = rerun.outcome.dtp;
      bounded.t_false_alarm_s = rerun.outcome.t_false_alarm_s;
      bounded.late = rerun.outcome.late;
      EXPECT_TRUE(same_outcome(bounded, rerun.outcome)) << "seed " << seed << " T " << T;
      if (swept.detected) {
        EXPECT_LE(swept.t_detect_s, rerun.outcome.t_detect_s);
      }
      if (swept.false_alarm) {
        EXPECT_LE(swept.t_false_alarm_s, rerun.outcome.t_false_alarm_s);
      }
      if (swept.late) {
        EXPECT_TRUE(rerun.outcome.late);
      }
    }
  }
}

TEST(ThresholdSweep, EqualsARerunAtEveryThresholdWithoutConfirmation) {
  RunScorerParams roomy;
  roomy.max_healthy_records = kSteps;
  roomy.max_fault_records = kSteps;
  roomy.fault_record_horizon_tmax = 100.0;
  int exact = 0, total = 0;
  Coverage coverage;
  expect_sweep_equals_rerun(1, roomy, &exact, &total, &coverage);
  EXPECT_EQ(exact, total);  // nothing was cut: every outcome is exact
  EXPECT_GT(total, 1000);
  coverage.expect_every_kind();
}

TEST(ThresholdSweep, EqualsARerunAtEveryThresholdWithConfirmationOverFourSamples) {
  RunScorerParams roomy;
  roomy.max_healthy_records = kSteps;
  roomy.max_fault_records = kSteps;
  roomy.fault_record_horizon_tmax = 100.0;
  int exact = 0, total = 0;
  Coverage coverage;
  expect_sweep_equals_rerun(4, roomy, &exact, &total, &coverage);
  EXPECT_EQ(exact, total);
  coverage.expect_every_kind();
}

TEST(ThresholdSweep, BoundedRecordListsStayExactWhereTheyReachAndBoundTheRest) {
  RunScorerParams tight;
  tight.max_healthy_records = 4;
  tight.max_fault_records = 6;
  tight.fault_record_horizon_tmax = 1.5;
  int exact = 0, total = 0;
  Coverage coverage;
  expect_sweep_equals_rerun(1, tight, &exact, &total, &coverage);
  EXPECT_LT(exact, total);  // the bounds did bite in this test
  EXPECT_GT(exact, 0);
}

TEST(ThresholdSweep, ARunScoredAtTGivesItsOwnVerdictBackAtT) {
  for (std::uint64_t seed = 100; seed < 120; ++seed) {
    const ScriptedRun run = scripted_run(seed);
    for (double T : {1.5, 3.0, 10.0}) {
      const RunScore r = test::score_with_monitor(run.truth, kSignals, run.scores, monitor_at(T, 1));
      const RunOutcome swept = outcome_at_threshold(r, T);
      if (swept.exact) {
        EXPECT_TRUE(same_outcome(swept, r.outcome)) << "seed " << seed << " T " << T;
      }
    }
  }
}

TEST(ThresholdSweep, SweepsEveryRunOfAList) {
  std::vector<RunScore> stored;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const ScriptedRun run = scripted_run(seed);
    stored.push_back(test::score_with_monitor(run.truth, kSignals, run.scores, monitor_at(3.0, 1)));
  }
  const std::vector<RunOutcome> swept = threshold_sweep(stored, 2.0);
  ASSERT_EQ(swept.size(), stored.size());
  for (std::size_t i = 0; i < stored.size(); ++i) EXPECT_TRUE(same_outcome(swept[i], outcome_at_threshold(stored[i], 2.0)));
}

TEST(RunningMaxRecords, FirstRecordAboveTIsTheFirstCrossingOfT) {
  Rng rng(derive_seed(11, "records"));
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> x(300);
    for (double& v : x) v = std::exp(rng.normal());
    RunningMaxRecords rec(300);
    for (std::size_t k = 0; k < x.size(); ++k) rec.push(static_cast<double>(k), x[k]);
    const auto pts = rec.points();
    for (std::size_t i = 1; i < pts.size(); ++i) EXPECT_GT(pts[i].score, pts[i - 1].score);
    EXPECT_EQ(rec.max(), *std::max_element(x.begin(), x.end()));
    for (double T : {0.5, 1.0, 2.0, 4.0, 8.0}) {
      const auto crossing = std::find_if(x.begin(), x.end(), [&](double v) { return v > T; });
      const auto record = std::find_if(pts.begin(), pts.end(), [&](const RecordPoint& p) { return p.score > T; });
      ASSERT_EQ(crossing == x.end(), record == pts.end());
      if (record != pts.end()) {
        EXPECT_EQ(record->t, static_cast<double>(crossing - x.begin()));
      }
    }
  }
}

TEST(RunningMaxRecords, AFullListRefusesEveryLaterRecordAndSaysFromWhen) {
  RunningMaxRecords rec(3, 10.0);
  for (int k = 0; k < 8; ++k) rec.push(k, k);  // every step a record
  ASSERT_EQ(rec.points().size(), 3u);
  EXPECT_EQ(rec.points()[2].t, 2.0);
  EXPECT_TRUE(rec.truncated());
  EXPECT_EQ(rec.complete_until_s(), 3.0);  // the first record refused
  EXPECT_EQ(rec.max(), 7.0);                // the maximum stays exact

  RunningMaxRecords horizon(100, 4.5);
  for (int k = 0; k < 8; ++k) horizon.push(k, k);
  EXPECT_EQ(horizon.points().size(), 5u);  // t = 0 .. 4
  EXPECT_EQ(horizon.complete_until_s(), 5.0);
  horizon.push(9.0, kNaN);
  EXPECT_EQ(horizon.max(), 7.0);
}

TEST(ConfirmedScore, IsTheMinimumOfTheLastMSamplesSkippingGaps) {
  Rng rng(derive_seed(5, "confirm"));
  for (int M : {1, 2, 5, 51}) {
    ConfirmedScore c(M);
    std::vector<double> seen;
    for (int k = 0; k < 3000; ++k) {
      // Noise, then long falling and rising runs: the queue fills up to M, and empties.
      const int phase = (k / 200) % 3;
      const double x = rng.uniform01() < 0.1 ? kNaN
                       : phase == 0      ? rng.uniform01()
                       : phase == 1      ? 10.0 - 0.01 * (k % 200)
                                         : 0.01 * (k % 200);
      const double got = c.push(x);
      if (std::isnan(x)) {
        EXPECT_TRUE(std::isnan(got));
        continue;
      }
      seen.push_back(x);
      if (seen.size() < static_cast<std::size_t>(M)) {
        EXPECT_EQ(got, -INFINITY);
      } else {
        ASSERT_EQ(got, *std::min_element(seen.end() - M, seen.end())) << "M " << M << " k " << k;
      }
    }
  }
}

}  // namespace threshold_sweep_test
}  // namespace fdi
