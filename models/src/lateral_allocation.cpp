#include "fdi/models/lateral_allocation.hpp"

namespace fdi {

namespace {
// Clamped minus commanded: what the stops take (0 within them).
Eigen::Vector2d clip(const Eigen::Vector2d& u, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  return u.cwiseMax(lo).cwiseMin(hi) - u;
}
}  // namespace

Eigen::Matrix2d lateral_cross_shares(const Eigen::Matrix2d& lateral) {
  // Columns of the inverse of `lateral`, each scaled to a unit of its own surface: a pure roll
  // demand's (aileron, rudder) is (N_r, -N_a) / det, a pure yaw demand's (-L_r, L_a) / det.
  Eigen::Matrix2d s;
  s << 1.0, -lateral(0, 1) / lateral(0, 0),
       -lateral(1, 0) / lateral(1, 1), 1.0;
  return s;
}

LateralAtStops lateral_at_stops(const Eigen::Matrix2d& lateral, const Eigen::Vector2d& command,
                                const Eigen::Vector2d& extra, const Eigen::Vector2d& lo,
                                const Eigen::Vector2d& hi) {
  const Eigen::Matrix2d shares = lateral_cross_shares(lateral);
  LateralAtStops out;
  // Only the other surface's share: the stop itself clips its own surface (the actuator).
  out.command = command + (shares - Eigen::Matrix2d::Identity()) * clip(command + extra, lo, hi);
  out.clipped = shares * clip(out.command + extra, lo, hi);
  return out;
}

}  // namespace fdi
