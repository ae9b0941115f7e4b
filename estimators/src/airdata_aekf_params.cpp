#include "fdi/estimators/airdata_aekf_params.hpp"

#include <cmath>

#include <fmt/format.h>

#include "fdi/estimators/rate_differentiator.hpp"
#include "fdi/models/validation.hpp"

namespace fdi {
namespace {

bool positive(double x) { return std::isfinite(x) && x > 0.0; }
bool non_negative(double x) { return std::isfinite(x) && x >= 0.0; }

}  // namespace

bool AirdataAekfParams::is_valid(std::string* why) const {
  if (!(std::isfinite(gravity_mps2) && gravity_mps2 > 9.0 && gravity_mps2 < 10.5))
    return invalid(why, fmt::format("gravity_mps2 must be in (9, 10.5), got {}", gravity_mps2));
  if (!non_negative(wind_vertical_gradient_per_s) || !non_negative(wind_horizontal_gradient_per_s))
    return invalid(why, fmt::format("wind gradients must be >= 0, got {} and {}", wind_vertical_gradient_per_s,
                                    wind_horizontal_gradient_per_s));
  if (!(std::isfinite(lag_fraction) && lag_fraction > 0.0 && lag_fraction < 1.0))
    return invalid(why, fmt::format("lag_fraction must be in (0, 1), got {}", lag_fraction));
  if (!positive(b_cl_tau_s)) return invalid(why, fmt::format("b_cl_tau_s must be positive, got {}", b_cl_tau_s));
  if (!positive(b_cl_sigma)) return invalid(why, fmt::format("b_cl_sigma must be positive, got {}", b_cl_sigma));
  if (!non_negative(delta_isa_change_K) || !non_negative(z_c_change_m))
    return invalid(why, fmt::format("delta_isa_change_K and z_c_change_m must be >= 0, got {} and {}",
                                    delta_isa_change_K, z_c_change_m));
  if (!positive(atmosphere_change_s))
    return invalid(why, fmt::format("atmosphere_change_s must be positive, got {}", atmosphere_change_s));
  if (rate_derivative_samples < 2 || rate_derivative_samples > RateDifferentiator::kMaxSamples)
    return invalid(why, fmt::format("rate_derivative_samples must be in [2, {}], got {}",
                                    RateDifferentiator::kMaxSamples, rate_derivative_samples));
  if (!positive(min_airspeed_mps))
    return invalid(why, fmt::format("min_airspeed_mps must be positive, got {}", min_airspeed_mps));
  if (!positive(initial_sigma_wind_mps) || !positive(initial_sigma_delta_isa_K) || !positive(initial_sigma_z_c_m))
    return invalid(why, fmt::format("initial sigmas must be positive, got {}, {} and {}", initial_sigma_wind_mps,
                                    initial_sigma_delta_isa_K, initial_sigma_z_c_m));
  return fdi.is_valid(why);
}

}  // namespace fdi
