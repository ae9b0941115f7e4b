// The decision scheme of Alcalay et al. (Fig. 3) on scripted indicator sequences: each indicator
// pattern gives its verdict, one verdict per detection, nothing while suspended.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fdi/estimators/airdata_fdi_scheme.hpp"

namespace fdi {
namespace airdata_fdi_scheme_test {

struct Step {
  double t;
  AirdataFdiIndicators in;
};

// Runs a sequence through the pure function; returns the verdict of every step.
std::vector<AirdataFdiVerdict> run(const std::vector<Step>& seq, const AirdataFdiSchemeParams& p = {},
                                   std::vector<bool>* isolate_tt = nullptr,
                                   AirdataFdiSchemeState* final_state = nullptr) {
  AirdataFdiSchemeState s;
  std::vector<AirdataFdiVerdict> out;
  for (const Step& st : seq) {
    const AirdataFdiSchemeResult r = airdata_fdi_decide(st.t, st.in, s, p);
    s = r.next;
    out.push_back(r.verdict);
    if (isolate_tt) isolate_tt->push_back(r.isolate_tt);
  }
  if (final_state) *final_state = s;
  return out;
}

AirdataFdiIndicators ind(bool detected, bool i_sl = false, bool i_pt = false, bool i_ps = false) {
  AirdataFdiIndicators i;
  i.detected = detected;
  i.i_sl = i_sl;
  i.i_pt = i_pt;
  i.i_ps = i_ps;
  return i;
}

int count(const std::vector<AirdataFdiVerdict>& v, AirdataFdiVerdict x) {
  int n = 0;
  for (auto y : v) n += y == x;
  return n;
}

TEST(AirdataFdiScheme, NothingWithoutDetection) {
  // Turbulence may raise I_PT and I_PS; without a b_CL detection they isolate nothing.
  std::vector<Step> seq;
  for (int k = 0; k < 100; ++k) seq.push_back({0.1 * k, ind(false, false, k % 3 == 0, k % 5 == 0)});
  EXPECT_EQ(count(run(seq), AirdataFdiVerdict::none), 100);
}

TEST(AirdataFdiScheme, PsIndicatorIsolatesPs) {
  // Section 4 at t = 135 s: I_SL = 0, I_PT = 0, I_PS = 1.
  const auto v = run({{0.0, ind(false)}, {1.0, ind(false, false, false, true)}, {2.0, ind(true, false, false, true)}});
  EXPECT_EQ(v[2], AirdataFdiVerdict::ps);
}

TEST(AirdataFdiScheme, PsWinsOverPt) {
  // A Ps fault moves the Mach of eq. (9.1) too: with both indicators up, Ps.
  EXPECT_EQ(run({{0.0, ind(true, false, true, true)}})[0], AirdataFdiVerdict::ps);
}

TEST(AirdataFdiScheme, PtIndicatorIsolatesPt) {
  // Section 4 at t = 272 s: I_SL = 0, I_PT = 1, I_PS = 0.
  EXPECT_EQ(run({{0.0, ind(true, false, true, false)}})[0], AirdataFdiVerdict::pt);
}

TEST(AirdataFdiScheme, SlowDriftIsUnidentifiedAndNothingIsIsolated) {
  std::vector<Step> seq;
  for (int k = 0; k < 50; ++k) seq.push_back({0.1 * k, ind(k >= 10, k >= 10)});
  AirdataFdiSchemeState s;
  const auto v = run(seq, {}, nullptr, &s);
  EXPECT_EQ(v[10], AirdataFdiVerdict::unidentified);
  EXPECT_EQ(count(v, AirdataFdiVerdict::alpha) + count(v, AirdataFdiVerdict::ps) + count(v, AirdataFdiVerdict::pt), 0);
  EXPECT_TRUE(s.unidentified);
}

TEST(AirdataFdiScheme, UnidentifiedStaysOpenToAnIdentifyingIndicatorButNotToTable1) {
  std::vector<Step> seq = {{0.0, ind(true, true)}};
  AirdataFdiIndicators a = ind(true, true);
  a.table1_alpha = true;
  seq.push_back({1.0, a});  // the residuals of a slow Pt drift can look like alpha: not taken
  seq.push_back({2.0, ind(true, true, false, true)});
  const auto v = run(seq);
  EXPECT_EQ(v[0], AirdataFdiVerdict::unidentified);
  EXPECT_EQ(v[1], AirdataFdiVerdict::none);
  EXPECT_EQ(v[2], AirdataFdiVerdict::ps);
}

TEST(AirdataFdiScheme, UnidentifiedClosesToIndicatorsThatRiseAfterTheIdentificationWindow) {
  // A detection that stays up (a lift-model offset, a slow drift) with no identifying indicator:
  // I_PT rising 10 s after the confirmation is a gust or a manoeuvre, not the detection's cause
  // (the isolated-fault campaign: healthy Pt probes isolated 10-15 s into such detections).
  const AirdataFdiSchemeParams p;
  for (const bool slow : {true, false}) {
    std::vector<Step> seq;
    for (int k = 0; k <= 150; ++k) seq.push_back({100.0 + 0.1 * k, ind(true, slow, k >= 100, false)});
    AirdataFdiSchemeState s;
    const auto v = run(seq, p, nullptr, &s);
    EXPECT_EQ(count(v, AirdataFdiVerdict::unidentified), 1) << slow;
    EXPECT_EQ(count(v, AirdataFdiVerdict::pt), 0) << slow;
    EXPECT_TRUE(s.unidentified);
    // The same indicator at the window's last step still identifies the fault.
    std::vector<Step> edge;
    const int last = static_cast<int>(std::lround(p.identify_timeout_s / 0.1));
    for (int k = 0; k <= last; ++k) edge.push_back({100.0 + 0.1 * k, ind(true, slow, k == last, false)});
    EXPECT_EQ(run(edge, p).back(), AirdataFdiVerdict::pt) << slow;
  }
  // A new detection (after the first ended) opens a new window.
  std::vector<Step> seq;
  for (int k = 0; k <= 100; ++k) seq.push_back({0.1 * k, ind(true, true)});
  seq.push_back({10.1, ind(false)});
  seq.push_back({10.2, ind(true, false, true, false)});
  EXPECT_EQ(run(seq, p).back(), AirdataFdiVerdict::pt);
}

TEST(AirdataFdiScheme, UnidentifiedClearsWhenTheDetectionEnds) {
  AirdataFdiSchemeState s;
  run({{0.0, ind(true, true)}, {1.0, ind(false)}}, {}, nullptr, &s);
  EXPECT_FALSE(s.unidentified);
  EXPECT_TRUE(s.armed);
}

TEST(AirdataFdiScheme, AlphaOnTable1EvidenceOnly) {
  AirdataFdiIndicators a = ind(true);
  a.table1_alpha = true;
  EXPECT_EQ(run({{0.0, a}})[0], AirdataFdiVerdict::alpha);
  // Without it: wait identify_timeout_s, then unidentified.
  std::vector<Step> seq;
  for (int k = 0; k <= 60; ++k) seq.push_back({10.0 + 0.1 * k, ind(true)});
  const auto v = run(seq);
  for (int k = 0; k < 50; ++k) EXPECT_EQ(v[k], AirdataFdiVerdict::none) << k;
  EXPECT_EQ(v[50], AirdataFdiVerdict::unidentified);  // 5 s after the detection
  EXPECT_EQ(count(v, AirdataFdiVerdict::unidentified), 1);
}

TEST(AirdataFdiScheme, AlphaByEliminationWhenConfiguredSo) {
  AirdataFdiSchemeParams p;
  p.table1_confirms_alpha = false;
  std::vector<Step> seq;
  for (int k = 0; k <= 60; ++k) seq.push_back({0.1 * k, ind(true)});
  const auto v = run(seq, p);
  EXPECT_EQ(v[50], AirdataFdiVerdict::alpha);
  EXPECT_EQ(count(v, AirdataFdiVerdict::alpha), 1);
}

TEST(AirdataFdiScheme, AnIndicatorArrivingWhilePendingIdentifies) {
  std::vector<Step> seq = {{0.0, ind(true)}, {1.0, ind(true)}, {2.5, ind(true, false, true)}};
  EXPECT_EQ(run(seq)[2], AirdataFdiVerdict::pt);
}

TEST(AirdataFdiScheme, OneVerdictPerDetection) {
  // After Ps is isolated the pulled b_CL stays above its release level for a while: no second
  // verdict (in particular no alpha by a later Table 1) until the detection ends; then a new
  // detection may isolate again.
  AirdataFdiIndicators late = ind(true);
  late.table1_alpha = true;
  std::vector<Step> seq = {{0.0, ind(true, false, false, true)}, {1.0, ind(true)}, {2.0, late},
                           {3.0, ind(false)}, {4.0, ind(true, false, true)}};
  const auto v = run(seq);
  EXPECT_EQ(v[0], AirdataFdiVerdict::ps);
  EXPECT_EQ(v[1], AirdataFdiVerdict::none);
  EXPECT_EQ(v[2], AirdataFdiVerdict::none);
  EXPECT_EQ(v[4], AirdataFdiVerdict::pt);
}

TEST(AirdataFdiScheme, NothingWhileSuspendedAndADetectionSeenThenMustEndFirst) {
  AirdataFdiIndicators s = ind(true, false, true, true);
  s.i_tt = true;
  s.suspended = true;
  std::vector<bool> tt;
  const auto v = run({{0.0, s}, {1.0, ind(true, false, false, true)}, {2.0, ind(false)},
                      {3.0, ind(true, false, false, true)}},
                     {}, &tt);
  EXPECT_EQ(v[0], AirdataFdiVerdict::none);
  EXPECT_FALSE(tt[0]);
  EXPECT_EQ(v[1], AirdataFdiVerdict::none);  // the reconvergence's detection, still on
  EXPECT_EQ(v[3], AirdataFdiVerdict::ps);    // a new one after it ended
  // A suspension without a detection leaves the scheme armed.
  AirdataFdiIndicators quiet = ind(false);
  quiet.suspended = true;
  EXPECT_EQ(run({{0.0, quiet}, {1.0, ind(true, false, false, true)}})[1], AirdataFdiVerdict::ps);
}

TEST(AirdataFdiScheme, TtIsolatedByItsOwnMonitorWithoutDetection) {
  AirdataFdiIndicators t = ind(false);
  t.i_tt = true;
  std::vector<bool> tt;
  const auto v = run({{0.0, t}}, {}, &tt);
  EXPECT_EQ(v[0], AirdataFdiVerdict::none);
  EXPECT_TRUE(tt[0]);
}

TEST(AirdataFdiScheme, VerdictNames) {
  EXPECT_STREQ(airdata_fdi_verdict_name(AirdataFdiVerdict::unidentified), "unidentified");
  EXPECT_STREQ(airdata_fdi_verdict_name(AirdataFdiVerdict::ps), "ps");
}

}  // namespace airdata_fdi_scheme_test
}  // namespace fdi
