#include "fdi/estimators/airdata_aekf_kalman.hpp"

#include <cmath>

namespace fdi {

void AirdataKalman::reset(const AirdataState& x0, const AirdataMatrix& P0) {
  x_ = x0;
  P_ = 0.5 * (P0 + P0.transpose());
}

void AirdataKalman::predict(const AirdataStepNoise& n) {
  x_ = x_.cwiseProduct(n.phi_mean);
  P_ = P_.cwiseProduct(n.phi_cov * n.phi_cov.transpose());
  P_.diagonal() += n.q;
}

bool AirdataKalman::update(const AirdataRow& H, double innovation, double r, const AirdataState& mask) {
  if (!std::isfinite(innovation) || !std::isfinite(r) || !(r > 0.0)) return false;
  const AirdataState u = P_ * H.transpose();
  const double s = H.dot(u) + r;
  const AirdataState K = mask.cwiseProduct(u) / s;
  x_ += K * innovation;
  const AirdataMatrix Ku = K * u.transpose();
  P_ += s * K * K.transpose() - Ku - Ku.transpose();
  // Rounding alone can leave the two triangles a few ulps apart.
  P_ = 0.5 * (P_ + P_.transpose()).eval();
  return true;
}

}  // namespace fdi
