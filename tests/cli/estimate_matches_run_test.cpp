// fdibench estimate and fdibench run feed their estimators through one loop (EstimatorBank) and
// tell them the same (estimator_knowledge.hpp): a run's flight, without dispersion or turbulence,
// flown by the runner and by `fdibench estimate` with the run's sensor seed gives every estimator
// the same frames and the same context, hence the same outputs, written digit for digit in
// estimate's CSV and in the run's stored history.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "cli/cli_runner.hpp"
#include "fdi/runner/campaign_runner.hpp"
#include "fdi/runner/loaded_campaign.hpp"
#include "fdi/runner/run_table.hpp"
#include "numeric_csv.hpp"
#include "test_support.hpp"

namespace estimate_matches_run_test {

namespace fs = std::filesystem;

TEST(EstimateMatchesRun, EveryEstimatorColumnEqualsTheRunsHistory) {
  const fs::path dir = fs::temp_directory_path() / ("fdibench-estimate-run-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string flight = fdi::test::source_path("scenarios/flights/approach.yaml");
  const std::string sensors = fdi::test::source_path("scenarios/sensors/default.yaml");
  const std::string estimators = fdi::test::source_path("scenarios/estimators/default.yaml");
  const std::string faults = fdi::test::source_path("scenarios/faults/van-eykeren-chu-case-3.yaml");
  const fs::path campaign = dir / "one-run.yaml";
  std::ofstream(campaign) << "name: one-run\nseed: 7\nflights:\n  - {name: approach, file: " << flight
                          << "}\nsensors: " << sensors << "\nestimators: " << estimators
                          << "\nfault_cases:\n  - {file: " << faults << ", name: case-3}\n";

  const fdi::LoadedCampaign c = fdi::load_campaign(campaign.string());
  const fdi::RunTable table = fdi::build_run_table(c.spec);
  ASSERT_EQ(table.runs.size(), 1u);
  const auto runs = fdi::run_flight_sample(c, table, 0, {0}, [](const fdi::RunEntry&) { return true; });
  ASSERT_TRUE(runs.front().ok) << runs.front().error;
  const fdi::test::CsvText history = fdi::test::parse_csv_text(runs.front().history_csv);

  const fs::path out = dir / "estimate.csv";
  const std::string seed = std::to_string(fdi::stream_seed(table.samples[0], "sensors"));
  const fdi::test::CliResult r =
      fdi::test::run_fdibench({"estimate", flight, "--sensors", sensors, "--faults", faults, "--estimators",
                               estimators, "--out", out.string(), "--seed", seed, "--air-data-channels"},
                              dir / "stderr.txt");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream estimate_file(out);
  const std::string estimate_text((std::istreambuf_iterator<char>(estimate_file)), std::istreambuf_iterator<char>());
  const fdi::test::CsvText estimate = fdi::test::parse_csv_text(estimate_text);

  ASSERT_EQ(estimate.rows.size(), history.rows.size());
  ASSERT_GT(estimate.header.size(), 1u);
  for (std::size_t j = 0; j < estimate.header.size(); ++j) {
    const auto at = std::find(history.header.begin(), history.header.end(), estimate.header[j]);
    ASSERT_NE(at, history.header.end()) << estimate.header[j] << " is not in the run's history";
    const auto k = static_cast<std::size_t>(at - history.header.begin());
    for (std::size_t i = 0; i < estimate.rows.size(); ++i)
      ASSERT_EQ(estimate.rows[i].at(j), history.rows[i].at(k)) << estimate.header[j] << " at row " << i + 2;
  }
  fs::remove_all(dir);
}

}  // namespace estimate_matches_run_test
