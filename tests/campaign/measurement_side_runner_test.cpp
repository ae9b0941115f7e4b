// The measurement side of a campaign through the runner (run_flight_sample), on a 40 s cruise:
//  - dispersed sensor and fault values are the flight sample's: its faulty and fault-free runs
//    have the same frames up to the (dispersed) onset, which is the one scored, and the dispersed
//    vane bias shows in the frames;
//  - a flight whose frames are recorded (source: measurements_csv) runs: its fault-free run scores
//    exactly as the simulated run its frames were recorded from, a fault is injected on the
//    recorded frames and detected, and no estimation error is scored (there is no truth).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fdi/models/constants.hpp"
#include "fdi/runner/campaign_runner.hpp"
#include "fdi/runner/flight_sample_build.hpp"
#include "fdi/runner/flight_truth.hpp"
#include "fdi/runner/loaded_campaign.hpp"
#include "numeric_csv.hpp"
#include "test_support.hpp"

namespace fdi {
namespace measurement_side_runner_test {

namespace fs = std::filesystem;


class MeasurementSide : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fdi-measurement-side-" + std::to_string(getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // The cruise without turbulence, 40 s: the Van Eykeren & Chu faults start at 30 s.
    std::ofstream(dir_ / "short.yaml") << "aircraft: " << test::source_path("scenarios/aircraft/b747.yaml") << "\n"
                                       << "initial: {altitude_ft: 35000, mach: 0.8, heading_deg: 90, trim: level}\n"
                                       << "duration_s: 40\nrate_hz: 100\n"
                                       << "autopilot: {altitude_hold: true, speed_hold: true, heading_hold: true}\n";
    // Two estimators at their defaults: the kinematic AEKF and the voter.
    std::ofstream(dir_ / "estimators.yaml") << "estimators:\n  - {type: kinematic_aekf, name: aekf}\n"
                                            << "  - {type: triplex_voter, name: voter}\n";
  }
  void TearDown() override {
    if (!::testing::Test::HasFailure()) fs::remove_all(dir_);
  }

  // A campaign of `flight` (a file in the test folder) with the case-3 runaway and a fault-free set.
  LoadedCampaign campaign(const std::string& name, const std::string& flight, const std::string& dispersions) {
    std::ofstream(dir_ / (name + ".yaml"))
        << "seed: 7\nflights: [{name: f, file: " << flight << "}]\n"
        << "sensors: " << test::source_path("scenarios/sensors/default.yaml") << "\n"
        << "estimators: estimators.yaml\n"
        << dispersions << "fault_cases:\n"
        << "  - {file: " << test::source_path("scenarios/faults/van-eykeren-chu-case-3.yaml") << ", name: case-3}\n"
        << "  - {name: fault-free}\n";
    return load_campaign((dir_ / (name + ".yaml")).string());
  }

  static std::vector<StoredRun> run_sample(const LoadedCampaign& c, const RunTable& t, int sample) {
    std::vector<int> runs;
    for (int r = 0; r < static_cast<int>(t.runs.size()); ++r)
      if (t.runs[r].sample == sample) runs.push_back(r);
    return run_flight_sample(c, t, sample, runs, [](const RunEntry&) { return true; });
  }

  fs::path dir_;
};

TEST_F(MeasurementSide, DispersedSensorsAndFaultsAreTheSamplesAndReachTheFrames) {
  const LoadedCampaign c = campaign("dispersed", "short.yaml",
                                    "dispersions:\n  monte_carlo:\n    runs: 1\n    draw:\n"
                                    "      alpha_bias_deg: {uniform: [0.4, 0.6]}\n"
                                    "      fault.onset_s: {uniform: [20, 25]}\n");
  const RunTable t = build_run_table(c.spec);
  ASSERT_EQ(t.runs.size(), 2u);
  const auto runs = run_sample(c, t, 0);
  ASSERT_TRUE(runs[0].ok) << runs[0].error;
  ASSERT_TRUE(runs[1].ok) << runs[1].error;
  const auto values = nlohmann::json::parse(runs[0].parameters_json);
  const double bias_deg = values.at("alpha_bias_deg").get<double>(), onset = values.at("fault.onset_s").get<double>();
  EXPECT_EQ(runs[1].parameters_json, runs[0].parameters_json);
  // The scored onset is the dispersed one.
  for (const auto& e : runs[0].estimators) EXPECT_EQ(nlohmann::json::parse(e.score_json).at("t_onset_s"), onset);
  const test::NumericCsv faulty = test::parse_numeric_csv(runs[0].history_csv), free = test::parse_numeric_csv(runs[1].history_csv);
  ASSERT_EQ(faulty.rows.size(), free.rows.size());
  ASSERT_GT(faulty.rows.size(), 3000u);
  const int a1 = faulty.column("alpha_1"), truth = faulty.column("truth_alpha");
  double mean_offset = 0;
  int before = 0, after_differ = 0;
  for (std::size_t k = 0; k < faulty.rows.size(); ++k) {
    if (faulty.rows[k][0] < onset) {
      // Same sensors, same streams, same estimators: the same row, bit for bit.
      for (std::size_t i = 0; i < faulty.header.size(); ++i) {
        if (!(std::isnan(faulty.rows[k][i]) && std::isnan(free.rows[k][i]))) {
          ASSERT_EQ(faulty.rows[k][i], free.rows[k][i]) << faulty.header[i] << " at t = " << faulty.rows[k][0];
        }
      }
      for (int u = 0; u < 3; ++u) mean_offset += faulty.rows[k][a1 + u] - faulty.rows[k][truth];
      ++before;
    } else {
      after_differ += faulty.rows[k][a1] != free.rows[k][a1];
    }
  }
  ASSERT_GT(before, 1000);
  EXPECT_GT(after_differ, 100);
  // The three vanes read the common bias on top of their own calibration scatter (0.05 deg RMS
  // each) and the local flow (small in level flight).
  EXPECT_NEAR(mean_offset / (3 * before) * kRadToDeg, bias_deg, 0.1);
}

TEST_F(MeasurementSide, RecordedFramesRunWithFaultsAndWithoutEstimationErrors) {
  const LoadedCampaign sim = campaign("sim", "short.yaml", "");
  const RunTable st = build_run_table(sim.spec);
  // Record the simulated fault-free run's frames as the runner makes them: a new sample as a
  // number, a held one as an empty cell, a lost one as nan.
  {
    FlightSampleBuild b = build_flight_sample(sim, st, 0, {1});
    ASSERT_EQ(st.run_key(1), "f/nominal/fault-free");
    std::ofstream csv(dir_ / "frames.csv");
    csv << "t";
    for (int s = 0; s < kSignalCount; ++s) csv << ',' << signal_name(s);
    csv << '\n';
    ASSERT_FALSE(run_flight(b.flight, [&](const TruthSample& truth) {
      const MeasurementFrame& f = *b.runs[0].next(&truth);
      csv << fmt::format("{:.17g}", f.t);
      for (int s = 0; s < kSignalCount; ++s) {
        csv << ',';
        if (f.flags[s] & kFresh) csv << (std::isnan(f.value[s]) ? std::string("nan") : fmt::format("{:.17g}", f.value[s]));
      }
      csv << '\n';
      return true;
    }));
  }
  std::ofstream(dir_ / "recorded.yaml") << "aircraft: " << test::source_path("scenarios/aircraft/b747.yaml") << "\n"
                                        << "source: {kind: measurements_csv, file: frames.csv}\n";
  const LoadedCampaign rec = campaign("rec", "recorded.yaml", "");
  const RunTable rt = build_run_table(rec.spec);
  const auto simulated = run_sample(sim, st, 0);
  const auto recorded = run_sample(rec, rt, 0);
  ASSERT_EQ(recorded.size(), 2u);
  for (const auto& r : recorded) ASSERT_TRUE(r.ok) << r.run_key << ": " << r.error;
  ASSERT_EQ(recorded[1].estimators.size(), simulated[1].estimators.size());
  for (std::size_t i = 0; i < recorded[1].estimators.size(); ++i) {
    SCOPED_TRACE(recorded[1].estimators[i].estimator);
    auto r = nlohmann::json::parse(recorded[1].estimators[i].score_json);
    auto s = nlohmann::json::parse(simulated[1].estimators[i].score_json);
    // No truth: no estimation error, where the simulated run has one.
    for (const auto& e : r.at("estimation")) EXPECT_EQ(e.at("whole_run").at("samples"), 0);
    r.erase("estimation");
    s.erase("estimation");
    EXPECT_EQ(r, s);  // the same frames: the same scores and flags
  }
  // The runaway added on the recorded frames is detected by the kinematic AEKF.
  const StoredScore& aekf = recorded[0].estimators[0];
  ASSERT_EQ(aekf.estimator, "aekf");
  EXPECT_TRUE(aekf.detected);
  EXPECT_FALSE(aekf.false_alarm);
  // The history has the frames and the estimators' columns; the truth columns are empty.
  const test::NumericCsv h = test::parse_numeric_csv(recorded[0].history_csv);
  ASSERT_FALSE(h.rows.empty());
  EXPECT_TRUE(std::isnan(h.rows[10][h.column("truth_alpha")]));
  EXPECT_FALSE(std::isnan(h.rows[10][h.column("alpha_1")]));
}

}  // namespace measurement_side_runner_test
}  // namespace fdi
