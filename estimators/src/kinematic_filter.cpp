#include "fdi/estimators/kinematic_filter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fdi/estimators/measurement_noise.hpp"
#include "fdi/models/atmosphere.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {

KinematicFilter::KinematicFilter(const KinematicFilterParams& params, const SensorErrorBudget& budget)
    : params_(params), front_(params, budget, "kinematic filter") {}

void KinematicFilter::reset(const MeasurementFrame& first) {
  const KinematicState x0 = kinematic_state_from(first, params_.min_airspeed_mps);
  ekf_.reset(x0, kinematic_initial_covariance(params_));
  front_.reset(first);
  x_prior_ = x0;
}

void KinematicFilter::predict(const MeasurementFrame& frame) {
  const double dt = front_.advance(frame);
  if (std::isfinite(dt) && dt > 0.0) {
    const IruInputConditioner& iru = front_.iru();
    noise_ = front_.noise_model().evaluate(ekf_.x(), iru.f_iru(), iru.omega(), front_.turbulence());
    ekf_.predict(front_.input(), dt, params_.gravity_mps2, params_.integrator, noise_);
    ekf_.limit_airspeed(params_.min_airspeed_mps);
  }
  x_prior_ = ekf_.x();
  front_.evaluate_slots(frame, x_prior_, ekf_.P(), ekf_.linearization());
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
  front_.slots().start_output(out, front_.t(), threshold);
  write_estimates(out, {});
}

void KinematicFilter::write_estimates(EstimatorOutput& out,
                                      const std::array<bool, kKinematicStates>& virtual_sensor) const {
  write_kinematic_estimates(out, ekf_.x(), ekf_.P(), virtual_sensor, front_.skipped());
}

}  // namespace fdi
