// The probe-selection rule and the re-admission / suspension state machine of Alcalay et al. section 4,
// on scripted score sequences.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "fdi/estimators/airdata_fdi_probe_selection.hpp"
#include "fdi/estimators/airdata_fdi_reconfiguration.hpp"

namespace fdi {
namespace airdata_fdi_reconfiguration_test {

constexpr int kPs = airdata_quantity_index(AirdataQuantity::ps);
constexpr int kPt = airdata_quantity_index(AirdataQuantity::pt);

AirdataProbeFlags all_usable() {
  AirdataProbeFlags u{};
  for (auto& row : u) row.fill(true);
  return u;
}
AirdataProbeValues scores(double s) {
  AirdataProbeValues v{};
  for (auto& row : v) row.fill(s);
  return v;
}

TEST(AirdataFdiProbeSelection, ScoreIsTheNormalisedDistanceToThePrediction) {
  EXPECT_DOUBLE_EQ(airdata_fdi_probe_score(101300.0, true, 101325.0, 5.0), 5.0);
  EXPECT_TRUE(std::isnan(airdata_fdi_probe_score(101300.0, false, 101325.0, 5.0)));
  EXPECT_TRUE(std::isnan(airdata_fdi_probe_score(101300.0, true, 101325.0, 0.0)));
  EXPECT_TRUE(std::isnan(airdata_fdi_probe_score(std::nan(""), true, 101325.0, 5.0)));
}

TEST(AirdataFdiProbeSelection, ConsolidationIsTheMedianOfTheProbesInUse) {
  EXPECT_DOUBLE_EQ(airdata_fdi_consolidate({3.0, 1.0, 2.0}, {true, true, true}), 2.0);
  EXPECT_DOUBLE_EQ(airdata_fdi_consolidate({1.0, 3.0, 2.0}, {true, true, true}), 2.0);
  EXPECT_DOUBLE_EQ(airdata_fdi_consolidate({2.0, 3.0, 1.0}, {true, true, true}), 2.0);
  EXPECT_DOUBLE_EQ(airdata_fdi_consolidate({3.0, 1.0, 2.0}, {true, false, true}), 2.5);
  EXPECT_DOUBLE_EQ(airdata_fdi_consolidate({3.0, 1.0, 2.0}, {false, true, false}), 1.0);
  EXPECT_TRUE(std::isnan(airdata_fdi_consolidate({3.0, 1.0, 2.0}, {false, false, false})));
}

TEST(AirdataFdiProbeSelection, MinorityNeedsAPeerThatAgreesWithThePrediction) {
  const AirdataFdiProbeParams p;
  EXPECT_TRUE(airdata_fdi_minority_disagrees({8.0, 1.0, 9.0}, {true, true, true}, 0, p));
  EXPECT_FALSE(airdata_fdi_minority_disagrees({8.0, 1.0, 9.0}, {true, true, true}, 1, p));
  // Every probe away from the prediction (a common fault): not a minority.
  EXPECT_FALSE(airdata_fdi_minority_disagrees({8.0, 7.0, 9.0}, {true, true, true}, 0, p));
  // The peer that agrees is not in use: no tie-break.
  EXPECT_FALSE(airdata_fdi_minority_disagrees({8.0, 1.0, 9.0}, {true, false, true}, 0, p));
  // Between the two thresholds: neither disagreeing nor agreeing.
  EXPECT_FALSE(airdata_fdi_minority_disagrees({4.0, 1.0, 1.0}, {true, true, true}, 0, p));
  EXPECT_FALSE(airdata_fdi_minority_disagrees({8.0, 4.0, 4.0}, {true, true, true}, 0, p));
}

// Two of three Ps probes drift together (section 4): the median, hence I_PS and Table 1, follows
// the pair; each probe's own signal says which moved, and the values split into two groups.
TEST(AirdataFdiProbeSelection, IsolationExcludesTheProbesWhoseOwnSignalShowsTheFault) {
  const AirdataFdiProbeParams p;  // exclude_score 5
  const double sigma = 50.0;
  using Flags = std::array<bool, 3>;
  // Probes 1-2 700 Pa above probe 3 (14 sigma), their signals up, probe 3's quiet: 1-2 only.
  EXPECT_EQ(airdata_fdi_probes_to_isolate({true, true, false}, {true, true, true}, {102600.0, 102590.0, 101870.0}, sigma, p),
            (Flags{true, true, false}));
  // One probe's signal up, two quiet and apart from it: that one only.
  EXPECT_EQ(airdata_fdi_probes_to_isolate({false, true, false}, {true, true, true}, {101870.0, 102600.0, 101880.0}, sigma, p),
            (Flags{false, true, false}));
}

// A fault common to the three probes: near its threshold the own signals are up on some probes and
// not on others, but the values stay together; then every probe in use goes.
TEST(AirdataFdiProbeSelection, IsolationExcludesEveryProbeWhenTheyCannotBeToldApart) {
  const AirdataFdiProbeParams p;
  const double sigma = 50.0;
  using Flags = std::array<bool, 3>;
  const std::array<double, 3> together{105480.0, 105520.0, 105470.0};  // within 1 sigma
  EXPECT_EQ(airdata_fdi_probes_to_isolate({false, true, false}, {true, true, true}, together, sigma, p),
            (Flags{true, true, true}));
  // Apart from one showing probe but not from the other (4.6 sigma < 5): together.
  EXPECT_EQ(airdata_fdi_probes_to_isolate({true, true, false}, {true, true, true}, {102600.0, 102100.0, 101870.0}, sigma, p),
            (Flags{true, true, true}));
  // Every signal up, or none: every probe.
  EXPECT_EQ(airdata_fdi_probes_to_isolate({true, true, true}, {true, true, true}, {1.0, 2.0, 900.0}, sigma, p),
            (Flags{true, true, true}));
  EXPECT_EQ(airdata_fdi_probes_to_isolate({false, false, false}, {true, true, true}, {1.0, 2.0, 900.0}, sigma, p),
            (Flags{true, true, true}));
  // No usable scale: together.
  EXPECT_EQ(airdata_fdi_probes_to_isolate({true, true, false}, {true, true, true}, {102600.0, 102590.0, 101870.0},
                                          std::nan(""), p),
            (Flags{true, true, true}));
  // A probe not in use is neither excluded again nor counted: probe 3 out already, 1 and 2 both
  // up -> both; probe 1 without a value -> together.
  EXPECT_EQ(airdata_fdi_probes_to_isolate({true, false, false}, {true, true, false}, {900.0, 0.0, 0.0}, sigma, p),
            (Flags{true, false, false}));
  EXPECT_EQ(airdata_fdi_probes_to_isolate({true, true, false}, {true, false, true}, {900.0, 0.0, 0.0}, sigma, p),
            (Flags{true, false, false}));
  EXPECT_EQ(airdata_fdi_probes_to_isolate({true, false, false}, {true, true, true}, {std::nan(""), 0.0, 0.0}, sigma, p),
            (Flags{true, true, true}));
}

TEST(AirdataFdiReconfiguration, IsolationOfChosenProbesKeepsTheOthersInUse) {
  AirdataFdiReconfiguration r;
  const auto usable = all_usable();
  EXPECT_TRUE(r.isolate(AirdataQuantity::ps, 10.0, {true, true, false}));
  EXPECT_TRUE(r.excluded(AirdataQuantity::ps, 0));
  EXPECT_TRUE(r.excluded(AirdataQuantity::ps, 1));
  EXPECT_FALSE(r.excluded(AirdataQuantity::ps, 2));
  EXPECT_FALSE(r.all_lost(AirdataQuantity::ps, usable));
  EXPECT_TRUE(r.suspended(14.9));  // a reconfiguration all the same
  EXPECT_FALSE(r.isolate(AirdataQuantity::ps, 20.0, {true, false, false}));  // nothing new
  EXPECT_FALSE(r.isolate(AirdataQuantity::ps, 20.0, {false, false, false}));
}

// Section 4's Ps sequence with isolate_by_own_signal off (or own signals that cannot tell the
// probes apart): isolated at t0 with probes 1-2 drifting, probe 3 healthy.
TEST(AirdataFdiReconfiguration, IsolationExcludesAllThenReadmitsTheHealthyProbe) {
  AirdataFdiReconfiguration r;  // defaults: reconvergence 5 s, hold 5 s
  const auto usable = all_usable();
  const double t0 = 135.0;
  EXPECT_TRUE(r.isolate(AirdataQuantity::ps, t0));
  EXPECT_FALSE(r.isolate(AirdataQuantity::ps, t0));  // nothing new
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(r.excluded(AirdataQuantity::ps, i));
  EXPECT_TRUE(r.all_lost(AirdataQuantity::ps, usable));
  EXPECT_TRUE(r.suspended(t0 + 4.99));
  AirdataProbeValues s = scores(1.0);
  s[kPs] = {40.0, 38.0, 1.0};
  double t_readmitted = std::nan("");
  for (int k = 1; k <= 3000; ++k) {
    const double t = t0 + 0.01 * k;
    if (r.update(t, s, usable, !r.suspended(t)) && std::isnan(t_readmitted)) t_readmitted = t;
  }
  // Clean from t0 + 5 (the reconverged estimate), re-admitted 5 s later.
  EXPECT_NEAR(t_readmitted, t0 + 10.0, 0.011);
  EXPECT_TRUE(r.excluded(AirdataQuantity::ps, 0));
  EXPECT_TRUE(r.excluded(AirdataQuantity::ps, 1));
  EXPECT_FALSE(r.excluded(AirdataQuantity::ps, 2));
  EXPECT_FALSE(r.all_lost(AirdataQuantity::ps, usable));
  // The re-admission suspended the FDI for the reconvergence.
  EXPECT_TRUE(r.suspended(t_readmitted + 4.9));
  EXPECT_FALSE(r.suspended(t_readmitted + 5.01));
}

TEST(AirdataFdiReconfiguration, ReadmissionNeedsAnUnbrokenRun) {
  AirdataFdiProbeParams p;
  AirdataFdiReconfiguration r(p);
  const auto usable = all_usable();
  r.isolate(AirdataQuantity::pt, 0.0);
  AirdataProbeValues s = scores(1.0);
  double t_readmitted = std::nan("");
  for (int k = 1; k <= 2000; ++k) {
    const double t = 0.01 * k;
    // One sample above readmit_score at t = 8 s breaks the run that started at 5 s.
    s[kPt] = {std::abs(t - 8.0) < 0.005 ? 3.5 : 1.0, 1.0, 1.0};
    if (r.update(t, s, usable, !r.suspended(t)) && std::isnan(t_readmitted)) t_readmitted = t;
  }
  EXPECT_NEAR(t_readmitted, 10.0, 0.011);  // probes 2 and 3 at 10 s
  EXPECT_FALSE(r.excluded(AirdataQuantity::pt, 1));
  EXPECT_FALSE(r.excluded(AirdataQuantity::pt, 2));
  // Probe 1: from 8.01 s, re-admitted at 13.01 s (the re-admission of its peers does not restart
  // its clock).
  EXPECT_FALSE(r.excluded(AirdataQuantity::pt, 0));
}

TEST(AirdataFdiReconfiguration, UnusableProbeIsNeverReadmitted) {
  AirdataFdiReconfiguration r;
  auto usable = all_usable();
  usable[kPt][1] = false;
  r.isolate(AirdataQuantity::pt, 0.0);
  AirdataProbeValues s = scores(1.0);
  s[kPt][1] = std::nan("");
  for (int k = 1; k <= 3000; ++k) r.update(0.01 * k, s, usable, true);
  EXPECT_TRUE(r.excluded(AirdataQuantity::pt, 1));
  EXPECT_FALSE(r.excluded(AirdataQuantity::pt, 0));
}

TEST(AirdataFdiReconfiguration, MinorityProbeExcludedAfterTheConfirmation) {
  AirdataFdiReconfiguration r;
  const auto usable = all_usable();
  AirdataProbeValues s = scores(1.0);
  s[kPs] = {1.0, 9.0, 1.2};
  double t_excluded = std::nan("");
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.01 * k;
    if (r.update(t, s, usable, !r.suspended(t)) && std::isnan(t_excluded)) t_excluded = t;
  }
  EXPECT_NEAR(t_excluded, 1.0, 0.011);
  EXPECT_TRUE(r.excluded(AirdataQuantity::ps, 1));
  EXPECT_FALSE(r.excluded(AirdataQuantity::ps, 0));
  EXPECT_FALSE(r.all_lost(AirdataQuantity::ps, usable));
  EXPECT_TRUE(r.suspended(2.0));
}

TEST(AirdataFdiReconfiguration, SingleSampleSpikeDoesNotExclude) {
  AirdataFdiReconfiguration r;
  const auto usable = all_usable();
  AirdataProbeValues s = scores(1.0);
  for (int k = 0; k <= 1000; ++k) {
    const double t = 0.01 * k;
    // One 8 Hz sample (held 0.125 s) of probe 2 far off, every 2 s.
    s[kPs][1] = std::fmod(t, 2.0) < 0.125 ? 50.0 : 1.0;
    EXPECT_FALSE(r.update(t, s, usable, true)) << t;
  }
}

TEST(AirdataFdiReconfiguration, CommonFaultIsNoMinority) {
  AirdataFdiReconfiguration r;
  const auto usable = all_usable();
  AirdataProbeValues s = scores(1.0);
  s[kPt] = {12.0, 11.0, 13.0};
  for (int k = 0; k <= 500; ++k) EXPECT_FALSE(r.update(0.01 * k, s, usable, true));
}

TEST(AirdataFdiReconfiguration, NoMinorityExclusionWhileBlocked) {
  AirdataFdiReconfiguration r;
  const auto usable = all_usable();
  AirdataProbeValues s = scores(1.0);
  s[kPs] = {1.0, 9.0, 1.0};
  for (int k = 0; k <= 500; ++k) EXPECT_FALSE(r.update(0.01 * k, s, usable, false));
  AirdataFdiProbeParams off;
  off.exclude_minority = false;
  AirdataFdiReconfiguration r2(off);
  for (int k = 0; k <= 500; ++k) EXPECT_FALSE(r2.update(0.01 * k, s, usable, true));
}

TEST(AirdataFdiReconfiguration, AllLostCountsUnusableProbes) {
  AirdataFdiReconfiguration r;
  auto usable = all_usable();
  usable[kPt] = {false, false, false};
  EXPECT_TRUE(r.all_lost(AirdataQuantity::pt, usable));
  EXPECT_FALSE(r.all_lost(AirdataQuantity::ps, usable));
  EXPECT_FALSE(r.suspended(0.0));
}

TEST(AirdataFdiReconfiguration, ResetClearsEverything) {
  AirdataFdiReconfiguration r;
  r.isolate(AirdataQuantity::tt, 1.0);
  r.reset();
  EXPECT_FALSE(r.excluded(AirdataQuantity::tt, 0));
  EXPECT_FALSE(r.suspended(2.0));
}

}  // namespace airdata_fdi_reconfiguration_test
}  // namespace fdi
