#include "fdi/estimators/kinematic_slots.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fdi/estimators/frame_values.hpp"
#include "fdi/estimators/measurement_noise.hpp"
#include "fdi/models/atmosphere.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {

KinematicSlots::KinematicSlots(const KinematicFilterParams& params, const SensorErrorBudget& budget)
    : budget_(budget) {
  int i = 0;
  for (int state = 0; state < kKinematicStates; ++state) {
    const Channel c = kKinematicStateChannel[state];
    for (int sensor = 0; sensor < sensor_count(c); ++sensor, ++i) {
      KinematicSlot& s = slots_[i];
      s.channel = c;
      s.sensor = sensor;
      s.model.state = state;
      s.model.angle = state != kin::kV;
      s.model.tau_s = params.lag_compensation ? budget[c].lag_s + budget[c].delay_s : 0.0;
      if (params.vane_rate_correction && c == Channel::alpha && !budget.aoa_vane_arms_body_m[sensor].isZero()) {
        s.model.kind = MeasurementKind::alpha_vane;
        s.model.vane_arm_body_m = budget.aoa_vane_arms_body_m[sensor];
      }
      if (params.vane_rate_correction && c == Channel::beta && !budget.sideslip_vane_arms_body_m[sensor].isZero()) {
        s.model.kind = MeasurementKind::beta_vane;
        s.model.vane_arm_body_m = budget.sideslip_vane_arms_body_m[sensor];
      }
    }
  }
  // R must not vanish: a slot without noise would be trusted absolutely.
  const double r_alpha = measurement_variance(budget[Channel::alpha], 0.0);
  const double r_beta = measurement_variance(budget[Channel::beta], 0.0);
  const double r_att = std::min(measurement_variance(budget[Channel::phi], 0.0, true),
                                measurement_variance(budget[Channel::theta], 0.0, true));
  const double r_vtas = vtas_variance(budget, 23842.0, 36000.0, 248.0);  // FL350, M 0.8
  if (!(r_alpha > 0.0 && r_beta > 0.0 && r_att > 0.0 && r_vtas > 0.0)) {
    throw std::invalid_argument("kinematic filter: the budget gives no noise for alpha, beta, phi/theta or the "
                                "ps/pt/tt of V_TAS");
  }
}

void KinematicSlots::reset() {
  for (auto& in : innovations_) in = SlotInnovation{};
  vtas_r_ = kNaN;
  vtas_r_t_ = kNaN;
}

double KinematicSlots::slot_variance(int slot, const MeasurementFrame& frame, const KinematicState& x) {
  const KinematicSlot& s = slots_[slot];
  if (s.channel == Channel::vtas) {
    // The flight condition changes slowly against the 1 s between evaluations: the operating
    // point of the unit's speed computation (medians: robust to one faulty probe) is only read
    // when the variance is due.
    if (!(frame.t - vtas_r_t_ < 1.0)) {
      const double ps = channel_median(frame, Channel::ps), pt = channel_median(frame, Channel::pt),
                   tt = channel_median(frame, Channel::tt);
      if (std::isfinite(ps) && std::isfinite(pt) && std::isfinite(tt) && pt > ps && ps > 0.0 && tt > 0.0) {
        vtas_r_ = vtas_variance(budget_, ps, pt, tt);
        vtas_r_t_ = frame.t;
      }
    }
    return std::isfinite(vtas_r_) ? vtas_r_ : vtas_variance(budget_, 23842.0, 36000.0, 248.0);
  }
  // The scale-factor term at the estimate, not at the (possibly faulty) measured value.
  const bool attitude = s.channel == Channel::phi || s.channel == Channel::theta;
  return measurement_variance(budget_[s.channel], x[s.state()], attitude);
}

int KinematicSlots::evaluate(const MeasurementFrame& frame, const KinematicState& x, const KinematicMatrix& P,
                             const KinematicInput& u, const KinematicLinearization& lin) {
  int refused = 0;
  const AirPath air(x);
  for (int i = 0; i < kKinematicSlots; ++i) {
    SlotInnovation& in = innovations_[i];
    in = SlotInnovation{};
    const int signal = signal_index(slots_[i].channel, slots_[i].sensor);
    if (!(frame.flags[signal] & kFresh)) continue;  // held from an earlier tick: fused then
    if (!usable(frame, signal)) {
      ++refused;
      continue;
    }
    const MeasurementPrediction pred = predict_measurement(slots_[i].model, x, u, lin.xdot, lin.F, air);
    in.present = true;
    in.z = frame.value[signal];
    in.z_hat = pred.z_hat;
    in.innovation = measurement_innovation(slots_[i].model, in.z, pred.z_hat);
    in.hph = pred.H * P * pred.H.transpose();
    in.r = slot_variance(i, frame, x);
    in.H = pred.H;
  }
  return refused;
}

void KinematicSlots::write_status(int slot, SensorStatus& s) const {
  const SlotInnovation& in = innovations_[slot];
  s.signal = signal_index(slots_[slot].channel, slots_[slot].sensor);
  s.innovation = in.present ? in.innovation : kNaN;
  s.innovation_variance = in.present ? in.hph + in.r : kNaN;  // eq. (19)
}

void KinematicSlots::start_output(EstimatorOutput& out, double t, double threshold) const {
  out = EstimatorOutput{};
  out.t = t;
  out.sensor_count = kKinematicSlots;
  for (int i = 0; i < kKinematicSlots; ++i) {
    write_status(i, out.sensors[i]);
    out.sensors[i].threshold = threshold;
  }
}

void write_kinematic_estimates(EstimatorOutput& out, const KinematicState& x, const KinematicMatrix& P,
                               const std::array<bool, kKinematicStates>& virtual_sensor, long skipped) {
  out.estimate_count = kKinematicStates;
  for (int s = 0; s < kKinematicStates; ++s) {
    ChannelEstimate& e = out.estimates[s];
    e.channel = kKinematicStateChannel[s];
    e.publish(x[s], P(s, s));
    e.virtual_sensor = virtual_sensor[s];
  }
  out.skipped_measurements = skipped;
}

KinematicState kinematic_state_from(const MeasurementFrame& first, double min_airspeed_mps) {
  KinematicState x0;
  const double fallback[kKinematicStates] = {100.0, 0.0, 0.0, 0.0, 0.0};  // no valid value at all
  for (int s = 0; s < kKinematicStates; ++s) {
    const double m = channel_mean(first, kKinematicStateChannel[s]);
    x0[s] = std::isnan(m) ? fallback[s] : m;
  }
  x0[kin::kV] = std::max(x0[kin::kV], min_airspeed_mps);
  return x0;
}

KinematicMatrix kinematic_initial_covariance(const KinematicFilterParams& p) {
  KinematicState sigma;
  sigma << p.initial_sigma_vtas_mps, p.initial_sigma_alpha_deg * kDegToRad, p.initial_sigma_beta_deg * kDegToRad,
      p.initial_sigma_phi_deg * kDegToRad, p.initial_sigma_theta_deg * kDegToRad;
  return sigma.cwiseProduct(sigma).asDiagonal();
}

double frame_altitude_m(const MeasurementFrame& frame, double previous) {
  const int h = signal_index(Channel::gps_h);
  if (usable(frame, h)) return frame.value[h];
  const double ps = channel_median(frame, Channel::ps);
  if (std::isfinite(ps) && ps > 0.0) return isa_pressure_altitude(ps);
  return previous;
}

}  // namespace fdi
