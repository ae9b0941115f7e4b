#pragma once
// The aircraft kinematic relations of Van Eykeren & Chu eqs. (5)-(9) (Duke, Antoniewicz & Krambeer 1988):
// the state x = [V_TAS, alpha, beta, phi, theta] driven by u = [Ax, Ay, Az, p, q, r], the specific
// force at the CG and the body rates. They assume a flat, non-rotating Earth and a uniform,
// steady air mass.
#include <Eigen/Core>

namespace fdi {

inline constexpr int kKinematicStates = 5;  // V, alpha, beta, phi, theta
using KinematicState = Eigen::Matrix<double, kKinematicStates, 1>;
using KinematicInput = Eigen::Matrix<double, 6, 1>;  // Ax, Ay, Az, p, q, r
using KinematicMatrix = Eigen::Matrix<double, 5, 5>;       // F, Phi, P
using KinematicInputMatrix = Eigen::Matrix<double, 5, 6>;  // G
using KinematicRow = Eigen::Matrix<double, 1, 5>;          // H of one scalar measurement

namespace kin {
inline constexpr int kV = 0, kAlpha = 1, kBeta = 2, kPhi = 3, kTheta = 4;
inline constexpr int kAx = 0, kAy = 1, kAz = 2, kP = 3, kQ = 4, kR = 5;
}  // namespace kin

// x_dot = f(x) + G(x) u, Van Eykeren & Chu eq. (1) with eqs. (5)-(9).
KinematicState kinematic_derivative(const KinematicState& x, const KinematicInput& u, double g);

// G(x) of eq. (1): the input matrix of eqs. (5)-(9) (they are affine in u).
KinematicInputMatrix kinematic_input_matrix(const KinematicState& x);

// Everything the EKF needs at one point, sharing one evaluation of the trigonometric functions:
// x_dot = f + G u, the Jacobian F = d(f + G u)/dx of eq. (13) (analytic) and G.
struct KinematicLinearization {
  KinematicState xdot = KinematicState::Zero();
  KinematicMatrix F = KinematicMatrix::Zero();
  KinematicInputMatrix G = KinematicInputMatrix::Zero();
};
KinematicLinearization kinematic_linearization(const KinematicState& x, const KinematicInput& u, double g);

}  // namespace fdi
