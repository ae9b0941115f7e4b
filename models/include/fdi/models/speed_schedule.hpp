#pragma once
// The speed an airliner climbs at: calibrated airspeeds by altitude (V2 + 10 kt to the
// acceleration altitude, 250 kt below 10 000 ft, then the climb CAS), capped by a Mach number
// above the crossover altitude, where the climb CAS reaches that Mach. The target is a smooth
// function of the altitude (each CAS change blended over an acceleration height, the crossover a
// smooth minimum), so that the commands built on it stay smooth for the integrator.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "fdi/models/atmosphere.hpp"
#include "fdi/models/atmosphere_profile.hpp"

namespace fdi {

struct CasSegment {
  double cas_mps = 0.0;
  // The CAS holds up to this altitude, then blends to the next one over the acceleration height;
  // the last segment has no ceiling.
  double up_to_altitude_m = std::numeric_limits<double>::infinity();
};

struct SpeedSchedule {
  std::vector<CasSegment> cas;  // by increasing ceiling; may be empty when a Mach is given
  std::optional<double> mach;   // the Mach held above the crossover (or everywhere, without CAS)
  double acceleration_height_m = 457.2;  // 1 500 ft: each CAS change is spread over this climb

  bool is_valid(std::string* why) const;
};

// The scheduled CAS at a geopotential altitude (the schedule must have CAS segments).
double scheduled_cas(const SpeedSchedule& s, double altitude_m);

// The target Mach at an altitude and its static pressure: the scheduled CAS as a Mach there, or
// the schedule's Mach where that is smaller. The minimum is smoothed over kCrossoverMachBand
// (the target sits kCrossoverMachBand / 2 below both at the crossover itself).
inline constexpr double kCrossoverMachBand = 0.004;
double scheduled_mach(const SpeedSchedule& s, double altitude_m, double p_static_Pa);

// The scheduled true airspeed in an atmosphere, and its rate with altitude (a constant CAS
// climbs at a rising TAS, a constant Mach at a falling one in the troposphere), which the
// autopilot feeds forward along the vertical speed. Returns false outside the atmosphere model.
struct ScheduledSpeed {
  double tas_mps = 0.0;
  double tas_per_m = 0.0;  // d(TAS)/dh, 1/s
};
bool scheduled_tas(const SpeedSchedule& s, const AtmosphereOffsets& air, double altitude_m,
                   ScheduledSpeed& out);
// The same in offsets that vary with altitude (AtmosphereProfile, added to `air`).
bool scheduled_tas(const SpeedSchedule& s, const AtmosphereOffsets& air,
                   const AtmosphereProfile& profile, double altitude_m, ScheduledSpeed& out);

}  // namespace fdi
