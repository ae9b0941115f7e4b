#pragma once
// The measurement functions h(x) of the kinematic filters. Van Eykeren & Chu takes z = x (H = I, eq. 4);
// two physical effects of real sensors are modelled on top, each optional and zero when the
// budget says so:
//  - a vane at the arm r from the CG senses the local flow v' = v_air + w x r (local_flow.hpp):
//    alpha' = atan2(w', u'), beta' = asin(v' / |v'|), with the measured rates (pitch rate at a
//    nose vane: -q x / V, 0.6 deg at q = 0.05 rad/s, x = 20 m, V = 100 m/s);
//  - a first-order lag and a pure delay, together tau: z(t) ~ h(x(t)) - tau dh/dt, with dh/dt
//    taken as the state's own rate from the kinematics (the vane's w_dot term is left out).
#include "fdi/estimators/kinematic_model.hpp"
#include "fdi/models/linear_algebra.hpp"

namespace fdi {

enum class MeasurementKind { state, alpha_vane, beta_vane };

struct MeasurementModel {
  int state = 0;  // kin::kV ... kin::kTheta
  MeasurementKind kind = MeasurementKind::state;
  Vec3 vane_arm_body_m = Vec3::Zero();
  double tau_s = 0.0;  // lag + delay (0: none)
  bool angle = false;  // innovations wrapped to (-pi, pi]
};

struct MeasurementPrediction {
  double z_hat = 0.0;
  KinematicRow H = KinematicRow::Zero();
};

// The air-path direction (cos alpha cos beta, sin beta, sin alpha cos beta) at x and its
// derivatives, shared by every vane at one step.
struct AirPath {
  explicit AirPath(const KinematicState& x);
  Vec3 v_air_body;  // V times the direction
  Mat3 J;           // d v_air_body / d(V, alpha, beta)
};

// h(x) and H = dh/dx at x with the inputs u (the vane's rates); xdot and F are the kinematics'
// rate and Jacobian near the same point (for the lag term); `air` is AirPath(x).
MeasurementPrediction predict_measurement(const MeasurementModel& m, const KinematicState& x,
                                          const KinematicInput& u, const KinematicState& xdot,
                                          const KinematicMatrix& F, const AirPath& air);
inline MeasurementPrediction predict_measurement(const MeasurementModel& m, const KinematicState& x,
                                                 const KinematicInput& u, const KinematicState& xdot,
                                                 const KinematicMatrix& F) {
  return predict_measurement(m, x, u, xdot, F, AirPath(x));
}

// An angle difference wrapped to [-pi, pi].
double wrapped_angle(double a);
// z - z_hat, wrapped for angles.
double measurement_innovation(const MeasurementModel& m, double z, double z_hat);

}  // namespace fdi
