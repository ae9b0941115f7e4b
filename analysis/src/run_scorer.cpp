#include "fdi/analysis/run_scorer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "fdi/analysis/signal_effects.hpp"

namespace fdi {

bool RunScorerParams::is_valid(std::string* why) const {
  auto fail = [&](std::string msg) {
    if (why) *why = std::move(msg);
    return false;
  };
  if (confirm_samples < 1) {
    return fail(fmt::format("confirm_samples must be at least 1, got {}", confirm_samples));
  }
  if (max_healthy_records < 1) {
    return fail(fmt::format("max_healthy_records must be at least 1, got {}", max_healthy_records));
  }
  if (max_fault_records < 1) {
    return fail(fmt::format("max_fault_records must be at least 1, got {}", max_fault_records));
  }
  if (!(fault_record_horizon_tmax >= 1.0)) {
    // Below 1 a sweep could not even tell a timely detection from a late one.
    return fail(fmt::format("fault_record_horizon_tmax must be >= 1 (a multiple of t_max), got {}",
                            fault_record_horizon_tmax));
  }
  return true;
}

RunScorer::RunScorer(const FaultTruth& injected, const RunScorerParams& params) : params_(params) {
  std::string why;
  if (!injected.is_valid(&why)) throw std::invalid_argument("fault truth: " + why);
  if (!params.is_valid(&why)) throw std::invalid_argument("run scorer: " + why);
  // Judged against what the faults make wrong: a Ps fault also makes its ADIRU's speeds faulty
  // (signal_effects.hpp), so the stored traces carry each monitored signal's effective onset.
  const FaultTruth truth = with_effects(injected);
  context_ = {truth.faulty_signals(), truth.first_onset_s(), truth.max_detection_time_s};
  isolation_deadline_s_ = isolation_deadline_s(truth);
  slot_of_signal_.fill(-1);
  for (SensorState& st : slots_) {
    st.confirmed = ConfirmedScore(params.confirm_samples);
    st.healthy = RunningMaxRecords(params.max_healthy_records);
  }
  for (int s = 0; s < kSignalCount; ++s) {
    if (!truth.faulty(s)) continue;
    after_onset_[s] = RunningMaxRecords(
        params.max_fault_records,
        truth.onset_s[s] + params.fault_record_horizon_tmax * truth.max_detection_time_s);
  }
  onset_s_ = truth.onset_s;
}

void RunScorer::step(const EstimatorOutput& output, const ChannelValues& truth) {
  const double t = output.t;
  if (steps_ == 0) t_start_s_ = t;
  t_end_s_ = t;
  ++steps_;
  const int n_sensors = std::clamp(output.sensor_count, 0, kMaxMonitoredSensors);
  for (int i = 0; i < n_sensors; ++i) score_sensor(t, output.sensors[i]);
  const int n_estimates = std::clamp(output.estimate_count, 0, kMaxChannelEstimates);
  for (int i = 0; i < n_estimates; ++i) score_estimate(t, output.estimates[i], truth);
}

RunScorer::SensorState* RunScorer::slot_for(int signal) {
  if (signal < 0 || signal >= kSignalCount) return nullptr;
  int& slot = slot_of_signal_[signal];
  if (slot < 0) {
    if (slots_used_ == kMaxMonitoredSensors) return nullptr;
    slot = slots_used_++;
    SensorState& s = slots_[slot];
    s.signal = signal;
    s.onset_s = onset_s_[signal];
    s.faulty = !std::isnan(s.onset_s);
    s.events.signal = signal;
  }
  return &slots_[slot];
}

void RunScorer::score_sensor(double t, const SensorStatus& status) {
  SensorState* slot = slot_for(status.signal);
  if (!slot) {
    ++untracked_statuses_;
    return;
  }
  SensorState& s = *slot;
  const bool after_onset = s.faulty && t >= s.onset_s;
  const bool by_deadline = t <= isolation_deadline_s_;
  if (after_onset && std::isnan(s.t_first_after_onset_s)) s.t_first_after_onset_s = t;

  if (status.fault) {
    if (std::isnan(s.t_first_flag_s)) s.t_first_flag_s = t;
    double& first = after_onset ? s.events.t_detect_s : s.events.t_false_alarm_s;
    if (std::isnan(first)) first = t;
    if (by_deadline) s.events.flagged_by_deadline = true;
  }

  const double c = s.confirmed.push(status.score);
  if (std::isnan(c)) return;
  if (after_onset) {
    after_onset_[s.signal].push(t, c);
    if (by_deadline) s.max_after_onset_to_deadline = std::max(s.max_after_onset_to_deadline, c);
  } else {
    s.healthy.push(t, c);
    if (by_deadline) s.max_healthy_to_deadline = std::max(s.max_healthy_to_deadline, c);
  }
}

void RunScorer::ErrorAccumulator::add(double error) {
  ++samples;
  sum_squares += error * error;
  max_abs = std::max(max_abs, std::abs(error));
}

ErrorStats RunScorer::ErrorAccumulator::stats() const {
  if (samples == 0) return {};
  return {samples, std::sqrt(sum_squares / static_cast<double>(samples)), max_abs};
}

void RunScorer::score_estimate(double t, const ChannelEstimate& estimate, const ChannelValues& truth) {
  const int c = static_cast<int>(estimate.channel);
  if (c < 0 || c >= kChannelCount) return;
  if (estimate.model_failure && std::isnan(t_model_failure_s_)) t_model_failure_s_ = t;
  if (!channel_seen_[c]) {
    channel_seen_[c] = true;
    channel_order_[channels_seen_++] = c;
  }
  if (!estimate.valid) return;  // no estimate at this step
  const double error = estimate.value - truth[c];
  if (!std::isfinite(error)) return;  // no truth at this step
  error_whole_[c].add(error);
  if (t >= context_.t_onset_s) error_after_onset_[c].add(error);  // never true when fault-free
}

RunScore RunScorer::finish() const {
  RunScore r;
  r.t_start_s = t_start_s_;
  r.t_end_s = t_end_s_;
  r.steps = steps_;
  r.faulty_signals = context_.faulty_signals;
  r.t_onset_s = context_.t_onset_s;
  r.t_max_s = context_.t_max_s;
  r.isolation_deadline_s = isolation_deadline_s_;
  r.confirm_samples = params_.confirm_samples;

  std::vector<SensorEvents> events;
  events.reserve(static_cast<std::size_t>(slots_used_));
  r.sensors.reserve(static_cast<std::size_t>(slots_used_));
  for (int i = 0; i < slots_used_; ++i) {
    const SensorState& s = slots_[i];
    const RunningMaxRecords& after = after_onset_[s.signal];
    events.push_back(s.events);
    SensorScoreTrace tr;
    tr.signal = s.signal;
    tr.onset_s = s.onset_s;
    tr.max_healthy_score = s.healthy.max();
    tr.max_healthy_score_to_deadline = s.max_healthy_to_deadline;
    tr.healthy_records.assign(s.healthy.points().begin(), s.healthy.points().end());
    tr.healthy_records_complete_until_s = s.healthy.complete_until_s();
    tr.t_first_after_onset_s = s.t_first_after_onset_s;
    tr.max_score_after_onset = after.max();
    tr.max_score_after_onset_to_deadline = s.max_after_onset_to_deadline;
    tr.fault_records.assign(after.points().begin(), after.points().end());
    tr.fault_records_complete_until_s = after.complete_until_s();
    tr.t_first_flag_s = s.t_first_flag_s;
    r.sensors.push_back(std::move(tr));
  }
  r.untracked_statuses = untracked_statuses_;
  r.outcome = combine_sensor_events(events, context_);
  r.outcome.model_failure = !std::isnan(t_model_failure_s_);
  r.outcome.t_model_failure_s = t_model_failure_s_;

  r.estimation.reserve(static_cast<std::size_t>(channels_seen_));
  for (int i = 0; i < channels_seen_; ++i) {
    const int c = channel_order_[i];
    r.estimation.push_back(
        {static_cast<Channel>(c), error_whole_[c].stats(), error_after_onset_[c].stats()});
  }
  return r;
}

}  // namespace fdi
