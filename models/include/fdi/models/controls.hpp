#pragma once
// Pilot / autopilot commands: surface position commands and throttle positions.
#include <array>

#include "fdi/models/aero_model.hpp"

namespace fdi {

inline constexpr int kMaxEngineCount = 4;

struct ControlCommands {
  SurfacePositions surfaces;                        // commanded positions, rad
  std::array<double, kMaxEngineCount> throttle{};   // per engine, in the engine's throttle units
  // The high-lift configuration's position (configuration.hpp) for fixed commands (a trim, a
  // linearisation); a simulation reads its flight's ConfigurationSchedule instead.
  double configuration = 0.0;
};

}  // namespace fdi
