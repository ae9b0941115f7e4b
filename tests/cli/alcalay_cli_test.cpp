// End to end, the commands Alcalay et al.'s scenario adds: `fdibench estimate --air-data-channels`
// (the air-data AEKF's CAS and its pressure probes in the CSV), `fdibench report
// --estimation-errors` (Alcalay et al. Figs. 6-7 as a table, checked against the stored scores read
// independently) and its plot, analysis/plots/estimation_errors.py.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "cli/campaign_db.hpp"
#include "fdi/store/results_store.hpp"
#include "fdi/store/score_json.hpp"
#include "numeric_csv.hpp"

namespace alcalay_cli_test {

namespace fs = std::filesystem;
using fdi::test::CliResult;

class AlcalayCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("fdibench-alcalay-cli-" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    fs::create_directories(*dir_);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete db_;
  }
  static const std::string& db() {
    if (!db_) db_ = new std::string(fdi::test::small_campaign_db(*dir_));
    return *db_;
  }
  CliResult run(const std::vector<std::string>& args) { return fdi::test::run_fdibench(args, *dir_ / "stderr.txt"); }
  static fs::path* dir_;
  static std::string* db_;
};
fs::path* AlcalayCli::dir_ = nullptr;
std::string* AlcalayCli::db_ = nullptr;

// The CAS of Mach 0.8 at 35 000 ft in ISA, from the textbook formulas (ICAO troposphere and
// stratosphere; the subsonic Pitot formula): the reference the air-data AEKF's CAS must meet.
double isa_cas_mps(double mach, double altitude_m) {
  const double T0 = 288.15, P0 = 101325.0, L = 0.0065, R = 287.05287, g = 9.80665, gamma = 1.4;
  const double p11 = P0 * std::pow(216.65 / T0, g / (R * L));
  const double p = altitude_m < 11000 ? P0 * std::pow(1 - L * altitude_m / T0, g / (R * L))
                                      : p11 * std::exp(-g * (altitude_m - 11000) / (R * 216.65));
  const double qc = p * (std::pow(1 + 0.2 * mach * mach, gamma / (gamma - 1)) - 1);
  return std::sqrt(gamma * R * T0 / 0.2 * (std::pow(qc / P0 + 1, (gamma - 1) / gamma) - 1));
}

TEST_F(AlcalayCli, EstimateWithAirDataChannelsWritesTheCasAndTheProbesOfEveryEstimator) {
  // scenarios/flights/cruise.yaml cut to 20 s, without turbulence: M 0.8 at 35 000 ft.
  std::string text = fdi::test::file_text(fdi::test::source_path("scenarios/flights/cruise.yaml"));
  for (const auto& [from, to] : std::map<std::string, std::string>{
           {"aircraft: ../aircraft/b747.yaml", "aircraft: " + fdi::test::source_path("scenarios/aircraft/b747.yaml")},
           {"duration_s: 120", "duration_s: 20"},
           {"turbulence: {model: dryden, intensity: light, seed: 1}", "wind_ned_mps: [0, 0, 0]"}}) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << "cruise.yaml no longer has '" << from << "'";
    text.replace(at, from.size(), to);
  }
  const fs::path flight = *dir_ / "cruise-20s.yaml", csv = *dir_ / "air-data.csv", plain = *dir_ / "plain.csv";
  std::ofstream(flight) << text;
  const std::vector<std::string> common = {
      "estimate", flight.string(), "--sensors", fdi::test::source_path("scenarios/sensors/default.yaml"),
      "--estimators", fdi::test::source_path("scenarios/estimators/alcalay.yaml")};
  std::vector<std::string> args = common;
  for (const std::string& a : {std::string("--air-data-channels"), std::string("--out"), csv.string()}) args.push_back(a);
  const CliResult r = run(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fdi::test::NumericCsv table = fdi::test::parse_numeric_csv(fdi::test::file_text(csv));
  const auto& header = table.header;
  // t, then 3 estimators x 8 channels (V_tas, alpha, beta, cas, mach, ps, pt, tt) x 7 columns.
  ASSERT_EQ(header.size(), 1u + 3u * 8u * 7u);
  EXPECT_EQ(header[1], "airdata.V_tas_hat");
  EXPECT_EQ(header[1 + 3 * 7], "airdata.cas_hat");
  EXPECT_EQ(header[1 + 5 * 7 + 4], "airdata.flag_ps_1");
  EXPECT_EQ(header[1 + 8 * 7], "aekf.V_tas_hat");
  const int cas = table.column("airdata.cas_hat"), voter_cas = table.column("voter.cas_hat"),
            ps1 = table.column("airdata.score_ps_1");
  const double reference = isa_cas_mps(0.8, 35000 * 0.3048);
  int scored_ps = 0;
  for (const auto& v : table.rows) {
    ASSERT_EQ(v.size(), header.size());
    EXPECT_TRUE(std::isnan(v[voter_cas]));  // the voter consolidates no CAS
    if (!std::isnan(v[ps1])) ++scored_ps;
    if (v[0] > 5.0) {
      ASSERT_NEAR(v[cas], reference, 1.5) << v[0];
    }
  }
  EXPECT_EQ(table.rows.size(), 2000u);
  EXPECT_GT(scored_ps, 0);  // the air-data AEKF's status records of the Ps probes reach the CSV
  // Without the flag, the classic three channels.
  args = common;
  for (const std::string& a : {std::string("--out"), plain.string()}) args.push_back(a);
  ASSERT_EQ(run(args).exit_code, 0);
  EXPECT_EQ(fdi::test::parse_csv_text(fdi::test::file_text(plain)).header.size(), 1u + 3u * 3u * 7u);
}

TEST_F(AlcalayCli, EstimationErrorsAreTheLargestStoredAfterOnsetErrorsOverTheTargets) {
  ASSERT_FALSE(db().empty());
  const fs::path json = *dir_ / "estimation.json";
  const CliResult r = run({"report", db(), "--estimation-errors", "5", "2", "--format", "json", "--out", json.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The same maxima read from the database directly: the fault runs of each estimator (the small
  // campaign flies one flight without a dispersed Mach: one row per estimator).
  std::map<std::string, double> alpha_max;
  const fdi::ResultsStore store(db(), fdi::ResultsStore::Mode::read);
  for (const auto& run : store.runs()) {
    if (run.fault_case.rfind("fault-free", 0) == 0) continue;
    for (const auto& e : run.estimators)
      for (const auto& c : fdi::score_from_json(e.score_json).estimation)
        if (c.channel == fdi::Channel::alpha)
          alpha_max[e.estimator] = std::max(alpha_max[e.estimator], c.after_onset.max_abs);
  }
  ASSERT_FALSE(alpha_max.empty());
  const auto j = nlohmann::json::parse(fdi::test::file_text(json));
  EXPECT_DOUBLE_EQ(j.at("lambda_cas_kt").get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(j.at("lambda_alpha_deg").get<double>(), 2.0);
  ASSERT_EQ(j.at("rows").size(), alpha_max.size());
  for (const auto& row : j.at("rows")) {
    const std::string est = row.at("estimator");
    ASSERT_TRUE(alpha_max.count(est)) << est;
    EXPECT_NEAR(row.at("max_alpha_error_deg").get<double>(), alpha_max[est] * 180 / M_PI, 1e-12);
    EXPECT_NEAR(row.at("alpha_normalised").get<double>(), alpha_max[est] * 180 / M_PI / 2.0, 1e-12);
    EXPECT_EQ(row.at("flight"), "cruise");
    EXPECT_TRUE(row.at("mach_low").is_null());
  }
  // Markdown by default; targets that are not positive and the other formats are refused.
  const CliResult md = run({"report", db(), "--estimation-errors", "5", "2"});
  EXPECT_EQ(md.exit_code, 0);
  EXPECT_NE(md.out.find("| cruise | its own | aekf |"), std::string::npos) << md.out;
  const CliResult zero = run({"report", db(), "--estimation-errors", "0", "2"});
  EXPECT_EQ(zero.exit_code, 2);
  EXPECT_EQ(zero.err, "error: --estimation-errors: lambda_CAS must be positive\n");
  const CliResult csv = run({"report", db(), "--estimation-errors", "5", "2", "--format", "csv"});
  EXPECT_EQ(csv.exit_code, 2);
  EXPECT_EQ(csv.err, "error: --estimation-errors: the table is written as md or json\n");

  // The plot of that JSON: a PNG.
  const char* env = std::getenv("FDIBENCH_PYTHON");
  const std::string python = env && *env ? env : "/usr/bin/python3";
  // Not a skip: make test installs python3-matplotlib, so a missing one is a set-up defect.
  ASSERT_EQ(std::system((fdi::test::shell_quote(python) + " -c 'import matplotlib' 2>/dev/null").c_str()), 0)
      << python << " has no matplotlib (scripts/install-deps.sh installs python3-matplotlib)";
  const fs::path png = *dir_ / "estimation.png";
  const std::string cmd = fdi::test::shell_quote(python) + " " +
                          fdi::test::shell_quote(fdi::test::source_path("analysis/plots/estimation_errors.py")) + " " +
                          fdi::test::shell_quote(json.string()) + " --out " + fdi::test::shell_quote(png.string()) +
                          " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string bytes = fdi::test::file_text(png);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

}  // namespace alcalay_cli_test
