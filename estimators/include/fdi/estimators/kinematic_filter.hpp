#pragma once
// What kinematic_aekf and ekf_chi2 share: the EKF of Van Eykeren & Chu eqs. (10)-(19) on the kinematic
// relations, fed from a MeasurementFrame. Per step it conditions the IRU inputs (lever arm,
// causal w_dot), predicts (eqs. 10-15, Q from the budget plus the model-error term), and
// evaluates every measurement slot's fresh sample against the prior (innovation, R and
// H P- H^T of eq. 19). The two filters differ only in how they weight and fuse those samples,
// which they do through update().
#include <array>
#include <cstdint>

#include "fdi/estimators/estimator.hpp"
#include "fdi/estimators/iru_input.hpp"
#include "fdi/estimators/kinematic_ekf.hpp"
#include "fdi/estimators/kinematic_filter_params.hpp"
#include "fdi/estimators/kinematic_noise.hpp"
#include "fdi/estimators/kinematic_slots.hpp"
#include "fdi/estimators/sensor_monitor.hpp"
#include "fdi/models/sensors/sensor_error_budget.hpp"

namespace fdi {

class KinematicFilter {
 public:
  KinematicFilter() = default;
  // Throws std::invalid_argument for invalid params or a budget without the noise of a slot.
  KinematicFilter(const KinematicFilterParams& params, const SensorErrorBudget& budget);

  // The state from the first frame (mean of the valid values of each channel), P = P0.
  void reset(const MeasurementFrame& first);
  // Predicts from the previous frame's time to frame.t with the inputs of `frame` and evaluates
  // every slot against the prior. Counts refused samples (fresh but invalid or non-finite).
  void predict(const MeasurementFrame& frame);

  // Van Eykeren & Chu eqs. (16)-(18), Joseph form, for a scalar measurement of row H, innovation nu and
  // variance r. Returns false (and changes nothing) for a non-finite nu or r <= 0.
  bool update(const KinematicRow& H, double innovation, double r);
  // A slot's innovation against the CURRENT estimate, its h linearised at the prior:
  // nu - H (x - x(k|k-1)). Sequential updates with it equal the batch update of eqs. (16)-(17),
  // every measurement taken at h(x(k|k-1)).
  double current_innovation(int slot) const;
  // update() with a present slot's sample, variance r.
  bool update_slot(int slot, double r);
  const KinematicSlot& slot(int i) const { return slots_.slot(i); }
  const SlotInnovation& innovation(int i) const { return slots_.innovation(i); }
  static SlotRange slots_of_state(int state) { return KinematicSlots::slots_of_state(state); }

  const KinematicEkf& ekf() const { return ekf_; }
  const KinematicInput& input() const { return u_; }
  const IruInputConditioner& iru() const { return iru_; }
  const KinematicNoise& noise() const { return noise_; }
  const KinematicNoiseModel& noise_model() const { return noise_model_; }
  double t() const { return t_; }
  double altitude_m() const { return altitude_m_; }
  long skipped_measurements() const { return skipped_; }
  const KinematicFilterParams& params() const { return params_; }

  // ChannelEstimate for vtas, alpha, beta, phi, theta from the posterior; `virtual_sensor[s]`
  // marks a state that no sensor feeds any more.
  void write_estimates(EstimatorOutput& out, const std::array<bool, kKinematicStates>& virtual_sensor) const;
  // signal, innovation and innovation_variance (eq. 19) of a slot's SensorStatus.
  void write_status(int slot, SensorStatus& status) const { slots_.write_status(slot, status); }
  // An output at the last reset: every slot's status with its threshold, the initial estimates.
  void start_output(EstimatorOutput& out, double threshold) const;

 private:
  KinematicFilterParams params_{};
  KinematicSlots slots_;
  IruInputConditioner iru_;
  KinematicNoiseModel noise_model_;
  KinematicNoise noise_{};
  KinematicEkf ekf_;
  KinematicInput u_ = KinematicInput::Zero();
  KinematicState x_prior_ = KinematicState::Zero();  // x(k|k-1) of this step
  double t_ = 0.0;
  double altitude_m_ = 0.0;              // GPS altitude, else pressure altitude (turbulence scales)
  double turbulence_altitude_m_ = kNaN;  // where turbulence_ was evaluated
  DrydenScales turbulence_{};
  long skipped_ = 0;
};

}  // namespace fdi
