// End to end: `fdibench tune` on the small campaign's database. At the stored threshold its pooled
// numbers are the report's (the same runs, summed over the fault cases); every bad request is
// refused with its message and exit code 2.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli/campaign_db.hpp"
#include "fdi/store/results_store.hpp"
#include "fdi/store/score_json.hpp"
#include "fdi/store/tuning_runs.hpp"

namespace tune_cli_test {

namespace fs = std::filesystem;
using fdi::test::CliResult;

class TuneCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("fdibench-tune-cli-" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    fs::create_directories(*dir_);
    db_ = new std::string(fdi::test::shared_small_campaign_db());
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete db_;
  }
  CliResult run(const std::vector<std::string>& args) { return fdi::test::run_fdibench(args, *dir_ / "stderr.txt"); }
  // The estimators of scenarios/estimators/default.yaml as stored, "aekf, ekf, voter, ...".
  static std::string stored_names() {
    std::string s;
    for (const std::string& n : fdi::stored_estimators(fdi::ResultsStore(*db_, fdi::ResultsStore::Mode::read).runs()))
      s += (s.empty() ? "" : ", ") + n;
    return s;
  }

  static fs::path* dir_;
  static std::string* db_;
};
fs::path* TuneCli::dir_ = nullptr;
std::string* TuneCli::db_ = nullptr;

TEST_F(TuneCli, AtTheStoredThresholdItsNumbersAreTheReportsSummedOverTheCases) {
  // aekf's threshold in scenarios/estimators/default.yaml is 10.
  const CliResult t = run({"tune", *db_, "--estimator", "aekf", "--thresholds", "10", "--format", "json"});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const CliResult r = run({"report", *db_, "--format", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto tune = nlohmann::json::parse(t.out);
  const auto report = nlohmann::json::parse(r.out);
  ASSERT_EQ(tune.size(), 1u);
  const auto& point = tune[0]["variants"][0]["points"][0];
  int runs = 0, fault_runs = 0, detected = 0, missed = 0, late = 0, false_alarms = 0;
  double dtp_max = 0.0;
  for (const auto& row : report) {
    if (row["estimator"] != "aekf") continue;
    runs += row["runs"].get<int>();
    false_alarms += row["false_alarms"].get<int>();
    if (row["detection_pct"].is_null()) continue;
    fault_runs += row["runs"].get<int>();
    detected += static_cast<int>(std::lround(row["detection_pct"].get<double>() * row["runs"].get<int>() / 100.0));
    missed += row["missed"].get<int>();
    late += row["late"].get<int>();
    if (!row["dtp_max"].is_null()) dtp_max = std::max(dtp_max, row["dtp_max"].get<double>());
  }
  EXPECT_EQ(point["threshold"], 10.0);
  EXPECT_EQ(point["runs"], runs);
  EXPECT_EQ(point["fault_runs"], fault_runs);
  EXPECT_EQ(point["detected"], detected);
  EXPECT_EQ(point["missed"], missed);
  EXPECT_EQ(point["late"], late);
  EXPECT_EQ(point["false_alarm_runs"].get<int>() + point["flagged_healthy_after_onset"].get<int>(), false_alarms);
  EXPECT_EQ(point["dtp_max"], dtp_max);
  EXPECT_EQ(runs, 12);
}

TEST_F(TuneCli, WithoutOptionsEveryEstimatorIsSweptOnItsOwnGrid) {
  const CliResult t = run({"tune", *db_});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  for (const char* heading : {"## aekf\n", "## ekf\n", "## voter\n"}) EXPECT_NE(t.out.find(heading), std::string::npos) << heading;
  EXPECT_NE(t.out.find("| Variant | T | Detection (%) | False alarms (%) | DTP mean | DTP max |"), std::string::npos);
  const CliResult csv = run({"tune", *db_, "--estimator", "voter", "--thresholds", "0.5:2:0.5", "--format", "csv"});
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_EQ(std::count(csv.out.begin(), csv.out.end(), '\n'), 5);  // header + T = 0.5, 1, 1.5, 2
  EXPECT_NE(csv.out.find("\nvoter,voter,,1.5,"), std::string::npos) << csv.out;
}

TEST_F(TuneCli, HelpListsTuneAndPlot) {
  const CliResult r = run({"--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("\n  tune "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n  plot "), std::string::npos) << r.out;
  const CliResult kinds = run({"plot"});  // a kind is required
  EXPECT_EQ(kinds.exit_code, 2);
  EXPECT_NE(kinds.err.find("A subcommand is required"), std::string::npos) << kinds.err;
}

TEST_F(TuneCli, BadRequestsAreRefusedWithTheirMessage) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--estimator", "aekff"}, "error: no estimator 'aekff' in " + *db_ + "; did you mean 'aekf'?\n"},
      {{"--estimator", "kalman-filter"}, "error: no estimator 'kalman-filter' in " + *db_ + "; valid estimators: " + stored_names() + "\n"},
      {{"--thresholds", "5:1:1"}, "error: --thresholds: FROM (5) is above TO (1) in '5:1:1'\n"},
      {{"--thresholds", "1:5:0"}, "error: --thresholds: STEP must be positive, got 0 in '1:5:0'\n"},
      {{"--thresholds", "1,x"}, "error: --thresholds: 'x' is not a finite number, in '1,x'\n"},
  };
  for (const auto& [extra, message] : cases) {
    std::vector<std::string> args = {"tune", *db_};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = run(args);
    EXPECT_EQ(r.exit_code, 2) << message;
    EXPECT_EQ(r.err, message);
    EXPECT_EQ(r.out, "");
  }
}

TEST_F(TuneCli, AnEstimatorThatStoredNoScoreHasNothingToSweep) {
  // A database whose one estimator reports statuses without scores: a RunScore with no sensors.
  const std::string db = (*dir_ / "silent.db").string();
  {
    fdi::CampaignMeta meta;
    meta.campaign_file = "silent.yaml";
    meta.campaign_text = "silent";
    meta.hash = fdi::campaign_hash(meta.campaign_text);
    fdi::ResultsStore store(db, fdi::ResultsStore::Mode::force, meta);
    fdi::StoredRun run;
    run.run_key = "cruise/mc000/fault-free";
    run.flight = "cruise";
    run.sample = "mc000";
    run.fault_case = "fault-free";
    fdi::StoredScore s;
    s.estimator = "silent";
    s.score_json = fdi::score_to_json(fdi::RunScore{});
    run.estimators.push_back(s);
    store.append({run});
  }
  const CliResult named = run({"tune", db, "--estimator", "silent"});
  EXPECT_EQ(named.exit_code, 2);
  EXPECT_EQ(named.err, "error: estimator 'silent' stored no health score in " + db +
                           " (its sensor statuses carry no score): there is nothing to sweep\n");
  const CliResult all = run({"tune", db});
  EXPECT_EQ(all.exit_code, 2);
  EXPECT_EQ(all.err, "error: no estimator in " + db + " stored a health score: there is nothing to sweep\n");
  const CliResult missing = run({"tune", (*dir_ / "absent.db").string()});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_EQ(missing.err, "error: " + (*dir_ / "absent.db").string() + ": no such results database\n");
}

}  // namespace tune_cli_test
