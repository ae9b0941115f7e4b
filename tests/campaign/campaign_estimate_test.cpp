// fdibench validate's estimate: the extrapolation from the probes worked out by hand, the
// warnings on a large campaign, and a failed probe named instead of counted as free.
#include <gtest/gtest.h>

#include "fdi/runner/campaign_estimate.hpp"

namespace fdi {
namespace campaign_estimate_test {

// A simulated flight of 100 s probed at 4 s and 8 s: CPU 0.5 and 0.9 s (0.1 s per second of
// flight), its 2 runs' records 1000 and 1400 bytes, one history 400 and 800 bytes.
FlightProbe cruise() {
  FlightProbe p;
  p.flight = "cruise";
  p.duration_s = 100.0;
  p.samples = 10, p.runs = 20, p.histories = 2, p.probe_runs = 2;
  p.t1_s = 4.0, p.t2_s = 8.0;
  p.cpu1_s = 0.5, p.cpu2_s = 0.9;
  p.bytes1 = 1000.0, p.bytes2 = 1400.0;
  p.history1 = 400.0, p.history2 = 800.0;
  return p;
}

// A recorded flight of 10 s, flown whole: its one length is its duration.
FlightProbe recorded() {
  FlightProbe p;
  p.flight = "recorded";
  p.duration_s = 10.0;
  p.samples = 3, p.runs = 3, p.probe_runs = 3;
  p.t1_s = p.t2_s = 10.0;
  p.cpu1_s = p.cpu2_s = 2.0;
  p.bytes1 = p.bytes2 = 300.0;
  return p;
}

TEST(CampaignEstimate, ExtrapolatesEachFlightToItsDurationAndSamples) {
  const CampaignEstimate e = extrapolate({cruise(), recorded()}, 2);
  // cruise: 0.5 + 0.1 (100 - 4) = 10.1 s a sample, x 10; recorded: 2 s a sample, x 3.
  EXPECT_NEAR(e.cpu_s, 101.0 + 6.0, 1e-9);
  EXPECT_NEAR(e.wall_s, 107.0 / 2.0, 1e-9);
  EXPECT_EQ(e.cores, 2);
  // cruise: (1000 + 100 (100 - 4)) / 2 runs = 5300 bytes a run, x 20; its histories
  // 400 + 100 (100 - 4) = 10000 bytes, x 2; recorded: 300 / 3 = 100 bytes a run, x 3.
  EXPECT_NEAR(e.history_bytes, 20000.0, 1e-9);
  EXPECT_NEAR(e.database_bytes, 106000.0 + 300.0 + 20000.0, 1e-9);
  EXPECT_TRUE(e.unestimated.empty());
}

TEST(CampaignEstimate, TheWallTimeIsAtLeastTheLongestSample) {
  // 100 cores for 13 samples: the cruise's 10.1 s sample is the wall time.
  EXPECT_NEAR(extrapolate({cruise(), recorded()}, 100).wall_s, 10.1, 1e-9);
}

TEST(CampaignEstimate, AFailedProbeIsNamedNotCountedAsFree) {
  FlightProbe failed = cruise();
  failed.flight = "descent";
  failed.failure = "flight.yaml:2:10: initial: cannot be trimmed";
  const CampaignEstimate e = extrapolate({recorded(), failed}, 2);
  EXPECT_NEAR(e.cpu_s, 6.0, 1e-9);
  ASSERT_EQ(e.unestimated.size(), 1u);
  EXPECT_EQ(e.unestimated[0], "descent: flight.yaml:2:10: initial: cannot be trimmed");
  EXPECT_NE(estimate_text(e).find("  not estimated (its probe failed): descent: flight.yaml:2:10"), std::string::npos);
}

TEST(CampaignEstimate, ALargeCampaignIsWarnedOf) {
  CampaignEstimate e;
  e.cpu_s = 4.0 * 3600.0, e.wall_s = 2.0 * 3600.0, e.cores = 2;
  e.database_bytes = 2.5e9, e.history_bytes = 1e8;
  const std::string text = estimate_text(e);
  EXPECT_NE(text.find("  CPU time   4.0 h\n  wall time  2.0 h on 2 cores\n  database   2.5 GB (100 MB of it time histories)\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("warning: about 2.0 h of wall time on this machine: split it with --shard K/N over several "
                      "machines, or thin the dispersions\n"),
            std::string::npos);
  EXPECT_NE(text.find("warning: a results database of about 2.5 GB: check the room on the disk of --db\n"),
            std::string::npos);
  e.history_bytes = 2e9;  // most of it histories: say which key keeps fewer
  EXPECT_NE(estimate_text(e).find("--db (most of it time histories: histories.per_fault_case)\n"), std::string::npos);
}

TEST(CampaignEstimate, ASmallCampaignIsNot) {
  CampaignEstimate e;
  e.cpu_s = 100.0, e.wall_s = 50.0, e.cores = 2, e.database_bytes = 3e6;
  const std::string text = estimate_text(e);
  EXPECT_NE(text.find("  CPU time   100 s\n  wall time  50 s on 2 cores\n  database   3 MB\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("warning"), std::string::npos);
}

}  // namespace campaign_estimate_test
}  // namespace fdi
