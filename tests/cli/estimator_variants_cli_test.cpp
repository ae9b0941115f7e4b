// Estimator variants end to end: a campaign whose estimator lists values (`window: [25, 50]`,
// `threshold: [5, 10]`) runs one estimator per combination, each built with its own values and
// named "aekf[window=25,threshold=5]"; the report, `tune` and `replay` all carry those names, and
// the replayed CSV stays parseable although the names hold commas (quoted header fields).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <any>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "cli/cli_runner.hpp"
#include "fdi/recorded/estimate_csv.hpp"
#include "fdi/runner/loaded_campaign.hpp"
#include "fdi/estimators/kinematic_aekf.hpp"
#include "numeric_csv.hpp"

namespace estimator_variants_cli_test {

namespace fs = std::filesystem;
using fdi::test::CliResult;

const std::set<std::string> kVariants = {"aekf[window=25,threshold=5]", "aekf[window=25,threshold=10]",
                                         "aekf[window=50,threshold=5]", "aekf[window=50,threshold=10]"};

class EstimatorVariantsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fdibench-variants-cli-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "short.yaml") << "aircraft: " << fdi::test::source_path("scenarios/aircraft/b747.yaml") << "\n"
                                       << "initial: {altitude_ft: 35000, mach: 0.8, heading_deg: 90, trim: level}\n"
                                       << "duration_s: 12\nrate_hz: 100\n"
                                       << "autopilot: {altitude_hold: true, speed_hold: true, heading_hold: true}\n";
    std::ofstream(dir_ / "estimators.yaml") << "estimators:\n"
                                            << "  - {type: kinematic_aekf, name: aekf, window: [25, 50], threshold: [5, 10]}\n"
                                            << "  - {type: triplex_voter, name: voter}\n";
    std::ofstream(dir_ / "fault.yaml") << "name: runaway\nmax_detection_time_s: 4\nfaults:\n"
                                       << "  - {channel: alpha, sensors: [1, 2], type: runaway, rate_deg_per_s: 3, onset_s: 6}\n";
    campaign_ = (dir_ / "c.yaml").string();
    std::ofstream(campaign_) << "seed: 5\nflights: [{name: cruise, file: short.yaml}]\n"
                             << "sensors: " << fdi::test::source_path("scenarios/sensors/default.yaml") << "\n"
                             << "estimators: estimators.yaml\n"
                             << "dispersions: {monte_carlo: {runs: 2, draw: {mass_kg: {uniform: [260000, 320000]}}}}\n"
                             << "fault_cases: [{file: fault.yaml, name: runaway}, {name: fault-free}]\n";
    db_ = (dir_ / "v.db").string();
  }
  void TearDown() override {
    if (!::testing::Test::HasFailure()) fs::remove_all(dir_);
  }
  CliResult run(const std::vector<std::string>& args) { return fdi::test::run_fdibench(args, dir_ / "stderr.txt"); }

  fs::path dir_;
  std::string campaign_, db_;
};

TEST_F(EstimatorVariantsCli, EachVariantIsBuiltWithItsOwnValues) {
  const fdi::LoadedCampaign c = fdi::load_campaign(campaign_);
  ASSERT_EQ(c.estimators.size(), 5u);
  std::set<std::string> names;
  for (const fdi::EstimatorSpec& e : c.estimators) {
    names.insert(e.name);
    if (e.type != "kinematic_aekf") continue;
    const auto& p = std::any_cast<const fdi::KinematicAekfParams&>(e.params);
    EXPECT_EQ(e.name, "aekf[window=" + std::to_string(p.window_samples) +
                          ",threshold=" + std::to_string(static_cast<int>(p.monitor.threshold)) + "]");
  }
  std::set<std::string> expected = kVariants;
  expected.insert("voter");
  EXPECT_EQ(names, expected);
}

TEST_F(EstimatorVariantsCli, ReportTuneAndReplayCarryTheVariantNames) {
  const CliResult r = run({"run", campaign_, "--db", db_, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const CliResult report = run({"report", db_, "--format", "json"});
  ASSERT_EQ(report.exit_code, 0) << report.err;
  std::set<std::string> reported;
  for (const auto& row : nlohmann::json::parse(report.out)) reported.insert(row["estimator"].get<std::string>());
  std::set<std::string> expected = kVariants;
  expected.insert("voter");
  EXPECT_EQ(reported, expected);

  // `tune aekf` sweeps the four variants; the window is read from each name.
  const CliResult tune = run({"tune", db_, "--estimator", "aekf", "--format", "json"});
  ASSERT_EQ(tune.exit_code, 0) << tune.err;
  const auto t = nlohmann::json::parse(tune.out);
  ASSERT_EQ(t.size(), 1u);
  std::set<std::string> swept;
  for (const auto& v : t[0]["variants"]) {
    const std::string name = v["variant"].get<std::string>();
    swept.insert(name);
    EXPECT_EQ(name.rfind("aekf[window=" + std::to_string(v["window"].get<int>()) + ",", 0), 0u) << name;
  }
  EXPECT_EQ(swept, kVariants);
  // One variant alone, by its full name.
  const CliResult one = run({"tune", db_, "--estimator", "aekf[window=50,threshold=10]", "--format", "json"});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(nlohmann::json::parse(one.out)[0]["variants"].size(), 1u);

  // The replayed history: every variant's columns, one field each, although the names hold commas.
  const std::string csv = (dir_ / "replay.csv").string();
  const CliResult replay = run({"replay", db_, "cruise/mc000/runaway", "--out", csv});
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  const fdi::test::NumericCsv table = fdi::test::parse_numeric_csv(fdi::test::file_text(csv));
  const auto has = [&](const std::string& name) {
    return std::find(table.header.begin(), table.header.end(), name) != table.header.end();
  };
  for (const std::string& v : kVariants) EXPECT_TRUE(has(v + ".alpha_hat")) << v;
  EXPECT_TRUE(has("voter.flag_alpha_3"));
  EXPECT_GT(table.rows.size(), 1000u);
  for (const auto& row : table.rows) ASSERT_EQ(row.size(), table.header.size());
}

}  // namespace estimator_variants_cli_test
