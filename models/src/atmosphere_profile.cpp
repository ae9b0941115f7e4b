#include "fdi/models/atmosphere_profile.hpp"

#include <algorithm>
#include <cmath>

#include "fdi/models/validation.hpp"

namespace fdi {

AtmosphereOffsets AtmosphereProfile::at(double h, const AtmosphereOffsets& constant) const {
  if (table.empty()) return constant;
  AtmosphereOffsets row;
  if (h <= table.front().altitude_m) {
    row = table.front().offsets;
  } else if (h >= table.back().altitude_m) {
    row = table.back().offsets;
  } else {
    const auto hi = std::upper_bound(table.begin(), table.end(), h,
                                     [](double x, const AtmosphereProfileRow& r) { return x < r.altitude_m; });
    const auto lo = hi - 1;
    const double f = (h - lo->altitude_m) / (hi->altitude_m - lo->altitude_m);
    row.delta_isa_K = lo->offsets.delta_isa_K + f * (hi->offsets.delta_isa_K - lo->offsets.delta_isa_K);
    row.baro_correction_m =
        lo->offsets.baro_correction_m + f * (hi->offsets.baro_correction_m - lo->offsets.baro_correction_m);
  }
  return {constant.delta_isa_K + row.delta_isa_K, constant.baro_correction_m + row.baro_correction_m};
}

bool AtmosphereProfile::is_valid(std::string* why) const {
  for (size_t i = 0; i < table.size(); ++i) {
    const AtmosphereProfileRow& r = table[i];
    if (!std::isfinite(r.altitude_m) || !std::isfinite(r.offsets.delta_isa_K) ||
        !std::isfinite(r.offsets.baro_correction_m))
      return invalid(why, "atmosphere table values must be finite");
    if (i > 0 && !(r.altitude_m > table[i - 1].altitude_m))
      return invalid(why, "atmosphere table altitudes must increase strictly");
  }
  return true;
}

}  // namespace fdi
