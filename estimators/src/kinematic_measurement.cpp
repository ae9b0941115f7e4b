#include "fdi/estimators/kinematic_measurement.hpp"

#include <cmath>

#include "fdi/models/constants.hpp"

namespace fdi {
AirPath::AirPath(const KinematicState& x) {
  using namespace kin;
  const double V = x[kV], ca = std::cos(x[kAlpha]), sa = std::sin(x[kAlpha]);
  const double cb = std::cos(x[kBeta]), sb = std::sin(x[kBeta]);
  const Vec3 dir(ca * cb, sb, sa * cb);
  v_air_body = V * dir;
  J.col(0) = dir;
  J.col(1) = Vec3(-V * sa * cb, 0.0, V * ca * cb);
  J.col(2) = Vec3(-V * ca * sb, V * cb, -V * sa * sb);
}

MeasurementPrediction predict_measurement(const MeasurementModel& m, const KinematicState& x,
                                          const KinematicInput& u, const KinematicState& xdot,
                                          const KinematicMatrix& F, const AirPath& air) {
  MeasurementPrediction out;
  if (m.kind == MeasurementKind::state) {
    out.z_hat = x[m.state];
    out.H[m.state] = 1.0;
  } else {
    // The vane's local air velocity v' = v_air + w x r (its Jacobian is the air path's: the
    // rates are inputs).
    const Vec3 w(u[kin::kP], u[kin::kQ], u[kin::kR]);
    const Vec3 v = air.v_air_body + w.cross(m.vane_arm_body_m);
    const double ul = v.x(), vl = v.y(), wl = v.z();
    const double uw2 = ul * ul + wl * wl;
    Eigen::RowVector3d grad;
    if (m.kind == MeasurementKind::alpha_vane) {
      out.z_hat = std::atan2(wl, ul);
      grad = (ul * air.J.row(2) - wl * air.J.row(0)) / uw2;  // d atan2(w, u)
    } else {
      const double n2 = uw2 + vl * vl;
      out.z_hat = std::asin(vl / std::sqrt(n2));
      // d asin(v / n) = (n^2 dv - v (v' . dv')) / (n^2 sqrt(u^2 + w^2))
      grad = (n2 * air.J.row(1) - vl * (v.transpose() * air.J)) / (n2 * std::sqrt(uw2));
    }
    out.H.head<3>() = grad;
  }
  if (m.tau_s > 0.0) {
    out.z_hat -= m.tau_s * xdot[m.state];
    out.H -= m.tau_s * F.row(m.state);
  }
  return out;
}

double wrapped_angle(double a) { return std::abs(a) > kPi ? std::remainder(a, 2.0 * kPi) : a; }

double measurement_innovation(const MeasurementModel& m, double z, double z_hat) {
  const double nu = z - z_hat;
  return m.angle ? wrapped_angle(nu) : nu;
}

}  // namespace fdi
