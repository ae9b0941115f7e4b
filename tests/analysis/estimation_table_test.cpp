// The estimation-error table of Alcalay et al. Figs. 6-7 (estimation_table.hpp): grouping by flight,
// Mach bin and estimator, the largest after-onset error and the run that had it, fault-free runs
// left out, failed runs counted apart, normalisation by lambda; the Markdown and JSON layouts
// rebuilt from the rows' own values.
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fdi/analysis/estimation_table.hpp"
#include "fdi/analysis/table_numbers.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {
namespace estimation_table_test {

ChannelError err(Channel c, double after_onset_max, double whole_max) {
  ChannelError e;
  e.channel = c;
  e.whole_run = {100, whole_max / 2, whole_max};
  e.after_onset = {50, after_onset_max / 2, after_onset_max};
  return e;
}

EstimationRecord rec(std::string flight, double mach, std::string fault, std::string est, double cas, double alpha) {
  EstimationRecord r{std::move(flight), mach, std::move(fault), std::move(est), false, {}};
  if (!std::isnan(cas)) r.errors.push_back(err(Channel::cas, cas, 100.0));
  r.errors.push_back(err(Channel::alpha, alpha, 1.0));
  return r;
}

EstimationTableParams params() {
  EstimationTableParams p;
  p.lambda_cas_mps = 5.0 * kKtToMps;
  p.lambda_alpha_rad = 1.0 * kDegToRad;
  return p;
}

std::vector<EstimationRecord> sample() {
  return {
      rec("level", 0.23, "ps-bias", "airdata", 3.0, 0.010),
      rec("level", 0.245, "pt-drift", "airdata", 7.0, 0.004),   // same bin as 0.23: 0.20-0.25
      rec("level", 0.23, "ps-bias", "voter", kNaN, 0.020),      // no CAS channel
      rec("level", 0.25, "ps-bias", "airdata", 1.0, 0.002),     // on the edge: the bin above
      rec("level", 0.80, "fault-free", "airdata", 50.0, 0.5),   // fault-free: left out
      rec("level", 0.80, "alpha-bias", "airdata", 2.0, 0.030),
      rec("climb", kNaN, "alpha-bias", "airdata", 4.0, 0.001),  // no Mach: a bin of its own
  };
}

TEST(EstimationTable, GroupsByFlightMachBinAndEstimatorAndKeepsTheLargestAfterOnsetError) {
  std::vector<EstimationRecord> records = sample();
  EstimationRecord failed = rec("level", 0.8, "alpha-bias", "airdata", 1e9, 1e9);
  failed.failed = true;
  records.push_back(failed);
  const auto rows = estimation_table(records, params());
  ASSERT_EQ(rows.size(), 5u);
  // Flights in order of first appearance, then Mach bins, then estimators.
  EXPECT_EQ(rows[0].flight, "level");
  EXPECT_NEAR(rows[0].mach_low, 0.20, 1e-12);
  EXPECT_NEAR(rows[0].mach_high, 0.25, 1e-12);
  EXPECT_EQ(rows[0].estimator, "airdata");
  EXPECT_EQ(rows[0].runs, 2);
  EXPECT_DOUBLE_EQ(rows[0].cas.max_abs, 7.0);  // the after-onset maximum, not the whole run's 100
  EXPECT_EQ(rows[0].cas.fault_case, "pt-drift");
  EXPECT_DOUBLE_EQ(rows[0].alpha.max_abs, 0.010);
  EXPECT_EQ(rows[0].alpha.fault_case, "ps-bias");
  EXPECT_DOUBLE_EQ(rows[0].cas_normalised, 7.0 / (5.0 * kKtToMps));
  EXPECT_DOUBLE_EQ(rows[0].alpha_normalised, 0.010 / kDegToRad);
  EXPECT_EQ(rows[1].estimator, "voter");
  EXPECT_TRUE(std::isnan(rows[1].cas.max_abs));
  EXPECT_TRUE(std::isnan(rows[1].cas_normalised));
  EXPECT_NEAR(rows[2].mach_low, 0.25, 1e-12);
  EXPECT_NEAR(rows[3].mach_low, 0.80, 1e-12);
  EXPECT_EQ(rows[3].runs, 1);  // the fault-free run is not counted ...
  EXPECT_EQ(rows[3].failed, 1);  // ... and the failed one apart
  EXPECT_DOUBLE_EQ(rows[3].cas.max_abs, 2.0);
  EXPECT_EQ(rows[4].flight, "climb");
  EXPECT_TRUE(std::isnan(rows[4].mach_low));
}

TEST(EstimationTable, RefusesTargetsThatAreNotPositive) {
  std::string why;
  EstimationTableParams p = params();
  EXPECT_TRUE(p.is_valid(&why)) << why;
  p.lambda_cas_mps = 0.0;
  EXPECT_FALSE(p.is_valid(&why));
  EXPECT_EQ(why, "lambda_CAS must be positive");
  p = params();
  p.lambda_alpha_rad = std::nan("");
  EXPECT_FALSE(p.is_valid(&why));
  EXPECT_EQ(why, "lambda_alpha must be positive");
  p = params();
  p.mach_bin_width = 0.0;
  EXPECT_FALSE(p.is_valid(&why));
  EXPECT_EQ(why, "the Mach bin width must lie in (0, 1]");
}

TEST(EstimationTable, MarkdownHasOneLinePerRowInKnotsAndDegrees) {
  const auto rows = estimation_table(sample(), params());
  const std::string md = estimation_table_markdown(rows, params());
  const EstimationRow& r = rows[0];
  const std::string line = fmt::format(
      "| level | 0.20-0.25 | airdata | 2 | 0 | {} | {} | {} | {} | — | pt-drift | ps-bias |",
      format_fixed(7.0 / kKtToMps, 2, "—"), format_fixed(r.cas_normalised, 2, "—"),
      format_fixed(0.010 * kRadToDeg, 2, "—"), format_fixed(r.alpha_normalised, 2, "—"));
  EXPECT_NE(md.find(line + "\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| level | 0.20-0.25 | voter | 1 | 0 | — | — |"), std::string::npos) << md;
  EXPECT_NE(md.find("| climb | its own | airdata |"), std::string::npos) << md;
  EXPECT_NE(md.find("lambda_CAS = 5.00 kt, lambda_alpha = 1.00 deg"), std::string::npos) << md;
}

TEST(EstimationTable, JsonCarriesTheTargetsAndEveryRowWithNullWhereAValueDoesNotApply) {
  const auto rows = estimation_table(sample(), params());
  const auto j = nlohmann::json::parse(estimation_table_json(rows, params()));
  EXPECT_DOUBLE_EQ(j.at("lambda_cas_kt").get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(j.at("lambda_alpha_deg").get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j.at("mach_bin_width").get<double>(), 0.05);
  ASSERT_EQ(j.at("rows").size(), rows.size());
  const auto& first = j.at("rows")[0];
  EXPECT_DOUBLE_EQ(first.at("max_cas_error_kt").get<double>(), 7.0 / kKtToMps);
  EXPECT_DOUBLE_EQ(first.at("cas_normalised").get<double>(), rows[0].cas_normalised);
  EXPECT_DOUBLE_EQ(first.at("max_alpha_error_deg").get<double>(), 0.010 * kRadToDeg);
  EXPECT_EQ(first.at("cas_worst_case"), "pt-drift");
  EXPECT_TRUE(first.at("max_vtas_error_kt").is_null());
  const auto& voter = j.at("rows")[1];
  EXPECT_TRUE(voter.at("cas_normalised").is_null());
  EXPECT_TRUE(voter.at("cas_worst_case").is_null());
  EXPECT_TRUE(j.at("rows")[4].at("mach_low").is_null());
  for (const auto& row : j.at("rows"))
    for (const char* key : {"flight", "mach_low", "mach_high", "fault_case", "estimator", "runs", "failed",
                            "max_cas_error_kt",
                            "cas_normalised", "max_alpha_error_deg", "alpha_normalised", "max_vtas_error_kt",
                            "cas_worst_case", "alpha_worst_case"})
      EXPECT_TRUE(row.contains(key)) << key;
}

TEST(EstimationTable, ByFaultCaseSplitsEachBinIntoItsFaultCases) {
  EstimationTableParams p = params();
  p.by_fault_case = true;
  const auto rows = estimation_table(sample(), p);
  // 0.20-0.25: ps-bias (airdata, voter), pt-drift (airdata); 0.25-0.30; 0.80-0.85; its own.
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[0].fault_case, "ps-bias");
  EXPECT_EQ(rows[0].estimator, "airdata");
  EXPECT_DOUBLE_EQ(rows[0].cas.max_abs, 3.0);
  EXPECT_EQ(rows[1].fault_case, "ps-bias");
  EXPECT_EQ(rows[1].estimator, "voter");
  EXPECT_EQ(rows[2].fault_case, "pt-drift");
  EXPECT_DOUBLE_EQ(rows[2].cas.max_abs, 7.0);
  const std::string md = estimation_table_markdown(rows, p);
  EXPECT_NE(md.find("| Flight | Mach | Fault case | Estimator |"), std::string::npos) << md;
  EXPECT_NE(md.find("| level | 0.20-0.25 | pt-drift | airdata | 1 | 0 |"), std::string::npos) << md;
  const auto j = nlohmann::json::parse(estimation_table_json(rows, p));
  EXPECT_EQ(j.at("rows")[2].at("fault_case"), "pt-drift");
  // Without it, no fault case.
  const auto plain = nlohmann::json::parse(estimation_table_json(estimation_table(sample(), params()), params()));
  EXPECT_TRUE(plain.at("rows")[0].at("fault_case").is_null());
}

}  // namespace estimation_table_test
}  // namespace fdi
