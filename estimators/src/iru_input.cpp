#include "fdi/estimators/iru_input.hpp"

#include <cmath>

#include "fdi/estimators/frame_values.hpp"

namespace fdi {
namespace {

constexpr std::array<Channel, 3> kForce = {Channel::fx, Channel::fy, Channel::fz};
constexpr std::array<Channel, 3> kRate = {Channel::p, Channel::q, Channel::r};

}  // namespace

void IruInputConditioner::reset() {
  diff_.reset();
  f_.setZero();
  w_.setZero();
  seen_f_ = seen_w_ = false;
}

int IruInputConditioner::update(const MeasurementFrame& frame) {
  int refused = 0;
  bool all_f = true, all_w = true, fresh_w = true;
  for (int i = 0; i < 3; ++i) {
    if (usable(frame, kForce[i])) {
      f_[i] = frame(kForce[i]);
    } else {
      all_f = false;
      if (frame.fresh(kForce[i])) ++refused;
    }
    if (usable(frame, kRate[i])) {
      w_[i] = frame(kRate[i]);
    } else {
      all_w = false;
      if (frame.fresh(kRate[i])) ++refused;
    }
    fresh_w = fresh_w && frame.fresh(kRate[i]);
  }
  seen_f_ = seen_f_ || all_f;
  seen_w_ = seen_w_ || all_w;
  // Held samples would put zero slopes, then a jump, into the differentiator.
  if (all_w && fresh_w) diff_.push(frame.t, w_);
  return refused;
}

KinematicInput IruInputConditioner::input() const {
  Vec3 a = f_;
  if (correct_) a -= omega_dot().cross(arm_) + w_.cross(w_.cross(arm_));
  KinematicInput u;
  u << a, w_;
  return u;
}

}  // namespace fdi
