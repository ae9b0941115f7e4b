// Every scoring rule (docs/analysis.md, "Scoring rules") on scripted flag patterns whose verdict
// can be read off the script: onset 10 s, t_max 4 s, steps of 0.25 s over 30 s.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "fdi/analysis/run_scorer.hpp"
#include "scripted_run.hpp"

namespace fdi {
namespace run_scorer_test {

using test::latched;
using test::score_flags;
using test::script_time;
using test::truth_of;

const int a1 = signal_index(Channel::alpha, 0);
const int a2 = signal_index(Channel::alpha, 1);
const int a3 = signal_index(Channel::alpha, 2);
const std::vector<int> kAlphas = {a1, a2, a3};
constexpr double kOnset = 10.0;
constexpr double kTmax = 4.0;
constexpr int kSteps = 120;                       // 0 .. 29.75 s
const int kOnsetStep = static_cast<int>(kOnset / test::kScriptDt);

TEST(RunScorer, DetectionAfterOnsetGivesItsTimeAndDtp) {
  const int k = kOnsetStep + 6;  // 1.5 s after the onset
  const RunScore r = score_flags(truth_of({a1}, kOnset, kTmax), kAlphas, kSteps,
                                 [&](int s, int j) { return s == a1 && latched(j, k); });
  const RunOutcome& o = r.outcome;
  EXPECT_FALSE(o.fault_free);
  EXPECT_TRUE(o.detected);
  EXPECT_EQ(o.t_detect_s, script_time(k));
  EXPECT_EQ(o.dtp, (script_time(k) - kOnset) / kTmax);
  EXPECT_FALSE(o.missed);
  EXPECT_FALSE(o.late);
  EXPECT_FALSE(o.false_alarm);
  EXPECT_TRUE(std::isnan(o.t_false_alarm_s));
  EXPECT_EQ(o.false_alarm_sensors, 0);
  EXPECT_EQ(o.isolated_signals, signal_bit(a1));
  EXPECT_TRUE(o.isolation_correct);
  EXPECT_TRUE(o.exact);
}

// A model failure (every vane beyond T at once, the estimator's own verdict) is an outcome of its
// own: its first time is kept, and with no flag it is neither a detection nor a false alarm.
TEST(RunScorer, AModelFailureIsItsOwnOutcome) {
  RunScorer scorer(truth_of({}, kOnset, kTmax));
  const ChannelValues none = test::no_truth();
  for (int k = 0; k < kSteps; ++k) {
    EstimatorOutput out;
    out.t = script_time(k);
    out.sensor_count = 3;
    for (int i = 0; i < 3; ++i) out.sensors[i].signal = kAlphas[static_cast<size_t>(i)];
    out.estimate_count = 1;
    out.estimates[0].channel = Channel::alpha;
    out.estimates[0].model_failure = k >= 40 && k < 48;  // 10-12 s
    scorer.step(out, none);
  }
  const RunOutcome o = scorer.finish().outcome;
  EXPECT_TRUE(o.fault_free);
  EXPECT_TRUE(o.model_failure);
  EXPECT_EQ(o.t_model_failure_s, script_time(40));
  EXPECT_TRUE(o.model_failure_recorded);
  EXPECT_FALSE(o.false_alarm);
  EXPECT_FALSE(o.detected);
  // Without one: no model failure, no time.
  const RunOutcome quiet = score_flags(truth_of({}, kOnset, kTmax), kAlphas, kSteps, [](int, int) { return false; }).outcome;
  EXPECT_FALSE(quiet.model_failure);
  EXPECT_TRUE(std::isnan(quiet.t_model_failure_s));
}

TEST(RunScorer, FlagAtTheOnsetStepIsADetectionWithZeroDtp) {
  const RunScore r = score_flags(truth_of({a1}, kOnset, kTmax), kAlphas, kSteps,
                                 [&](int s, int j) { return s == a1 && latched(j, kOnsetStep); });
  EXPECT_TRUE(r.outcome.detected);
  EXPECT_EQ(r.outcome.t_detect_s, kOnset);
  EXPECT_EQ(r.outcome.dtp, 0.0);
  EXPECT_FALSE(r.outcome.false_alarm);
}

TEST(RunScorer, FlagBeforeOnsetIsAFalseAlarmAndTheLatchedFlagDetectsAtOnset) {
  const int k = kOnsetStep - 8;  // 2 s before the onset, then latched
  const RunScore r = score_flags(truth_of({a1}, kOnset, kTmax), kAlphas, kSteps,
                                 [&](int s, int j) { return s == a1 && latched(j, k); });
  const RunOutcome& o = r.outcome;
  EXPECT_TRUE(o.false_alarm);
  EXPECT_EQ(o.t_false_alarm_s, script_time(k));
  EXPECT_EQ(o.false_alarm_sensors, 1);
  EXPECT_TRUE(o.detected);
  EXPECT_EQ(o.t_detect_s, kOnset);  // the first step at or after the onset
  EXPECT_EQ(o.dtp, 0.0);
  EXPECT_TRUE(o.isolation_correct);
}

TEST(RunScorer, TransientFlagBeforeOnsetIsAFalseAlarmOnly) {
  // Raised 2 s before the onset, dropped 1 s later (a re-admitting monitor), never again.
  const int k = kOnsetStep - 8;
  const RunScore r = score_flags(truth_of({a1}, kOnset, kTmax), kAlphas, kSteps,
                                 [&](int s, int j) { return s == a1 && j >= k && j < k + 4; });
  EXPECT_TRUE(r.outcome.false_alarm);
  EXPECT_FALSE(r.outcome.detected);
  EXPECT_TRUE(r.outcome.missed);
  // It was flagged before the deadline, so it is in the isolated set.
  EXPECT_EQ(r.outcome.isolated_signals, signal_bit(a1));
}

TEST(RunScorer, FlagOnAHealthySensorIsAFalseAlarmAndSpoilsIsolation) {
  const int k_healthy = kOnsetStep + 2, k_faulty = kOnsetStep + 6;
  const RunScore r = score_flags(truth_of({a1}, kOnset, kTmax), kAlphas, kSteps, [&](int s, int j) {
    return (s == a2 && latched(j, k_healthy)) || (s == a1 && latched(j, k_faulty));
  });
  const RunOutcome& o = r.outcome;
  EXPECT_TRUE(o.false_alarm);
  EXPECT_EQ(o.t_false_alarm_s, script_time(k_healthy));
  EXPECT_EQ(o.false_alarm_sensors, 1);
  // A healthy sensor flagged first is no detection: the detection is the faulty sensor's flag.
  EXPECT_TRUE(o.detected);
  EXPECT_EQ(o.t_detect_s, script_time(k_faulty));
  EXPECT_EQ(o.isolated_signals, signal_bit(a1) | signal_bit(a2));
  EXPECT_FALSE(o.isolation_correct);
}

TEST(RunScorer, AnyFlagInAFaultFreeRunIsAFalseAlarm) {
  const FaultTruth fault_free;  // no fault at all
  const RunScore flagged =
      score_flags(fault_free, kAlphas, kSteps, [&](int s, int j) { return s != a1 && latched(j, 100); });
  const RunOutcome& o = flagged.outcome;
  EXPECT_TRUE(o.fault_free);
  EXPECT_TRUE(o.false_alarm);
  EXPECT_EQ(o.t_false_alarm_s, script_time(100));
  EXPECT_EQ(o.false_alarm_sensors, 2);
  EXPECT_FALSE(o.detected);
  EXPECT_FALSE(o.missed);
  EXPECT_FALSE(o.late);
  EXPECT_TRUE(std::isnan(o.dtp));
  EXPECT_FALSE(o.isolation_correct);  // the isolated set must be empty in a fault-free run

  const RunScore quiet = score_flags(fault_free, kAlphas, kSteps, [](int, int) { return false; });
  EXPECT_FALSE(quiet.outcome.false_alarm);
  EXPECT_FALSE(quiet.outcome.missed);
  EXPECT_TRUE(quiet.outcome.isolation_correct);
  EXPECT_EQ(quiet.flight_time_s(), script_time(kSteps - 1));
  EXPECT_EQ(quiet.steps, kSteps);
}

TEST(RunScorer, DetectionAfterTmaxIsLateAndNotIsolatedInTime) {
  const int k = kOnsetStep + 24;  // 6 s = 1.5 t_max after the onset
  const RunScore r = score_flags(truth_of({a1}, kOnset, kTmax), kAlphas, kSteps,
                                 [&](int s, int j) { return s == a1 && latched(j, k); });
  EXPECT_TRUE(r.outcome.detected);
  EXPECT_TRUE(r.outcome.late);
  EXPECT_EQ(r.outcome.dtp, 1.5);
  EXPECT_FALSE(r.outcome.missed);
  EXPECT_EQ(r.outcome.isolated_signals, 0u);
  EXPECT_FALSE(r.outcome.isolation_correct);
}

TEST(RunScorer, DetectionExactlyAtTmaxIsInTime) {
  const int k = kOnsetStep + 16;  // 4 s = t_max
  const RunScore r = score_flags(truth_of({a1}, kOnset, kTmax), kAlphas, kSteps,
                                 [&](int s, int j) { return s == a1 && latched(j, k); });
  EXPECT_EQ(r.outcome.dtp, 1.0);
  EXPECT_FALSE(r.outcome.late);
  EXPECT_TRUE(r.outcome.isolation_correct);  // flagged at the deadline itself
}

TEST(RunScorer, NoFlagByTheEndIsMissed) {
  const RunScore r = score_flags(truth_of({a1}, kOnset, kTmax), kAlphas, kSteps, [](int, int) { return false; });
  EXPECT_FALSE(r.outcome.detected);
  EXPECT_TRUE(r.outcome.missed);
  EXPECT_FALSE(r.outcome.late);
  EXPECT_TRUE(std::isnan(r.outcome.t_detect_s));
  EXPECT_TRUE(std::isnan(r.outcome.dtp));
  EXPECT_FALSE(r.outcome.false_alarm);
  EXPECT_FALSE(r.outcome.isolation_correct);
}

TEST(RunScorer, TwoFaultySensorsIsolateOnlyWhenBothAreFlaggedByTheDeadline) {
  const FaultTruth truth = truth_of({a1, a2}, kOnset, kTmax);
  const int k1 = kOnsetStep + 8, k2 = kOnsetStep + 3;
  const RunScore both = score_flags(truth, kAlphas, kSteps, [&](int s, int j) {
    return (s == a1 && latched(j, k1)) || (s == a2 && latched(j, k2));
  });
  EXPECT_EQ(both.outcome.t_detect_s, script_time(k2));  // the first of the two
  EXPECT_EQ(both.outcome.isolated_signals, signal_bit(a1) | signal_bit(a2));
  EXPECT_TRUE(both.outcome.isolation_correct);
  EXPECT_FALSE(both.outcome.false_alarm);

  // The second one after the deadline: detected in time, isolated wrongly.
  const int k_late = kOnsetStep + 20;
  const RunScore one = score_flags(truth, kAlphas, kSteps, [&](int s, int j) {
    return (s == a1 && latched(j, k_late)) || (s == a2 && latched(j, k2));
  });
  EXPECT_TRUE(one.outcome.detected);
  EXPECT_FALSE(one.outcome.late);
  EXPECT_EQ(one.outcome.isolated_signals, signal_bit(a2));
  EXPECT_FALSE(one.outcome.isolation_correct);
}

TEST(RunScorer, VoterExcludingTheHealthyThirdIsAMissAndAFalseAlarm) {
  // Sensors 1 and 2 fail together and outvote sensor 3, which the voter excludes.
  const int k = kOnsetStep + 4;
  const RunScore r = score_flags(truth_of({a1, a2}, kOnset, kTmax), kAlphas, kSteps,
                                 [&](int s, int j) { return s == a3 && latched(j, k); });
  const RunOutcome& o = r.outcome;
  EXPECT_FALSE(o.detected);
  EXPECT_TRUE(o.missed);
  EXPECT_TRUE(o.false_alarm);
  EXPECT_EQ(o.t_false_alarm_s, script_time(k));
  EXPECT_EQ(o.isolated_signals, signal_bit(a3));
  EXPECT_FALSE(o.isolation_correct);
}

TEST(RunScorer, SuccessiveFaultsMeasureDtpFromTheFirstOnsetAndIsolateByTheLast) {
  FaultTruth truth;
  truth.onset_s[a1] = 5.0;
  truth.onset_s[a2] = 12.0;
  truth.max_detection_time_s = kTmax;  // isolation deadline 16 s
  const int k2 = 13 * 4;                // a2 flagged at 13 s, a1 at 15 s
  const int k1 = 15 * 4;
  const RunScore r = score_flags(truth, kAlphas, kSteps, [&](int s, int j) {
    return (s == a1 && latched(j, k1)) || (s == a2 && latched(j, k2));
  });
  EXPECT_EQ(r.outcome.t_detect_s, 13.0);
  EXPECT_EQ(r.outcome.dtp, (13.0 - 5.0) / kTmax);
  EXPECT_TRUE(r.outcome.late);
  EXPECT_EQ(r.isolation_deadline_s, 16.0);
  EXPECT_TRUE(r.outcome.isolation_correct);
  EXPECT_FALSE(r.outcome.false_alarm);  // a2 was not flagged before its own onset
}

TEST(RunScorer, FlagOnAFaultySensorBeforeItsOwnLaterOnsetIsAFalseAlarm) {
  FaultTruth truth;
  truth.onset_s[a1] = 5.0;
  truth.onset_s[a2] = 12.0;
  truth.max_detection_time_s = kTmax;
  const RunScore r = score_flags(truth, kAlphas, kSteps, [&](int s, int j) { return s == a2 && latched(j, 40); });
  EXPECT_TRUE(r.outcome.false_alarm);
  EXPECT_EQ(r.outcome.t_false_alarm_s, 10.0);
  EXPECT_EQ(r.outcome.t_detect_s, 12.0);  // its latched flag at its own onset
}

TEST(RunScorer, StatusesWithoutASignalAreLeftOutAndCounted) {
  RunScorer scorer(truth_of({a1}, kOnset, kTmax));
  EstimatorOutput out;
  out.sensor_count = 2;
  out.sensors[0].signal = a1;
  out.sensors[1].signal = -1;  // no signal: nothing to score it against
  out.sensors[1].fault = true;
  for (int k = 0; k < 3; ++k) {
    out.t = script_time(k);
    scorer.step(out, test::no_truth());
  }
  const RunScore r = scorer.finish();
  ASSERT_EQ(r.sensors.size(), 1u);
  EXPECT_EQ(r.sensors[0].signal, a1);
  EXPECT_EQ(r.untracked_statuses, 3);
  EXPECT_FALSE(r.outcome.false_alarm);
}

TEST(FaultTruth, AddMarksTheChosenSensorsAndKeepsTheEarliestOnset) {
  FaultTruth t;
  t.add(Channel::alpha, {true, false, true}, 30.0);
  t.add(Channel::alpha, {true, false, false}, 20.0);
  t.add(Channel::ps, {false, true, false}, 40.0);
  EXPECT_EQ(t.onset_s[a1], 20.0);
  EXPECT_TRUE(std::isnan(t.onset_s[a2]));
  EXPECT_EQ(t.onset_s[a3], 30.0);
  EXPECT_EQ(t.onset_s[signal_index(Channel::ps, 1)], 40.0);
  EXPECT_EQ(t.faulty_signals(), signal_bit(a1) | signal_bit(a3) | signal_bit(signal_index(Channel::ps, 1)));
  EXPECT_EQ(t.first_onset_s(), 20.0);
  EXPECT_EQ(t.last_onset_s(), 40.0);
  EXPECT_FALSE(t.fault_free());
}

TEST(FaultTruth, BadTruthIsRefusedWithItsReason) {
  FaultTruth t = truth_of({a1}, kOnset, 0.0);
  std::string why;
  EXPECT_FALSE(t.is_valid(&why));
  EXPECT_EQ(why, "a fault run needs a maximal allowed detection time > 0 s, got 0");
  t.max_detection_time_s = kTmax;
  t.onset_s[a2] = INFINITY;
  EXPECT_FALSE(t.is_valid(&why));
  EXPECT_EQ(why, "onset of alpha_2 must be finite, got inf");
  EXPECT_THROW(RunScorer{t}, std::invalid_argument);
  EXPECT_TRUE(FaultTruth{}.is_valid(&why));  // fault-free needs no t_max
}

TEST(RunScorerParams, BadParamsAreRefusedWithTheirReason) {
  const auto why_of = [](RunScorerParams p) {
    std::string why;
    EXPECT_FALSE(p.is_valid(&why));
    return why;
  };
  RunScorerParams p;
  p.confirm_samples = 0;
  EXPECT_EQ(why_of(p), "confirm_samples must be at least 1, got 0");
  p = {};
  p.max_healthy_records = 0;
  EXPECT_EQ(why_of(p), "max_healthy_records must be at least 1, got 0");
  p = {};
  p.max_fault_records = -2;
  EXPECT_EQ(why_of(p), "max_fault_records must be at least 1, got -2");
  p = {};
  p.fault_record_horizon_tmax = 0.5;
  EXPECT_EQ(why_of(p), "fault_record_horizon_tmax must be >= 1 (a multiple of t_max), got 0.5");
  EXPECT_THROW(RunScorer(FaultTruth{}, p), std::invalid_argument);
  EXPECT_TRUE(RunScorerParams{}.is_valid(nullptr));
}

}  // namespace run_scorer_test
}  // namespace fdi
