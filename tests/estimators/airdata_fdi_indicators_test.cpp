// The indicator stages of Alcalay et al.'s FDI logic (Alcalay et al. sections 3.1-3.3) on their own,
// each against an independent check: the flight point against the ISA written out, eq. (9.1) as
// a Mach against the air-data computer's inverse, eqs. (9)-(10) against a consistent air state
// built from a chosen Mach with the models' own formulas, and the stateful indicators on scripted
// samples (confirmation times, per-probe signals, I_SL's slow and fast build-ups).
#include <gtest/gtest.h>

#include <cmath>

#include "fdi/estimators/airdata_fdi_cl_detector.hpp"
#include "fdi/estimators/airdata_fdi_flight_point.hpp"
#include "fdi/estimators/airdata_fdi_mach_indicator.hpp"
#include "fdi/estimators/airdata_fdi_residual_indicator.hpp"
#include "fdi/estimators/airdata_fdi_tt_indicator.hpp"
#include "fdi/estimators/airdata_fdi_vane_signals.hpp"
#include "fdi/models/air_data.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {
namespace airdata_fdi_indicators_test {

const double kNone = std::nan("");

TEST(AirdataFdiFlightPoint, IsaTemperatureWithTheHeldDeviation) {
  // Troposphere: T = 288.15 K - 6.5 K/km h + dISA; a = sqrt(gamma R T).
  const AirdataFdiFlightPoint f = airdata_fdi_flight_point(5000.0, 7.0, 0.6, 0.5);
  EXPECT_NEAR(f.T_static_K, 288.15 - 0.0065 * 5000.0 + 7.0, 1e-9);
  EXPECT_NEAR(f.a_mps, std::sqrt(1.4 * 287.05287 * f.T_static_K), 1e-9);
  EXPECT_EQ(f.delta_isa_K, 7.0);
  EXPECT_EQ(f.mach_ref, 0.6);
  // No held dISA yet: ISA itself; no filter Mach: the last Mach of eq. (9.1).
  const AirdataFdiFlightPoint g = airdata_fdi_flight_point(5000.0, kNone, kNone, 0.5);
  EXPECT_EQ(g.delta_isa_K, 0.0);
  EXPECT_NEAR(g.T_static_K, 288.15 - 32.5, 1e-9);
  EXPECT_EQ(g.mach_ref, 0.5);
  // No GPS altitude: no temperature, no speed of sound.
  const AirdataFdiFlightPoint h = airdata_fdi_flight_point(kNone, 7.0, 0.6, 0.5);
  EXPECT_TRUE(std::isnan(h.T_static_K));
  EXPECT_TRUE(std::isnan(h.a_mps));
}

TEST(AirdataFdiMachIndicator, MachFromPressuresIsTheAirDataComputersAndZeroBelowPs) {
  for (double m : {0.1, 0.45, 0.85}) {
    const double ps = 30000.0, pt = total_pressure(ps, m);
    EXPECT_NEAR(airdata_fdi_mach_from_pressures(pt, ps), mach_from_pressures(pt, ps), 1e-12) << m;
  }
  EXPECT_EQ(airdata_fdi_mach_from_pressures(29000.0, 30000.0), 0.0);
}

TEST(AirdataFdiMachIndicator, APtProbeStepShowsOnThatProbeOnly) {
  // 8 Hz pressures at a steady M 0.5; from 5 s probe 1 reads 1000 Pa high (its Mach steps by
  // ~0.025, above the threshold of a still flight, 3 sigma of 1 m/s of turbulence over a,
  // ~0.0095). The consolidated (median) Pt is unmoved, so I_PT stays quiet while probe 1's own
  // indicator confirms at the first sample 0.3 s or more after the median lets the step through
  // (one sample late): 5.125 + 0.375 s.
  const AirdataFdiMachHfParams p;
  AirdataFdiMachIndicator ind(0.05, p);
  const double ps = 50000.0, pt = total_pressure(ps, 0.5), T = 250.0;
  const double a = std::sqrt(1.4 * 287.05287 * T);
  AirdataProbeMask per_probe{};
  double t_probe = kNone;
  bool i_pt = false;
  for (int k = 0; k <= 80; ++k) {
    const double t = k * 0.125;
    AirdataProbeSamples probes{pt, pt, pt};
    if (t >= 5.0) probes[1] += 1000.0;
    ind.sample(t, pt, ps, probes, {true, true, true}, 150.0, 0.0, 0.5, a, T);
    i_pt = i_pt || ind.update(t, per_probe);
    EXPECT_FALSE(per_probe[0] || per_probe[2]) << t;
    if (per_probe[1] && std::isnan(t_probe)) t_probe = t;
  }
  EXPECT_FALSE(i_pt);
  EXPECT_NEAR(t_probe, 5.5, 1e-9);
  // An unusable probe starts again: its indicator is forgotten at once.
  ind.sample(10.125, pt, ps, {pt, pt + 1000.0, pt}, {true, false, true}, 150.0, 0.0, 0.5, a, T);
  ind.update(10.125, per_probe);
  EXPECT_FALSE(per_probe[1]);
}

TEST(AirdataFdiVaneSignals, AirspeedFromTheFlightPointElseTheGroundSpeed) {
  EXPECT_EQ(airdata_fdi_vane_airspeed(0.5, 300.0, 120.0), 150.0);
  EXPECT_EQ(airdata_fdi_vane_airspeed(kNone, 300.0, 120.0), 120.0);
  EXPECT_EQ(airdata_fdi_vane_airspeed(0.5, kNone, 120.0), 120.0);
}

// A transport at cruise whose eqs. (9.1)-(9.3) all give Mach M: Pt and Tt from the models'
// isentropic relations, n_z from the lift equation (eq. 5) with the test's own C_L.
AirdataFdiResidualInputs consistent_point(double mach, double b_cl) {
  AirdataFdiResidualInputs in;
  in.p_static_Pa = 26500.0;
  in.T_static_K = 223.0;
  in.p_total_Pa = total_pressure(in.p_static_Pa, mach);
  in.T_total_K = total_temperature(in.T_static_K, mach);
  in.alpha_rad = 2.5 * kDegToRad;
  in.nx = 0.04;
  in.lift_scale_Pa = 2.0 * 280000.0 * kStandardGravity / (kGammaAir * 511.0);
  in.cl_at_measured_alpha = 0.5;  // the model's; the aircraft's is 0.5 + b_cl
  in.b_cl_healthy = b_cl;
  in.nz = in.p_static_Pa * mach * mach * (0.5 + b_cl) / (in.lift_scale_Pa * std::cos(in.alpha_rad)) +
          in.nx * std::tan(in.alpha_rad);
  in.mach_ref = mach;
  return in;
}

TEST(AirdataFdiResidualIndicator, ResidualsVanishOnAConsistentPointWithTheHeldBcl) {
  const AirdataFdiResidualParams p;
  const AirdataFdiResidualInputs in = consistent_point(0.78, 0.03);
  const AirdataFdiResidualEvaluation e = airdata_fdi_evaluate_residuals(in, p);
  EXPECT_NEAR(e.eps.pt, 0.0, 1e-12);
  EXPECT_NEAR(e.eps.pl, 0.0, 1e-12);
  EXPECT_NEAR(e.eps.tl, 0.0, 1e-12);
  // The thresholds at the reference M^2 and n_z - n_x tan(alpha).
  const AirdataMachResiduals j = airdata_fdi_residual_thresholds(
      in.p_total_Pa, in.p_static_Pa, in.T_total_K, in.T_static_K, 0.78 * 0.78, in.nz - in.nx * std::tan(in.alpha_rad), p);
  EXPECT_EQ(e.threshold.pt, j.pt);
  EXPECT_EQ(e.threshold.pl, j.pl);
  EXPECT_EQ(e.threshold.tl, j.tl);
}

TEST(AirdataFdiResidualIndicator, WithoutTheHeldBclTheLiftMachCarriesItsRatio) {
  // M_L^2 = M^2 C_L,true / C_L,model: eps_PL = eps_TL = M^2 (1 - (0.5 + b) / 0.5).
  AirdataFdiResidualParams p;
  p.lift_uses_b_cl = false;
  const double m = 0.6, b = 0.03;
  const AirdataFdiResidualEvaluation e = airdata_fdi_evaluate_residuals(consistent_point(m, b), p);
  EXPECT_NEAR(e.eps.pt, 0.0, 1e-12);
  EXPECT_NEAR(e.eps.pl, m * m * (1.0 - (0.5 + b) / 0.5), 1e-12);
  EXPECT_NEAR(e.eps.tl, e.eps.pl, 1e-12);
  // No held b_CL yet counts as 0 too.
  p.lift_uses_b_cl = true;
  AirdataFdiResidualInputs in = consistent_point(m, b);
  in.b_cl_healthy = kNone;
  EXPECT_NEAR(airdata_fdi_evaluate_residuals(in, p).eps.pl, m * m * (1.0 - (0.5 + b) / 0.5), 1e-12);
}

TEST(AirdataFdiResidualIndicator, EvaluatedOnlyWithEveryInputButTheHeldBcl) {
  AirdataFdiResidualInputs in = consistent_point(0.5, 0.0);
  EXPECT_TRUE(in.complete());
  in.b_cl_healthy = kNone;
  EXPECT_TRUE(in.complete());
  for (double AirdataFdiResidualInputs::*field :
       {&AirdataFdiResidualInputs::p_total_Pa, &AirdataFdiResidualInputs::p_static_Pa,
        &AirdataFdiResidualInputs::T_total_K, &AirdataFdiResidualInputs::alpha_rad,
        &AirdataFdiResidualInputs::T_static_K, &AirdataFdiResidualInputs::nz, &AirdataFdiResidualInputs::nx,
        &AirdataFdiResidualInputs::lift_scale_Pa, &AirdataFdiResidualInputs::cl_at_measured_alpha,
        &AirdataFdiResidualInputs::mach_ref}) {
    AirdataFdiResidualInputs x = consistent_point(0.5, 0.0);
    x.*field = kNone;
    EXPECT_FALSE(x.complete());
  }
}

TEST(AirdataFdiResidualIndicator, AnExceedanceHeldBetweenEvaluationsConfirmsAfterConfirmS) {
  const AirdataFdiResidualParams p;  // confirm_s = 1
  AirdataFdiResidualIndicator ind(p);
  AirdataFdiResidualEvaluation e;
  e.eps = {0.02, 0.0, -0.02};
  e.threshold = {0.01, 0.01, 0.01};
  ind.sample(e);  // one evaluation at t = 0, then none: the raw exceedances hold
  double t_confirmed = kNone;
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.1 * k;
    const AirdataFdiResidualExceedances x = ind.update(t);
    EXPECT_FALSE(x.pl);
    EXPECT_EQ(x.pt, x.tl);
    if (x.pt && std::isnan(t_confirmed)) t_confirmed = t;
  }
  EXPECT_NEAR(t_confirmed, p.confirm_s, 1e-9);
  ind.reset();
  EXPECT_FALSE(ind.update(2.1).pt);
}

TEST(AirdataFdiTtIndicator, ASteadyDifferenceIsPassedAndConfirmedAfterConfirmS) {
  // The low-pass starts in equilibrium with the first difference; a constant one passes exactly.
  const AirdataFdiTtMonitorParams p;  // threshold 4 K level, confirm 2 s
  AirdataFdiTtIndicator ind(p);
  double t_confirmed = kNone;
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.5 * k;  // 2 Hz
    const AirdataFdiTtSample s = ind.sample(t, 260.0, 254.0, 0.0);
    EXPECT_NEAR(s.difference_K, 6.0, 1e-12);
    EXPECT_EQ(s.threshold_K, airdata_fdi_tt_threshold(0.0, p));
    if (ind.update(t) && std::isnan(t_confirmed)) t_confirmed = t;
  }
  EXPECT_NEAR(t_confirmed, p.confirm_s, 1e-9);
  ind.reset();
  EXPECT_FALSE(ind.update(5.5));
}

// b_CL built up to `level` at `rate` from t = 1 s, stepped at 10 Hz for 60 s with fixed
// thresholds; returns the detector after it.
AirdataFdiClDetector run_build_up(double rate, double level, double j_cl, double j_sl, double tau) {
  AirdataFdiClDetector det({}, {});
  for (int k = 0; k <= 600; ++k) {
    const double t = 0.1 * k;
    det.update(t, std::min(level, std::max(0.0, rate * (t - 1.0))), j_cl, j_sl, tau, false);
  }
  return det;
}

TEST(AirdataFdiClDetector, AFastBuildUpIsIdentifiableASlowOneIsNot) {
  // J_CL 0.05, J_SL 0.005 /s, tau 3.18 s: the window is 3 tau = 9.5 s.
  const double j_cl = 0.05, j_sl = 0.005, tau = 3.18;
  const AirdataFdiClDetector fast = run_build_up(0.1, 0.1, j_cl, j_sl, tau);
  EXPECT_TRUE(fast.detected());
  EXPECT_FALSE(fast.i_sl());
  // Crosses J_CL at 1.5 s, confirmed 1 s later (to a 10 Hz step).
  EXPECT_NEAR(fast.t_first_detection(), 2.5, 0.1 + 1e-9);
  const AirdataFdiClDetector slow = run_build_up(0.002, 0.1, j_cl, j_sl, tau);
  EXPECT_TRUE(slow.detected());
  EXPECT_TRUE(slow.i_sl());
  EXPECT_NEAR(slow.t_first_detection(), 1.0 + j_cl / 0.002 + 1.0, 0.1 + 1e-9);
}

TEST(AirdataFdiClDetector, AFrozenBclDetectsNothing) {
  AirdataFdiClDetector det({}, {});
  for (int k = 0; k <= 50; ++k) det.update(0.1 * k, 0.2, 0.05, 0.005, 3.18, true);
  EXPECT_FALSE(det.detected());
  EXPECT_TRUE(std::isnan(det.t_first_detection()));
}

// I_SL = detected and slow: when b_CL freezes under a slow detection, the detection ends and I_SL
// with it (it used to keep its last value, true, beside detected = false).
TEST(AirdataFdiClDetector, AFreezeEndsASlowDetectionAndItsIsl) {
  const double j_cl = 0.05, j_sl = 0.005, tau = 3.18;
  AirdataFdiClDetector det = run_build_up(0.002, 0.1, j_cl, j_sl, tau);
  ASSERT_TRUE(det.detected());
  ASSERT_TRUE(det.i_sl());
  det.update(60.1, 0.1, j_cl, j_sl, tau, true);
  EXPECT_FALSE(det.detected());
  EXPECT_FALSE(det.i_sl());
}

}  // namespace airdata_fdi_indicators_test
}  // namespace fdi
