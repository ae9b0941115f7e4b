#include "fdi/estimators/kinematic_front_end.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fdi {

KinematicFrontEnd::KinematicFrontEnd(const KinematicFilterParams& params, const SensorErrorBudget& budget,
                                     const char* who)
    : iru_(budget.iru_arm_body_m, params.lever_arm_correction, params.rate_derivative_samples),
      noise_model_(params, budget) {
  std::string why;
  if (!params.is_valid(&why)) throw std::invalid_argument(std::string(who) + ": " + why);
  if (!(budget.base_rate_hz > 0.0))
    throw std::invalid_argument(std::string(who) + ": budget base_rate_hz must be positive");
  slots_ = KinematicSlots(params, budget);
}

void KinematicFrontEnd::reset(const MeasurementFrame& first) {
  iru_.reset();
  iru_.update(first);
  u_ = iru_.input();
  t_ = first.t;
  skipped_ = 0;
  altitude_m_ = frame_altitude_m(first, 0.0);
  turbulence_altitude_m_ = kNaN;
  slots_.reset();
}

double KinematicFrontEnd::advance(const MeasurementFrame& frame) {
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
    t_ = frame.t;
  }
  return dt;
}

void KinematicFrontEnd::evaluate_slots(const MeasurementFrame& frame, const KinematicState& x, const KinematicMatrix& P,
                                       const KinematicLinearization& lin) {
  skipped_ += slots_.evaluate(frame, x, P, u_, lin);
}

}  // namespace fdi
