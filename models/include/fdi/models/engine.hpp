#pragma once
// Engine: thrust along the engine's axis, proportional to the throttle, with an optional density
// lapse, through a first-order lag.
#include <string>

#include "fdi/models/linear_algebra.hpp"

namespace fdi {

struct EngineParams {
  Vec3 position_struct_m = Vec3::Zero();  // thrust point, structural frame (x aft, y right, z up)
  Vec3 thrust_axis_body = Vec3::UnitX();  // unit vector, body axes
  // Thrust per unit throttle at sea-level density. RCAM: the throttle is thrust / (m_ref g), so
  // this is m_ref g with m_ref the nominal mass, kept fixed when the mass is dispersed.
  double thrust_per_throttle_N = 1.0;
  double throttle_min = 0.0;
  double throttle_max = 1.0;
  double density_lapse_exponent = 0.0;  // T ~ (rho/rho0)^n; RCAM has none (0)
  double time_constant_s = 1.0;         // thrust lag

  bool is_valid(std::string* why) const;
};

// Steady thrust for a throttle (clamped to its limits) at a density.
double thrust_command(double throttle, double rho_kgpm3, const EngineParams& p);
// The same in two parts: the density lapse (rho/rho0)^n, then the thrust at that lapse, so that a
// right-hand side evaluates the pow once for engines alike (same numbers as thrust_command).
double density_lapse(double rho_kgpm3, const EngineParams& p);
double thrust_command_at_lapse(double throttle, double lapse, const EngineParams& p);
double thrust_rate(double thrust_N, double command_N, const EngineParams& p);

}  // namespace fdi
