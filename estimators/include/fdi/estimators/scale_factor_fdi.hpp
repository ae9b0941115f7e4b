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
  }

  // After filter.predict(frame): scores every slot, then fuses each channel into the filter and
  // writes the statuses and estimates into `out`.
  template <class Filter>
  void step(Filter& filter, const MeasurementFrame& frame, EstimatorOutput& out) {
    out.t = frame.t;
    for (int i = 0; i < kKinematicSlots; ++i) score_slot(filter, i, frame.t, out.sensors[i]);
    for (int state = 0; state < kKinematicStates; ++state) fuse_channel(filter, state, out);
    // A state no sensor feeds any more goes on from the kinematics alone: its variance grows with Q.
    filter.write_estimates(out, virtual_states(monitor_, params_.exclude_flagged));
  }

  // S of eq. (23) for a measurement slot, NaN before any sample.
  double scale_factor(int slot) const { return s_[slot]; }
  const SensorMonitor& monitor(int slot) const { return monitor_[slot]; }
 private:
  template <class Filter>
  void score_slot(const Filter& filter, int i, double t, SensorStatus& st) {
    const SlotInnovation& in = filter.innovation(i);
    st.used = false;
    filter.write_status(i, st);
    // The published score is the one the monitor judged at this step, NaN at steps it judged
    // none (no new sample, window not full yet): scoring sweeps thresholds on exactly these.
    st.score = kNaN;
    if (in.present) {
      window_[i].push(in.innovation * in.innovation);  // eq. (20), diagonal
      s_[i] = (window_[i].mean() - in.hph) / in.r;     // eq. (23)
      // A window that is not full yet is no statistic to decide on.
      if (window_[i].full()) {
        monitor_[i].update(t, s_[i]);
        st.score = s_[i];
      }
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
};

}  // namespace fdi
