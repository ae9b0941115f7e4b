#include "fdi/estimators/airdata_fdi_params.hpp"

#include "airdata_fdi_param_checks.hpp"

namespace fdi {

bool AirdataFdiParams::is_valid(std::string* why) const {
  // The high-passes discretise exactly at any rate, but a cut-off at or above the pressure
  // sampling rate (8 Hz) leaves nothing to filter; 1 Hz is far beyond any sensible choice.
  return airdata_fdi_checks::inside(why, "high_pass_cutoff_hz", high_pass_cutoff_hz, 0.0, 1.0) &&
         airdata_fdi_checks::non_negative(why, "start_suspension_s", start_suspension_s) &&
         cl.is_valid(why) && slope.is_valid(why) && mach_hf.is_valid(why) && zp_hf.is_valid(why) &&
         tt.is_valid(why) && alpha_hf.is_valid(why) && residuals.is_valid(why) && scheme.is_valid(why) &&
         probes.is_valid(why);
}

}  // namespace fdi
