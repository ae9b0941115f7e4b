#include "fdi/models/environment.hpp"
#include "fdi/models/validation.hpp"

namespace fdi {

bool Environment::is_valid(std::string* why) const {
  if (!(gravity_mps2 > 0)) return invalid(why, "gravity must be positive");
  if (!(atmosphere.delta_isa_K > -100 && atmosphere.delta_isa_K < 100))
    return invalid(why, "dISA must lie within +-100 K");
  if (!atmosphere_profile.is_valid(why)) return false;
  for (const AtmosphereProfileRow& r : atmosphere_profile.table) {
    const double d = atmosphere_at(r.altitude_m).delta_isa_K;
    if (!(d > -100 && d < 100)) return invalid(why, "dISA must lie within +-100 K");
  }
  if (!wind.is_valid(why)) return false;
  if (!earth.is_valid(why)) return false;
  return true;
}

}  // namespace fdi
