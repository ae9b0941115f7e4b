#pragma once
// The FDI logic of Van Eykeren & Chu on a filter's eleven kinematic measurement slots: per slot the
// windowed innovation statistic (eq. 20, diagonal) and the scale factor S (eq. 23) judged by a
// SensorMonitor (threshold T, confirmation, re-admission), and per channel the fusion of the
// admitted sensors weighted by 1/S* (eq. 24). kinematic_aekf runs it on the paper's filter,
// wind_kinematic_aekf on the wind-aware one; both filters offer the same slot interface
// (innovation(i), current_innovation(i), update(H, nu, r), update_slot(i, r), write_status(i, st),
// write_estimates(out, virtual)).
#include <algorithm>
#include <array>
#include <cmath>

#include "fdi/estimators/estimator.hpp"
#include "fdi/estimators/kinematic_aekf_params.hpp"
#include "fdi/estimators/kinematic_slots.hpp"
#include "fdi/estimators/moving_mean.hpp"
#include "fdi/estimators/sensor_monitor.hpp"

namespace fdi {

class ScaleFactorFdi {
 public:
  ScaleFactorFdi() = default;
  explicit ScaleFactorFdi(const KinematicAekfParams& params) : params_(params) {
    for (auto& w : window_) w = MovingMean(params_.window_samples);
    for (auto& m : monitor_) m = SensorMonitor(params_.monitor);
    s_.fill(kNaN);
  }

  void reset() {
    for (auto& w : window_) w.clear();
    for (auto& m : monitor_) m.reset();
    s_.fill(kNaN);
    model_failure_.fill(false);
  }

  // After filter.predict(frame): scores every slot, then fuses each channel into the filter and
  // writes the statuses and estimates into `out`.
  template <class Filter>
  void step(Filter& filter, const MeasurementFrame& frame, EstimatorOutput& out) {
    out.t = frame.t;
    std::array<bool, kKinematicSlots> scored{};
    for (int i = 0; i < kKinematicSlots; ++i) scored[i] = update_statistic(filter.innovation(i), i);
    if (params_.model_failure_check)
      for (int state = 0; state < kKinematicStates; ++state) update_model_failure(state);
    for (int i = 0; i < kKinematicSlots; ++i) {
      filter.write_status(i, out.sensors[i]);
      judge_slot(i, scored[i], frame.t, out.sensors[i]);
    }
    for (int state = 0; state < kKinematicStates; ++state) fuse_channel(filter, state, out);
    // A state no sensor feeds any more goes on from the kinematics alone: its variance grows with Q.
    filter.write_estimates(out, virtual_states(monitor_, params_.exclude_flagged, filter, frame));
    for (int state = 0; state < kKinematicStates; ++state) out.estimates[state].model_failure = model_failure_[state];
  }

  // S of eq. (23) for a measurement slot, NaN before any sample.
  double scale_factor(int slot) const { return s_[slot]; }
  const SensorMonitor& monitor(int slot) const { return monitor_[slot]; }

 private:
  // Pushes a present sample into the slot's window and updates S; true when S is a statistic to
  // decide on (the window is full).
  bool update_statistic(const SlotInnovation& in, int i) {
    if (!in.present) return false;
    if (params_.windowed_covariance) {
      window_[i].push((in.innovation * in.innovation - in.hph) / in.r);
      s_[i] = window_[i].mean();
    } else {
      window_[i].push(in.innovation * in.innovation);  // eq. (20), diagonal
      s_[i] = (window_[i].mean() - in.hph) / in.r;     // eq. (23)
    }
    // A window that is not full yet is no statistic to decide on.
    return window_[i].full();
  }

  void update_model_failure(int state) {
    const SlotRange range = KinematicSlots::slots_of_state(state);
    int admitted = 0, above = 0, below = 0;
    for (int i = range.first; i < range.first + range.count; ++i) {
      if (monitor_[i].faulty() || !window_[i].full()) continue;
      ++admitted;
      above += s_[i] > params_.monitor.threshold;
      below += s_[i] <= params_.monitor.threshold;
    }
    bool& failure = model_failure_[state];
    if (!failure && admitted >= 2 && above == admitted) failure = true;
    else if (failure && below == admitted) failure = false;
  }

  void judge_slot(int i, bool scored, double t, SensorStatus& st) {
    st.used = false;
    // The published score is the one the monitor judged at this step, NaN at steps it judged
    // none (no new sample, window not full yet, the channel's model failed): scoring sweeps
    // thresholds on exactly these.
    st.score = kNaN;
    if (scored && !model_failure_[KinematicSlots::state_of_slot(i)]) {
      monitor_[i].update(t, s_[i]);
      st.score = s_[i];
    }
    st.fault = monitor_[i].faulty();
    st.t_first_fault = monitor_[i].t_first_fault();
  }

  template <class Filter>
  void fuse_channel(Filter& filter, int state, EstimatorOutput& out) {
    const SlotRange range = KinematicSlots::slots_of_state(state);
    const bool fused = params_.fusion == FusionMode::fused_measurement;
    double sum_w = 0.0, sum_w_over_r = 0.0, sum_w_nu = 0.0;
    KinematicRow sum_w_H = KinematicRow::Zero();
    for (int i = range.first; i < range.first + range.count; ++i) {
      const SlotInnovation& in = filter.innovation(i);
      if (!in.present || (params_.exclude_flagged && monitor_[i].faulty())) continue;
      // S* of eq. (24); a sensor without a statistic yet counts as nominal.
      const double s_star = std::isfinite(s_[i]) ? std::max(s_[i], params_.s_floor) : params_.s_floor;
      if (!fused) {
        out.sensors[i].used = filter.update_slot(i, s_star * in.r);  // (b): R_i scaled by S*_i
        continue;
      }
      // (a): alpha_c = sum(z_i / S*_i) / sum(1 / S*_i), eq. (24). The vanes sit at different arms,
      // so each z_i is taken through its own (linearised) h_i: the fused measurement is the same
      // weighted mean of the measurement equations, innovation sum(w nu_i) / sum(w), row
      // sum(w H_i) / sum(w).
      const double w = 1.0 / s_star;
      sum_w += w;
      sum_w_nu += w * filter.current_innovation(i);
      sum_w_H += w * in.H;
      sum_w_over_r += w / in.r;
      out.sensors[i].used = true;
    }
    if (fused && sum_w > 0.0) {
      // Its variance, for independent sensors of variance S*_i R_i: R / sum(1 / S*_i) for equal R,
      // 1 / sum(1 / (S*_i R_i)) in general. With equal R and H this update equals (b) exactly.
      const double r_c = 1.0 / sum_w_over_r;
      filter.update(sum_w_H / sum_w, sum_w_nu / sum_w, r_c);
    }
  }

  KinematicAekfParams params_{};
  std::array<MovingMean, kKinematicSlots> window_{};  // eq. (20) diagonal, per slot
  std::array<SensorMonitor, kKinematicSlots> monitor_{};
  std::array<double, kKinematicSlots> s_{};
  std::array<bool, kKinematicStates> model_failure_{};
};

}  // namespace fdi
