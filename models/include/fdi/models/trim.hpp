#pragma once
// Trim: steady wings-level flight at (altitude, TAS or Mach, flight-path angle), or a steady
// coordinated turn at a turn rate. Solved by Newton on the full 6-DOF right-hand side.
#include <optional>
#include <stdexcept>
#include <vector>

#include "fdi/models/aircraft.hpp"
#include "fdi/models/environment.hpp"
#include "fdi/models/truth_sample.hpp"

namespace fdi {

struct TrimRequest {
  double altitude_m = 0.0;
  std::optional<double> tas_mps;  // exactly one of tas_mps and mach
  std::optional<double> mach;
  double gamma_rad = 0.0;          // air-relative flight-path angle
  double heading_rad = 0.0;
  double turn_rate_radps = 0.0;    // 0: wings level; otherwise a coordinated turn (f_y = 0)
  double configuration = 0.0;      // the high-lift configuration's position (configuration.hpp)
};

struct TrimResult {
  double tas_mps = 0.0, mach = 0.0, alpha = 0.0, beta = 0.0;
  double phi = 0.0, theta = 0.0, psi = 0.0;
  ControlCommands commands;
  std::array<double, kMaxEngineCount> thrust_N{};
  std::vector<double> state;     // the simulator's state vector (rigid_body.hpp layout)
  TruthSample truth;             // the truth at the trimmed state
  double residual = 0.0;         // max |d(state)/dt| over velocity, rates, actuators, engines
  int iterations = 0;
};

class TrimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws TrimError when no steady flight exists (too slow, beyond the thrust or control limits,
// outside the model's angle-of-attack range) or when the request itself is invalid.
TrimResult trim(const Aircraft& aircraft, const Environment& env, const TrimRequest& request);

}  // namespace fdi
