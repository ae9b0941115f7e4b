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
  const Vector PHt = P * H.transpose();
  const double s = H.dot(PHt) + r;  // eq. (19) for this measurement
  const Vector K = PHt / s;         // eq. (16)
  x += K * innovation;              // eq. (17)
  // eq. (18): (I - K H) P (I - K H)^T + K r K^T, as A = P - K (H P), then A - (A H^T) K^T: three
  // rank-one updates in place, without an N x N temporary (for N = 10 the temporaries cost as much
  // as the arithmetic).
  P.noalias() -= K * PHt.transpose();
  const Vector AHt = P * H.transpose();
  P.noalias() -= AHt * K.transpose();
  const Vector rK = r * K;
  P.noalias() += rK * K.transpose();
  for (int i = 0; i < N; ++i)
    for (int j = i + 1; j < N; ++j) P(i, j) = P(j, i) = 0.5 * (P(i, j) + P(j, i));
}

}  // namespace fdi
