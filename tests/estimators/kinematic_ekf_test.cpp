// The EKF core of Van Eykeren & Chu eqs. (10)-(18): the Joseph update against the textbook forms, sequential
// scalar updates against one batch update, the prediction against a fine integration of the
// kinematics, and Q_d = Gamma Q Gamma^T (eqs. 14-15) against the Monte Carlo covariance of the
// nonlinear model driven by held input noise.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "fdi/estimators/kinematic_ekf.hpp"
#include "fdi/models/random.hpp"

namespace fdi {
namespace kinematic_ekf_test {

constexpr double kG = 9.80665;

KinematicState cruise_state() {
  KinematicState x;
  x << 236.0, 0.05, 0.01, 0.1, 0.06;
  return x;
}
KinematicInput manoeuvre_input() {
  KinematicInput u;
  u << 0.3, 0.2, -11.0, 0.02, 0.03, -0.01;
  return u;
}
KinematicMatrix some_covariance() {
  Eigen::Matrix<double, 5, 5> A;
  A << 1.0, 0.1, 0.0, 0.0, 0.2, 0.0, 2e-3, 1e-4, 0.0, 1e-4, 0.0, 0.0, 3e-3, 2e-4, 0.0, 0.0, 0.0, 0.0, 1e-3,
      0.0, 0.0, 0.0, 0.0, 0.0, 2e-3;
  return A * A.transpose() + 1e-8 * KinematicMatrix::Identity();
}

TEST(KinematicEkf, JosephUpdateEqualsTheTextbookForms) {
  KinematicEkf ekf;
  const KinematicMatrix P0 = some_covariance();
  ekf.reset(cruise_state(), P0);
  KinematicRow H;
  H << 1e-4, 0.98, -0.05, 0.0, 0.0;  // a vane's row
  const double r = 3e-6, nu = 2e-3;
  ekf.update(H, nu, r);
  const KinematicState K = P0 * H.transpose() / (H * P0 * H.transpose() + r);  // eq. (16)
  EXPECT_LT((ekf.x() - (cruise_state() + K * nu)).cwiseAbs().maxCoeff(), 1e-15);   // eq. (17)
  const KinematicMatrix simple = (KinematicMatrix::Identity() - K * H) * P0;     // optimal-gain form
  EXPECT_LT((ekf.P() - simple).cwiseAbs().maxCoeff(), 1e-15);
  // information form: P+^-1 = P-^-1 + H^T H / r
  const KinematicMatrix info = (P0.inverse() + H.transpose() * H / r).inverse();
  EXPECT_LT(((ekf.P() - info).array() / (info.array().abs() + 1e-12)).abs().maxCoeff(), 1e-6);
}

TEST(KinematicEkf, SequentialScalarUpdatesEqualOneBatchUpdate) {
  KinematicEkf ekf;
  const KinematicMatrix P0 = some_covariance();
  const KinematicState x0 = cruise_state();
  ekf.reset(x0, P0);
  Eigen::Matrix<double, 3, 5> H = Eigen::Matrix<double, 3, 5>::Zero();
  H(0, 1) = 1.0;
  H(1, 1) = 1.0;
  H(1, 0) = 2e-4;
  H(2, 0) = 1.0;
  const Eigen::Vector3d r(3e-6, 4e-6, 0.04), nu(1e-3, -2e-3, 0.3);
  // Sequential: each innovation against the current estimate, h linearised at the prior.
  for (int i = 0; i < 3; ++i) ekf.update(H.row(i), nu[i] - H.row(i).dot(ekf.x() - x0), r[i]);
  const Eigen::Matrix3d S = H * P0 * H.transpose() + Eigen::Matrix3d(r.asDiagonal());
  const Eigen::Matrix<double, 5, 3> K = P0 * H.transpose() * S.inverse();
  EXPECT_LT((ekf.x() - (x0 + K * nu)).cwiseAbs().maxCoeff(), 1e-12);
  const KinematicMatrix P = (KinematicMatrix::Identity() - K * H) * P0;
  EXPECT_LT((ekf.P() - P).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(KinematicEkf, PredictionFollowsTheKinematicsAndPropagatesPWithPhi) {
  const double dt = 0.01;
  for (KinematicIntegrator integ : {KinematicIntegrator::rk2, KinematicIntegrator::rk4}) {
    KinematicEkf ekf;
    const KinematicMatrix P0 = some_covariance();
    ekf.reset(cruise_state(), P0);
    ekf.predict(manoeuvre_input(), dt, kG, integ, KinematicNoise{});
    // reference: RK4 with 1000 sub-steps
    KinematicState x = cruise_state();
    const int n = 1000;
    for (int k = 0; k < n; ++k) {
      const double h = dt / n;
      const KinematicState k1 = kinematic_derivative(x, manoeuvre_input(), kG);
      const KinematicState k2 = kinematic_derivative(x + 0.5 * h * k1, manoeuvre_input(), kG);
      const KinematicState k3 = kinematic_derivative(x + 0.5 * h * k2, manoeuvre_input(), kG);
      const KinematicState k4 = kinematic_derivative(x + h * k3, manoeuvre_input(), kG);
      x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    // O(dt^3) against O(dt^5), relative (V is 236 m/s: its ulp is 3e-14)
    const double tol = integ == KinematicIntegrator::rk2 ? 1e-11 : 1e-15;
    EXPECT_LT(((ekf.x() - x).array() / (1.0 + x.array().abs())).abs().maxCoeff(), tol);
    const KinematicTransition tr = kinematic_transition(kinematic_linearization(cruise_state(), manoeuvre_input(), kG).F, dt);
    EXPECT_LT((ekf.P() - tr.phi * P0 * tr.phi.transpose()).cwiseAbs().maxCoeff(), 1e-16);
  }
}

// A held input error w ~ N(0, Q) over one step moves the state by Gamma w to first order:
// the sample covariance of the nonlinear prediction's spread is Q_d within its sampling error.
TEST(KinematicEkf, DiscreteProcessNoiseMatchesMonteCarloOfHeldInputNoise) {
  const double dt = 0.01;
  KinematicNoise noise;
  Eigen::Matrix<double, 6, 1> sigma;
  sigma << 0.05, 0.05, 0.05, 2e-3, 2e-3, 2e-3;
  noise.input_cov = sigma.cwiseProduct(sigma).asDiagonal();
  noise.model_psd << 0.04, 1e-6, 1e-6, 4e-7, 4e-7;  // white on x_dot: variance q dt per step
  KinematicEkf ekf;
  ekf.reset(cruise_state(), KinematicMatrix::Zero());
  ekf.predict(manoeuvre_input(), dt, kG, KinematicIntegrator::rk4, noise);
  const KinematicMatrix Qd = ekf.P();
  const KinematicState mean = ekf.x();

  Rng rng(derive_seed(5, "qd"));
  const int n = 40000;
  KinematicMatrix C = KinematicMatrix::Zero();
  for (int k = 0; k < n; ++k) {
    KinematicInput u = manoeuvre_input();
    for (int j = 0; j < 6; ++j) u[j] += sigma[j] * rng.normal();
    KinematicEkf one;
    one.reset(cruise_state(), KinematicMatrix::Zero());
    one.predict(u, dt, kG, KinematicIntegrator::rk4, KinematicNoise{});
    KinematicState d = one.x() - mean;
    for (int j = 0; j < 5; ++j) d[j] += std::sqrt(noise.model_psd[j] * dt) * rng.normal();
    C += d * d.transpose() / n;
  }
  for (int i = 0; i < 5; ++i) {
    // the variance of a sample variance is 2 sigma^4 / n: 5 sigma of it
    EXPECT_NEAR(C(i, i), Qd(i, i), 5.0 * std::sqrt(2.0 / n) * Qd(i, i)) << i;
  }
  // the coupling of V and alpha through eqs. (5)-(6) (input Ax, Az on both)
  const double rho_mc = C(0, 1) / std::sqrt(C(0, 0) * C(1, 1)), rho = Qd(0, 1) / std::sqrt(Qd(0, 0) * Qd(1, 1));
  EXPECT_NEAR(rho_mc, rho, 5.0 / std::sqrt(n));
}

}  // namespace kinematic_ekf_test
}  // namespace fdi
