#pragma once
// The wind-aware kinematic filter (docs/wind-kinematic-aekf.md): the EKF of Van Eykeren & Chu on
// x = [V_TAS, alpha, beta, phi, theta, psi, w_N, w_E, w_D, b_L] (wind_kinematic_model.hpp). Per
// step it conditions the IRU inputs, predicts (the wind a random walk whose density follows the
// design turbulence at the current altitude and the mean wind's gradients), evaluates the eleven
// monitored slots against the prior (KinematicSlots, the same as kinematic_aekf's), and prepares
// the aiding measurements that no FDI judges: the IRU heading, the GPS ground velocity and the
// lift reference (lift_reference.hpp). The FDI of eqs. (20)-(24) (ScaleFactorFdi) fuses the slots
// through the same interface as KinematicFilter's.
#include <array>
#include <string>

#include "fdi/estimators/ekf_math.hpp"
#include "fdi/estimators/estimator.hpp"
#include "fdi/estimators/kinematic_filter_params.hpp"
#include "fdi/estimators/kinematic_front_end.hpp"
#include "fdi/estimators/kinematic_slots.hpp"
#include "fdi/estimators/lift_reference.hpp"
#include "fdi/estimators/wind_kinematic_model.hpp"
#include "fdi/models/aircraft.hpp"
#include "fdi/models/sensors/sensor_error_budget.hpp"

namespace fdi {

// The wind's process: a random walk per NED axis whose density is the design turbulence's gust
// rate (the kinematic filter's model_error.turbulence, at the current altitude) plus the rate at
// which the mean wind may change along the flight path.
struct WindModelParams {
  double vertical_gradient_per_s = 0.02;     // mean-wind shear bound, (m/s)/m, times |climb rate|
  double horizontal_gradient_per_s = 1.0e-4;  // ... and (m/s)/m along the path, times V
  double initial_sigma_wind_mps = 3.0;       // P0 of the wind taken from the first frame
  double initial_sigma_psi_deg = 0.5;

  bool is_valid(std::string* why) const;
};

// An aiding measurement of the current step (not monitored): value, h at the prior, row, R.
struct AidingSample {
  bool present = false;
  double innovation = 0.0;
  double r = 0.0;
  WindRow H = WindRow::Zero();
};

class WindKinematicFilter {
 public:
  WindKinematicFilter() = default;
  // Throws std::invalid_argument for invalid params or a budget without the noise of a slot.
  WindKinematicFilter(const KinematicFilterParams& kinematic, const WindModelParams& wind,
                      const LiftReferenceParams& lift, const SensorErrorBudget& budget,
                      const AircraftParams& nominal);

  void reset(const MeasurementFrame& first);
  // Predicts to frame.t and evaluates the monitored slots and the aiding samples against the prior.
  void predict(const MeasurementFrame& frame);
  // Applies the aiding samples of this step (heading, GPS velocity, lift reference).
  void update_aiding();
  // The lift model disagrees with every vane: b_L's variance back to its prior, so that it
  // re-converges to what the vanes say.
  void reinflate_lift_bias();
  // A sensor of the state's channel was just excluded: its variance back up by P0's, so that the
  // state leaves what the excluded sensor pulled it to at the next sample of the others (as the
  // air-data AEKF's reinflate_on_exclusion).
  void reinflate_state(int state);

  // The slot interface ScaleFactorFdi uses (rows of the five kinematic states, padded here).
  const SlotInnovation& innovation(int i) const { return front_.slots().innovation(i); }
  const KinematicSlot& slot(int i) const { return front_.slots().slot(i); }
  double current_innovation(int slot) const;
  bool update(const KinematicRow& H, double innovation, double r);
  bool update_slot(int slot, double r);
  void write_status(int slot, SensorStatus& status) const { front_.slots().write_status(slot, status); }
  void write_estimates(EstimatorOutput& out, const std::array<bool, kKinematicStates>& virtual_sensor) const;
  void start_output(EstimatorOutput& out, double threshold) const;

  const WindState& x() const { return x_; }
  const WindMatrix& P() const { return P_; }
  Vec3 wind_ned() const { return x_.segment<3>(wind::kWn); }
  long skipped_measurements() const { return front_.skipped(); }
  // The aiding samples of this step: 0 heading, 1-3 GPS v_N, v_E, v_D, 4 lift reference.
  static constexpr int kAidingSamples = 5;
  const AidingSample& aiding(int i) const { return aiding_[i]; }

 private:
  bool update_full(const WindRow& H, double innovation, double r);
  void propagate(double dt);
  void evaluate_aiding(const MeasurementFrame& frame);
  // Q_c of the step: the kinematic states' rate-error densities, the wind's, b_L's.
  WindMatrix continuous_model_noise(const KinematicState& rate_error_psd) const;

  KinematicFilterParams params_{};
  WindModelParams wind_params_{};
  SensorErrorBudget budget_{};
  KinematicFrontEnd front_;
  LiftReference lift_;
  WindState x_ = WindState::Zero();
  WindMatrix P_ = WindMatrix::Identity();
  WindState x_prior_ = WindState::Zero();
  WindLinearization lin_{};
  std::array<AidingSample, kAidingSamples> aiding_{};
  double qbar_Pa_ = 0.0;  // of the last lift sample (b_L's manoeuvre term)
};

}  // namespace fdi
