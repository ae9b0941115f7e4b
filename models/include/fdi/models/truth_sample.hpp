#pragma once
// The simulator's truth at one instant: what ideal sensors would read, and the state derivatives
// the kinematic relations are checked against. SI units, radians; frames in the names.
#include <array>

#include "fdi/models/controls.hpp"
#include "fdi/models/linear_algebra.hpp"

namespace fdi {

struct TruthSample {
  double t = 0.0;
  Vec3 pos_ned_m = Vec3::Zero();       // x north, y east, z down (from the origin; on the rotating
                                       // Earth a local approximation, for plots)
  double altitude_m = 0.0;             // -z, geopotential
  double latitude_rad = 0.0, longitude_rad = 0.0;  // rotating Earth; else the flight's origin
  double gravity_mps2 = 0.0;           // local gravity (WGS-84 normal gravity on the rotating Earth)
  Vec3 v_body_mps = Vec3::Zero();      // ground-relative velocity, body axes (u, v, w)
  Vec3 v_ned_mps = Vec3::Zero();       // ground velocity, NED
  Vec3 wind_ned_mps = Vec3::Zero();    // air-mass velocity, NED
  Vec3 wind_dot_ned_mps2 = Vec3::Zero();  // rate of change of the wind along the flight path
  Vec3 gust_rates_body = Vec3::Zero();    // rotational turbulence (p_g, q_g, r_g)
  Vec3 v_air_body_mps = Vec3::Zero();  // air-relative velocity, body axes
  double tas_mps = 0.0, alpha = 0.0, beta = 0.0;
  double phi = 0.0, theta = 0.0, psi = 0.0;
  Vec3 omega_body = Vec3::Zero();      // p, q, r: inertial, as a gyro senses them
  Vec3 earth_rate_body = Vec3::Zero();       // Omega_ie (rotating Earth), body axes
  Vec3 navigation_rate_body = Vec3::Zero();  // Omega_ie + transport rate: omega_body minus this
                                             // drives the Euler angles
  // The terms the kinematic relations of Van Eykeren & Chu leave out (rotating Earth, wind varying along
  // the path), as an acceleration in body axes: adding it to the specific force makes the
  // relations' V, alpha, beta rates exact; subtracting navigation_rate_body from the rates makes
  // their phi, theta rates exact.
  Vec3 kinematic_accel_correction_body = Vec3::Zero();
  Vec3 omega_dot_body = Vec3::Zero();  // angular acceleration
  Vec3 f_cg_body = Vec3::Zero();       // specific force at the CG (non-gravitational / mass)
  Vec3 f_iru_body = Vec3::Zero();      // specific force at the IRU: f_cg + wdot x r + w x (w x r)
  Vec3 v_air_dot_body = Vec3::Zero();  // d/dt of v_air_body in the body frame
  // Derivatives of the air-relative state and attitude, from the 6-DOF equations.
  double tas_dot = 0.0, alpha_dot = 0.0, beta_dot = 0.0;
  double phi_dot = 0.0, theta_dot = 0.0, psi_dot = 0.0;
  // Air data.
  double p_static_Pa = 0.0, p_total_Pa = 0.0, T_static_K = 0.0, T_total_K = 0.0;
  double rho_kgpm3 = 0.0, mach = 0.0, cas_mps = 0.0, dynamic_pressure_Pa = 0.0;
  // Effectors: actual surface positions (after the actuators), commanded throttles, thrusts.
  SurfacePositions surfaces;
  std::array<double, kMaxEngineCount> throttle{};
  std::array<double, kMaxEngineCount> thrust_N{};
  int engine_count = 0;
  double lift_coefficient = 0.0, drag_coefficient = 0.0;
  double configuration = 0.0;  // the high-lift configuration's position (configuration.hpp)
};

// Specific force at a body point r from the CG: f_cg + wdot x r + w x (w x r).
Vec3 specific_force_at(const TruthSample& s, const Vec3& arm_body);

}  // namespace fdi
