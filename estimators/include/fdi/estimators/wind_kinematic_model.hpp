#pragma once
// The model of the wind-aware kinematic filter (docs/wind-kinematic-aekf.md): the kinematic relations
// of Van Eykeren & Chu eqs. (5)-(9) on the air-relative states, the heading, the wind in NED and the
// bias of the lift reference,
//   x = [V_TAS, alpha, beta, phi, theta, psi, w_N, w_E, w_D, b_L],
// driven by the IRU's u = [Ax, Ay, Az, p, q, r]. The air-relative states follow eqs. (5)-(9),
// which hold in a steady air mass; a change of the wind is the wind state's process noise, and it
// enters the air-relative states with the opposite sign (the ground velocity, C_nb v_air + w, is
// what the specific force drives), so that the GPS ground velocity separates the two. Pure
// functions, analytic Jacobians (tested against finite differences).
#include <Eigen/Core>

#include "fdi/estimators/kinematic_model.hpp"
#include "fdi/models/linear_algebra.hpp"

namespace fdi {

inline constexpr int kWindStates = 10;
using WindState = Eigen::Matrix<double, kWindStates, 1>;
using WindMatrix = Eigen::Matrix<double, kWindStates, kWindStates>;
using WindInputMatrix = Eigen::Matrix<double, kWindStates, 6>;
using WindNoiseMatrix = Eigen::Matrix<double, kWindStates, 3>;
using WindRow = Eigen::Matrix<double, 1, kWindStates>;

namespace wind {
// kin::kV .. kin::kTheta first, then:
inline constexpr int kPsi = 5, kWn = 6, kWe = 7, kWd = 8, kLiftBias = 9;
}  // namespace wind

// The kinematic part of the state and its embedding back (rows padded with zeros).
inline KinematicState kinematic_part(const WindState& x) { return x.head<kKinematicStates>(); }
inline WindRow padded_row(const KinematicRow& h) {
  WindRow r = WindRow::Zero();
  r.head<kKinematicStates>() = h;
  return r;
}

// C_nb of the 3-2-1 Euler angles and its partial derivatives by phi, theta, psi.
struct EulerRotation {
  Mat3 C;
  Mat3 dphi, dtheta, dpsi;
};
EulerRotation euler_rotation(double phi, double theta, double psi);

// x_dot = f(x) + G(x) u: eqs. (5)-(9), psi_dot = (q sin phi + r cos phi) / cos theta, a constant
// wind and a first-order Markov lift bias of time constant tau_bias_s.
WindState wind_kinematic_derivative(const WindState& x, const KinematicInput& u, double g, double tau_bias_s);

struct WindLinearization {
  WindState xdot = WindState::Zero();
  WindMatrix F = WindMatrix::Zero();        // d(f + G u)/dx
  WindInputMatrix G = WindInputMatrix::Zero();
  KinematicLinearization kinematic;         // the block of eqs. (5)-(9), for the vane lag terms
};
WindLinearization wind_kinematic_linearization(const WindState& x, const KinematicInput& u, double g,
                                               double tau_bias_s);

// How a white wind rate (NED, m/s^2) enters the state: +I on the wind, and -d(V, alpha, beta)/d(v_air)
// C_bn on the air-relative states (the ground velocity does not see it).
WindNoiseMatrix wind_noise_input(const WindState& x);
// Its air-relative block, -J^-1 C_bn, and the ground velocity C_nb v_air + w at the same x, from
// one evaluation of the air path and the rotation (the filter needs both at every step).
struct WindNoiseGeometry {
  Mat3 air_block;
  Vec3 v_ned;
};
WindNoiseGeometry wind_noise_geometry(const WindState& x);

// The GPS ground velocity, NED: h = C_nb v_air_body(V, alpha, beta) + w, and its rows.
struct GroundVelocityPrediction {
  Vec3 v_ned = Vec3::Zero();
  Eigen::Matrix<double, 3, kWindStates> H = Eigen::Matrix<double, 3, kWindStates>::Zero();
};
GroundVelocityPrediction predict_ground_velocity(const WindState& x);

}  // namespace fdi
