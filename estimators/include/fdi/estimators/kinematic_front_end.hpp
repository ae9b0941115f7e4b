#pragma once
// What both kinematic filters (KinematicFilter, WindKinematicFilter) do with a frame before and
// around their own EKF: the IRU inputs conditioned (lever arm, w_dot), the altitude and the design
// turbulence's Dryden scales there, the eleven measurement slots evaluated against the prior, and
// the count of refused samples.
#include "fdi/estimators/iru_input.hpp"
#include "fdi/estimators/kinematic_filter_params.hpp"
#include "fdi/estimators/kinematic_noise.hpp"
#include "fdi/estimators/kinematic_slots.hpp"
#include "fdi/models/sensors/sensor_error_budget.hpp"

namespace fdi {

class KinematicFrontEnd {
 public:
  KinematicFrontEnd() = default;
  // Throws std::invalid_argument for invalid params, a non-positive base rate or a budget without
  // the noise of a slot; `who` names the filter in the message.
  KinematicFrontEnd(const KinematicFilterParams& params, const SensorErrorBudget& budget, const char* who);

  void reset(const MeasurementFrame& first);
  // Reads the frame's IRU values and altitude; returns the time step from the previous frame (the
  // turbulence scales updated when it is positive), NaN or <= 0 when there is none.
  double advance(const MeasurementFrame& frame);
  // The slots' samples of the frame against the prior x, P of the kinematic states.
  void evaluate_slots(const MeasurementFrame& frame, const KinematicState& x, const KinematicMatrix& P,
                      const KinematicLinearization& lin);
  void count_skipped() { ++skipped_; }

  const KinematicInput& input() const { return u_; }
  const IruInputConditioner& iru() const { return iru_; }
  const KinematicNoiseModel& noise_model() const { return noise_model_; }
  const KinematicSlots& slots() const { return slots_; }
  const DrydenScales& turbulence() const { return turbulence_; }
  double t() const { return t_; }
  double altitude_m() const { return altitude_m_; }
  long skipped() const { return skipped_; }

 private:
  IruInputConditioner iru_;
  KinematicNoiseModel noise_model_;
  KinematicSlots slots_;
  KinematicInput u_ = KinematicInput::Zero();
  double t_ = 0.0;
  double altitude_m_ = 0.0;              // GPS altitude, else pressure altitude (turbulence scales)
  double turbulence_altitude_m_ = kNaN;  // where turbulence_ was evaluated
  DrydenScales turbulence_{};
  long skipped_ = 0;
};

}  // namespace fdi
