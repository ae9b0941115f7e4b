// What `fdibench replay` reports of a run flown again against the stored one: each way a replay can
// differ, named, and nothing when the runs are equal bit for bit (a history the campaign did not
// store is not compared).
#include <gtest/gtest.h>

#include "fdi/runner/replay.hpp"

namespace fdi {
namespace replay_difference_test {

StoredRun stored_run() {
  StoredRun r;
  r.run_key = "cruise/mc000/case-2";
  r.estimators = {{"aekf", true, false, false, false, true, 1.5, R"({"dtp":1.5})"},
                  {"voter", false, true, false, false, false, 0.0, R"({"dtp":null})"}};
  r.history_csv = "t,aekf_alpha\n0.01,0.05\n";
  return r;
}

TEST(ReplayDifference, EqualRunsDifferInNothing) { EXPECT_EQ(replay_difference(stored_run(), stored_run()), ""); }

TEST(ReplayDifference, NamesTheFirstEstimatorWhoseScoreDiffers) {
  StoredRun replayed = stored_run();
  replayed.estimators[1].score_json = R"({"dtp":2.0})";
  EXPECT_EQ(replay_difference(stored_run(), replayed), "score of voter");
  replayed.estimators[0].estimator = "aekf[window=50]";
  EXPECT_EQ(replay_difference(stored_run(), replayed), "score of aekf[window=50]");
}

TEST(ReplayDifference, AnotherListOfEstimatorsIsNamedAsSuch) {
  StoredRun replayed = stored_run();
  replayed.estimators.pop_back();
  EXPECT_EQ(replay_difference(stored_run(), replayed), "estimators");
}

TEST(ReplayDifference, TheHistoryIsComparedOnlyWhenTheCampaignStoredOne) {
  StoredRun replayed = stored_run();
  replayed.history_csv += "0.02,0.05\n";
  EXPECT_EQ(replay_difference(stored_run(), replayed), "history");
  StoredRun without_history = stored_run();
  without_history.history_csv.clear();
  EXPECT_EQ(replay_difference(without_history, replayed), "");
}

}  // namespace replay_difference_test
}  // namespace fdi
