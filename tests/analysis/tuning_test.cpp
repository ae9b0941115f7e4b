// Threshold tuning (tuning.hpp): the grid text, the default grid, the pooled numbers at each T,
// the largest healthy score, the recommendation and its margin, on scripted runs whose every
// number is worked out by hand below (dt = 0.25 s, so that times and DTPs are exact in binary).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "fdi/analysis/threshold_sweep.hpp"
#include "fdi/analysis/tuning.hpp"
#include "fdi/analysis/tuning_thresholds.hpp"
#include "fdi/analysis/tuning_writers.hpp"
#include "scripted_run.hpp"

namespace fdi {
namespace tuning_test {

const int kA1 = signal_index(Channel::alpha, 0);
const int kA2 = signal_index(Channel::alpha, 1);
const int kA3 = signal_index(Channel::alpha, 2);
constexpr int kSteps = 200;    // 50 s
constexpr int kOnsetStep = 40;  // 10 s
constexpr double kOnset = 10.0, kTmax = 4.0;

MonitorParams monitor_at(double t) {
  MonitorParams m;
  m.threshold = t;
  return m;
}

// Scores of alpha_1..3 at steps 0..kSteps-1, all 1 unless `bump` says otherwise.
std::vector<std::vector<double>> flat_scores() { return std::vector<std::vector<double>>(3, std::vector<double>(kSteps, 1.0)); }

// The runs below are scored by monitors at threshold `t` (1000: never flagged, open loop).

// A fault-free run whose alpha_2 reaches 4 at 5 s.
RunScore fault_free_run(double t) {
  auto s = flat_scores();
  s[1][20] = 4.0;
  return test::score_with_monitor(test::truth_of({}, kNaN, 0.0), {kA1, kA2, kA3}, s, monitor_at(t));
}

// alpha_1 faulty from 10 s, its score k - 40 at step k >= 40 (> T first at k = 40 + floor(T) + 1);
// alpha_3 reaches 3 before the onset; the healthy alpha_2 reaches 6 after it.
RunScore fault_run_a(double t) {
  auto s = flat_scores();
  for (int k = kOnsetStep; k < kSteps; ++k) s[0][k] = k - kOnsetStep;
  s[2][30] = 3.0;
  s[1][100] = 6.0;
  return test::score_with_monitor(test::truth_of({kA1}, kOnset, kTmax), {kA1, kA2, kA3}, s, monitor_at(t));
}

// alpha_2 faulty from 10 s, its score 2 (k - 40).
RunScore fault_run_b(double t) {
  auto s = flat_scores();
  for (int k = kOnsetStep; k < kSteps; ++k) s[1][k] = 2.0 * (k - kOnsetStep);
  return test::score_with_monitor(test::truth_of({kA2}, kOnset, kTmax), {kA1, kA2, kA3}, s, monitor_at(t));
}

std::vector<TuningRun> scripted_runs(const std::string& variant, double t = 1000.0) {
  return {{"f/0/case-a", "case-a", variant, false, fault_run_a(t)},
          {"f/0/case-b", "case-b", variant, false, fault_run_b(t)},
          {"f/0/fault-free", "fault-free", variant, false, fault_free_run(t)},
          {"f/1/case-a", "case-a", variant, true, {}}};
}

TEST(TuningThresholds, ARangeIncludesItsEndAndAListIsSortedWithoutRepeats) {
  std::string why;
  const auto r = parse_thresholds("0:1:0.1", &why);
  ASSERT_TRUE(r) << why;
  ASSERT_EQ(r->size(), 11u);
  for (int i = 0; i <= 10; ++i) EXPECT_DOUBLE_EQ((*r)[i], 0.1 * i);
  const auto l = parse_thresholds("10, 2,5,2", &why);
  ASSERT_TRUE(l) << why;
  EXPECT_EQ(*l, (std::vector<double>{2, 5, 10}));
  const auto one = parse_thresholds("-3.5", &why);
  ASSERT_TRUE(one) << why;
  EXPECT_EQ(*one, std::vector<double>{-3.5});
}

TEST(TuningThresholds, BadTextsAreRefusedWithTheirMessage) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "expected FROM:TO:STEP or a comma-separated list of numbers, got ''"},
      {"1:5", "expected FROM:TO:STEP or a comma-separated list of numbers, got '1:5'"},
      {"1:5:1:2", "expected FROM:TO:STEP or a comma-separated list of numbers, got '1:5:1:2'"},
      {"1,,2", "expected FROM:TO:STEP or a comma-separated list of numbers, got '1,,2'"},
      {"1,x", "'x' is not a finite number, in '1,x'"},
      {"1:inf:1", "'inf' is not a finite number, in '1:inf:1'"},
      {"nan", "'nan' is not a finite number, in 'nan'"},
      {"1:5:0", "STEP must be positive, got 0 in '1:5:0'"},
      {"1:5:-1", "STEP must be positive, got -1 in '1:5:-1'"},
      {"5:1:1", "FROM (5) is above TO (1) in '5:1:1'"},
      {"0:1:1e-5", "'0:1:1e-5' gives 100001 thresholds; at most 10000"},
  };
  for (const auto& [text, message] : cases) {
    std::string why;
    EXPECT_FALSE(parse_thresholds(text, &why)) << text;
    EXPECT_EQ(why, message) << text;
  }
}

TEST(Tuning, PooledNumbersAtEachThresholdAreTheHandWorkedOnes) {
  const std::vector<TuningRun> runs = scripted_runs("est");
  const std::vector<double> grid = {2, 3.5, 5, 100};
  const EstimatorTuning t = tune_estimator("est", runs, grid);
  ASSERT_EQ(t.variants.size(), 1u);
  const VariantSweep& v = t.variants[0];
  EXPECT_TRUE(std::isnan(v.window));
  // Fault-free and before the onsets: 4 (alpha_2, fault-free run); the 6 of run A's healthy
  // alpha_2 comes after the onset and does not count.
  EXPECT_EQ(v.healthy_peak.score, 4.0);
  EXPECT_EQ(v.healthy_peak.run_key, "f/0/fault-free");
  EXPECT_EQ(v.healthy_peak.signal, kA2);
  // Largest faulty scores: A 159, B 318.
  EXPECT_EQ(v.detection_edge, 159.0);
  ASSERT_EQ(v.points.size(), grid.size());
  for (const TuningPoint& p : v.points) {
    EXPECT_EQ(p.runs, 3);  // the failed run is left out
    EXPECT_EQ(p.fault_runs, 2);
  }
  // T = 2: A detected at k = 43 (DTP 0.75 / 4), B at k = 42 (0.5 / 4); false alarms in the
  // fault-free run and before A's onset (alpha_3, 3 > 2); A's alpha_2 flagged after the onset too,
  // but A already counts as a false-alarm run.
  const TuningPoint& p2 = v.points[0];
  EXPECT_EQ(p2.detected, 2);
  EXPECT_EQ(p2.detection_pct, 100.0);
  EXPECT_EQ(p2.false_alarm_runs, 2);
  EXPECT_DOUBLE_EQ(p2.false_alarm_pct, 200.0 / 3.0);
  EXPECT_EQ(p2.flagged_healthy_after_onset, 0);
  EXPECT_EQ(p2.dtp_count, 2);
  EXPECT_EQ(p2.dtp_mean, (0.75 / 4 + 0.5 / 4) / 2);
  EXPECT_EQ(p2.dtp_max, 0.75 / 4);
  // T = 3.5: only the fault-free run's 4; A's alpha_2 (6) is flagged after the onset.
  const TuningPoint& p35 = v.points[1];
  EXPECT_EQ(p35.false_alarm_runs, 1);
  EXPECT_EQ(p35.flagged_healthy_after_onset, 1);
  EXPECT_EQ(p35.dtp_mean, (1.0 / 4 + 0.5 / 4) / 2);  // A at k = 44, B at k = 42
  // T = 5: no false alarm; A at k = 46 (1.5 s), B at k = 43 (0.75 s).
  const TuningPoint& p5 = v.points[2];
  EXPECT_EQ(p5.false_alarm_runs, 0);
  EXPECT_EQ(p5.flagged_healthy_after_onset, 1);
  EXPECT_EQ(p5.detected, 2);
  EXPECT_EQ(p5.dtp_mean, (1.5 / 4 + 0.75 / 4) / 2);
  EXPECT_EQ(p5.dtp_max, 1.5 / 4);
  // T = 100: A at k = 141 (25.25 s after the onset), B at k = 91 (12.75 s), both after the 3 t_max
  // = 12 s the fault records are kept for: late for certain, their DTP left out as inexact.
  const TuningPoint& p100 = v.points[3];
  EXPECT_EQ(p100.detected, 0);
  EXPECT_EQ(p100.late, 2);
  EXPECT_EQ(p100.missed, 0);
  EXPECT_EQ(p100.inexact, 2);
  EXPECT_EQ(p100.dtp_count, 0);
  EXPECT_TRUE(std::isnan(p100.dtp_mean));
  for (int i = 0; i < 3; ++i) EXPECT_EQ(v.points[i].inexact, 0);
  // The smallest DTP mean with 100 % detection and no false alarm: T = 5, margin 5 - 4.
  ASSERT_TRUE(t.recommended);
  EXPECT_EQ(t.recommended->point, 2u);
  EXPECT_EQ(t.recommended->margin, 1.0);
  // Its per-case table, in table order.
  ASSERT_EQ(t.recommended->rows.size(), 3u);
  EXPECT_EQ(t.recommended->rows[0].fault_case, "case-a");
  EXPECT_EQ(t.recommended->rows[0].failed, 1);
  EXPECT_EQ(t.recommended->rows[0].dtp.mean, 1.5 / 4);
  EXPECT_EQ(t.recommended->rows[2].fault_case, "fault-free");
}

TEST(Tuning, TheSweptPointEqualsThePointOfTheRunsScoredAtThatThreshold) {
  // Scored open loop and swept to T, or scored by monitors at T: the same point, field by field.
  for (double t : {2.0, 3.5, 5.0, 100.0}) {
    const std::vector<TuningRun> open = scripted_runs("est");
    const std::vector<TuningRun> rerun = scripted_runs("est", t);
    std::vector<RunOutcome> swept, stored;
    for (const TuningRun& r : open) swept.push_back(r.failed ? RunOutcome{} : outcome_at_threshold(r.score, t));
    for (const TuningRun& r : rerun) stored.push_back(r.score.outcome);
    std::vector<TableRow> swept_rows, stored_rows;
    const TuningPoint p = tuning_point(t, open, swept, &swept_rows);
    const TuningPoint q = tuning_point(t, rerun, stored, &stored_rows);
    EXPECT_EQ(p.detected, q.detected) << t;
    EXPECT_EQ(p.missed, q.missed) << t;
    EXPECT_EQ(p.late, q.late) << t;
    EXPECT_EQ(p.false_alarm_runs, q.false_alarm_runs) << t;
    EXPECT_EQ(p.flagged_healthy_after_onset, q.flagged_healthy_after_onset) << t;
    EXPECT_EQ(p.dtp_count + p.inexact, q.dtp_count) << t;  // the rerun knows the times the lists cut
    if (p.inexact == 0) {
      EXPECT_EQ(p.dtp_mean, q.dtp_mean) << t;
      EXPECT_EQ(p.dtp_max, q.dtp_max) << t;
    }
    ASSERT_EQ(swept_rows.size(), stored_rows.size());
    for (std::size_t i = 0; i < swept_rows.size(); ++i) EXPECT_EQ(swept_rows[i].isolated, stored_rows[i].isolated) << t;
  }
}

TEST(Tuning, BetweenEqualDtpMeansTheLargerMarginIsRecommended) {
  // Scores are whole numbers: T = 5 and T = 5.5 flag at the same steps.
  const EstimatorTuning t = tune_estimator("est", scripted_runs("est"), std::vector<double>{5, 5.5});
  ASSERT_TRUE(t.recommended);
  EXPECT_EQ(t.variants[0].points[0].dtp_mean, t.variants[0].points[1].dtp_mean);
  EXPECT_EQ(t.recommended->point, 1u);
  EXPECT_EQ(t.recommended->margin, 1.5);
}

TEST(Tuning, VariantsAreSweptApartAndTheirWindowReadFromTheName) {
  std::vector<TuningRun> runs = scripted_runs("est[window=50,threshold=3]");
  for (TuningRun r : scripted_runs("est[threshold=3,window=100]")) runs.push_back(std::move(r));
  const EstimatorTuning t = tune_estimator("est", runs, std::vector<double>{5});
  ASSERT_EQ(t.variants.size(), 2u);
  EXPECT_EQ(t.variants[0].window, 50.0);
  EXPECT_EQ(t.variants[1].window, 100.0);
  EXPECT_EQ(t.variants[1].points[0].runs, 3);
  EXPECT_EQ(estimator_base_name("est[window=50]"), "est");
}

TEST(Tuning, NoRecommendationWhenNoThresholdOfTheGridQualifies) {
  const EstimatorTuning t = tune_estimator("est", scripted_runs("est"), std::vector<double>{2, 3.5, 200});
  EXPECT_FALSE(t.recommended);
  EXPECT_NE(tuning_markdown(std::span(&t, 1)).find("No recommendation"), std::string::npos);
}

TEST(Tuning, TheDefaultGridIsTheOneTwoFiveSeriesAroundBothEdges) {
  // Healthy peak 4 and detection edge 159: from the largest 1-2-5 value at or below 2 to the
  // smallest at or above 318.
  EXPECT_EQ(default_thresholds(scripted_runs("est")), (std::vector<double>{2, 5, 10, 20, 50, 100, 200, 500}));
  EXPECT_TRUE(has_health_scores(scripted_runs("est")));
  std::vector<TuningRun> silent = {{"k", "case-a", "est", false, {}}};
  EXPECT_FALSE(has_health_scores(silent));
  EXPECT_EQ(default_thresholds(silent), std::vector<double>{1.0});
}

TEST(TuningWriters, JsonCarriesEveryPointAndTheRecommendation) {
  const EstimatorTuning t = tune_estimator("est", scripted_runs("est[window=50]"), std::vector<double>{3.5, 5});
  const auto j = nlohmann::json::parse(tuning_json(std::span(&t, 1)));
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["estimator"], "est");
  const auto& v = j[0]["variants"][0];
  EXPECT_EQ(v["variant"], "est[window=50]");
  EXPECT_EQ(v["window"], 50.0);
  EXPECT_EQ(v["largest_healthy_score"], 4.0);
  EXPECT_EQ(v["largest_healthy_sensor"], "alpha_2");
  EXPECT_EQ(v["largest_healthy_run"], "f/0/fault-free");
  ASSERT_EQ(v["points"].size(), 2u);
  const TuningPoint& p = t.variants[0].points[1];
  EXPECT_EQ(v["points"][1]["threshold"], 5.0);
  EXPECT_EQ(v["points"][1]["detected"], p.detected);
  EXPECT_EQ(v["points"][1]["false_alarm_runs"], 0);
  EXPECT_EQ(v["points"][1]["flagged_healthy_after_onset"], 1);
  EXPECT_EQ(v["points"][1]["dtp_mean"], p.dtp_mean);
  EXPECT_EQ(v["points"][0]["false_alarm_pct"], 100.0 / 3.0);
  EXPECT_EQ(j[0]["recommended"]["threshold"], 5.0);
  EXPECT_EQ(j[0]["recommended"]["margin"], 1.0);
}

TEST(TuningWriters, CsvHasOneLinePerPointAndMarkdownBoldsTheRecommendedT) {
  const EstimatorTuning t = tune_estimator("est", scripted_runs("est"), std::vector<double>{3.5, 5, 100});
  const std::string csv = tuning_csv(std::span(&t, 1));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  EXPECT_NE(csv.find("\nest,est,,5,3,2,2,100,0,0,0,0,1,2,0.28125,0.375,0,4,1\n"), std::string::npos) << csv;
  const std::string md = tuning_markdown(std::span(&t, 1));
  EXPECT_NE(md.find("| est | **5** | 100.0 | 0.0 | 0.28 | 0.38 | 0 | 0 | 0 | 1 | 3 | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("Margin to the nearest false alarm: T − 4.00 = 1.00 (T / 4.00 = 1.25)"), std::string::npos) << md;
}

}  // namespace tuning_test
}  // namespace fdi
