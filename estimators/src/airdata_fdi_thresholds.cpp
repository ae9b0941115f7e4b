#include "fdi/estimators/airdata_fdi_thresholds.hpp"

#include <algorithm>
#include <cmath>

#include "airdata_fdi_param_checks.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {
namespace c = airdata_fdi_checks;

bool AirdataFdiClThresholdParams::is_valid(std::string* why) const {
  return c::positive(why, "cl.clean_cl_error", clean_cl_error) &&
         c::inside(why, "cl.transonic_onset_mach", transonic_onset_mach, 0.0, 1.0) &&
         c::non_negative(why, "cl.transonic_cl_error_per_mach", transonic_cl_error_per_mach) &&
         c::positive(why, "cl.high_lift_cl_error", high_lift_cl_error) &&
         c::non_negative(why, "cl.estimate_sigmas", estimate_sigmas) &&
         c::non_negative(why, "cl.confirm_s", confirm_s) &&
         c::in_left_open(why, "cl.release_fraction", release_fraction, 0.0, 1.0);
}

bool AirdataFdiSlopeParams::is_valid(std::string* why) const {
  return c::positive(why, "slope.derivative_time_constant_s", derivative_time_constant_s) &&
         c::positive(why, "slope.slow_build_up_time_constants", slow_build_up_time_constants);
}

bool AirdataFdiMachHfParams::is_valid(std::string* why) const {
  return c::positive(why, "mach_hf.turbulence_hf_sigma_mps", turbulence_hf_sigma_mps) &&
         c::positive(why, "mach_hf.sigmas", sigmas) &&
         c::non_negative(why, "mach_hf.ground_speed_gain", ground_speed_gain) &&
         c::non_negative(why, "mach_hf.wind_shear_per_s", wind_shear_per_s) &&
         c::non_negative(why, "mach_hf.temperature_gradient_K_per_m", temperature_gradient_K_per_m) &&
         c::non_negative(why, "mach_hf.confirm_s", confirm_s) && c::non_negative(why, "mach_hf.hold_s", hold_s);
}

bool AirdataFdiPressureAltitudeHfParams::is_valid(std::string* why) const {
  return c::non_negative(why, "zp_hf.gps_altitude_hf_sigma_m", gps_altitude_hf_sigma_m) &&
         c::non_negative(why, "zp_hf.static_pressure_hf_sigma_Pa", static_pressure_hf_sigma_Pa) &&
         (gps_altitude_hf_sigma_m > 0.0 || static_pressure_hf_sigma_Pa > 0.0 ||
          invalid(why, "zp_hf: gps_altitude_hf_sigma_m and static_pressure_hf_sigma_Pa cannot both be 0")) &&
         c::positive(why, "zp_hf.sigmas", sigmas) &&
         c::non_negative(why, "zp_hf.temperature_deviation_margin_K", temperature_deviation_margin_K) &&
         c::non_negative(why, "zp_hf.confirm_s", confirm_s) && c::non_negative(why, "zp_hf.hold_s", hold_s);
}

bool AirdataFdiAlphaHfParams::is_valid(std::string* why) const {
  return c::non_negative(why, "alpha_hf.vertical_gust_hf_sigma_mps", vertical_gust_hf_sigma_mps) &&
         c::positive(why, "alpha_hf.sigmas", sigmas) && c::non_negative(why, "alpha_hf.confirm_s", confirm_s) &&
         c::non_negative(why, "alpha_hf.hold_s", hold_s);
}

bool AirdataFdiTtMonitorParams::is_valid(std::string* why) const {
  return c::positive(why, "tt.smoothing_time_constant_s", smoothing_time_constant_s) &&
         c::positive(why, "tt.threshold_K", threshold_K) && c::non_negative(why, "tt.lag_mismatch_s", lag_mismatch_s) &&
         c::non_negative(why, "tt.lapse_K_per_m", lapse_K_per_m) && c::non_negative(why, "tt.confirm_s", confirm_s);
}

double airdata_fdi_cl_threshold(double mach, int configuration, double b_cl_sigma,
                                const AirdataFdiClThresholdParams& p) {
  double model_error = p.clean_cl_error;
  if (configuration > 0) {
    model_error = p.high_lift_cl_error;
  } else if (mach > p.transonic_onset_mach) {
    model_error += p.transonic_cl_error_per_mach * (mach - p.transonic_onset_mach);
  }
  // A filter that does not state its b_CL sigma gets the model allowance alone.
  const double scatter = std::isfinite(b_cl_sigma) ? p.estimate_sigmas * std::max(b_cl_sigma, 0.0) : 0.0;
  return model_error + scatter;
}

double airdata_fdi_slope_threshold(double j_cl, double high_pass_time_constant_s, const AirdataFdiSlopeParams& p) {
  return j_cl / (p.slow_build_up_time_constants * high_pass_time_constant_s);
}

double airdata_fdi_mach_hf_threshold(double dvg_hf_mps, double vgz_mps, double mach, double a_mps,
                                     double T_static_K, double tau_s, const AirdataFdiMachHfParams& p) {
  const double vz = std::isfinite(vgz_mps) ? std::abs(vgz_mps) : 0.0;
  const double dvg = std::isfinite(dvg_hf_mps) ? std::abs(dvg_hf_mps) : 0.0;
  // Airspeed terms (m/s), then the speed of sound's own change: da / a = dT / (2 T).
  const double airspeed_mps = p.sigmas * p.turbulence_hf_sigma_mps + p.ground_speed_gain * dvg +
                              tau_s * p.wind_shear_per_s * vz;
  const double sound = tau_s * std::abs(mach) * p.temperature_gradient_K_per_m * vz / (2.0 * T_static_K);
  return airspeed_mps / a_mps + sound;
}

double airdata_fdi_pressure_altitude_hf_threshold(double vgz_mps, double z_g_m, double delta_isa_K,
                                                  double p_static_Pa, double T_static_K, double tau_s,
                                                  const AirdataFdiPressureAltitudeHfParams& p) {
  // dz/dp of the hydrostatic equation: dz = -R T / (g p) dp.
  const double dz_dp = kGasConstantAir * T_static_K / (kStandardGravity * p_static_Pa);
  const double sz_p = p.static_pressure_hf_sigma_Pa * dz_dp;
  const double noise = p.sigmas * std::sqrt(p.gps_altitude_hf_sigma_m * p.gps_altitude_hf_sigma_m + sz_p * sz_p);
  // eq. (4): dz_P/dz_G = 1 / (1 + dISA / T_layer); the worse sign of a deviation d gives
  // |1 / (1 - d / T) - 1| = d / (T - d).
  const double t_layer = z_g_m < kIsaTropopause ? kIsaT0 : kIsaTTropopause;
  const double d = (std::isfinite(delta_isa_K) ? std::abs(delta_isa_K) : 0.0) + p.temperature_deviation_margin_K;
  const double slope = d / std::max(t_layer - d, 1.0);
  const double vz = std::isfinite(vgz_mps) ? std::abs(vgz_mps) : 0.0;
  return noise + tau_s * slope * vz;
}

double airdata_fdi_alpha_hf_threshold(double predicted_sigma_rad, double tas_mps, const AirdataFdiAlphaHfParams& p) {
  const double noise = std::isfinite(predicted_sigma_rad) ? std::max(predicted_sigma_rad, 0.0) : 0.0;
  const double gust = std::isfinite(tas_mps) && tas_mps > 0.0 ? p.vertical_gust_hf_sigma_mps / tas_mps : 0.0;
  return p.sigmas * std::hypot(noise, gust);
}

double airdata_fdi_tt_threshold(double vgz_mps, const AirdataFdiTtMonitorParams& p) {
  const double vz = std::isfinite(vgz_mps) ? std::abs(vgz_mps) : 0.0;
  return p.threshold_K + p.lag_mismatch_s * p.lapse_K_per_m * vz;
}

}  // namespace fdi
