// fdibench tune's promise (docs/analysis.md, "Tuning"): its numbers at a threshold T, computed from
// a database scored at another threshold, equal those of the campaign rerun at T. The small test
// campaign (6 cruise samples x Van Eykeren & Chu case 3 and fault-free) is run through the runner library
// at T0 = 10 and again at T, and the tuning of the first database is compared with the stored
// verdicts of the second, field by field.
//  - Open loop (exclude_flagged: false, the scores never depend on the flags): every number.
//  - Closed loop (kinematic_aekf's default exclude_flagged: true) swept down to T < T0: the runs
//    are the same up to their first flag at T, so the false alarms before the onset and the DTP
//    of each run first flagged at its detection (docs/analysis.md, "When the sweep equals a rerun").
#include <gtest/gtest.h>

#include <unistd.h>

#include <fmt/format.h>

#include <any>
#include <filesystem>
#include <limits>
#include <map>

#include "fdi/analysis/threshold_sweep.hpp"
#include "fdi/estimators/kinematic_aekf.hpp"
#include "fdi/runner/campaign_runner.hpp"
#include "fdi/runner/loaded_campaign.hpp"
#include "fdi/store/tuning_runs.hpp"
#include "test_support.hpp"

namespace fdi {
namespace tune_rerun_test {

namespace fs = std::filesystem;

class TuneRerunTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    base_ = new LoadedCampaign(load_campaign(test::data_path("campaigns/small.yaml")));
    table_ = new RunTable(build_run_table(base_->spec));
  }
  static void TearDownTestSuite() {
    delete base_;
    delete table_;
  }
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fdi-tune-rerun-" + std::to_string(getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!::testing::Test::HasFailure()) fs::remove_all(dir_);
  }

  // The small campaign with its kinematic AEKF alone, at threshold t; its stored runs.
  std::vector<TuningRun> run_at(double t, bool exclude_flagged) {
    LoadedCampaign c = *base_;
    std::vector<EstimatorSpec> kept;
    for (EstimatorSpec& e : c.estimators) {
      if (auto* p = std::any_cast<KinematicAekfParams>(&e.params)) {
        p->monitor.threshold = t;
        p->exclude_flagged = exclude_flagged;
        kept.push_back(e);
      }
    }
    EXPECT_EQ(kept.size(), 1u);
    c.estimators = kept;
    CampaignMeta m;
    m.campaign_file = c.spec.file;
    m.campaign_text = c.resolved_text + fmt::format("\n# T = {}, exclude_flagged = {}", t, exclude_flagged);
    m.hash = campaign_hash(m.campaign_text);
    m.seed = c.spec.seed;
    const std::string path = (dir_ / fmt::format("t{}-{}.db", t, exclude_flagged)).string();
    ResultsStore store(path, ResultsStore::Mode::create, m);
    RunnerOptions o;
    o.threads = 2;
    EXPECT_EQ(run_campaign(c, *table_, store, o).failed, 0u);
    return tuning_runs(store.runs(), kept.front().name, store.path());
  }

  static LoadedCampaign* base_;
  static RunTable* table_;
  fs::path dir_;
};
LoadedCampaign* TuneRerunTest::base_ = nullptr;
RunTable* TuneRerunTest::table_ = nullptr;

std::vector<RunOutcome> stored_outcomes(const std::vector<TuningRun>& runs) {
  std::vector<RunOutcome> out;
  for (const TuningRun& r : runs) out.push_back(r.score.outcome);
  return out;
}

void expect_same_rows(const std::vector<TableRow>& a, const std::vector<TableRow>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE(a[i].fault_case);
    EXPECT_EQ(a[i].fault_case, b[i].fault_case);
    EXPECT_EQ(a[i].runs, b[i].runs);
    EXPECT_EQ(a[i].detected, b[i].detected);
    EXPECT_EQ(a[i].missed, b[i].missed);
    EXPECT_EQ(a[i].late, b[i].late);
    EXPECT_EQ(a[i].isolated, b[i].isolated);
    EXPECT_EQ(a[i].false_alarms, b[i].false_alarms);
    EXPECT_EQ(a[i].false_alarm_sensors, b[i].false_alarm_sensors);
    EXPECT_EQ(a[i].dtp.count, b[i].dtp.count);
    if (a[i].dtp.count > 0) {
      EXPECT_EQ(a[i].dtp.mean, b[i].dtp.mean);
      EXPECT_EQ(a[i].dtp.max, b[i].dtp.max);
      EXPECT_EQ(a[i].dtp.min, b[i].dtp.min);
      EXPECT_EQ(a[i].dtp.median, b[i].dtp.median);
    }
    EXPECT_EQ(a[i].inexact, 0);
  }
}

TEST_F(TuneRerunTest, OpenLoopTuningAtTEqualsTheRerunAtTInEveryNumber) {
  const std::vector<TuningRun> at10 = run_at(10.0, false);
  for (double t : {3.0, 20.0}) {
    SCOPED_TRACE(t);
    const std::vector<TuningRun> rerun = run_at(t, false);
    const EstimatorTuning tuned = tune_estimator("aekf", at10, std::vector<double>{t});
    ASSERT_EQ(tuned.variants.size(), 1u);
    const TuningPoint& p = tuned.variants[0].points[0];
    std::vector<TableRow> swept_rows, rerun_rows;
    std::vector<RunOutcome> swept;
    for (const TuningRun& r : at10) swept.push_back(outcome_at_threshold(r.score, t));
    tuning_point(t, at10, swept, &swept_rows);
    const TuningPoint q = tuning_point(t, rerun, stored_outcomes(rerun), &rerun_rows);
    EXPECT_EQ(p.runs, q.runs);
    EXPECT_EQ(p.fault_runs, q.fault_runs);
    EXPECT_EQ(p.detected, q.detected);
    EXPECT_EQ(p.detection_pct, q.detection_pct);
    EXPECT_EQ(p.missed, q.missed);
    EXPECT_EQ(p.late, q.late);
    EXPECT_EQ(p.false_alarm_runs, q.false_alarm_runs);
    EXPECT_EQ(p.false_alarm_pct, q.false_alarm_pct);
    EXPECT_EQ(p.flagged_healthy_after_onset, q.flagged_healthy_after_onset);
    EXPECT_EQ(p.dtp_count, q.dtp_count);
    EXPECT_EQ(p.dtp_mean, q.dtp_mean);
    EXPECT_EQ(p.dtp_max, q.dtp_max);
    EXPECT_EQ(p.inexact, 0);
    expect_same_rows(swept_rows, rerun_rows);
    // Not a comparison of two empty tables: the runs detect, and T = 3 raises false alarms.
    EXPECT_EQ(q.fault_runs, 6);
    EXPECT_GT(q.dtp_count, 0);
    if (t == 3.0) {
      EXPECT_GT(q.false_alarm_runs, 0);
    }
  }
}

TEST_F(TuneRerunTest, ClosedLoopSweptDownIsExactUpToEachRunsFirstFlag) {
  const std::vector<TuningRun> at10 = run_at(10.0, true);
  const double t = 3.0;
  const std::vector<TuningRun> rerun = run_at(t, true);
  std::vector<RunOutcome> swept;
  for (const TuningRun& r : at10) swept.push_back(outcome_at_threshold(r.score, t));
  const TuningPoint p = tuning_point(t, at10, swept);
  const TuningPoint q = tuning_point(t, rerun, stored_outcomes(rerun));
  EXPECT_EQ(p.false_alarm_runs, q.false_alarm_runs);
  EXPECT_GT(q.false_alarm_runs, 0);
  std::map<std::string, const TuningRun*> by_key;
  for (const TuningRun& r : rerun) by_key[r.run_key] = &r;
  int compared = 0;
  for (std::size_t i = 0; i < at10.size(); ++i) {
    const TuningRun& r = *by_key.at(at10[i].run_key);
    double first_flag = std::numeric_limits<double>::infinity();
    for (const SensorScoreTrace& tr : r.score.sensors)
      if (tr.t_first_flag_s < first_flag) first_flag = tr.t_first_flag_s;
    if (!(r.score.outcome.detected && r.score.outcome.t_detect_s == first_flag)) continue;
    ++compared;
    EXPECT_EQ(swept[i].t_detect_s, r.score.outcome.t_detect_s) << r.run_key;
    EXPECT_EQ(swept[i].dtp, r.score.outcome.dtp) << r.run_key;
  }
  EXPECT_GT(compared, 0);
}

}  // namespace tune_rerun_test
}  // namespace fdi
