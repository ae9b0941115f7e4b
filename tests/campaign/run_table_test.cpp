// The run table's derived lists: the runs that keep their time history, computed from the spec
// alone, are the first ones of each fault case in the whole table's order plus the listed ones.
#include <gtest/gtest.h>

#include <map>

#include "fdi/campaign/campaign_spec.hpp"
#include "fdi/campaign/run_table.hpp"
#include "test_support.hpp"

namespace fdi {
namespace {

std::vector<std::string> from_the_table(const CampaignSpec& c) {
  std::vector<std::string> keys = c.history_runs;
  std::map<int, int> per_case;
  for (const RunEntry& r : build_run_table(c).runs)
    if (per_case[r.fault_case]++ < c.histories_per_case) keys.push_back(r.key);
  return keys;
}

TEST(HistoryRunKeys, AreTheFirstRunsOfEachFaultCaseInTheTable) {
  for (const char* file : {"scenarios/campaigns/seed-000-table2.yaml", "tests/data/campaigns/small.yaml"}) {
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
  EXPECT_EQ(history_run_keys(c).front(), "cruise/nominal/seed-000-case-3");
}

}  // namespace
}  // namespace fdi
