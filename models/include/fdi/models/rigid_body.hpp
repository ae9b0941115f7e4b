#pragma once
// 6-DOF rigid-body equations on a flat, non-rotating Earth, with actuator and engine states.
// One pure function evaluates the state derivative; with a TruthSample it also fills every
// output, so the right-hand side and the truth output can never disagree.
#include <span>
#include <vector>

#include "fdi/models/aircraft.hpp"
#include "fdi/models/attitude.hpp"
#include "fdi/models/command_source.hpp"
#include "fdi/models/configuration.hpp"
#include "fdi/models/controls.hpp"
#include "fdi/models/environment.hpp"
#include "fdi/models/truth_sample.hpp"

namespace fdi {

// Layout of the state vector.
namespace state {
inline constexpr int kPos = 0;        // x_n, y_e, z_d (m); rotating Earth: latitude, longitude (rad), z_d
inline constexpr int kVel = 3;        // u, v, w: ground-relative velocity, body axes (m/s)
inline constexpr int kQuat = 6;       // q0..q3, body-to-NED
inline constexpr int kOmega = 10;     // p, q, r (rad/s): inertial body rates, what gyros sense
inline constexpr int kSurf = 13;      // elevator, aileron, rudder positions (rad)
inline constexpr int kThrust = 16;    // thrust per engine (N)
inline constexpr int size(int engines) { return kThrust + engines; }
}  // namespace state

// The whole state vector: the aircraft's states (above), then the environment's (the path
// coordinates xi_u, xi_v, xi_w of the turbulence field, when there is one), then the command
// source's (a control law's integrators).
struct StateLayout {
  int engines = 0;
  int environment_states = 0;
  int command_states = 0;
  int aircraft_size() const { return state::kThrust + engines; }
  int environment() const { return aircraft_size(); }
  int commands() const { return environment() + environment_states; }
  int size() const { return commands() + command_states; }
};
StateLayout make_layout(const Aircraft& ac, const Environment& env, const CommandSource& src);

// The full initial state: the aircraft's (from trim), the environment's (path coordinates at 0),
// the command source's.
std::vector<double> full_state(std::span<const double> aircraft_state, const StateLayout& layout,
                               std::span<const double> command_state);

// What the right-hand side needs, wired once per flight (nothing in it is mutable).
struct FlightModel {
  const Aircraft* aircraft = nullptr;
  const Environment* environment = nullptr;
  const CommandSource* commands = nullptr;
  StateLayout layout;
  // The high-lift configuration: the flight's schedule, or (none) a fixed position (a trim's).
  const ConfigurationSchedule* configuration = nullptr;
  double fixed_configuration = 0.0;
  double configuration_at(double t) const { return configuration ? configuration->position(t) : fixed_configuration; }
};
FlightModel make_flight_model(const Aircraft& ac, const Environment& env, const CommandSource& src);

// Why a derivative could not be evaluated.
enum class RhsStatus { ok, non_finite_state, airspeed_too_low, outside_atmosphere };
const char* to_string(RhsStatus s);

// The local NED frame the attitude is measured against: its rotation (Earth rate + transport rate,
// zero on the flat Earth) and the gravity there, for a position (rigid_body layout) and velocity.
struct NavigationFrame {
  double gravity = 0.0;
  Vec3 earth_rate_body = Vec3::Zero();  // Omega_ie in body axes
  Vec3 rate_body = Vec3::Zero();        // omega_in = Omega_ie + omega_en in body axes
};
NavigationFrame navigation_frame(const Environment& env, const Vec3& position_state,
                                 const Vec3& v_ned, const Mat3& c_bn);

// Initial state from a pose and an air-relative velocity (body axes) in an environment; surfaces
// at the commanded positions, thrusts at their steady values, body rates those that hold the
// attitude fixed in the local frame (zero on the flat Earth).
void make_state(const Aircraft& ac, const Environment& env, const Vec3& pos_ned,
                const EulerAngles& att, const Vec3& v_air_body, const ControlCommands& cmd,
                std::span<double> y);

// dy/dt at time t for the whole layout. `out` may be null; when given, it is filled with the
// truth at (t, y). `segment_hint`: see CommandSource::commands.
RhsStatus flight_derivative(const FlightModel& model, double t, double segment_hint,
                            std::span<const double> y, std::span<double> ydot, TruthSample* out);

// The aircraft alone under fixed commands in calm air (trim, linearisation): y holds the
// aircraft's states; turbulence, if the environment has one, is left out.
RhsStatus rigid_body_derivative(const Aircraft& ac, const Environment& env, double t,
                                std::span<const double> y, const ControlCommands& cmd,
                                std::span<double> ydot, TruthSample* out);

}  // namespace fdi
