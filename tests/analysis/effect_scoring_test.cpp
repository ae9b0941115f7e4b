// The effect-aware rules (docs/analysis.md, "Effects of a probe fault") on scripted runs: a flag
// on an ADIRU's V_TAS under a fault of that unit's Ps, Pt or Tt probe detects it; a flag on a
// healthy unit's, or on a speed the faulty probe does not feed, is still a false alarm; isolation
// compares the monitored faulty signals; runs with faults on the vanes only (Van Eykeren & Chu) are scored
// as before. Onset 10 s, t_max 4 s, steps of 0.25 s over 30 s.
#include <gtest/gtest.h>

#include <cmath>

#include "fdi/analysis/signal_effects.hpp"
#include "fdi/analysis/threshold_sweep.hpp"
#include "fdi/models/random.hpp"
#include "scripted_run.hpp"

namespace fdi {
namespace effect_scoring_test {

using test::latched;
using test::score_flags;
using test::score_with_monitor;
using test::script_time;

constexpr double kOnset = 10.0;
constexpr double kTmax = 4.0;
constexpr int kSteps = 120;
const int kOnsetStep = static_cast<int>(kOnset / test::kScriptDt);

int sig(Channel c, int unit) { return signal_index(c, unit); }
const int v1 = sig(Channel::vtas, 0), v2 = sig(Channel::vtas, 1), v3 = sig(Channel::vtas, 2);
const int a1 = sig(Channel::alpha, 0), a2 = sig(Channel::alpha, 1), a3 = sig(Channel::alpha, 2);
// What kinematic_aekf and triplex_voter monitor: the vanes and each ADIRU's V_TAS.
const std::vector<int> kKinematic = {a1, a2, a3, sig(Channel::beta, 0), sig(Channel::beta, 1), sig(Channel::beta, 2),
                                     v1, v2, v3};
// What airdata_aekf monitors: alpha, Ps, Pt, Tt of each ADIRU.
std::vector<int> airdata_signals() {
  std::vector<int> s;
  for (Channel c : {Channel::alpha, Channel::ps, Channel::pt, Channel::tt})
    for (int u = 0; u < kAdiruCount; ++u) s.push_back(sig(c, u));
  return s;
}

// The injected faults: `channel` on the given units from `onset`.
FaultTruth injected(Channel channel, std::array<bool, kAdiruCount> units, double onset = kOnset) {
  FaultTruth t;
  t.add(channel, units, onset);
  t.max_detection_time_s = kTmax;
  return t;
}

// Scores that cross T = 10 at the given step per signal and stay above it (-1: never), flagged by
// a latching SensorMonitor: the run the scorer sees and the one a sweep reconstructs.
RunScore score_crossings(const FaultTruth& truth, const std::vector<int>& signals,
                         const std::function<int(int)>& crossing_step) {
  std::vector<std::vector<double>> scores(signals.size(), std::vector<double>(kSteps, 1.0));
  for (std::size_t i = 0; i < signals.size(); ++i) {
    const int from = crossing_step(signals[i]);
    for (int k = 0; k < kSteps; ++k) scores[i][k] = latched(k, from) ? 20.0 : 1.0;
  }
  return score_with_monitor(truth, signals, scores, MonitorParams{});
}

void expect_sweep_agrees(const RunScore& r) {
  const RunOutcome s = outcome_at_threshold(r, MonitorParams{}.threshold);
  EXPECT_EQ(s.detected, r.outcome.detected);
  if (r.outcome.detected) {
    EXPECT_EQ(s.t_detect_s, r.outcome.t_detect_s);
  }
  EXPECT_EQ(s.false_alarm, r.outcome.false_alarm);
  EXPECT_EQ(s.false_alarm_sensors, r.outcome.false_alarm_sensors);
  EXPECT_EQ(s.isolated_signals, r.outcome.isolated_signals);
  EXPECT_EQ(s.isolation_correct, r.outcome.isolation_correct);
}

TEST(EffectScoring, VtasFlagUnderAPsFaultOfItsUnitIsADetection) {
  const int k = kOnsetStep + 6;
  const RunScore r = score_crossings(injected(Channel::ps, {true, false, false}), kKinematic,
                                     [&](int s) { return s == v1 ? k : -1; });
  const RunOutcome& o = r.outcome;
  EXPECT_TRUE(o.detected);
  EXPECT_EQ(o.t_detect_s, script_time(k));
  EXPECT_EQ(o.dtp, (script_time(k) - kOnset) / kTmax);
  EXPECT_FALSE(o.false_alarm);
  EXPECT_EQ(o.isolated_signals, signal_bit(v1));
  EXPECT_TRUE(o.isolation_correct);
  // The stored truth and trace carry the effect: vtas_1 faulty from the Ps onset.
  EXPECT_TRUE(r.faulty_signals & signal_bit(v1));
  EXPECT_EQ(r.sensors[6].signal, v1);
  EXPECT_EQ(r.sensors[6].onset_s, kOnset);
  expect_sweep_agrees(r);
}

TEST(EffectScoring, PtAndTtFaultsAreDetectedThroughTheirUnitsVtasToo) {
  for (Channel probe : {Channel::pt, Channel::tt}) {
    const int k = kOnsetStep + 3;
    const RunScore r = score_crossings(injected(probe, {false, false, true}), kKinematic,
                                       [&](int s) { return s == v3 ? k : -1; });
    EXPECT_TRUE(r.outcome.detected) << channel_name(probe);
    EXPECT_EQ(r.outcome.t_detect_s, script_time(k));
    EXPECT_FALSE(r.outcome.false_alarm);
    EXPECT_TRUE(r.outcome.isolation_correct);
    expect_sweep_agrees(r);
  }
}

TEST(EffectScoring, FlagOnAHealthyUnitsVtasIsStillAFalseAlarmAndAMiss) {
  // Ps 1 and 2 drift together and drag the median: the voter excludes the healthy vtas_3.
  const int k = kOnsetStep + 4;
  const RunScore r = score_crossings(injected(Channel::ps, {true, true, false}), kKinematic,
                                     [&](int s) { return s == v3 ? k : -1; });
  const RunOutcome& o = r.outcome;
  EXPECT_FALSE(o.detected);
  EXPECT_TRUE(o.missed);
  EXPECT_TRUE(o.false_alarm);
  EXPECT_EQ(o.t_false_alarm_s, script_time(k));
  EXPECT_EQ(o.false_alarm_sensors, 1);
  EXPECT_EQ(o.isolated_signals, signal_bit(v3));
  EXPECT_FALSE(o.isolation_correct);
  expect_sweep_agrees(r);
}

TEST(EffectScoring, FlagOnASpeedTheFaultyProbeDoesNotFeedIsAFalseAlarm) {
  // CAS is computed from Ps and Pt only: a Tt fault leaves cas_1 healthy.
  const int c1 = sig(Channel::cas, 0);
  const RunScore r = score_flags(injected(Channel::tt, {true, false, false}), {v1, c1}, kSteps,
                                 [&](int s, int j) { return s == c1 && latched(j, kOnsetStep + 2); });
  EXPECT_FALSE(r.outcome.detected);
  EXPECT_TRUE(r.outcome.false_alarm);
  EXPECT_FALSE(r.outcome.isolation_correct);
}

TEST(EffectScoring, VtasFlaggedBeforeItsSourcesOnsetIsAFalseAlarm) {
  // Successive faults: Ps 1-2 at 5 s, Pt 1-3 at 12 s (Alcalay et al. section 4's order): vtas_3 is
  // faulty from 12 s only, so its flag at 8 s is a false alarm; its latched flag detects at 12 s.
  FaultTruth t;
  t.add(Channel::ps, {true, true, false}, 5.0);
  t.add(Channel::pt, {true, true, true}, 12.0);
  t.max_detection_time_s = kTmax;  // isolation deadline 16 s
  const RunScore r = score_crossings(t, kKinematic, [](int s) { return s == v3 ? 32 : s == v1 || s == v2 ? 56 : -1; });
  const RunOutcome& o = r.outcome;
  EXPECT_TRUE(o.false_alarm);
  EXPECT_EQ(o.t_false_alarm_s, 8.0);
  EXPECT_EQ(o.false_alarm_sensors, 1);
  EXPECT_TRUE(o.detected);
  EXPECT_EQ(o.t_detect_s, 12.0);
  EXPECT_EQ(o.dtp, (12.0 - 5.0) / kTmax);  // from the run's first onset
  EXPECT_EQ(o.isolated_signals, signal_bit(v1) | signal_bit(v2) | signal_bit(v3));
  EXPECT_TRUE(o.isolation_correct);  // every unit's V_TAS was wrong by the deadline, and flagged
  expect_sweep_agrees(r);
}

TEST(EffectScoring, IsolationComparesTheMonitoredFaultySignalsUnitByUnit) {
  const FaultTruth ps12 = injected(Channel::ps, {true, true, false});
  const int k = kOnsetStep + 2;
  // Both faulty units' V_TAS flagged: isolated.
  const RunScore both = score_crossings(ps12, kKinematic, [&](int s) { return s == v1 || s == v2 ? k : -1; });
  EXPECT_TRUE(both.outcome.isolation_correct);
  EXPECT_FALSE(both.outcome.false_alarm);
  // One of the two: detected, not isolated.
  const RunScore one = score_crossings(ps12, kKinematic, [&](int s) { return s == v1 ? k : -1; });
  EXPECT_TRUE(one.outcome.detected);
  EXPECT_FALSE(one.outcome.isolation_correct);
  // The air-data AEKF monitors the probes: flagging ps_1 and ps_2 isolates (it sees no V_TAS) ...
  const std::vector<int> probes = airdata_signals();
  const int ps1 = sig(Channel::ps, 0), ps2 = sig(Channel::ps, 1), ps3 = sig(Channel::ps, 2), pt1 = sig(Channel::pt, 0);
  const RunScore airdata = score_crossings(ps12, probes, [&](int s) { return s == ps1 || s == ps2 ? k : -1; });
  EXPECT_TRUE(airdata.outcome.detected);
  EXPECT_FALSE(airdata.outcome.false_alarm);
  EXPECT_TRUE(airdata.outcome.isolation_correct);
  expect_sweep_agrees(airdata);
  // ... excluding the healthy ps_3 or the healthy pt_1 of a faulty unit with them does not.
  for (int healthy : {ps3, pt1}) {
    const RunScore extra =
        score_crossings(ps12, probes, [&](int s) { return s == ps1 || s == ps2 || s == healthy ? k : -1; });
    EXPECT_TRUE(extra.outcome.false_alarm) << signal_name(healthy);
    EXPECT_FALSE(extra.outcome.isolation_correct) << signal_name(healthy);
  }
}

TEST(EffectScoring, AFaultTheEstimatorCannotSeeIsMissedAndNotIsolated) {
  // Only the vanes monitored: nothing computed from Ps is in sight, even with no flag at all.
  const RunScore r =
      score_flags(injected(Channel::ps, {true, false, false}), {a1, a2, a3}, kSteps, [](int, int) { return false; });
  EXPECT_TRUE(r.outcome.missed);
  EXPECT_EQ(r.outcome.isolated_signals, 0u);
  EXPECT_FALSE(r.outcome.isolation_correct);
  EXPECT_FALSE(r.outcome.false_alarm);
}

TEST(EffectScoring, VaneFaultsAreScoredAsWithoutEffects) {
  // Van Eykeren & Chu's faults are on the alpha vanes, which feed nothing: random vane-fault truths and
  // random latched flags on the kinematic estimators' nine signals; the faulty set, the onsets and
  // the verdict are those of the rule without effects (isolated set = injected faulty set).
  Rng rng(derive_seed(7, "effect-scoring.vanes"));
  int detected = 0, isolated = 0, false_alarms = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::array<bool, kAdiruCount> units{};
    for (auto& u : units) u = rng.uniform01() < 0.5;
    if (!units[0] && !units[1] && !units[2]) units[trial % 3] = true;
    const FaultTruth truth = injected(Channel::alpha, units, 5.0 + 10.0 * rng.uniform01());
    std::array<int, kSignalCount> from{};
    for (int s : kKinematic) {
      const double u = rng.uniform01();
      from[s] = u < 0.4 ? -1 : static_cast<int>(u * kSteps);
    }
    const RunScore r = score_flags(truth, kKinematic, kSteps, [&](int s, int j) { return latched(j, from[s]); });
    ASSERT_EQ(r.faulty_signals, truth.faulty_signals());
    for (const SensorScoreTrace& tr : r.sensors) {
      if (std::isnan(truth.onset_s[tr.signal])) {
        EXPECT_TRUE(std::isnan(tr.onset_s));
      } else {
        EXPECT_EQ(tr.onset_s, truth.onset_s[tr.signal]);
      }
    }
    EXPECT_EQ(r.outcome.isolation_correct, r.outcome.isolated_signals == truth.faulty_signals());
    detected += r.outcome.detected;
    isolated += r.outcome.isolation_correct;
    false_alarms += r.outcome.false_alarm;
  }
  // Both verdicts occur: the comparison above is not vacuous.
  EXPECT_GT(isolated, 0);
  EXPECT_LT(isolated, 200);
  EXPECT_GT(detected, 0);
  EXPECT_GT(false_alarms, 0);
}

}  // namespace effect_scoring_test
}  // namespace fdi
