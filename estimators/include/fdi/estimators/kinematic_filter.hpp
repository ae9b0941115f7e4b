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
#include "fdi/estimators/kinematic_ekf.hpp"
#include "fdi/estimators/kinematic_filter_params.hpp"
#include "fdi/estimators/kinematic_front_end.hpp"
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
  const KinematicSlot& slot(int i) const { return front_.slots().slot(i); }
  const SlotInnovation& innovation(int i) const { return front_.slots().innovation(i); }
  static SlotRange slots_of_state(int state) { return KinematicSlots::slots_of_state(state); }

  const KinematicEkf& ekf() const { return ekf_; }
  const KinematicInput& input() const { return front_.input(); }
  const IruInputConditioner& iru() const { return front_.iru(); }
  const KinematicNoise& noise() const { return noise_; }
  const KinematicNoiseModel& noise_model() const { return front_.noise_model(); }
  double t() const { return front_.t(); }
  double altitude_m() const { return front_.altitude_m(); }
  long skipped_measurements() const { return front_.skipped(); }
  const KinematicFilterParams& params() const { return params_; }

  // ChannelEstimate for vtas, alpha, beta, phi, theta from the posterior; `virtual_sensor[s]`
  // marks a state that no sensor feeds any more.
  void write_estimates(EstimatorOutput& out, const std::array<bool, kKinematicStates>& virtual_sensor) const;
  // signal, innovation and innovation_variance (eq. 19) of a slot's SensorStatus.
  void write_status(int slot, SensorStatus& status) const { front_.slots().write_status(slot, status); }
  // An output at the last reset: every slot's status with its threshold, the initial estimates.
  void start_output(EstimatorOutput& out, double threshold) const;

 private:
  KinematicFilterParams params_{};
  KinematicFrontEnd front_;
  KinematicNoise noise_{};
  KinematicEkf ekf_;
  KinematicState x_prior_ = KinematicState::Zero();  // x(k|k-1) of this step
};

}  // namespace fdi
