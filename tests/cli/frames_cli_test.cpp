// fdibench simulate --sensors --faults --frames, end to end: the frame CSV's columns and rows, the
// truth CSV kept alongside, reproducibility from --seed, a fault on its signals only, and the
// usage errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "numeric_csv.hpp"
#include "test_support.hpp"

namespace frames_cli_test {

namespace fs = std::filesystem;
using fdi::test::CliResult;
using fdi::test::file_text;

fdi::test::CsvText read_csv(const fs::path& p) { return fdi::test::parse_csv_text(file_text(p)); }

// The frame columns of docs/sensors.md ("Frames CSV"), in order.
const std::vector<std::string> kSignals = {
    "alpha_1", "alpha_2", "alpha_3", "beta_1", "beta_2", "beta_3", "ps_1", "ps_2", "ps_3", "pt_1",
    "pt_2", "pt_3", "tt_1", "tt_2", "tt_3", "vtas_1", "vtas_2", "vtas_3", "cas_1", "cas_2",
    "cas_3", "mach_1", "mach_2", "mach_3", "fx_iru", "fy_iru", "fz_iru", "p_m", "q_m", "r_m",
    "phi_m", "theta_m", "psi_m", "gps_vn", "gps_ve", "gps_vd", "gps_h", "eng_ps", "eng_mach", "eng_tt"};

class FramesCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("fdibench-frames-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // A 4 s RCAM approach with a pitch doublet at 1 s: short, with rates to see.
    flight_ = dir_ / "flight.yaml";
    std::ofstream(flight_) << "aircraft: " << fdi::test::source_path("scenarios/aircraft/rcam.yaml") << "\n"
                           << "initial: {altitude_m: 600, tas_mps: 80, trim: level}\n"
                           << "duration_s: 4\nrate_hz: 100\n"
                           << "controls:\n  - {channel: elevator, shape: doublet, start_s: 1, width_s: 1, amplitude_deg: 2}\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  CliResult run(const std::vector<std::string>& args) { return fdi::test::run_fdibench(args, dir_ / "stderr.txt"); }

  fs::path dir_, flight_;
};

TEST_F(FramesCli, WritesTheIssuesColumnsOneRowPerTick) {
  const fs::path frames = dir_ / "out" / "frames.csv";
  const CliResult r = run({"simulate", flight_.string(), "--sensors",
                           fdi::test::source_path("scenarios/sensors/default.yaml"), "--frames", frames.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("frames: sensors "), std::string::npos) << r.err;
  const auto csv = read_csv(frames);
  const auto& rows = csv.rows;
  ASSERT_EQ(rows.size(), 401u);  // 4 s at 100 Hz, both ends
  std::vector<std::string> expected = {"t"};
  expected.insert(expected.end(), kSignals.begin(), kSignals.end());
  for (const auto& s : kSignals) expected.push_back("valid_" + s);
  for (const auto& s : kSignals) expected.push_back("fresh_" + s);
  expected.push_back("configuration");  // the flaps' position: RCAM's one configuration, 0
  EXPECT_EQ(csv.header, expected);
  int alpha_fresh = 0, tt_fresh = 0;
  for (size_t k = 0; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), expected.size()) << "row " << k;
    EXPECT_NEAR(std::stod(rows[k][0]), k * 0.01, 1e-12);
    for (size_t i = 1; i <= kSignals.size(); ++i) EXPECT_TRUE(std::isfinite(std::stod(rows[k][i]))) << expected[i];
    for (size_t i = 0; i < kSignals.size(); ++i) EXPECT_EQ(rows[k][1 + kSignals.size() + i], "1") << expected[i];
    EXPECT_EQ(rows[k].back(), "0");
    alpha_fresh += rows[k][1 + 2 * kSignals.size()] == "1";     // fresh_alpha_1
    tt_fresh += rows[k][1 + 2 * kSignals.size() + 12] == "1";   // fresh_tt_1
  }
  EXPECT_EQ(alpha_fresh, 4 * 16 + 1);  // AoA at 16 Hz
  EXPECT_EQ(tt_fresh, 4 * 2 + 1);      // TAT at 2 Hz
  // SI and radians: alpha about RCAM's approach trim (a few degrees), Ps near 600 m (~94 kPa).
  EXPECT_NEAR(std::stod(rows[0][1]), 0.05, 0.1);
  EXPECT_NEAR(std::stod(rows[0][7]), 94300.0, 500.0);
}

TEST_F(FramesCli, KeepsTheTruthCsvAlongside) {
  const fs::path truth = dir_ / "truth.csv", frames = dir_ / "frames.csv", only = dir_ / "only.csv";
  ASSERT_EQ(run({"simulate", flight_.string(), "--out", truth.string(), "--frames", frames.string()}).exit_code, 0);
  ASSERT_EQ(run({"simulate", flight_.string(), "--out", only.string()}).exit_code, 0);
  EXPECT_EQ(file_text(truth), file_text(only));  // the frames change nothing in the truth
  const auto t = read_csv(truth).rows, f = read_csv(frames).rows;
  ASSERT_EQ(t.size(), f.size());
  for (size_t k = 0; k < t.size(); ++k) EXPECT_EQ(t[k][0], f[k][0]);
}

// Without --sensors the suite is the built-in one, which default.yaml states: the same frames.
TEST_F(FramesCli, DefaultSuiteIsDefaultYaml) {
  const fs::path a = dir_ / "a.csv", b = dir_ / "b.csv";
  ASSERT_EQ(run({"simulate", flight_.string(), "--frames", a.string()}).exit_code, 0);
  ASSERT_EQ(run({"simulate", flight_.string(), "--frames", b.string(), "--sensors",
                 fdi::test::source_path("scenarios/sensors/default.yaml")}).exit_code, 0);
  EXPECT_EQ(file_text(a), file_text(b));
}

TEST_F(FramesCli, SameSeedSameFramesOtherSeedOtherFrames) {
  const fs::path a = dir_ / "a.csv", b = dir_ / "b.csv", c = dir_ / "c.csv", d = dir_ / "d.csv";
  ASSERT_EQ(run({"simulate", flight_.string(), "--frames", a.string(), "--seed", "5"}).exit_code, 0);
  ASSERT_EQ(run({"simulate", flight_.string(), "--frames", b.string(), "--seed", "5"}).exit_code, 0);
  ASSERT_EQ(run({"simulate", flight_.string(), "--frames", c.string(), "--seed", "6"}).exit_code, 0);
  ASSERT_EQ(run({"simulate", flight_.string(), "--frames", d.string()}).exit_code, 0);
  EXPECT_EQ(file_text(a), file_text(b));
  EXPECT_NE(file_text(a), file_text(c));
  EXPECT_NE(file_text(a), file_text(d));  // the default run seed is 1, not 5
}

// A fault on alpha_2 from 2 s: alpha_2 departs from the fault-free twin (same seed) after its
// onset and every other column is identical.
TEST_F(FramesCli, AFaultShowsOnItsSignalOnly) {
  const fs::path faults = dir_ / "faults.yaml", clean = dir_ / "clean.csv", faulty = dir_ / "faulty.csv";
  std::ofstream(faults) << "name: alpha-2-bias\nmax_detection_time_s: 1\n"
                        << "faults:\n  - {channel: alpha, sensors: [2], type: bias, amplitude_deg: 3, onset_s: 2}\n";
  ASSERT_EQ(run({"simulate", flight_.string(), "--frames", clean.string(), "--seed", "3"}).exit_code, 0);
  const CliResult r = run({"simulate", flight_.string(), "--frames", faulty.string(), "--seed", "3", "--faults", faults.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("fault case 'alpha-2-bias'"), std::string::npos) << r.err;
  const auto c = read_csv(clean).rows, f = read_csv(faulty).rows;
  ASSERT_EQ(c.size(), f.size());
  const size_t alpha2 = 2;  // column of alpha_2
  for (size_t k = 0; k < c.size(); ++k) {
    const double t = std::stod(c[k][0]);
    for (size_t i = 0; i < c[k].size(); ++i) {
      if (i == alpha2 && t >= 2.0) {
        EXPECT_NEAR(std::stod(f[k][i]) - std::stod(c[k][i]), 3.0 * 3.14159265358979323846 / 180.0, 1e-4) << t;
      } else {
        EXPECT_EQ(f[k][i], c[k][i]) << "column " << i << " at t = " << t;
      }
    }
  }
}

// The frames written, read back as a recorded flight (source: measurements_csv, default column
// map: the signal names): the same values and validity (freshness follows that file's own rule).
// Such a flight has no truth: --out is refused.
TEST_F(FramesCli, WrittenFramesReadBackAsRecordedMeasurements) {
  const fs::path first = dir_ / "first.csv", again = dir_ / "again.csv", rec = dir_ / "recorded.yaml";
  ASSERT_EQ(run({"simulate", flight_.string(), "--frames", first.string(), "--seed", "4"}).exit_code, 0);
  std::ofstream(rec) << "aircraft: " << fdi::test::source_path("scenarios/aircraft/rcam.yaml") << "\n"
                     << "source: {kind: measurements_csv, file: first.csv}\n";
  const CliResult r = run({"simulate", rec.string(), "--frames", again.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto a = read_csv(first), b = read_csv(again);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (size_t i = 0; i <= 2 * kSignals.size(); ++i) EXPECT_EQ(a.header[i], b.header[i]) << "column " << i;
  for (size_t k = 0; k < a.rows.size(); ++k)
    for (size_t i = 0; i <= 2 * kSignals.size(); ++i)
      EXPECT_EQ(a.rows[k][i], b.rows[k][i]) << "row " << k << " column " << i;
  const CliResult no_truth = run({"simulate", rec.string(), "--out", (dir_ / "t.csv").string()});
  EXPECT_EQ(no_truth.exit_code, 2);
  EXPECT_NE(no_truth.err.find("has recorded measurements and no truth: give --frames, not --out"), std::string::npos)
      << no_truth.err;
}

TEST_F(FramesCli, UsageErrors) {
  const std::string frames = (dir_ / "f.csv").string();
  CliResult r = run({"simulate", flight_.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nothing to write: give --out (truth CSV), --frames (measurement frames) or both"),
            std::string::npos) << r.err;
  r = run({"simulate", flight_.string(), "--out", frames, "--faults",
           fdi::test::source_path("scenarios/faults/van-eykeren-chu-case-1.yaml")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--faults requires --frames"), std::string::npos) << r.err;
  const std::string bad = fdi::test::data_path("bad-sensors/negative_noise.yaml");
  r = run({"simulate", flight_.string(), "--frames", frames, "--sensors", bad});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("error: " + bad + ":2:"), std::string::npos) << r.err;
  // A channel faster than the frames.
  const fs::path fast = dir_ / "fast.yaml";
  std::ofstream(fast) << "air_data:\n  alpha: {rate_hz: 200}\n";
  r = run({"simulate", flight_.string(), "--frames", frames, "--sensors", fast.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot be sampled by the frames of " + flight_.string() +
                       " (100 Hz): alpha samples at 200 Hz, above the base rate of 100 Hz"),
            std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(frames));  // refused before anything runs
}

}  // namespace frames_cli_test
