// AirdataFdi as a whole on scripted flights (airdata_fdi_scripted_world.hpp): section 4's
// successive pressure faults, a slow drift, an AoA and a Tt fault, turbulence and a climb through
// a warm atmosphere, single-sample spikes; allocation-free and reproducible.
#include <gtest/gtest.h>

#include <array>

#include <cmath>
#include <functional>

#include "airdata_fdi_scripted_world.hpp"
#include "allocation_counting/counting_allocator.hpp"
#include "fdi/estimators/airdata_fdi.hpp"

namespace fdi {
namespace airdata_fdi_test {

using test::ScriptedFault;
using test::ScriptedWorld;
using test::ScriptedWorldParams;

constexpr int kAlpha = airdata_quantity_index(AirdataQuantity::alpha);
constexpr int kPs = airdata_quantity_index(AirdataQuantity::ps);
constexpr int kPt = airdata_quantity_index(AirdataQuantity::pt);
constexpr int kTt = airdata_quantity_index(AirdataQuantity::tt);
// Faults start here, after the FDI's start suspension (start_suspension_s = 30 s).
constexpr double kOn = 40.0;

// What a run did, step by step, summarised.
struct Trace {
  int verdicts = 0;
  double t_verdict_ps = NAN, t_verdict_pt = NAN, t_verdict_alpha = NAN, t_unidentified = NAN;
  double first_suspended = NAN;
  bool ever_excluded = false, ever_suspended = false, suspended_after_start = false, ever_unidentified = false, ever_i_ps = false;
  bool ever_i_pt = false, ever_detected = false;
  double max_abs_zp_hf = 0.0, max_abs_mach_hf = 0.0;
};

Trace run(AirdataFdi& fdi, ScriptedWorld& world, double t_end,
          const std::function<void(const AirdataFdiInputs&, const AirdataFdiDecision&)>& each = nullptr) {
  Trace tr;
  AirdataFdiDecision last{};
  while (world.t() < t_end - 1e-9) {
    const AirdataFdiInputs in = world.next(last);
    last = fdi.step(in);
    const double t = in.t;
    switch (last.verdict) {
      case AirdataFdiVerdict::ps: tr.t_verdict_ps = t; ++tr.verdicts; break;
      case AirdataFdiVerdict::pt: tr.t_verdict_pt = t; ++tr.verdicts; break;
      case AirdataFdiVerdict::alpha: tr.t_verdict_alpha = t; ++tr.verdicts; break;
      case AirdataFdiVerdict::unidentified: tr.t_unidentified = t; ++tr.verdicts; break;
      default: break;
    }
    for (const auto& row : last.excluded) {
      for (bool x : row) tr.ever_excluded = tr.ever_excluded || x;
    }
    if (last.suspended && !tr.ever_suspended) tr.first_suspended = t;
    tr.ever_suspended = tr.ever_suspended || last.suspended;
    tr.suspended_after_start = tr.suspended_after_start || (last.suspended && t > AirdataFdiParams{}.start_suspension_s);
    tr.ever_unidentified = tr.ever_unidentified || last.unidentified_fault;
    tr.ever_i_ps = tr.ever_i_ps || last.i_ps;
    tr.ever_i_pt = tr.ever_i_pt || last.i_pt;
    tr.ever_detected = tr.ever_detected || last.detected;
    if (std::isfinite(last.zp_minus_zg_hf_m)) tr.max_abs_zp_hf = std::max(tr.max_abs_zp_hf, std::abs(last.zp_minus_zg_hf_m));
    if (std::isfinite(last.mach_hf)) tr.max_abs_mach_hf = std::max(tr.max_abs_mach_hf, std::abs(last.mach_hf));
    if (each) each(in, last);
  }
  return tr;
}

// Section 4, first fault: a common drift on Ps probes 1 and 2 (here -100 Pa/s from kOn),
// with a filter whose Ps prediction follows the mean of the probes it uses (two faulty probes
// outvote the healthy one: the estimate sides with them, and no probe is a minority for long
// enough). I_PS, on the median, names Ps; each probe's own z_P - z_G names probes 1 and 2, whose
// values have left probe 3's: they are excluded, probe 3 is kept throughout ("makes sure that any
// valid information is used") and the engine's Ps is never needed.
TEST(AirdataFdi, CommonPsDriftOnTwoProbesIsolatesPsAndKeepsProbe3) {
  ScriptedWorldParams wp;
  wp.follow_fraction = 1.0;
  wp.faults.push_back({AirdataQuantity::ps, {true, true, false}, kOn, 1e9, -100.0, 0.0});
  ScriptedWorld world(wp, 1);
  AirdataFdi fdi;
  bool probe3_ever_out = false, ever_engine = false;
  std::array<bool, 3> signal_at_verdict{};
  const Trace tr = run(fdi, world, kOn + 100.0, [&](const AirdataFdiInputs&, const AirdataFdiDecision& d) {
    probe3_ever_out = probe3_ever_out || d.excluded[kPs][2];
    ever_engine = ever_engine || d.use_engine[kPs];
    if (d.verdict == AirdataFdiVerdict::ps) signal_at_verdict = d.probe_signal[kPs];
  });
  ASSERT_TRUE(std::isfinite(tr.t_verdict_ps));
  EXPECT_GT(tr.t_verdict_ps, kOn);
  EXPECT_LT(tr.t_verdict_ps, kOn + 40.0);
  EXPECT_EQ(tr.verdicts, 1);
  EXPECT_TRUE(std::isnan(tr.t_verdict_pt));
  EXPECT_TRUE(signal_at_verdict[0] && signal_at_verdict[1] && !signal_at_verdict[2]);
  EXPECT_FALSE(probe3_ever_out);
  EXPECT_FALSE(ever_engine);
  const AirdataFdiDecision& d = fdi.decision();
  EXPECT_TRUE(d.excluded[kPs][0]);
  EXPECT_TRUE(d.excluded[kPs][1]);
  EXPECT_FALSE(d.excluded[kPs][2]);
  EXPECT_FALSE(d.use_engine[kPs]);
  EXPECT_FALSE(d.freeze_b_cl);
  EXPECT_NEAR(d.t_isolated[kPs], tr.t_verdict_ps, 1e-9);
  for (int q : {kAlpha, kPt, kTt}) {
    for (int i = 0; i < 3; ++i) EXPECT_FALSE(d.excluded[q][i]) << q << i;
  }
}

// The same drift with isolate_by_own_signal off (what happens too when the probes' own signals
// cannot tell them apart): every Ps probe excluded while the filter reconverges on the engine's
// Ps, then probe 3, healthy, re-admitted by the comparison; probes 1-2 stay excluded.
TEST(AirdataFdi, CommonPsDriftWithoutOwnSignalsExcludesAllThenReadmitsProbe3) {
  ScriptedWorldParams wp;
  wp.follow_fraction = 1.0;
  wp.faults.push_back({AirdataQuantity::ps, {true, true, false}, kOn, 1e9, -100.0, 0.0});
  ScriptedWorld world(wp, 1);
  AirdataFdiParams fp;
  fp.probes.isolate_by_own_signal = false;
  AirdataFdi fdi(fp);
  bool engine_while_all_out = true, ever_engine = false;
  double t_readmitted = NAN;
  const Trace tr = run(fdi, world, kOn + 100.0, [&](const AirdataFdiInputs& in, const AirdataFdiDecision& d) {
    const double t = in.t;
    const auto& x = d.excluded[kPs];
    if (x[0] && x[1] && x[2]) engine_while_all_out = engine_while_all_out && d.use_engine[kPs];
    ever_engine = ever_engine || d.use_engine[kPs];
    if (x[0] && x[1] && !x[2] && std::isnan(t_readmitted)) t_readmitted = t;
  });
  ASSERT_TRUE(std::isfinite(tr.t_verdict_ps));
  EXPECT_EQ(tr.verdicts, 1);
  EXPECT_TRUE(ever_engine);
  EXPECT_TRUE(engine_while_all_out);
  // Re-admitted after the reconvergence (5 s) and the hold (5 s).
  EXPECT_NEAR(t_readmitted - tr.t_verdict_ps, 10.0, 0.5);
  const AirdataFdiDecision& d = fdi.decision();
  EXPECT_TRUE(d.excluded[kPs][0]);
  EXPECT_TRUE(d.excluded[kPs][1]);
  EXPECT_FALSE(d.excluded[kPs][2]);
  EXPECT_FALSE(d.use_engine[kPs]);
}

// Section 4, second and third: a drift on all three Pt probes, isolated by I_PT; every Pt probe
// rejected, the engine's Pt (from its Ps and Mach) used, b_CL no longer estimated; then the
// probes healthy again with a small bias (0.4 sigma): re-admitted after the hold, with the FDI
// suspended while the filter reconverges.
TEST(AirdataFdi, PtDriftOnAllProbesThenRecoveryWithASmallBias) {
  ScriptedWorldParams wp;
  wp.faults.push_back({AirdataQuantity::pt, {true, true, true}, kOn, kOn + 80.0, 300.0, 0.0});
  wp.faults.push_back({AirdataQuantity::pt, {true, true, true}, kOn + 80.0, 1e9, 0.0, 8.0});
  ScriptedWorld world(wp, 2);
  AirdataFdi fdi;
  bool all_out_between = true, engine_between = true, frozen_between = true;
  double t_readmitted = NAN;
  double t_unsuspended_after = NAN;
  const Trace tr = run(fdi, world, kOn + 110.0, [&](const AirdataFdiInputs& in, const AirdataFdiDecision& d) {
    const double t = in.t;
    const auto& x = d.excluded[kPt];
    const bool all_out = x[0] && x[1] && x[2];
    if (t > kOn + 20.0 && t < kOn + 80.0) {
      all_out_between = all_out_between && all_out;
      engine_between = engine_between && d.use_engine[kPt];
      frozen_between = frozen_between && d.freeze_b_cl;
    }
    if (t > kOn + 80.0 && !x[0] && !x[1] && !x[2] && std::isnan(t_readmitted)) t_readmitted = t;
    if (std::isfinite(t_readmitted) && !d.suspended && std::isnan(t_unsuspended_after)) t_unsuspended_after = t;
    if (std::isfinite(t_readmitted) && t > t_readmitted && t < t_readmitted + 4.9) {
      EXPECT_TRUE(d.suspended) << t;
    }
  });
  ASSERT_TRUE(std::isfinite(tr.t_verdict_pt));
  EXPECT_GT(tr.t_verdict_pt, kOn);
  EXPECT_LT(tr.t_verdict_pt, kOn + 20.0);
  EXPECT_TRUE(std::isnan(tr.t_verdict_ps));
  EXPECT_TRUE(all_out_between);
  EXPECT_TRUE(engine_between);
  EXPECT_TRUE(frozen_between);
  // Healthy from 100 s: every probe re-admitted once its score has stayed low for 5 s.
  ASSERT_TRUE(std::isfinite(t_readmitted));
  EXPECT_NEAR(t_readmitted, kOn + 85.0, 0.2);
  EXPECT_NEAR(t_unsuspended_after - t_readmitted, 5.0, 0.02);
  const AirdataFdiDecision& d = fdi.decision();
  EXPECT_FALSE(d.use_engine[kPt]);
  EXPECT_FALSE(d.freeze_b_cl);
  EXPECT_FALSE(d.detected);
  EXPECT_FALSE(d.unidentified_fault);
}

// A slow drift (10 Pa/s on all three Pt probes): b_CL creeps past J_CL, the high-passed Mach
// never rises above its threshold, I_SL = 1: detected but unidentified, nothing excluded.
TEST(AirdataFdi, SlowDriftIsDetectedButUnidentifiedAndNothingIsExcluded) {
  ScriptedWorldParams wp;
  wp.faults.push_back({AirdataQuantity::pt, {true, true, true}, kOn, 1e9, 10.0, 0.0});
  ScriptedWorld world(wp, 3);
  AirdataFdi fdi;
  const Trace tr = run(fdi, world, kOn + 290.0);
  EXPECT_TRUE(tr.ever_detected);
  ASSERT_TRUE(std::isfinite(tr.t_unidentified));
  EXPECT_TRUE(fdi.decision().unidentified_fault);
  EXPECT_TRUE(fdi.decision().i_sl);
  EXPECT_LT(fdi.decision().b_cl_slope, fdi.decision().j_sl);
  EXPECT_FALSE(tr.ever_i_pt);
  EXPECT_FALSE(tr.ever_excluded);
  EXPECT_EQ(tr.verdicts, 1);
}

// A common bias of 3 deg on the three AoA vanes: b_CL jumps, no pressure indicator, and Table 1
// (eps_PL exceeded, eps_PT not) names alpha; the filter is left to its model for alpha.
TEST(AirdataFdi, CommonAoaBiasIsIsolatedOnTable1Evidence) {
  ScriptedWorldParams wp;
  wp.faults.push_back({AirdataQuantity::alpha, {true, true, true}, kOn, 1e9, 0.0, 3.0 * kDegToRad});
  ScriptedWorld world(wp, 4);
  AirdataFdi fdi;
  std::array<bool, 3> signal_at_verdict{};
  const Trace tr = run(fdi, world, kOn + 40.0, [&](const AirdataFdiInputs&, const AirdataFdiDecision& d) {
    if (d.verdict == AirdataFdiVerdict::alpha) signal_at_verdict = d.probe_signal[kAlpha];
  });
  ASSERT_TRUE(std::isfinite(tr.t_verdict_alpha));
  EXPECT_LT(tr.t_verdict_alpha, kOn + 10.0);
  EXPECT_EQ(tr.verdicts, 1);
  // Every vane's own signal shows the step: one group, every vane goes.
  EXPECT_TRUE(signal_at_verdict[0] && signal_at_verdict[1] && signal_at_verdict[2]);
  const AirdataFdiDecision& d = fdi.decision();
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(d.excluded[kAlpha][i]);
  EXPECT_FALSE(d.use_engine[kAlpha]);  // no engine AoA
  EXPECT_FALSE(d.freeze_b_cl);
}

// The same bias on vanes 1 and 2 only, with a filter whose alpha follows the vanes it uses (the
// pair pulls it towards them, so vane minus prediction would step on the healthy vane too): the
// median names alpha, each vane's own high-passed alpha names vanes 1 and 2, 3 deg (12 sigma)
// from vane 3, which is kept throughout.
TEST(AirdataFdi, CommonAoaBiasOnTwoVanesKeepsTheHealthyVane) {
  ScriptedWorldParams wp;
  wp.follow_fraction = 1.0;
  wp.faults.push_back({AirdataQuantity::alpha, {true, true, false}, kOn, 1e9, 0.0, 3.0 * kDegToRad});
  ScriptedWorld world(wp, 4);
  AirdataFdi fdi;
  std::array<bool, 3> signal_at_verdict{};
  bool vane3_ever_out = false;
  const Trace tr = run(fdi, world, kOn + 40.0, [&](const AirdataFdiInputs&, const AirdataFdiDecision& d) {
    if (d.verdict == AirdataFdiVerdict::alpha) signal_at_verdict = d.probe_signal[kAlpha];
    vane3_ever_out = vane3_ever_out || d.excluded[kAlpha][2];
  });
  ASSERT_TRUE(std::isfinite(tr.t_verdict_alpha));
  EXPECT_LT(tr.t_verdict_alpha, kOn + 10.0);
  EXPECT_EQ(tr.verdicts, 1);
  EXPECT_TRUE(signal_at_verdict[0] && signal_at_verdict[1] && !signal_at_verdict[2]);
  EXPECT_FALSE(vane3_ever_out);
  const AirdataFdiDecision& d = fdi.decision();
  EXPECT_TRUE(d.excluded[kAlpha][0]);
  EXPECT_TRUE(d.excluded[kAlpha][1]);
  EXPECT_FALSE(d.excluded[kAlpha][2]);
  EXPECT_NEAR(d.t_isolated[kAlpha], tr.t_verdict_alpha, 1e-9);
}

// A common bias of +8 K on the three TAT probes: the Tt monitor against the engine's Tt isolates
// Tt without any b_CL detection; the engine's Tt takes over.
TEST(AirdataFdi, CommonTtBiasIsIsolatedAgainstTheEngineTt) {
  ScriptedWorldParams wp;
  wp.faults.push_back({AirdataQuantity::tt, {true, true, true}, kOn, 1e9, 0.0, 8.0});
  ScriptedWorld world(wp, 5);
  AirdataFdi fdi;
  double t_tt = NAN;
  run(fdi, world, kOn + 40.0, [&](const AirdataFdiInputs& in, const AirdataFdiDecision& d) {
    const double t = in.t;
    if (d.excluded[kTt][0] && std::isnan(t_tt)) t_tt = t;
  });
  ASSERT_TRUE(std::isfinite(t_tt));
  EXPECT_GT(t_tt, kOn);
  EXPECT_LT(t_tt, kOn + 6.0);
  const AirdataFdiDecision& d = fdi.decision();
  EXPECT_TRUE(d.excluded[kTt][0] && d.excluded[kTt][1] && d.excluded[kTt][2]);
  EXPECT_TRUE(d.use_engine[kTt]);
  EXPECT_NEAR(d.t_isolated[kTt], t_tt, 1e-9);
}

// Light turbulence on the airspeed (sigma_u 1 m/s) in a 20 m/s climb through an atmosphere
// 40 K warmer than ISA, probe and GPS noise, b_CL scatter: the high-passed signals stay under
// their adaptive thresholds; nothing is detected, isolated or excluded. The climb's z_P - z_G
// ramp exceeds the level-flight threshold: the adaptation in V_gz is what keeps I_PS quiet.
TEST(AirdataFdi, TurbulenceAndClimbBelowTheAdaptiveThresholdsGiveNothing) {
  ScriptedWorldParams wp;
  wp.z0_m = 1500.0;
  wp.vgz_mps = 20.0;
  wp.delta_isa_K = 40.0;
  wp.gust_sigma_mps = 1.0;
  ScriptedWorld world(wp, 6);
  AirdataFdi fdi;
  double level_threshold = 0.0;
  const Trace tr = run(fdi, world, 400.0);
  // The level-flight threshold at the end of the climb (V_gz = 0 in the same function).
  {
    const double z = 1500.0 + 20.0 * 400.0, T = isa_temperature(z) + 40.0;
    const double ps = isa_pressure(pressure_altitude_alcalay_eq4(z, {40.0, 100.0}));
    level_threshold = airdata_fdi_pressure_altitude_hf_threshold(0.0, z, 40.0, ps, T,
                                                                 1.0 / (2.0 * kPi * 0.05), AirdataFdiParams{}.zp_hf);
  }
  EXPECT_GT(tr.max_abs_zp_hf, level_threshold);
  EXPECT_FALSE(tr.ever_i_ps);
  EXPECT_FALSE(tr.ever_i_pt);
  EXPECT_FALSE(tr.ever_detected);
  EXPECT_FALSE(tr.ever_excluded);
  EXPECT_FALSE(tr.ever_unidentified);
  EXPECT_FALSE(tr.suspended_after_start);
  EXPECT_EQ(tr.verdicts, 0);
  EXPECT_GT(tr.max_abs_mach_hf, 0.0);
}

// Debounce: a single 8 Hz sample 2 kPa off on all three Ps probes, while b_CL is above J_CL for
// a reason the probes do not explain: the 3-sample median ahead of the high-pass removes it and
// I_PS never confirms, so Ps is not isolated (the detection ends up unidentified). A
// single-sample spike on one Pt probe excludes nothing (the minority rule's confirmation), nor
// does one TAT sample far off on all three probes (the Tt monitor's median and confirmation).
TEST(AirdataFdi, SingleSampleSpikeDoesNotIsolate) {
  ScriptedWorldParams wp;
  wp.faults.push_back({AirdataQuantity::ps, {true, true, true}, kOn + 10.0, kOn + 10.125, 0.0, -2000.0});
  wp.faults.push_back({AirdataQuantity::pt, {false, true, false}, kOn + 30.0, kOn + 30.125, 0.0, 3000.0});
  // One 2 Hz TAT sample 30 K off on all three probes: the engine comparison lets it pass.
  wp.faults.push_back({AirdataQuantity::tt, {true, true, true}, kOn + 40.0, kOn + 40.5, 0.0, 30.0});
  wp.b_cl_extra_start = kOn + 9.0;
  wp.b_cl_extra_end = kOn + 25.0;
  wp.b_cl_extra_level = 0.08;
  ScriptedWorld world(wp, 7);
  AirdataFdi fdi;
  int spike_steps = 0;
  const Trace tr = run(fdi, world, kOn + 60.0, [&](const AirdataFdiInputs& in, const AirdataFdiDecision&) {
    spike_steps += in.probe[kPs][0] < in.predicted[kPs] - 1500.0;
  });
  EXPECT_GE(spike_steps, 10);  // the spike was there: one 8 Hz sample held over 12-13 steps
  EXPECT_LE(spike_steps, 13);
  EXPECT_TRUE(tr.ever_detected);
  EXPECT_FALSE(tr.ever_i_ps);
  EXPECT_TRUE(std::isnan(tr.t_verdict_ps));
  EXPECT_TRUE(std::isfinite(tr.t_unidentified));
  EXPECT_FALSE(tr.ever_excluded);
}

// The start suspension: a fault present from the first seconds is not acted on before
// start_suspension_s, and the detection it caused meanwhile must end before a verdict; the
// default run of the other tests starts their faults after it.
TEST(AirdataFdi, NothingIsDecidedDuringTheStartSuspension) {
  ScriptedWorldParams wp;
  wp.faults.push_back({AirdataQuantity::alpha, {true, true, true}, 5.0, 1e9, 0.0, 3.0 * kDegToRad});
  ScriptedWorld world(wp, 11);
  AirdataFdi fdi;
  bool suspended_first_30 = true, detected_early = false;
  const Trace tr = run(fdi, world, 60.0, [&](const AirdataFdiInputs& in, const AirdataFdiDecision& d) {
    if (in.t < 29.99) suspended_first_30 = suspended_first_30 && d.suspended;
    detected_early = detected_early || (in.t < 30.0 && d.detected);
  });
  EXPECT_TRUE(suspended_first_30);
  EXPECT_TRUE(detected_early);
  EXPECT_EQ(tr.verdicts, 0);  // the detection never ended: not armed
  EXPECT_FALSE(tr.ever_excluded);
  EXPECT_FALSE(fdi.decision().suspended);
}

TEST(AirdataFdi, DisabledComputesIndicatorsButExcludesNothing) {
  ScriptedWorldParams wp;
  wp.faults.push_back({AirdataQuantity::pt, {true, true, true}, kOn, 1e9, 300.0, 0.0});
  ScriptedWorld world(wp, 2);
  AirdataFdiParams p;
  p.enabled = false;
  AirdataFdi fdi(p);
  const Trace tr = run(fdi, world, kOn + 40.0);
  EXPECT_TRUE(tr.ever_detected);
  EXPECT_TRUE(tr.ever_i_pt);
  EXPECT_FALSE(tr.ever_excluded);
  EXPECT_FALSE(tr.suspended_after_start);
}

// The same drift with a filter that follows only half the error of the probes it uses: the
// estimate stays nearer the healthy probe 3, and the minority rule excludes probes 1-2 long
// before b_CL could detect anything; nothing else is excluded.
TEST(AirdataFdi, CommonPsDriftTheEstimateResistsIsCaughtByTheMinorityRule) {
  ScriptedWorldParams wp;
  wp.follow_fraction = 0.5;
  wp.faults.push_back({AirdataQuantity::ps, {true, true, false}, kOn, 1e9, -100.0, 0.0});
  ScriptedWorld world(wp, 1);
  AirdataFdi fdi;
  double t_out = NAN;
  const Trace tr = run(fdi, world, kOn + 60.0, [&](const AirdataFdiInputs& in, const AirdataFdiDecision& d) {
    if (d.excluded[kPs][0] && d.excluded[kPs][1] && std::isnan(t_out)) t_out = in.t;
  });
  ASSERT_TRUE(std::isfinite(t_out));
  EXPECT_LT(t_out, kOn + 5.0);
  EXPECT_EQ(tr.verdicts, 0);
  EXPECT_FALSE(tr.ever_detected);
  const AirdataFdiDecision& d = fdi.decision();
  EXPECT_TRUE(d.excluded[kPs][0] && d.excluded[kPs][1]);
  EXPECT_FALSE(d.excluded[kPs][2]);
  EXPECT_FALSE(d.use_engine[kPs]);
}

TEST(AirdataFdi, ResetReplaysTheSameRun) {
  ScriptedWorldParams wp;
  wp.follow_fraction = 1.0;
  wp.faults.push_back({AirdataQuantity::ps, {true, true, false}, kOn, 1e9, -100.0, 0.0});
  AirdataFdi fdi;
  ScriptedWorld w1(wp, 9);
  const Trace a = run(fdi, w1, kOn + 60.0);
  fdi.reset();
  ScriptedWorld w2(wp, 9);
  const Trace b = run(fdi, w2, kOn + 60.0);
  ASSERT_TRUE(std::isfinite(a.t_verdict_ps));
  EXPECT_EQ(a.t_verdict_ps, b.t_verdict_ps);
  EXPECT_EQ(a.first_suspended, b.first_suspended);
  EXPECT_EQ(a.max_abs_zp_hf, b.max_abs_zp_hf);
}

TEST(AirdataFdi, StepIsAllocationFree) {
  ScriptedWorldParams wp;
  wp.faults.push_back({AirdataQuantity::ps, {true, true, false}, kOn, 1e9, -300.0, 0.0});
  ScriptedWorld world(wp, 10);
  AirdataFdi fdi;
  AirdataFdiDecision last{};
  std::vector<AirdataFdiInputs> inputs;
  inputs.reserve(9000);
  // The world allocates nothing either, but keep it out of the count.
  for (int k = 0; k < 9000; ++k) {  // through a detection, an isolation and a re-admission
    inputs.push_back(world.next(last));
    last = fdi.step(inputs.back());
  }
  fdi.reset();
  const std::uint64_t before = test::allocation_count();
  for (const AirdataFdiInputs& in : inputs) fdi.step(in);
  EXPECT_EQ(test::allocation_count() - before, 0u);
}

}  // namespace airdata_fdi_test
}  // namespace fdi
