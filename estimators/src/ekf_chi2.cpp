#include "fdi/estimators/ekf_chi2.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "fdi/estimators/chi_square.hpp"

namespace fdi {

bool EkfChi2Params::is_valid(std::string* why) const {
  auto fail = [&](std::string msg) {
    if (why) *why = std::move(msg);
    return false;
  };
  if (window_samples < 1) return fail(fmt::format("window_samples must be at least 1, got {}", window_samples));
  if (!(false_alarm_probability > 0.0 && false_alarm_probability < 0.5)) {
    return fail(fmt::format("false_alarm_probability must be in (0, 0.5), got {}", false_alarm_probability));
  }
  if (confirm_samples < 1) return fail(fmt::format("confirm_samples must be at least 1, got {}", confirm_samples));
  if (recovery_hold_samples < 1) {
    return fail(fmt::format("recovery_hold_samples must be at least 1, got {}", recovery_hold_samples));
  }
  return filter.is_valid(why);
}

MonitorParams EkfChi2Params::monitor_params() const {
  const double n = window_samples;
  MonitorParams m;
  // N * (windowed mean NIS) is chi-square with N degrees of freedom for a healthy sensor of a
  // consistent filter (white innovations).
  m.threshold = chi_square_quantile(1.0 - false_alarm_probability, n) / n;
  m.confirm_samples = confirm_samples;
  m.readmit = readmit;
  m.recovery_threshold = chi_square_quantile(0.5, n) / n;
  m.recovery_hold_samples = recovery_hold_samples;
  return m;
}

namespace {
const EkfChi2Params& checked(const EkfChi2Params& p) {
  std::string why;
  if (!p.is_valid(&why)) throw std::invalid_argument("ekf_chi2: " + why);
  return p;
}
}  // namespace

EkfChi2::EkfChi2(const EkfChi2Params& params, const SensorErrorBudget& budget)
    : params_(checked(params)), monitor_params_(params_.monitor_params()), filter_(params.filter, budget) {
  for (auto& w : window_) w = MovingMean(params_.window_samples);
  for (auto& m : monitor_) m = SensorMonitor(monitor_params_);
}

void EkfChi2::reset(const MeasurementFrame& first) {
  filter_.reset(first);
  for (auto& w : window_) w.clear();
  for (auto& m : monitor_) m.reset();
  filter_.start_output(out_, monitor_params_.threshold);
}

const EstimatorOutput& EkfChi2::step(const MeasurementFrame& frame) {
  filter_.predict(frame);
  out_.t = frame.t;
  for (int i = 0; i < kKinematicSlots; ++i) {
    const SlotInnovation& in = filter_.innovation(i);
    SensorStatus& st = out_.sensors[i];
    filter_.write_status(i, st);
    st.used = false;
    // As the AEKF: the score the monitor judged at this step, else NaN.
    st.score = kNaN;
    if (in.present) {
      window_[i].push(in.innovation * in.innovation / st.innovation_variance);  // NIS, eq. (19)
      if (window_[i].full()) {
        st.score = window_[i].mean();
        monitor_[i].update(frame.t, st.score);
      }
    }
    st.fault = monitor_[i].faulty();
    st.t_first_fault = monitor_[i].t_first_fault();
  }
  // Fig. 3: every sensor a separate measurement with its fixed R.
  for (int i = 0; i < kKinematicSlots; ++i) {
    const SlotInnovation& in = filter_.innovation(i);
    if (!in.present || (params_.exclude_flagged && monitor_[i].faulty())) continue;
    out_.sensors[i].used = filter_.update_slot(i, in.r);
  }
  filter_.write_estimates(out_, virtual_states(monitor_, params_.exclude_flagged, filter_, frame));
  return out_;
}

}  // namespace fdi
