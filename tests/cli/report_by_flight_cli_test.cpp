// End to end: `fdibench report DB --by flight` on a campaign of two flights. Each flight's rows
// hold that flight's runs alone and add up to the row over both flights; every format leads with
// the flight; --by with --estimation-errors, or by anything but flight, is a usage error.
#include <gtest/gtest.h>
#include <unistd.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "cli/campaign_db.hpp"
#include "test_support.hpp"

namespace report_by_flight_cli_test {

using fdi::test::CliResult;

class ReportByFlight : public fdi::test::CampaignDbSuite<ReportByFlight> {
 public:
  static constexpr const char* kCampaign = "two-flights";
};

TEST_F(ReportByFlight, EachFlightsRowsAddUpToTheRowOverBothFlights) {
  const CliResult whole = run({"report", *db_, "--format", "json"});
  const CliResult split = run({"report", *db_, "--format", "json", "--by", "flight"});
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  ASSERT_EQ(split.exit_code, 0) << split.err;
  using Pair = std::pair<std::string, std::string>;  // (fault case, estimator)
  std::map<Pair, nlohmann::json> rows;
  for (const auto& row : nlohmann::json::parse(whole.out)) {
    EXPECT_FALSE(row.contains("flight"));
    rows[{row["fault_case"], row["estimator"]}] = row;
  }
  std::map<Pair, int> runs, missed, late, false_alarms;
  std::map<std::string, int> rows_of_flight;
  for (const auto& row : nlohmann::json::parse(split.out)) {
    const Pair key{row["fault_case"], row["estimator"]};
    ASSERT_TRUE(rows.count(key)) << row.dump();
    EXPECT_EQ(row["runs"], 1) << row.dump();  // one sample of each flight per fault case
    ++rows_of_flight[row["flight"]];
    runs[key] += row["runs"].get<int>();
    missed[key] += row["missed"].get<int>();
    late[key] += row["late"].get<int>();
    false_alarms[key] += row["false_alarms"].get<int>();
  }
  EXPECT_EQ(rows_of_flight.size(), 2u);
  EXPECT_EQ(rows_of_flight["cruise"], static_cast<int>(rows.size()));
  EXPECT_EQ(rows_of_flight["sideslip"], static_cast<int>(rows.size()));
  for (const auto& [key, row] : rows) {
    EXPECT_EQ(runs[key], row["runs"].get<int>()) << key.first << " " << key.second;
    EXPECT_EQ(missed[key], row["missed"].get<int>()) << key.first << " " << key.second;
    EXPECT_EQ(late[key], row["late"].get<int>()) << key.first << " " << key.second;
    EXPECT_EQ(false_alarms[key], row["false_alarms"].get<int>()) << key.first << " " << key.second;
  }
}

TEST_F(ReportByFlight, EveryFormatLeadsWithTheFlight) {
  const CliResult md = run({"report", *db_, "--by", "flight"});
  ASSERT_EQ(md.exit_code, 0) << md.err;
  EXPECT_NE(md.out.find("| Flight | # | Detection (%) |"), std::string::npos) << md.out;
  EXPECT_NE(md.out.find("| sideslip | fault-free |"), std::string::npos) << md.out;
  const CliResult csv = run({"report", *db_, "--by", "flight", "--format", "csv"});
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_TRUE(csv.out.starts_with("flight,fault_case,estimator,")) << csv.out;
  const CliResult latex = run({"report", *db_, "--by", "flight", "--format", "latex"});
  ASSERT_EQ(latex.exit_code, 0) << latex.err;
  EXPECT_NE(latex.out.find("Flight & \\# &"), std::string::npos) << latex.out;
}

TEST_F(ReportByFlight, ByWithEstimationErrorsOrByAnythingElseIsAUsageError) {
  const CliResult both = run({"report", *db_, "--by", "flight", "--estimation-errors", "5", "1"});
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("--by flight splits the detection tables; the --estimation-errors rows are per flight already"),
            std::string::npos)
      << both.err;
  const CliResult other = run({"report", *db_, "--by", "sample"});
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("--by"), std::string::npos) << other.err;
}

}  // namespace report_by_flight_cli_test
