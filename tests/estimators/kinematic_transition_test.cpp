// Phi = exp(F dt) of Van Eykeren & Chu eq. (12) and its integral (the Gamma of eq. 15 without G), against
// an independent route: a fine-step RK4 integration of the linearised system dX/dt = F X, X(0) = I
// (and of int_0^t X), at the Jacobian of a manoeuvring point; and against Eigen's Pade-based
// matrix exponential.
#include <gtest/gtest.h>

#include <unsupported/Eigen/MatrixFunctions>

#include "fdi/estimators/kinematic_ekf.hpp"

namespace fdi {
namespace kinematic_transition_test {

constexpr double kV0 = 120.0;

KinematicMatrix manoeuvring_jacobian() {
  KinematicState x;
  x << kV0, 0.15, 0.05, 0.6, 0.2;
  KinematicInput u;
  u << 1.5, 0.8, -14.0, 0.2, 0.1, -0.05;
  return kinematic_linearization(x, u, 9.80665).F;
}

// In the units of the state scaled by D = diag(V, 1, 1, 1, 1) (m/s against rad), where the
// truncation bound of kinematic_ekf.hpp is stated.
KinematicMatrix scaled(const KinematicMatrix& M) {
  const Eigen::Matrix<double, 5, 1> d = (Eigen::Matrix<double, 5, 1>() << kV0, 1, 1, 1, 1).finished();
  return d.cwiseInverse().asDiagonal() * M * d.asDiagonal();
}
double truncation_bound(const KinematicMatrix& F, double dt) {
  const double a = (scaled(F) * dt).cwiseAbs().rowwise().sum().maxCoeff();  // infinity norm
    double factorial = 1.0;
  for (int n = 2; n <= kTransitionOrder + 2; ++n) factorial *= n;
  return std::pow(a, kTransitionOrder + 1) / factorial / (1.0 - a / (kTransitionOrder + 3));
}

TEST(KinematicTransition, MatchesFineStepIntegrationOfTheLinearisedSystem) {
  const KinematicMatrix F = manoeuvring_jacobian();
  EXPECT_LT(truncation_bound(F, 0.01), 1e-12);  // the filter's step
  for (double dt : {0.01, 0.02, 0.1}) {
    const KinematicTransition tr = kinematic_transition(F, dt);
    // RK4 on (X, Y) with X' = F X, Y' = X, 10 000 steps: error ~ (F h)^5, far below the test's 1e-12.
    KinematicMatrix X = KinematicMatrix::Identity(), Y = KinematicMatrix::Zero();
    const int n = 10000;
    const double h = dt / n;
    for (int k = 0; k < n; ++k) {
      const KinematicMatrix k1 = F * X, k2 = F * (X + 0.5 * h * k1), k3 = F * (X + 0.5 * h * k2),
                            k4 = F * (X + h * k3);
      const KinematicMatrix l1 = X, l2 = X + 0.5 * h * k1, l3 = X + 0.5 * h * k2, l4 = X + h * k3;
      X += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
      Y += h / 6.0 * (l1 + 2 * l2 + 2 * l3 + l4);
    }
    const double bound = truncation_bound(F, dt) + 1e-14;
    EXPECT_LT(scaled(tr.phi - X).cwiseAbs().maxCoeff(), bound) << "dt " << dt;
    EXPECT_LT(scaled(tr.phi_integral - Y).cwiseAbs().maxCoeff(), bound * dt) << "dt " << dt;
  }
}

TEST(KinematicTransition, MatchesEigenMatrixExponentialAtTheFilterRate) {
  const KinematicMatrix F = manoeuvring_jacobian();
  const double dt = 0.01;
  const KinematicMatrix ref = (F * dt).exp();
  EXPECT_LT(scaled(kinematic_transition(F, dt).phi - ref).cwiseAbs().maxCoeff(), 1e-15);
}

}  // namespace kinematic_transition_test
}  // namespace fdi
