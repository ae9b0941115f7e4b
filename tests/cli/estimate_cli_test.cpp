// End to end: `fdibench estimate` as a user runs it. The CSV's columns, the scenario of Van Eykeren & Chu
// Fig. 3 (an equal runaway on alpha sensors 1 and 2: the voter flags the healthy sensor 3), common
// random numbers (a faulty run and its fault-free twin agree up to the onset; a seed reproduces a
// run byte for byte) and the refusal of bad files before anything is written.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli/cli_runner.hpp"
#include "numeric_csv.hpp"
#include "test_support.hpp"

namespace estimate_cli_test {

namespace fs = std::filesystem;
using fdi::test::CliResult;

constexpr double kPi = 3.14159265358979323846;

using fdi::test::CsvText;

CsvText read_csv(const fs::path& p) { return fdi::test::parse_csv_text(fdi::test::file_text(p)); }

// The number in row `row`, column `name`.
double at(const CsvText& c, std::size_t row, const std::string& name) {
  return fdi::test::csv_number(c.rows.at(row).at(static_cast<std::size_t>(c.column(name))));
}

const std::string kSensors = fdi::test::source_path("scenarios/sensors/default.yaml");
const std::string kEstimators = fdi::test::source_path("scenarios/estimators/default.yaml");
const std::string kDoubleRunaway = fdi::test::source_path("scenarios/faults/van-eykeren-chu-case-3.yaml");

class EstimateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("fdibench-estimate-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  CliResult run(const std::vector<std::string>& args) { return fdi::test::run_fdibench(args, dir_ / "stderr.txt"); }

  // scenarios/flights/cruise.yaml cut to 36 s: the Van Eykeren & Chu faults start at 30 s.
  std::string short_cruise() {
    std::string text = fdi::test::file_text(fdi::test::source_path("scenarios/flights/cruise.yaml"));
    const auto replace = [&](const std::string& from, const std::string& to) {
      const auto at = text.find(from);
      EXPECT_NE(at, std::string::npos) << "cruise.yaml no longer has '" << from << "'";
      if (at != std::string::npos) text.replace(at, from.size(), to);
    };
    replace("aircraft: ../aircraft/b747.yaml", "aircraft: " + fdi::test::source_path("scenarios/aircraft/b747.yaml"));
    replace("duration_s: 120", "duration_s: 36");
    const fs::path p = dir_ / "cruise-36s.yaml";
    std::ofstream(p) << text;
    return p.string();
  }

  fs::path dir_;
};

TEST_F(EstimateCli, HelpSaysWhatEachFileIsAndWhatTheColumnsAre) {
  const CliResult top = run({"--help"});
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_NE(top.out.find("\n  estimate "), std::string::npos) << top.out;
  const CliResult r = run({"estimate", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  for (const char* s : {"--sensors", "Sensor file", "--faults", "fault-free run", "--estimators",
                        "Estimator file", "--out", "--seed", "NAME.C_hat", "NAME.score_C_1..3",
                        "NAME.flag_C_1..3", "Examples:", "scenarios/estimators/default.yaml"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

// Van Eykeren & Chu Fig. 3 through the command line: the runaway of 9 % of alpha_max (30 deg) per second
// on sensors 1 and 2 from 30 s. The median follows the two faulty vanes; sensor 3 is 1.5 deg away
// after 1.5 / 2.7 = 0.56 s and is flagged 0.5 s later, about 31.06 s.
TEST_F(EstimateCli, DoubleRunawayMakesTheVoterFlagTheHealthySensor) {
  const fs::path csv = dir_ / "out" / "case-3.csv";
  const CliResult r = run({"estimate", short_cruise(), "--sensors", kSensors, "--faults", kDoubleRunaway,
                           "--estimators", kEstimators, "--out", csv.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("voter: flagged alpha_3 at 31."), std::string::npos) << r.err;
  const CsvText c = read_csv(csv);

  // t, then 5 estimators x 3 channels x (hat, 3 scores, 3 flags), in the file's order (the voter's
  // columns are the third block).
  ASSERT_EQ(c.header.size(), 1u + 5u * 3u * 7u);
  EXPECT_EQ(c.header[0], "t");
  EXPECT_EQ(c.header[1], "aekf.V_tas_hat");
  EXPECT_EQ(c.header[22], "ekf.V_tas_hat");
  const std::vector<std::string> voter(c.header.begin() + 43, c.header.begin() + 64);
  EXPECT_EQ(voter, (std::vector<std::string>{
                       "voter.V_tas_hat", "voter.score_V_tas_1", "voter.score_V_tas_2", "voter.score_V_tas_3",
                       "voter.flag_V_tas_1", "voter.flag_V_tas_2", "voter.flag_V_tas_3", "voter.alpha_hat",
                       "voter.score_alpha_1", "voter.score_alpha_2", "voter.score_alpha_3", "voter.flag_alpha_1",
                       "voter.flag_alpha_2", "voter.flag_alpha_3", "voter.beta_hat", "voter.score_beta_1",
                       "voter.score_beta_2", "voter.score_beta_3", "voter.flag_beta_1", "voter.flag_beta_2",
                       "voter.flag_beta_3"}));

  // One row per frame after the first: 36 s at 100 Hz.
  ASSERT_EQ(c.rows.size(), 3600u);
  EXPECT_DOUBLE_EQ(at(c, 0, "t"), 0.01);
  EXPECT_DOUBLE_EQ(at(c, c.rows.size() - 1, "t"), 36.0);
  for (const auto& row : c.rows) ASSERT_EQ(row.size(), c.header.size());

  double t_flag = -1.0;
  std::size_t before_onset = 0;
  for (std::size_t k = 0; k < c.rows.size(); ++k) {
    const double t = at(c, k, "t");
    if (t < 30.0) before_onset = k;
    ASSERT_EQ(at(c, k, "voter.flag_alpha_1"), 0.0) << "t = " << t;
    ASSERT_EQ(at(c, k, "voter.flag_alpha_2"), 0.0) << "t = " << t;
    const bool flagged = at(c, k, "voter.flag_alpha_3") == 1.0;
    if (flagged && t_flag < 0.0) t_flag = t;
    if (t_flag >= 0.0) {
      ASSERT_TRUE(flagged) << "sensor 3 re-admitted at t = " << t;
      ASSERT_GT(at(c, k, "voter.score_alpha_3"), 1.0) << "t = " << t;
    }
  }
  EXPECT_GT(t_flag, 30.9);
  EXPECT_LT(t_flag, 31.3);
  // The consolidated alpha follows the faulty pair: 6 s x 2.7 deg/s above its value at the onset.
  const double rise_deg =
      (at(c, c.rows.size() - 1, "voter.alpha_hat") - at(c, before_onset, "voter.alpha_hat")) * 180.0 / kPi;
  EXPECT_NEAR(rise_deg, 6.0 * 2.7, 1.0);
}

// Common random numbers: with the same seed, the fault-free twin shows the very same rows up to
// the onset (every estimator, every column); the seed reproduces a run byte for byte; another seed
// draws other sensor errors.
TEST_F(EstimateCli, FaultFreeTwinAgreesUpToTheOnsetAndTheSeedReproducesTheRun) {
  const std::string flight = short_cruise();
  const fs::path faulty = dir_ / "faulty.csv", twin = dir_ / "twin.csv", again = dir_ / "again.csv",
                 other = dir_ / "other.csv";
  auto args = [&](const fs::path& out, bool with_fault, const std::string& seed = "42") {
    std::vector<std::string> a = {"estimate", flight, "--sensors", kSensors, "--estimators", kEstimators,
                                  "--seed", seed, "--out", out.string()};
    if (with_fault) {
      a.push_back("--faults");
      a.push_back(kDoubleRunaway);
    }
    return a;
  };
  ASSERT_EQ(run(args(faulty, true)).exit_code, 0);
  const CliResult t = run(args(twin, false));
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.err.find("fault case 'fault-free' (seed 42)"), std::string::npos) << t.err;
  ASSERT_EQ(run(args(again, true)).exit_code, 0);
  ASSERT_EQ(run(args(other, false, "43")).exit_code, 0);

  EXPECT_EQ(fdi::test::file_text(faulty), fdi::test::file_text(again));
  const CsvText f = read_csv(faulty), w = read_csv(twin), o = read_csv(other);
  ASSERT_EQ(f.rows.size(), w.rows.size());
  std::size_t first_difference = f.rows.size();
  for (std::size_t k = 0; k < f.rows.size(); ++k)
    if (f.rows[k] != w.rows[k]) {
      first_difference = k;
      break;
    }
  ASSERT_LT(first_difference, f.rows.size()) << "the fault changed nothing";
  EXPECT_GE(at(f, first_difference, "t"), 30.0);
  EXPECT_LT(at(f, first_difference, "t"), 30.2);
  // The fault-free twin raises no voter flag.
  for (std::size_t k = 0; k < w.rows.size(); ++k)
    for (const char* ch : {"V_tas", "alpha", "beta"})
      for (int i = 1; i <= 3; ++i)
        ASSERT_EQ(at(w, k, "voter.flag_" + std::string(ch) + "_" + std::to_string(i)), 0.0);
  // Another seed: other sensor errors from the first frame on.
  EXPECT_NE(w.rows[0], o.rows[0]);
}

TEST_F(EstimateCli, BadEstimatorFileIsRefusedBeforeAnythingIsWritten) {
  const std::string bad = fdi::test::data_path("bad-estimators/unknown_type_typo.yaml");
  const fs::path csv = dir_ / "out" / "est.csv";
  const CliResult r = run({"estimate", short_cruise(), "--sensors", kSensors, "--estimators", bad, "--out",
                           csv.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: " + bad +
                       ":3:12: estimators[0].type: unknown estimator type 'triplex_votr'; did you mean "
                       "'triplex_voter'?\n");
  EXPECT_FALSE(fs::exists(csv.parent_path()));
}

TEST_F(EstimateCli, MissingEstimatorFileIsAUsageError) {
  const CliResult r = run({"estimate", short_cruise(), "--sensors", kSensors, "--out", (dir_ / "x.csv").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--estimators is required"), std::string::npos) << r.err;
}

}  // namespace estimate_cli_test
