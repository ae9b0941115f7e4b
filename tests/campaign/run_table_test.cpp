// The run table's derived lists: the runs that keep their time history, computed from the spec
// alone, are the first ones of each fault case in the whole table's order plus the listed ones.
#include <gtest/gtest.h>

#include <map>

#include "fdi/config/campaign_spec.hpp"
#include "fdi/models/random.hpp"
#include "fdi/runner/run_table.hpp"
#include "test_support.hpp"

namespace fdi {
namespace run_table_test {

std::vector<std::string> from_the_table(const CampaignSpec& c) {
  std::vector<std::string> keys = c.history_runs;
  std::map<int, int> per_case;
  const RunTable t = build_run_table(c);
  for (const RunEntry& r : t.runs)
    if (per_case[r.fault_case]++ < c.histories_per_case) keys.push_back(t.run_key(r));
  return keys;
}

TEST(HistoryRunKeys, AreTheFirstRunsOfEachFaultCaseInTheTable) {
  for (const char* file : {"scenarios/campaigns/van-eykeren-chu-table2.yaml", "tests/data/campaigns/small.yaml"}) {
    SCOPED_TRACE(file);
    CampaignSpec c = load_campaign_file(test::source_path(file));
    for (int k : {0, 1, 3, 300}) {  // 300: more than a case has on one flight
      c.histories_per_case = k;
      c.history_runs = {"cruise/p001/fault-free"};
      std::vector<std::string> expected = from_the_table(c), got = history_run_keys(c);
      std::sort(expected.begin(), expected.end());
      std::sort(got.begin(), got.end());
      EXPECT_EQ(got, expected) << "per_fault_case " << k;
    }
  }
}

TEST(HistoryRunKeys, ANominalCampaignKeepsItsNominalRuns) {
  CampaignSpec c = load_campaign_file(test::source_path("tests/data/campaigns/small.yaml"));
  c.parametric = {};
  c.monte_carlo = {};
  c.histories_per_case = 1;
  EXPECT_EQ(history_run_keys(c), from_the_table(c));
  EXPECT_EQ(history_run_keys(c).front(), "cruise/nominal/van-eykeren-chu-case-3");
}

// The table keeps a sample as an index into the design's values: every flight's samples are the
// design functions' own, in order, with the seed of their key, on the whole table and on shards.
TEST(RunTable, SamplesAreTheDesignsOwnValuesKeysAndSeeds) {
  CampaignSpec c = load_campaign_file(test::source_path("tests/data/campaigns/small.yaml"));
  // Points that set different parameters (three name lists), beside the Monte Carlo draws.
  c.parametric.points = {{{"mass_kg", 280000.0}}, {{"altitude_ft", 31000.0}, {"mass_kg", 300000.0}}, {}};
  c.flights.push_back(c.flights.front());
  c.flights.back().name = "cruise2";
  std::vector<DesignSample> design = expand_parametric(c.parametric);
  for (DesignSample& d : draw_monte_carlo(c.monte_carlo, derive_seed(c.seed, "monte_carlo"))) design.push_back(d);
  ASSERT_GT(design.size(), c.parametric.size());
  const RunTable t = build_run_table(c);
  ASSERT_EQ(t.samples.size(), 2 * design.size());
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    const DesignSample& d = design[i % design.size()];
    const FlightSample s = t.samples[i];
    const std::string key = c.flights[i / design.size()].name + "/" + d.key;
    EXPECT_EQ(s.key, key);
    EXPECT_EQ(s.flight, static_cast<int>(i / design.size()));
    EXPECT_EQ(s.seed, derive_seed(c.seed, key));
    ASSERT_EQ(s.values.size(), d.values.size()) << key;
    for (std::size_t j = 0; j < d.values.size(); ++j) {
      EXPECT_EQ(s.values[j].name, d.values[j].name) << key;
      EXPECT_EQ(s.values[j].value, d.values[j].value) << key;
    }
  }
  for (int k = 1; k <= 3; ++k) {
    const RunTable shard = shard_of(t, k, 3);
    for (std::size_t i = 0; i < shard.samples.size(); ++i) {
      const std::size_t whole = 3 * i + static_cast<std::size_t>(k - 1);
      EXPECT_EQ(shard.samples.key(i), t.samples.key(whole));
      EXPECT_EQ(shard.samples.values(i).size(), t.samples.values(whole).size());
    }
  }
}

// Replaced values are the sample's only, survive a shard and keep the key and seed.
TEST(RunTable, SetValuesReplacesOneSamplesValues) {
  const CampaignSpec c = load_campaign_file(test::source_path("tests/data/campaigns/small.yaml"));
  RunTable t = build_run_table(c);
  const RunTable before = t;
  t.samples.set_values(1, {{"mach", 0.5}, {"mass_kg", 270000.0}});
  ASSERT_EQ(t.samples.values(1).size(), 2u);
  EXPECT_EQ(t.samples.values(1)[0].name, "mach");
  EXPECT_EQ(t.samples.values(1)[1].value, 270000.0);
  EXPECT_EQ(t.samples.key(1), before.samples.key(1));
  EXPECT_EQ(t.samples.seed(1), before.samples.seed(1));
  EXPECT_EQ(t.samples.values(0).size(), before.samples.values(0).size());
  EXPECT_EQ(before.samples.values(1).size(), 1u);  // the copy kept its own: altitude_ft
  const RunTable shard = shard_of(t, 2, 2);         // samples 1, 3, ... of the whole table
  EXPECT_EQ(shard.samples.values(0)[0].name, "mach");
}

}  // namespace run_table_test
}  // namespace fdi
