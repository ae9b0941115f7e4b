#pragma once
#include <string>

// The air and the Earth a flight happens in: a flat Earth with constant gravity or the rotating
// WGS-84 Earth; a steady wind that may vary with altitude.
#include "fdi/models/atmosphere.hpp"
#include "fdi/models/atmosphere_profile.hpp"
#include "fdi/models/constants.hpp"
#include <memory>

#include "fdi/models/dryden_turbulence.hpp"
#include "fdi/models/earth.hpp"
#include "fdi/models/linear_algebra.hpp"
#include "fdi/models/wind_profile.hpp"

namespace fdi {

struct Environment {
  EarthModel earth;
  double gravity_mps2 = kStandardGravity;  // flat Earth only; the rotating Earth uses WGS-84
  AtmosphereOffsets atmosphere;
  AtmosphereProfile atmosphere_profile;  // dISA and z_C by altitude, added to `atmosphere`
  WindProfile wind;  // mean wind by altitude
  // Dryden turbulence on top of the mean wind (null: calm air). Immutable, so flights on several
  // threads may share one; the simulator integrates its three path coordinates.
  std::shared_ptr<const DrydenField> turbulence;

  // The ISA offsets at a geopotential altitude: what the atmosphere model is given there.
  AtmosphereOffsets atmosphere_at(double altitude_m) const {
    return atmosphere_profile.at(altitude_m, atmosphere);
  }

  bool is_valid(std::string* why) const;
};

}  // namespace fdi
