#pragma once
// The eleven measurement slots of the kinematic filters (the three V_TAS, alpha and beta of the
// ADIRUs, phi and theta of the IRU) and, at each step, every slot's fresh sample against the
// filter's prior: innovation, R from the budget and [H P- H^T] of Van Eykeren & Chu eq. (19). The
// slots see only the five kinematic states; a filter with more states (wind_kinematic_filter.hpp)
// pads their rows with zeros.
#include <array>

#include "fdi/estimators/estimator.hpp"
#include "fdi/estimators/kinematic_filter_params.hpp"
#include "fdi/estimators/kinematic_measurement.hpp"
#include "fdi/estimators/sensor_monitor.hpp"
#include "fdi/models/sensors/sensor_error_budget.hpp"

namespace fdi {

// Measurement slots, in this order: vtas_1..3, alpha_1..3, beta_1..3, phi, theta.
inline constexpr int kKinematicSlots = 11;

struct KinematicSlot {
  Channel channel = Channel::alpha;
  int sensor = 0;  // 0-based
  MeasurementModel model;
  int state() const { return model.state; }
};

// A slot's sample at the current step, against the prior x(k|k-1), P(k|k-1).
struct SlotInnovation {
  bool present = false;      // fresh, valid and finite at this step
  double z = kNaN;           // measured value
  double z_hat = kNaN;       // h(x(k|k-1))
  double innovation = kNaN;  // z - z_hat
  double hph = kNaN;         // [H P(k|k-1) H^T], eq. (19) without R
  double r = kNaN;           // R of this sample from the budget (measurement_noise.hpp)
  KinematicRow H = KinematicRow::Zero();  // dh/dx at x(k|k-1)
};

// The slots of each state (first, count), for fusing a channel.
struct SlotRange {
  int first = 0;
  int count = 0;
};

// The channel of each kinematic state.
inline constexpr std::array<Channel, kKinematicStates> kKinematicStateChannel = {
    Channel::vtas, Channel::alpha, Channel::beta, Channel::phi, Channel::theta};

class KinematicSlots {
 public:
  KinematicSlots() = default;
  // Throws std::invalid_argument for a budget without the noise of a slot.
  KinematicSlots(const KinematicFilterParams& params, const SensorErrorBudget& budget);

  void reset();
  // Every slot's fresh sample of `frame` against the prior x, P (of the kinematic states), with
  // the inputs u and the kinematics' linearisation there (vane rates, lag terms). Returns the
  // number of fresh samples refused (invalid or non-finite).
  int evaluate(const MeasurementFrame& frame, const KinematicState& x, const KinematicMatrix& P,
               const KinematicInput& u, const KinematicLinearization& lin);

  const KinematicSlot& slot(int i) const { return slots_[i]; }
  const SlotInnovation& innovation(int i) const { return innovations_[i]; }
  static SlotRange slots_of_state(int state) {
    return state < 3 ? SlotRange{3 * state, 3} : SlotRange{9 + (state - 3), 1};
  }
  // Its inverse: the state a slot measures.
  static int state_of_slot(int slot) { return slot < 9 ? slot / 3 : 3 + (slot - 9); }
  // signal, innovation and innovation_variance (eq. 19) of a slot's SensorStatus.
  void write_status(int slot, SensorStatus& status) const;
  // An output at a reset: every slot's status with its threshold (no estimates yet).
  void start_output(EstimatorOutput& out, double t, double threshold) const;

 private:
  double slot_variance(int slot, const MeasurementFrame& frame, const KinematicState& x);

  SensorErrorBudget budget_{};
  std::array<KinematicSlot, kKinematicSlots> slots_{};
  std::array<SlotInnovation, kKinematicSlots> innovations_{};
  double vtas_r_ = kNaN;    // R of V_TAS at the operating point (re-evaluated at 1 Hz)
  double vtas_r_t_ = kNaN;  // when vtas_r_ was evaluated
};

// ChannelEstimate for vtas, alpha, beta, phi, theta from x and P; `virtual_sensor[s]` marks a
// state that no sensor feeds any more.
void write_kinematic_estimates(EstimatorOutput& out, const KinematicState& x, const KinematicMatrix& P,
                               const std::array<bool, kKinematicStates>& virtual_sensor, long skipped);

// The states whose every sensor is out: excluded (flagged, when flagged sensors are excluded), or
// with no valid value in `frame` (lost, or not a number on the bus). They go on from the
// kinematics alone. `filter.slot(i)` names each slot's sensor.
template <class Filter>
std::array<bool, kKinematicStates> virtual_states(const std::array<SensorMonitor, kKinematicSlots>& monitors,
                                                  bool exclude_flagged, const Filter& filter,
                                                  const MeasurementFrame& frame) {
  std::array<bool, kKinematicStates> out{};
  for (int state = 0; state < kKinematicStates; ++state) {
    const SlotRange range = KinematicSlots::slots_of_state(state);
    bool all_out = true;
    for (int i = range.first; i < range.first + range.count; ++i) {
      const KinematicSlot& s = filter.slot(i);
      const bool lost = !frame.valid(s.channel, s.sensor) || !std::isfinite(frame(s.channel, s.sensor));
      all_out = all_out && ((exclude_flagged && monitors[i].faulty()) || lost);
    }
    out[state] = all_out;
  }
  return out;
}

// The state from a frame: the mean of the valid values of each channel (fallbacks when none), V
// at least min_airspeed_mps.
KinematicState kinematic_state_from(const MeasurementFrame& first, double min_airspeed_mps);
// P0 of the kinematic states from the params' initial sigmas.
KinematicMatrix kinematic_initial_covariance(const KinematicFilterParams& params);
// The altitude the turbulence scales use: GPS altitude, else the pressure altitude of the median
// static pressure, else `previous`.
double frame_altitude_m(const MeasurementFrame& frame, double previous);

}  // namespace fdi
