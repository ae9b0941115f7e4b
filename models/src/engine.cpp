#include "fdi/models/engine.hpp"

#include <algorithm>
#include <cmath>

#include "fdi/models/constants.hpp"
#include "fdi/models/validation.hpp"

namespace fdi {

bool EngineParams::is_valid(std::string* why) const {
  if (!(thrust_per_throttle_N > 0)) return invalid(why, "thrust per throttle must be positive");
  if (!(throttle_min < throttle_max)) return invalid(why, "throttle_min must be below throttle_max");
  if (!(time_constant_s > 0)) return invalid(why, "time constant must be positive");
  if (!(std::abs(thrust_axis_body.norm() - 1.0) < 1e-9)) return invalid(why, "thrust axis must be a unit vector");
  return true;
}

double density_lapse(double rho, const EngineParams& p) {
  return p.density_lapse_exponent == 0.0 ? 1.0 : std::pow(rho / kIsaRho0, p.density_lapse_exponent);
}

double thrust_command_at_lapse(double throttle, double lapse, const EngineParams& p) {
  const double t = std::clamp(throttle, p.throttle_min, p.throttle_max);
  return t * p.thrust_per_throttle_N * lapse;
}

double thrust_command(double throttle, double rho, const EngineParams& p) {
  return thrust_command_at_lapse(throttle, density_lapse(rho, p), p);
}

double thrust_rate(double thrust, double command, const EngineParams& p) {
  return (command - thrust) / p.time_constant_s;
}

}  // namespace fdi
