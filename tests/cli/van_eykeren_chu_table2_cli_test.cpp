// Van Eykeren & Chu's Table 2 reproduction (Van Eykeren & Chu, README "Van Eykeren & Chu reproduction campaign")
// guarded in the suite: `fdibench run` of the reduced campaign tests/data/campaigns/
// van-eykeren-chu-table2-reduced.yaml (the full campaign's flights, faults, estimators, flight points
// and distributions, 63 runs per fault case instead of 252, 189 fault-free instead of 756), then
// `fdibench report --format json`, and every row of the three estimators (kinematic AEKF,
// ekf_chi2, triplex voter) against bands derived from the full campaign's rates:
//
// The full campaign (fdibench run scenarios/campaigns/van-eykeren-chu-table2.yaml, then fdibench report,
// at 399dcf1) observed k of N runs (N = 252 per fault case, 756 fault-free). The reduced
// campaign draws n = N / 4 runs of the same population with its own seed, keeping the full
// campaign's mix (38 parametric : 25 Monte Carlo = 152 : 100; the rates differ between the two,
// e.g. the AEKF's false alarms 1/152 against 5/100, so the mix must be the same for p to apply).
//  - 0 < k < N: p = k / N; the reduced count c and the full one are two binomial samples of the
//    same p, so c - n p has the variance n^2 p (1 - p) (1/n + 1/N); the band is n p +- 5 sigma,
//    clipped to [0, n].
//  - k = 0: the rate is not 0 but below 3 / N at 95 % confidence (the rule of three: (1 - p)^N =
//    0.05); c <= n 3/N + 5 sqrt(n (3/N) (1 - 3/N)). k = N: the same for the misses, c >= n - that.
// Treating each row as one binomial ignores the strata (flights, parametric or Monte Carlo): the
// stratified variance is smaller, so the bands are conservative, never tighter than 5 sigma.
// The bands, in runs (full k/N -> the reduced count's band; n = 63, fault-free 189):
//
//   estimator, rows        detected           isolated           runs with a false alarm
//   aekf  cases 1,2,4,5,6  252/252 -> 58..63  247/252 -> 56..63    6/252 ->  0..8
//   aekf  case 3           252/252 -> 58..63  215/252 -> 39..63   39/252 ->  0..25
//   aekf  fault-free                                               6/756 ->  0..8
//   ekf   case 1           252/252 -> 58..63   13/252 ->  0..13  239/252 -> 50..63
//   ekf   case 5           252/252 -> 58..63   33/252 ->  0..23  220/252 -> 41..63
//   ekf   cases 2,3,4,6    252/252 -> 58..63    0/252 ->  0..5   252/252 -> 58..63
//   ekf   fault-free                                             192/756 -> 15..81
//   voter cases 1,2,5        0/252 ->  0..5     0/252 ->  0..5     0/252 ->  0..5
//   voter cases 3,4          0/252 ->  0..5     0/252 ->  0..5   252/252 -> 58..63
//   voter case 6            43/252 ->  0..27    0/252 ->  0..5   128/252 -> 10..54
//   voter fault-free                                               0/756 ->  0..5
//
// So a change that makes the AEKF miss 6 of 63 runs of any case (90 % detection), isolate fewer
// than 56 of 63 in a case other than 3 (89 %), or raise 9 fault-free false alarms fails; so do
// a voter that detects the one-vane faults below its 1.5 deg threshold or stops flagging the
// healthy vane in cases 3-4, and an ekf_chi2 that stops raising its false alarms.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "cli/cli_runner.hpp"

namespace van_eykeren_chu_table2_cli_test {

namespace fs = std::filesystem;

constexpr int kRunsPerCase = 63, kFaultFreeRuns = 189;

// k of the full campaign's n runs.
struct FullCount {
  int k = 0, n = 0;
};

struct CountBand {
  double low = 0.0, high = 0.0;
};

// The band of a count in n runs of the population where the full campaign counted `full`.
CountBand five_sigma_band(FullCount full, int n) {
  if (full.k == 0) {
    const double p = 3.0 / full.n;  // 95 % upper confidence limit of a rate never observed
    return {0.0, n * p + 5.0 * std::sqrt(n * p * (1.0 - p))};
  }
  if (full.k == full.n) {
    const CountBand misses = five_sigma_band({0, full.n}, n);
    return {n - misses.high, static_cast<double>(n)};
  }
  const double p = static_cast<double>(full.k) / full.n;
  const double sigma = n * std::sqrt(p * (1.0 - p) * (1.0 / n + 1.0 / full.n));
  return {std::max(0.0, n * p - 5.0 * sigma), std::min(static_cast<double>(n), n * p + 5.0 * sigma)};
}

// One row of the full campaign's report: detected and isolated of 252 (fault cases), false alarms
// of 252 or 756.
struct FullRow {
  std::string fault_case, estimator;
  int detected = 0, isolated = 0, false_alarms = 0;
};

const FullRow kFullCampaign[] = {
    {"case-1", "aekf", 252, 247, 6},     {"case-1", "ekf", 252, 13, 239},   {"case-1", "voter", 0, 0, 0},
    {"case-2", "aekf", 252, 247, 6},     {"case-2", "ekf", 252, 0, 252},    {"case-2", "voter", 0, 0, 0},
    {"case-3", "aekf", 252, 215, 39},    {"case-3", "ekf", 252, 0, 252},    {"case-3", "voter", 0, 0, 252},
    {"case-4", "aekf", 252, 247, 6},     {"case-4", "ekf", 252, 0, 252},    {"case-4", "voter", 0, 0, 252},
    {"case-5", "aekf", 252, 247, 6},     {"case-5", "ekf", 252, 33, 220},   {"case-5", "voter", 0, 0, 0},
    {"case-6", "aekf", 252, 247, 6},     {"case-6", "ekf", 252, 0, 252},    {"case-6", "voter", 43, 0, 128},
    {"fault-free", "aekf", 0, 0, 6},     {"fault-free", "ekf", 0, 0, 192},  {"fault-free", "voter", 0, 0, 0},
};

bool fault_free(const FullRow& row) { return row.fault_case == "fault-free"; }

// A count of the reduced campaign's report against its band.
void expect_within(const char* what, int count, FullCount full, int n) {
  const CountBand band = five_sigma_band(full, n);
  EXPECT_TRUE(count >= band.low && count <= band.high)
      << what << ": " << count << " of " << n << " runs, outside [" << band.low << ", " << band.high
      << "] (the full campaign: " << full.k << " of " << full.n << ")";
}

// The reduced campaign's report rows by (fault case, estimator).
using ReportRows = std::map<std::pair<std::string, std::string>, nlohmann::json>;

// Runs the reduced campaign in `dir` and reads its report (a test failure and no rows if either fails).
ReportRows reduced_campaign_rows(const fs::path& dir) {
  const std::string db = (dir / "reduced.db").string(), json = (dir / "report.json").string();
  const fdi::test::CliResult run = fdi::test::run_fdibench(
      {"run", fdi::test::data_path("campaigns/van-eykeren-chu-table2-reduced.yaml"), "--db", db, "--quiet", "--force"},
      dir / "run-stderr.txt");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  const fdi::test::CliResult report =
      fdi::test::run_fdibench({"report", db, "--format", "json", "--out", json}, dir / "report-stderr.txt");
  EXPECT_EQ(report.exit_code, 0) << report.err;
  ReportRows rows;
  if (run.exit_code != 0 || report.exit_code != 0) return rows;
  for (const auto& row : nlohmann::json::parse(fdi::test::file_text(json)))
    rows[{row.at("fault_case").get<std::string>(), row.at("estimator").get<std::string>()}] = row;
  return rows;
}

// A percentage of the row as a count of its runs (the report's percentages are exact ratios).
int count_of(const nlohmann::json& row, const char* pct_key) {
  return static_cast<int>(std::lround(row.at(pct_key).get<double>() * row.at("runs").get<int>() / 100.0));
}

// One test, so that ctest (one process per test) runs the campaign once.
TEST(VanEykerenChuTable2, EveryRowIsWithinItsBands) {
  const fs::path dir = fs::temp_directory_path() / ("fdibench-van-eykeren-chu-table2-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const ReportRows rows = reduced_campaign_rows(dir);
  fs::remove_all(dir);
  ASSERT_EQ(rows.size(), std::size(kFullCampaign));
  for (const FullRow& full : kFullCampaign) {
    SCOPED_TRACE(full.fault_case + " / " + full.estimator);
    const auto it = rows.find({full.fault_case, full.estimator});
    ASSERT_NE(it, rows.end());
    const nlohmann::json& row = it->second;
    const bool ff = fault_free(full);
    const int n = ff ? kFaultFreeRuns : kRunsPerCase;
    EXPECT_EQ(row.at("runs").get<int>(), n);
    EXPECT_EQ(row.at("failed").get<int>(), 0);
    expect_within("runs with a false alarm", row.at("false_alarms").get<int>(), {full.false_alarms, ff ? 756 : 252}, n);
    if (ff) continue;
    expect_within("detected", count_of(row, "detection_pct"), {full.detected, 252}, n);
    expect_within("isolated", count_of(row, "isolation_pct"), {full.isolated, 252}, n);
  }
}

}  // namespace van_eykeren_chu_table2_cli_test
