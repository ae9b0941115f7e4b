// End to end: `fdibench plot` and the scripts of analysis/plots/. Each kind of figure drawn from
// what fdibench writes (a replayed run, the small campaign's database, its tuning) is a PNG with
// pixels in it; a file without the column or key a script reads, a missing python3 and a python3
// without matplotlib are refused with their message. The scripts need python3 with matplotlib
// (scripts/install-deps.sh installs python3-matplotlib).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli/campaign_db.hpp"
#include "fdi/store/tuning_runs.hpp"

namespace plot_cli_test {

namespace fs = std::filesystem;
using fdi::test::CliResult;

// A PNG: its signature, then an IHDR chunk with a non-zero width and height.
void expect_png(const fs::path& p) {
  ASSERT_TRUE(fs::exists(p)) << p;
  const std::string bytes = fdi::test::file_text(p);
  ASSERT_GT(bytes.size(), 1000u) << p;
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) | (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) | static_cast<unsigned char>(bytes[at + 3]);
  };
  EXPECT_GT(be32(16), 100u);  // width, pixels
  EXPECT_GT(be32(20), 100u);  // height
}

class PlotCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("fdibench-plot-cli-" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    fs::create_directories(*dir_);
    db_ = new std::string(fdi::test::shared_small_campaign_db());
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete db_;
  }
  CliResult run(const std::vector<std::string>& args, const std::vector<std::string>& env = {}) {
    return fdi::test::run_fdibench_with_env(env, args, *dir_ / "stderr.txt");
  }
  static fs::path* dir_;
  static std::string* db_;
};
fs::path* PlotCli::dir_ = nullptr;
std::string* PlotCli::db_ = nullptr;

TEST_F(PlotCli, HistoryOfAReplayedRunIsAPng) {
  const std::string key = "cruise/mc000/van-eykeren-chu-case-3";
  const fs::path csv = *dir_ / "case-3.csv", png = *dir_ / "case-3.png";
  const CliResult replay = run({"replay", *db_, key, "--out", csv.string()});
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  const CliResult r = run({"plot", "history", csv.string(), "--estimator", "aekf", "--threshold", "10", "--db", *db_,
                           "--run", key, "--out", png.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "wrote " + png.string() + "\n");
  expect_png(png);
}

// Alcalay et al.'s channels from the same replay: the CAS and the Ps probes with the air-data AEKF's
// scores (the small campaign runs every estimator of default.yaml).
TEST_F(PlotCli, HistoryOfAnAirDataChannelIsAPng) {
  const std::string key = "cruise/mc000/van-eykeren-chu-case-3";
  const fs::path csv = *dir_ / "case-3-air.csv";
  const CliResult replay = run({"replay", *db_, key, "--out", csv.string()});
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  for (const char* channel : {"cas", "ps"}) {
    const fs::path png = *dir_ / (std::string("air-") + channel + ".png");
    // cas: without a fused value by default; ps: asked for none.
    std::vector<std::string> args = {"plot", "history", csv.string(), "--estimator", "airdata", "--channel", channel,
                                     "--out", png.string()};
    if (std::string(channel) == "ps") args.insert(args.end(), {"--fused", "none"});
    const CliResult r = run(args);
    ASSERT_EQ(r.exit_code, 0) << channel << ": " << r.err;
    expect_png(png);
  }
  const CliResult bad = run({"plot", "history", csv.string(), "--channel", "altitude"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("altitude"), std::string::npos) << bad.err;
}

TEST_F(PlotCli, HistoryWithoutAScoreColumnNamesIt) {
  // The columns of fdibench replay but the third alpha score.
  const fs::path csv = *dir_ / "short.csv";
  {
    std::ofstream f(csv);
    f << "t,truth_V_tas,truth_alpha,truth_beta,vtas_1,vtas_2,vtas_3,alpha_1,alpha_2,alpha_3,beta_1,beta_2,beta_3,"
         "est.alpha_hat,est.score_alpha_1,est.score_alpha_2,est.flag_alpha_1,est.flag_alpha_2,est.flag_alpha_3\n";
    for (int k = 0; k < 10; ++k) f << k * 0.01 << ",250,0.05,0,250,250,250,0.05,0.05,0.05,0,0,0,0.05,1,1,0,0,0\n";
  }
  const CliResult r = run({"plot", "history", csv.string(), "--out", (*dir_ / "short.png").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "error: " + csv.string() + " has no column 'est.score_alpha_3'\n");
  EXPECT_FALSE(fs::exists(*dir_ / "short.png"));
  const CliResult other = run({"plot", "history", csv.string(), "--estimator", "aekf"});
  EXPECT_EQ(other.exit_code, 1);
  EXPECT_EQ(other.err, "error: " + csv.string() + " has no estimator 'aekf' (estimators in it: est)\n");
}

TEST_F(PlotCli, DtpDistributionIsDrawnFromTheDatabaseOutcomes) {
  const fs::path csv = *dir_ / "outcomes.csv", png = *dir_ / "dtp.png";
  const CliResult r = run({"plot", "dtp", *db_, "--csv", csv.string(), "--out", png.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_png(png);
  // One line per run and estimator: 12 runs x the estimators of scenarios/estimators/default.yaml.
  const std::string text = fdi::test::file_text(csv);
  EXPECT_EQ(text.substr(0, text.find('\n')), "fault_case,estimator,failed,detected,missed,late,exact,dtp,flight,false_alarm,model_failure");
  const auto estimators = fdi::stored_estimators(fdi::ResultsStore(*db_, fdi::ResultsStore::Mode::read).runs());
  EXPECT_GE(estimators.size(), 3u);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), static_cast<long>(1 + 12 * estimators.size()));
  EXPECT_NE(text.find("\nvan-eykeren-chu-case-3,aekf,0,1,0,0,1,"), std::string::npos);
}

TEST_F(PlotCli, TuningCurvesAreDrawnFromTheDatabaseAndABadJsonIsRefused) {
  const fs::path png = *dir_ / "tuning.png";
  const CliResult r = run({"plot", "tuning", *db_, "--estimator", "aekf", "--out", png.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_png(png);
  const fs::path bad = *dir_ / "bad.json";
  std::ofstream(bad) << R"([{"estimator": "aekf"}])";
  const CliResult b = run({"plot", "tuning", bad.string(), "--out", (*dir_ / "bad.png").string()});
  EXPECT_EQ(b.exit_code, 1);
  EXPECT_EQ(b.err, "error: " + bad.string() +
                       ": estimator 'aekf' has no key 'variants' (expected the output of fdibench tune --format json)\n");
}

TEST_F(PlotCli, WithoutPythonOrMatplotlibTheCommandSaysWhatToInstall) {
  const fs::path json = *dir_ / "empty.json";
  std::ofstream(json) << "[]";
  const CliResult none = run({"plot", "tuning", json.string()}, {"FDIBENCH_PYTHON=/nonexistent/python3"});
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_EQ(none.err,
            "error: no python3 found (tried /nonexistent/python3); the plots need python3 with matplotlib: `make deps` "
            "installs python3-matplotlib, FDIBENCH_PYTHON names another interpreter\n");
  // An interpreter that runs but cannot import matplotlib.
  const fs::path fake = *dir_ / "python-without-matplotlib";
  std::ofstream(fake) << "#!/bin/sh\nexit 1\n";
  fs::permissions(fake, fs::perms::owner_all);
  const CliResult bare = run({"plot", "tuning", json.string()}, {"FDIBENCH_PYTHON=" + fake.string()});
  EXPECT_EQ(bare.exit_code, 1);
  EXPECT_EQ(bare.err, "error: matplotlib is not installed for " + fake.string() +
                          "; `make deps` installs python3-matplotlib, FDIBENCH_PYTHON names another interpreter\n");
}

// `fdibench plot estimation` on a small Alcalay et al. Monte Carlo (tests/data/campaigns/
// alcalay-estimation.yaml: 2 flight points x Ps and Pt biases and fault-free x the Alcalay et al.
// estimators; 1.5 s): the figure of Figs. 6-7 is drawn from the very table `fdibench report
// --estimation-errors` prints, and bad inputs are refused with their message, drawing nothing.
class EstimationPlotCli : public fdi::test::CampaignDbSuite<EstimationPlotCli> {
 public:
  static constexpr const char* kCampaign = "alcalay-estimation";
};

TEST_F(EstimationPlotCli, FiguresSixAndSevenAreDrawnFromTheReportsTable) {
  const fs::path png = *dir_ / "errors.png", json = *dir_ / "errors.json", report = *dir_ / "report.json";
  const CliResult r = run({"plot", "estimation", *db_, "--lambdas", "5", "1", "--json", json.string(), "--out",
                           png.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "wrote " + png.string() + "\n");
  expect_png(png);
  const CliResult t =
      run({"report", *db_, "--estimation-errors", "5", "1", "--format", "json", "--out", report.string()});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const std::string table = fdi::test::file_text(json);
  EXPECT_EQ(table, fdi::test::file_text(report));
  // Not an empty figure: both Mach bins, with a CAS error of the air-data AEKF in each.
  const auto j = nlohmann::json::parse(table);
  EXPECT_EQ(j.at("lambda_cas_kt"), 5.0);
  std::vector<double> airdata_bins;
  for (const auto& row : j.at("rows")) {
    if (row.at("estimator") != "airdata") continue;
    airdata_bins.push_back(row.at("mach_low").get<double>());
    EXPECT_GT(row.at("cas_normalised").get<double>(), 0.0);
  }
  ASSERT_EQ(airdata_bins.size(), 2u) << table;
  EXPECT_NEAR(airdata_bins[0], 0.20, 1e-9);
  EXPECT_NEAR(airdata_bins[1], 0.80, 1e-9);
  // The default lambdas are 5 kt and 1 deg; one curve per fault case, one estimator.
  const fs::path by_case = *dir_ / "by-case.png";
  const CliResult c = run({"plot", "estimation", *db_, "--estimator", "airdata", "--by-fault-case", "--out",
                           by_case.string()});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  expect_png(by_case);
}

TEST_F(EstimationPlotCli, BadInputsAreRefusedAndDrawNothing) {
  const fs::path png = *dir_ / "bad.png";
  const auto refused = [&](const std::vector<std::string>& args, const std::string& message) {
    const CliResult r = run(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err.substr(0, r.err.find('\n') + 1), message);
    EXPECT_FALSE(fs::exists(png));
  };
  const std::string out = png.string();
  refused({"plot", "estimation", (*dir_ / "missing.db").string(), "--out", out},
          "db: File does not exist: " + (*dir_ / "missing.db").string() + "\n");
  refused({"plot", "estimation", *db_, "--lambdas", "0", "1", "--out", out},
          "error: --lambdas: lambda_CAS must be positive\n");
  refused({"plot", "estimation", *db_, "--lambdas", "5", "-1", "--out", out},
          "error: --lambdas: lambda_alpha must be positive\n");
  refused({"plot", "estimation", *db_, "--lambdas", "5", "--out", out}, "--lambdas: At least 2 required but received 1\n");
  refused({"plot", "estimation", *db_, "--estimator", "nobody", "--out", out},
          "error: no fault run of estimator 'nobody' in " + *db_ + "\n");
}

}  // namespace plot_cli_test
