#include "fdi/estimators/airdata_aekf_inputs.hpp"

#include <cmath>

#include "fdi/estimators/frame_values.hpp"
#include "fdi/models/sensors/iru_misalignment.hpp"

namespace fdi {
AirdataInputConditioner::AirdataInputConditioner(const SensorErrorBudget& budget, const AirdataAekfParams& params)
    : g_(params.gravity_mps2),
      iru_(budget.iru_arm_body_m, params.lever_arm_correction, params.rate_derivative_samples) {}

void AirdataInputConditioner::reset(const MeasurementFrame& first) {
  iru_.reset();
  z_ = AirdataTrustedInputs{};
  a_cg_.setZero();
  seen_attitude_ = seen_velocity_ = seen_altitude_ = false;
  t_ = first.t;
  int refused = 0;
  read(first, 0.0, &refused);
}

int AirdataInputConditioner::update(const MeasurementFrame& frame) {
  const double dt = frame.t - t_;
  t_ = frame.t;
  int refused = 0;
  read(frame, std::isfinite(dt) && dt > 0.0 ? dt : 0.0, &refused);
  return refused;
}

void AirdataInputConditioner::read(const MeasurementFrame& frame, double dt, int* refused) {
  // Carry the ground velocity and altitude over the step with the previous step's attitude and
  // specific force (the IRU sample that held over it).
  if (dt > 0.0 && iru_.has_input()) {
    const Vec3 v_dot = z_.c_bn.transpose() * a_cg_ + Vec3(0.0, 0.0, g_);
    const double vd_old = z_.v_ground_ned.z();
    z_.v_ground_ned += v_dot * dt;
    z_.z_g_m -= 0.5 * (vd_old + z_.v_ground_ned.z()) * dt;
  }

  const bool fresh_f = frame.fresh(Channel::fx) && frame.fresh(Channel::fy) && frame.fresh(Channel::fz);
  *refused += iru_.update(frame);
  force_fresh_ = fresh_f && usable(frame, Channel::fx) && usable(frame, Channel::fy) && usable(frame, Channel::fz);
  z_.omega_body = iru_.omega();
  z_.configuration = frame.configuration;

  if (usable(frame, Channel::phi) && usable(frame, Channel::theta) && usable(frame, Channel::psi)) {
    z_.c_bn = dcm_ned_to_body({frame(Channel::phi), frame(Channel::theta), frame(Channel::psi)});
    seen_attitude_ = true;
  } else {
    for (Channel c : {Channel::phi, Channel::theta, Channel::psi})
      if (frame.fresh(c) && !usable(frame, c)) ++*refused;
  }

  // A fresh GPS fix replaces the carried value.
  bool fix = true;
  for (Channel c : {Channel::gps_vn, Channel::gps_ve, Channel::gps_vd}) {
    if (!frame.fresh(c)) fix = false;
    else if (!usable(frame, c)) {
      fix = false;
      ++*refused;
    }
  }
  if (fix || (!seen_velocity_ && usable(frame, Channel::gps_vn) && usable(frame, Channel::gps_ve) &&
              usable(frame, Channel::gps_vd))) {
    z_.v_ground_ned = Vec3(frame(Channel::gps_vn), frame(Channel::gps_ve), frame(Channel::gps_vd));
    seen_velocity_ = true;
  }
  if (usable(frame, Channel::gps_h) && (frame.fresh(Channel::gps_h) || !seen_altitude_)) {
    z_.z_g_m = frame(Channel::gps_h);
    seen_altitude_ = true;
  } else if (frame.fresh(Channel::gps_h) && !usable(frame, Channel::gps_h)) {
    ++*refused;
  }

  a_cg_ = iru_.input().head<3>();
  z_.n_x = a_cg_.x() / g_;
  n_z_ = -a_cg_.z() / g_;
}

}  // namespace fdi
