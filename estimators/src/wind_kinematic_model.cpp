#include "fdi/estimators/wind_kinematic_model.hpp"

#include <cmath>

#include "fdi/estimators/kinematic_measurement.hpp"

namespace fdi {

EulerRotation euler_rotation(double phi, double theta, double psi) {
  const double cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta), st = std::sin(theta);
  const double cp = std::cos(psi), sp = std::sin(psi);
  EulerRotation r;
  // C_nb = Rz(psi) Ry(theta) Rx(phi), the body axes in NED (3-2-1 sequence).
  r.C << ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp,  //
      ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp,     //
      -st, sf * ct, cf * ct;
  r.dphi << 0.0, cf * st * cp + sf * sp, -sf * st * cp + cf * sp,  //
      0.0, cf * st * sp - sf * cp, -sf * st * sp - cf * cp,        //
      0.0, cf * ct, -sf * ct;
  r.dtheta << -st * cp, sf * ct * cp, cf * ct * cp,  //
      -st * sp, sf * ct * sp, cf * ct * sp,          //
      -ct, -sf * st, -cf * st;
  r.dpsi << -ct * sp, -sf * st * sp - cf * cp, -cf * st * sp + sf * cp,  //
      ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp,           //
      0.0, 0.0, 0.0;
  return r;
}

WindState wind_kinematic_derivative(const WindState& x, const KinematicInput& u, double g, double tau_bias_s) {
  WindState d = WindState::Zero();
  d.head<kKinematicStates>() = kinematic_derivative(kinematic_part(x), u, g);
  const double phi = x[kin::kPhi], theta = x[kin::kTheta];
  d[wind::kPsi] = (u[kin::kQ] * std::sin(phi) + u[kin::kR] * std::cos(phi)) / std::cos(theta);
  d[wind::kLiftBias] = -x[wind::kLiftBias] / tau_bias_s;
  return d;
}

WindLinearization wind_kinematic_linearization(const WindState& x, const KinematicInput& u, double g,
                                               double tau_bias_s) {
  WindLinearization L;
  L.kinematic = kinematic_linearization(kinematic_part(x), u, g);
  L.F.topLeftCorner<kKinematicStates, kKinematicStates>() = L.kinematic.F;
  L.G.topRows<kKinematicStates>() = L.kinematic.G;
  L.xdot.head<kKinematicStates>() = L.kinematic.xdot;
  const double phi = x[kin::kPhi], theta = x[kin::kTheta];
  const double cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta), st = std::sin(theta);
  const double q = u[kin::kQ], r = u[kin::kR];
  L.xdot[wind::kPsi] = (q * sf + r * cf) / ct;
  L.F(wind::kPsi, kin::kPhi) = (q * cf - r * sf) / ct;
  L.F(wind::kPsi, kin::kTheta) = (q * sf + r * cf) * st / (ct * ct);
  L.G(wind::kPsi, kin::kQ) = sf / ct;
  L.G(wind::kPsi, kin::kR) = cf / ct;
  L.xdot[wind::kLiftBias] = -x[wind::kLiftBias] / tau_bias_s;
  L.F(wind::kLiftBias, wind::kLiftBias) = -1.0 / tau_bias_s;
  return L;
}

WindNoiseGeometry wind_noise_geometry(const WindState& x) {
  const AirPath air(kinematic_part(x));
  const Mat3 C = euler_rotation(x[kin::kPhi], x[kin::kTheta], x[wind::kPsi]).C;
  // v_air_body = C_bn (v_ground - w): dw moves it by -C_bn dw, and (V, alpha, beta) by J^-1 of that.
  return {-air.J.inverse() * C.transpose(), C * air.v_air_body + x.segment<3>(wind::kWn)};
}

WindNoiseMatrix wind_noise_input(const WindState& x) {
  WindNoiseMatrix B = WindNoiseMatrix::Zero();
  B.topRows<3>() = wind_noise_geometry(x).air_block;
  B.block<3, 3>(wind::kWn, 0) = Mat3::Identity();
  return B;
}

GroundVelocityPrediction predict_ground_velocity(const WindState& x) {
  const AirPath air(kinematic_part(x));
  const EulerRotation R = euler_rotation(x[kin::kPhi], x[kin::kTheta], x[wind::kPsi]);
  GroundVelocityPrediction out;
  out.v_ned = R.C * air.v_air_body + x.segment<3>(wind::kWn);
  out.H.leftCols<3>() = R.C * air.J;
  out.H.col(kin::kPhi) = R.dphi * air.v_air_body;
  out.H.col(kin::kTheta) = R.dtheta * air.v_air_body;
  out.H.col(wind::kPsi) = R.dpsi * air.v_air_body;
  out.H.block<3, 3>(0, wind::kWn) = Mat3::Identity();
  return out;
}

}  // namespace fdi
