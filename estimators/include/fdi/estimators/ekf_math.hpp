#pragma once
// The EKF arithmetic the kinematic filters share, for any fixed state size N: the transition of
// Van Eykeren & Chu eq. (12) with its integral over the step (eq. 15), and the scalar measurement
// update of eqs. (16)-(18) in Joseph form. Allocation-free (fixed-size Eigen).
#include <Eigen/Core>

namespace fdi {

template <int N>
struct EkfTransition {
  Eigen::Matrix<double, N, N> phi;           // exp(F dt), eq. (12)
  Eigen::Matrix<double, N, N> phi_integral;  // int_0^dt exp(F s) ds
};

// By the Taylor series of order `order`: psi = sum_{n <= order} (F dt)^n / (n + 1)!
// (phi_integral = psi dt) and Phi = I + F dt psi, one order higher (kinematic_ekf.hpp bounds the
// truncation error at the filters' rates).
template <int N>
EkfTransition<N> ekf_transition(const Eigen::Matrix<double, N, N>& F, double dt, int order) {
  using Matrix = Eigen::Matrix<double, N, N>;
  // psi by Horner, then exp(F dt) = I + (F dt) psi, the same series.
  const Matrix A = F * dt;
  const Matrix I = Matrix::Identity();
  Matrix psi = I;
  for (int n = order; n >= 1; --n) psi = I + A * psi / static_cast<double>(n + 1);
  return {I + A * psi, psi * dt};
}

// eqs. (16)-(18) for one scalar measurement with row H, innovation nu and variance r; P in Joseph
// form, then symmetrised.
template <int N>
void ekf_scalar_update(Eigen::Matrix<double, N, 1>& x, Eigen::Matrix<double, N, N>& P,
                       const Eigen::Matrix<double, 1, N>& H, double innovation, double r) {
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;
  const Vector PHt = P * H.transpose();
  const double s = H.dot(PHt) + r;  // eq. (19) for this measurement
  const Vector K = PHt / s;         // eq. (16)
  x += K * innovation;              // eq. (17)
  // eq. (18): (I - K H) P (I - K H)^T + K r K^T, as A = P - K (H P), then A - (A H^T) K^T.
  const Matrix A = P - K * PHt.transpose();
  const Vector AHt = A * H.transpose();
  P = A - AHt * K.transpose() + r * K * K.transpose();
  P = 0.5 * (P + P.transpose());
}

}  // namespace fdi
