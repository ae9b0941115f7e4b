// Campaign files: every bad file in tests/data/bad-campaigns/ is refused before anything runs,
// with the exact message a user reads (file:line:column: key.path: what was expected, what was
// found); and a good one loads with its run count exact.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "fdi/config/campaign_spec.hpp"
#include "fdi/parsing/config_error.hpp"
#include "fdi/runner/loaded_campaign.hpp"
#include "fdi/runner/run_table.hpp"
#include "test_support.hpp"

namespace fdi {
namespace campaign_file_errors_test {

namespace fs = std::filesystem;

struct BadCampaign {
  std::string file;      // under tests/data/bad-campaigns/
  std::string expected;  // after the file name: ":line:column: key.path: message"
};
void PrintTo(const BadCampaign& c, std::ostream* os) { *os << c.file; }

std::string bad(const std::string& name) { return test::data_path("bad-campaigns/" + name); }

const std::vector<BadCampaign>& cases() {
  // Files a message names are printed as the loader resolves them: the campaign's folder joined
  // with the reference.
  static const std::string data = test::data_path("");
  static const std::string source = test::source_path("");
  static const std::vector<BadCampaign> list = {
      {"dispersions_unknown_key.yaml", ":7:3: dispersions.montecarlo: unknown key 'montecarlo'; did you mean 'monte_carlo'?"},
      {"duplicate_key.yaml", ":15:1: seed: duplicate key (first given on line 1)"},
      {"estimators_missing_file.yaml", ":5:13: estimators: estimator file not found: " + data + "bad-campaigns/none.yaml"},
      {"extremes_bad_mode.yaml", ":8:22: dispersions.parametric.extremes.mode: expected one of min, max, min_max, corners, found 'corner'; did you mean 'corners'?"},
      {"extremes_three_values.yaml", ":8:47: dispersions.parametric.extremes.over.mass_kg: expected [low, high], found 3 numbers"},
      {"fault_case_duplicate.yaml", ":14:5: fault_cases[1]: two fault cases named 'fault-free'"},
      {"fault_case_file_missing.yaml", ":13:12: fault_cases[0].file: fault file not found: " + data + "faults/none.yaml"},
      {"fault_case_unknown_flight.yaml", ":13:34: fault_cases[0].flights[0]: no flight named 'cruize'; did you mean 'cruise'?"},
      // A misspelt required key: the missing-key error asks about the typo (fault_case: for fault_cases).
      {"fault_cases_misspelt.yaml", ":1:1: missing key 'fault_cases' (expected a sequence); is 'fault_case' on line 12 a misspelling of it?"},
      {"fault_cases_empty.yaml", ":12:14: fault_cases: expected at least one fault case"},
      {"fault_free_bad_name.yaml", ":13:12: fault_cases[0].name: a fault case without a 'file' is a fault-free set, and its name must start with 'fault-free'"},
      {"flight_duplicate_name.yaml", ":4:12: flights[1].name: two flights named 'cruise'"},
      {"flight_fixed_unknown_parameter.yaml", ":3:74: flights[0].fixed[0]: unknown parameter 'altitud_ft'; did you mean 'altitude_ft'?"},
      {"flight_file_missing.yaml", ":3:26: flights[0].file: flight file not found: " + data + "bad-campaigns/nowhere.yaml"},
      {"flight_name_with_slash.yaml", ":3:12: flights[0].name: expected a name without '/' (it is part of every run key)"},
      {"grid_not_a_list.yaml", ":8:21: dispersions.parametric.grid.mass_kg: expected a sequence, found '300000'"},
      {"grid_not_a_number.yaml", ":8:22: dispersions.parametric.grid.mass_kg[0]: expected a number > 0, found 'heavy'"},
      {"histories_negative.yaml", ":15:29: histories.per_fault_case: expected a number in [0, 1000], found -1"},
      {"mc_log_uniform_zero.yaml", ":7:63: dispersions.monte_carlo.draw.cl_alpha_scale.log_uniform: log_uniform needs [low, high] with 0 < low < high, got [0, 1.1]"},
      {"mc_no_draw.yaml", ":7:16: dispersions.monte_carlo: missing key 'draw' (expected a mapping of parameter: distribution, e.g. mass_kg: {uniform: [250000, 330000]})"},
      {"mc_normal_on_bounded.yaml", ":7:51: dispersions.monte_carlo.draw.mass_kg.normal: mass_kg takes a number > 0; this distribution reaches [-inf, inf] (use truncated_normal: [mean, sd, low, high])"},
      {"mc_runs_fraction.yaml", ":7:23: dispersions.monte_carlo.runs: expected an integer in [1, 10000000], found 2.5"},
      {"mc_runs_zero.yaml", ":7:23: dispersions.monte_carlo.runs: expected an integer in [1, 10000000], found 0"},
      {"mc_sampler_unknown.yaml", ":7:35: dispersions.monte_carlo.sampler: expected one of random, latin_hypercube, sobol, found 'sobel'; did you mean 'sobol'?"},
      {"mc_truncated_normal_arity.yaml", ":7:65: dispersions.monte_carlo.draw.xcg_pct_mac.truncated_normal: expected [mean, standard deviation, low, high] (4 numbers), found 2"},
      {"mc_truncation_outside_range.yaml", ":7:68: dispersions.monte_carlo.draw.cl_alpha_scale.truncated_normal: cl_alpha_scale takes a number in [0.5, 1.5]; this distribution reaches [0.2, 1.2]"},
      {"mc_two_distributions.yaml", ":7:78: dispersions.monte_carlo.draw.mass_kg.normal: give only one of uniform, normal, truncated_normal, log_uniform, choice, found uniform, normal"},
      {"mc_uniform_reversed.yaml", ":7:52: dispersions.monte_carlo.draw.mass_kg.uniform: uniform needs [low, high] with low < high, got [330000, 250000]"},
      {"mc_unknown_distribution.yaml", ":7:43: dispersions.monte_carlo.draw.mass_kg.gaussian: unknown distribution 'gaussian'; valid distributions: uniform, normal, truncated_normal, log_uniform, choice"},
      {"mc_unknown_parameter.yaml", ":7:33: dispersions.monte_carlo.draw.weight_kg: unknown parameter 'weight_kg'; the dispersible parameters are listed by `fdibench run --help` and docs/campaign-format.md"},
      {"missing_seed.yaml", ":1:1: missing key 'seed' (expected a whole number 0 .. 18446744073709551615: every random draw derives from it)"},
      {"no_flights.yaml", ":2:10: flights: expected at least one flight"},
      {"parameter_set_twice.yaml", ":8:5: dispersions.parametric: parameter 'mass_kg' is set twice in one design (point, grid and extremes must not overlap)"},
      {"point_empty.yaml", ":8:14: dispersions.parametric.points[0]: expected at least one parameter (see `fdibench run --help` for their names)"},
      {"point_unknown_parameter.yaml", ":8:15: dispersions.parametric.points[0].altitud_ft: unknown parameter 'altitud_ft'; did you mean 'altitude_ft'?"},
      {"point_value_out_of_range.yaml", ":8:21: dispersions.parametric.points[0].mach: expected a number in (0, 1), found 1.5"},
      {"seed_negative.yaml", ":1:7: seed: expected a whole number 0 .. 18446744073709551615, found '-1'"},
      {"seed_text.yaml", ":1:7: seed: expected a whole number 0 .. 18446744073709551615, found 'twenty'"},
      {"sensors_missing_file.yaml", ":4:10: sensors: sensor file not found: " + data + "sensors/none.yaml"},
      {"parameter_quantity_twice.yaml", ":8:5: dispersions.parametric: 'altitude_ft' and 'altitude_m' both set the initial altitude: give one of them"},
      {"fault_frequency_without_oscillation.yaml", ":9:12: dispersions.monte_carlo.draw.fault.frequency_hz: no fault case of the campaign has an oscillation: fault.frequency_hz would change nothing"},
      {"fault_index_beyond_cases.yaml", ":8:12: dispersions.parametric.grid.fault2.onset_s: no fault case of the campaign has a fault 2: fault2.onset_s would change nothing"},
      {"sensor_scale_without_error.yaml", ":8:67: dispersions.parametric.extremes.over.attitude_bias_scale: the sensor file gives iru.attitude no bias (bias_sigma and gm_sigma): attitude_bias_scale would change nothing"},
      {"flight_parameter_on_recorded_flight.yaml", ":10:12: dispersions.monte_carlo.draw.mass_kg: flight " + source + "scenarios/flights/recorded-cruise.yaml is recorded (source: truth_csv): it is not simulated, so its flight point, mass and aerodynamics cannot be dispersed (flight 'recorded'; list mass_kg in its `fixed` to fly it at its own value)"},
      {"coefficient_the_model_lacks.yaml", ":9:12: dispersions.monte_carlo.draw.cm_alpha_scale: cm_alpha_scale applies to the b747 aerodynamic model only (aircraft " + source + "scenarios/aircraft/rcam.yaml)"},
      {"sensors_on_recorded_frames.yaml", ":9:12: dispersions.monte_carlo.draw.alpha_bias_deg: flight " + data + "recorded/alpha-1-2.yaml has recorded frames (source: measurements_csv): no sensor model makes them, so its sensors cannot be dispersed"},
      {"fault_on_signal_not_recorded.yaml", ": fault_cases: fault case 'case-1' flies on flight 'recorded', whose frames are recorded in " + data + "recorded/alpha-1-2.csv without signal alpha_3: its faults[0] would act on nothing"},
      {"unknown_top_key.yaml", ":15:1: fault_case: unknown key 'fault_case'; did you mean 'fault_cases'?"},
  };
  return list;
}

class BadCampaignFile : public ::testing::TestWithParam<BadCampaign> {};

TEST_P(BadCampaignFile, IsRefusedWithItsMessage) {
  const BadCampaign& c = GetParam();
  std::string got = "(loaded without an error)";
  try {
    (void)load_campaign(bad(c.file));  // every file read, every check of the loaded campaign run
  } catch (const ConfigError& e) {
    got = e.what();
  }
  EXPECT_EQ(got, bad(c.file) + c.expected);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadCampaignFile, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<BadCampaign>& info) {
                           std::string name = fs::path(info.param.file).stem().string();
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

TEST(BadCampaignCorpus, EveryFileHasACaseAndThereAreAtLeast25) {
  std::set<std::string> listed;
  for (const auto& c : cases()) listed.insert(c.file);
  std::set<std::string> on_disk;
  for (const auto& entry : fs::directory_iterator(test::data_path("bad-campaigns")))
    on_disk.insert(entry.path().filename().string());
  EXPECT_EQ(on_disk, listed);
  EXPECT_GE(listed.size(), 25u);
}

TEST(CampaignFile, SmallCampaignLoadsWithExactRunCounts) {
  const CampaignSpec c = load_campaign_file(test::data_path("campaigns/small.yaml"));
  EXPECT_EQ(c.name, "small");
  EXPECT_EQ(c.seed, 20140601u);
  ASSERT_EQ(c.flights.size(), 1u);
  EXPECT_EQ(c.parametric.size(), 2u);
  EXPECT_EQ(c.monte_carlo.runs, 4);
  EXPECT_EQ(c.samples_per_flight(), 6u);
  ASSERT_EQ(c.fault_cases.size(), 2u);
  EXPECT_EQ(c.fault_cases[1].name, "fault-free");
  const RunTable t = build_run_table(c);
  EXPECT_EQ(t.samples.size(), 6u);
  ASSERT_EQ(t.runs.size(), 12u);
  EXPECT_EQ(t.run_key(0), "cruise/p000/van-eykeren-chu-case-3");
  EXPECT_EQ(t.run_key(1), "cruise/p000/fault-free");
  EXPECT_EQ(t.run_key(11), "cruise/mc003/fault-free");
  // Seeds differ between samples and do not depend on anything but the campaign seed and key.
  EXPECT_NE(t.samples[0].seed, t.samples[1].seed);
  EXPECT_EQ(build_run_table(c).samples[3].seed, t.samples[3].seed);
}

TEST(RunTable, ShardsPartitionTheSamplesAndKeepAFlightsCasesTogether) {
  const CampaignSpec c = load_campaign_file(test::data_path("campaigns/small.yaml"));
  const RunTable all = build_run_table(c);
  std::multiset<std::string> keys;
  for (int k = 1; k <= 4; ++k) {
    const RunTable s = shard_of(all, k, 4);
    for (const auto& r : s.runs) {
      keys.insert(s.run_key(r));
      EXPECT_EQ(s.run_key(r).rfind(s.samples[r.sample].key + "/", 0), 0u);
    }
  }
  std::multiset<std::string> expected;
  for (const auto& r : all.runs) expected.insert(all.run_key(r));
  EXPECT_EQ(keys, expected);
}

TEST(RunTable, DryRunCsvHasOneRowPerRunAndEveryDispersedValue) {
  const CampaignSpec c = load_campaign_file(test::data_path("campaigns/small.yaml"));
  const RunTable t = build_run_table(c);
  std::ostringstream out;
  write_run_table_csv(c, t, out);
  std::istringstream in(out.str());
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header, "run,flight,sample,fault_case,seed,altitude_ft,mass_kg");
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 12);
  EXPECT_NE(out.str().find("cruise/p001/fault-free,cruise,p001,fault-free,"), std::string::npos);
}

}  // namespace campaign_file_errors_test
}  // namespace fdi

namespace fdi {
namespace campaign_file_errors_test {

// The reproduction campaign of Van Eykeren & Chu: 152 parametric + 100 Monte Carlo = 252 runs per fault
// case, the six cases on the cruise and the fault-free set on three flights.
TEST(CampaignFile, SeedZeroCampaignHasThePapersRunCounts) {
  const CampaignSpec c = load_campaign_file(test::source_path("scenarios/campaigns/van-eykeren-chu-table2.yaml"));
  EXPECT_EQ(c.parametric.size(), 152u);
  EXPECT_EQ(c.monte_carlo.runs, 100);
  EXPECT_EQ(c.samples_per_flight(), 252u);
  const RunTable t = build_run_table(c);
  std::map<std::string, int> per_case;
  for (const auto& r : t.runs) ++per_case[c.fault_cases[r.fault_case].name];
  for (int k = 1; k <= 6; ++k) EXPECT_EQ(per_case["case-" + std::to_string(k)], 252);
  EXPECT_EQ(per_case["fault-free"], 3 * 252);
  ASSERT_EQ(c.flights.size(), 3u);
  EXPECT_EQ(c.flights[1].fixed, (std::vector<std::string>{"altitude_ft", "mach"}));
}

}  // namespace campaign_file_errors_test
}  // namespace fdi
