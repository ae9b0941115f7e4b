// The adaptive thresholds of Alcalay et al.'s FDI logic (J_CL, J_SL, I_PT's, I_PS's, Tt's) against hand
// computations of their documented formulas, their adaptation to the flight point, and the
// Dryden high-pass fraction their turbulence term is derived from.
#include <gtest/gtest.h>

#include <cmath>

#include "fdi/estimators/airdata_fdi_params.hpp"
#include "fdi/estimators/airdata_fdi_thresholds.hpp"
#include "fdi/models/atmosphere.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {
namespace airdata_fdi_thresholds_test {

TEST(AirdataFdiThresholds, ClThresholdByMachAndConfiguration) {
  const AirdataFdiClThresholdParams p;
  EXPECT_DOUBLE_EQ(airdata_fdi_cl_threshold(0.5, 0, 0.0, p), 0.04);
  EXPECT_DOUBLE_EQ(airdata_fdi_cl_threshold(0.70, 0, 0.0, p), 0.04);
  EXPECT_NEAR(airdata_fdi_cl_threshold(0.85, 0, 0.0, p), 0.04 + 0.2 * 0.15, 1e-12);
  EXPECT_DOUBLE_EQ(airdata_fdi_cl_threshold(0.25, 2, 0.0, p), 0.10);
  // Plus 3 sigma of the estimate; a filter that gives no sigma gets the allowance alone.
  EXPECT_NEAR(airdata_fdi_cl_threshold(0.5, 0, 0.005, p), 0.04 + 0.015, 1e-12);
  EXPECT_DOUBLE_EQ(airdata_fdi_cl_threshold(0.5, 0, std::nan(""), p), 0.04);
}

TEST(AirdataFdiThresholds, SlopeThresholdIsJclOverSomeHighPassTimeConstants) {
  const AirdataFdiSlopeParams p;
  EXPECT_NEAR(airdata_fdi_slope_threshold(0.06, 3.0, p), 0.06 / 9.0, 1e-15);
}

TEST(AirdataFdiThresholds, MachHfThresholdAdaptsToGroundSpeedChangeAndVerticalSpeed) {
  const AirdataFdiMachHfParams p;
  const double T = 268.0, a = speed_of_sound(T), tau = 1.0 / (2.0 * kPi * 0.05), M = 0.45;
  const double level = airdata_fdi_mach_hf_threshold(0.0, 0.0, M, a, T, tau, p);
  EXPECT_NEAR(level, 3.0 * 1.0 / a, 1e-15);  // n sigma of the design turbulence, in Mach
  // Sign-free in both variables.
  EXPECT_DOUBLE_EQ(airdata_fdi_mach_hf_threshold(-2.0, -10.0, M, a, T, tau, p),
                   airdata_fdi_mach_hf_threshold(2.0, 10.0, M, a, T, tau, p));
  // dV_g shows one to one, in Mach.
  EXPECT_NEAR(airdata_fdi_mach_hf_threshold(2.0, 0.0, M, a, T, tau, p) - level, 2.0 / a, 1e-15);
  // V_gz: the wind shear's ramp (tau shear V_gz / a) and the speed of sound's (tau M dT/dz V_gz / 2T).
  const double vz = 15.0;
  const double expected = tau * 0.02 * vz / a + tau * M * 0.01 * vz / (2.0 * T);
  EXPECT_NEAR(airdata_fdi_mach_hf_threshold(0.0, vz, M, a, T, tau, p) - level, expected, 1e-15);
  // Missing inputs count as zero (a flight point without GPS still has the level threshold).
  EXPECT_DOUBLE_EQ(airdata_fdi_mach_hf_threshold(std::nan(""), std::nan(""), M, a, T, tau, p), level);
}

TEST(AirdataFdiThresholds, PressureAltitudeHfThresholdAdaptsToVerticalSpeed) {
  const AirdataFdiPressureAltitudeHfParams p;
  const double tau = 1.0 / (2.0 * kPi * 0.05);
  const double z = 3000.0, disa = 20.0, T = isa_temperature(z) + disa;
  const double ps = isa_pressure(pressure_altitude_alcalay_eq4(z, {disa, 0.0}));
  // Hydrostatic dz/dp, by a central difference of the ISA inverse at the same temperature ratio:
  // isa_pressure_altitude is standard (ISA T), so scale by T / T_ISA(z_P).
  const double zp = isa_pressure_altitude(ps);
  const double dz_dp_isa = (isa_pressure_altitude(ps - 1.0) - isa_pressure_altitude(ps + 1.0)) / 2.0;
  const double dz_dp = dz_dp_isa * T / isa_temperature(zp);
  const double noise = 3.0 * std::hypot(1.5, 10.0 * dz_dp);
  EXPECT_NEAR(airdata_fdi_pressure_altitude_hf_threshold(0.0, z, disa, ps, T, tau, p), noise, 1e-3 * noise);
  // eq. (4): d(z_P - z_G)/dz_G for the worse sign of |dISA| + margin, times tau V_gz.
  const double d = disa + 10.0;
  const double slope = 1.0 / (1.0 - d / kIsaT0) - 1.0;
  EXPECT_NEAR(airdata_fdi_pressure_altitude_hf_threshold(-12.0, z, disa, ps, T, tau, p) - noise, tau * slope * 12.0,
              1e-3 * noise);
  // Above the tropopause the layer temperature is T_TP.
  const double z2 = 11500.0, T2 = isa_temperature(z2), ps2 = isa_pressure(z2);
  const double base2 = airdata_fdi_pressure_altitude_hf_threshold(0.0, z2, 0.0, ps2, T2, tau, p);
  EXPECT_NEAR(airdata_fdi_pressure_altitude_hf_threshold(5.0, z2, 0.0, ps2, T2, tau, p) - base2,
              tau * (10.0 / (kIsaTTropopause - 10.0)) * 5.0, 1e-9);
}

TEST(AirdataFdiThresholds, TtThresholdAdaptsToVerticalSpeed) {
  const AirdataFdiTtMonitorParams p;
  EXPECT_DOUBLE_EQ(airdata_fdi_tt_threshold(0.0, p), 4.0);
  EXPECT_NEAR(airdata_fdi_tt_threshold(-10.0, p), 4.0 + 5.0 * 0.0098 * 10.0, 1e-12);
}

// The per-vane signal's threshold: n hypot(sigma, w_g / V), by hand at 0.1 deg and 100 m/s; with
// no airspeed, the noise term alone.
TEST(AirdataFdiThresholds, AlphaHfThresholdIsNoiseAndGustsInQuadrature) {
  const AirdataFdiAlphaHfParams p;  // 1 m/s, 3 sigma
  const double sigma = 0.1 * kDegToRad, gust = 1.0 / 100.0;
  EXPECT_NEAR(airdata_fdi_alpha_hf_threshold(sigma, 100.0, p), 3.0 * std::sqrt(sigma * sigma + gust * gust), 1e-15);
  EXPECT_NEAR(airdata_fdi_alpha_hf_threshold(sigma, std::nan(""), p), 3.0 * sigma, 1e-15);
  // Faster: the same gust is a smaller angle.
  EXPECT_LT(airdata_fdi_alpha_hf_threshold(sigma, 250.0, p), airdata_fdi_alpha_hf_threshold(sigma, 100.0, p));
}

// The turbulence term's derivation: a first-order high-pass at omega_c passes the fraction
// omega_b / (omega_b + omega_c) of a Dryden u variance (Phi ~ 1 / (1 + (omega / omega_b)^2)).
// Checked by quadrature of Phi |H|^2 against Phi.
TEST(AirdataFdiThresholds, DrydenHighPassFractionUsedByTheDefaults) {
  const double L = 533.0, wc = 2.0 * kPi * 0.05;
  for (double V : {100.0, 150.0, 250.0}) {
    const double wb = V / L;
    double num = 0.0, den = 0.0;
    // Substitution omega = wb tan(theta) makes the Lorentzian integrable on a finite interval.
    const int n = 200000;
    for (int k = 0; k < n; ++k) {
      const double th = (k + 0.5) / n * (kPi / 2.0);
      const double w = wb * std::tan(th);
      const double phi_dw = wb;  // Phi(w) dw / dtheta = wb (1 + tan^2) / (1 + tan^2)
      const double h2 = (w / wc) * (w / wc) / (1.0 + (w / wc) * (w / wc));
      num += phi_dw * h2;
      den += phi_dw;
    }
    EXPECT_NEAR(num / den, wb / (wb + wc), 1e-4) << V;
  }
}

TEST(AirdataFdiThresholds, ParamsValidation) {
  std::string why;
  AirdataFdiParams all;
  EXPECT_TRUE(all.is_valid(&why)) << why;
  all.high_pass_cutoff_hz = 0.0;
  EXPECT_FALSE(all.is_valid(&why));
  EXPECT_EQ(why, "high_pass_cutoff_hz must be in (0, 1), got 0");
  all = {};
  all.cl.transonic_onset_mach = 1.2;
  EXPECT_FALSE(all.is_valid(&why));
  EXPECT_EQ(why, "cl.transonic_onset_mach must be in (0, 1), got 1.2");
  all = {};
  all.mach_hf.sigmas = -1.0;
  EXPECT_FALSE(all.is_valid(&why));
  EXPECT_EQ(why, "mach_hf.sigmas must be a positive number, got -1");
  all = {};
  all.zp_hf.gps_altitude_hf_sigma_m = 0.0;
  all.zp_hf.static_pressure_hf_sigma_Pa = 0.0;
  EXPECT_FALSE(all.is_valid(&why));
  EXPECT_EQ(why, "zp_hf: gps_altitude_hf_sigma_m and static_pressure_hf_sigma_Pa cannot both be 0");
  all = {};
  all.tt.smoothing_time_constant_s = 0.0;
  EXPECT_FALSE(all.is_valid(&why));
  EXPECT_EQ(why, "tt.smoothing_time_constant_s must be a positive number, got 0");
  all = {};
  all.alpha_hf.sigmas = 0.0;
  EXPECT_FALSE(all.is_valid(&why));
  EXPECT_EQ(why, "alpha_hf.sigmas must be a positive number, got 0");
  all = {};
  all.slope.slow_build_up_time_constants = 0.0;
  EXPECT_FALSE(all.is_valid(&why));
  EXPECT_EQ(why, "slope.slow_build_up_time_constants must be a positive number, got 0");
  all = {};
  all.probes.readmit_score = 6.0;
  EXPECT_FALSE(all.is_valid(&why));
  EXPECT_EQ(why, "probes.readmit_score (<= exclude_score) must be in (0, 5], got 6");
  all = {};
  all.scheme.identify_timeout_s = -1.0;
  EXPECT_FALSE(all.is_valid(&why));
  EXPECT_EQ(why, "scheme.identify_timeout_s must be >= 0, got -1");
}

}  // namespace airdata_fdi_thresholds_test
}  // namespace fdi
