#include "fdi/estimators/kinematic_filter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fdi/estimators/measurement_noise.hpp"
#include "fdi/models/atmosphere.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {

KinematicFilter::KinematicFilter(const KinematicFilterParams& params, const SensorErrorBudget& budget)
    : params_(params),
      iru_(budget.iru_arm_body_m, params.lever_arm_correction, params.rate_derivative_samples),
      noise_model_(params, budget) {
  std::string why;
  if (!params.is_valid(&why)) throw std::invalid_argument("kinematic filter: " + why);
  if (!(budget.base_rate_hz > 0.0)) throw std::invalid_argument("kinematic filter: budget base_rate_hz must be positive");
  slots_ = KinematicSlots(params, budget);
}

void KinematicFilter::reset(const MeasurementFrame& first) {
  const KinematicState x0 = kinematic_state_from(first, params_.min_airspeed_mps);
  ekf_.reset(x0, kinematic_initial_covariance(params_));
  iru_.reset();
  iru_.update(first);
  u_ = iru_.input();
  t_ = first.t;
  skipped_ = 0;
  altitude_m_ = frame_altitude_m(first, 0.0);
  turbulence_altitude_m_ = kNaN;
  slots_.reset();
  x_prior_ = x0;
}

void KinematicFilter::predict(const MeasurementFrame& frame) {
  skipped_ += iru_.update(frame);
  u_ = iru_.input();
  altitude_m_ = frame_altitude_m(frame, altitude_m_);
  const double dt = frame.t - t_;
  if (std::isfinite(dt) && dt > 0.0) {
    // The turbulence scales change with altitude only: re-evaluated every 10 m.
    if (!(std::abs(altitude_m_ - turbulence_altitude_m_) < 10.0)) {
      turbulence_altitude_m_ = altitude_m_;
      turbulence_ = noise_model_.turbulence_scales(altitude_m_);
    }
    noise_ = noise_model_.evaluate(ekf_.x(), iru_.f_iru(), iru_.omega(), turbulence_);
    ekf_.predict(u_, dt, params_.gravity_mps2, params_.integrator, noise_);
    ekf_.limit_airspeed(params_.min_airspeed_mps);
    t_ = frame.t;
  }
  x_prior_ = ekf_.x();
  skipped_ += slots_.evaluate(frame, x_prior_, ekf_.P(), u_, ekf_.linearization());
}

bool KinematicFilter::update(const KinematicRow& H, double innovation, double r) {
  if (!std::isfinite(innovation) || !(r > 0.0) || !std::isfinite(r)) return false;
  ekf_.update(H, innovation, r);
  ekf_.limit_airspeed(params_.min_airspeed_mps);
  return true;
}

double KinematicFilter::current_innovation(int slot) const {
  const SlotInnovation& in = innovation(slot);
  return in.innovation - in.H.dot(ekf_.x() - x_prior_);
}

bool KinematicFilter::update_slot(int slot, double r) {
  return innovation(slot).present && update(innovation(slot).H, current_innovation(slot), r);
}

void KinematicFilter::start_output(EstimatorOutput& out, double threshold) const {
  out = EstimatorOutput{};
  out.t = t_;
  out.sensor_count = kKinematicSlots;
  for (int i = 0; i < kKinematicSlots; ++i) {
    write_status(i, out.sensors[i]);
    out.sensors[i].threshold = threshold;
  }
  write_estimates(out, {});
}

void KinematicFilter::write_estimates(EstimatorOutput& out,
                                      const std::array<bool, kKinematicStates>& virtual_sensor) const {
  out.estimate_count = kKinematicStates;
  for (int s = 0; s < kKinematicStates; ++s) {
    ChannelEstimate& e = out.estimates[s];
    e.channel = kKinematicStateChannel[s];
    e.value = ekf_.x()[s];
    e.variance = ekf_.P()(s, s);
    e.virtual_sensor = virtual_sensor[s];
  }
  out.skipped_measurements = skipped_;
}

}  // namespace fdi
