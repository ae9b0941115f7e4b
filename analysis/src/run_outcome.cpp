#include "fdi/analysis/run_outcome.hpp"

#include <cmath>
#include <limits>

#include "fdi/analysis/signal_effects.hpp"

namespace fdi {
namespace {

// The earliest of several event times, some of which may be lower bounds: the minimum is exact
// when an exact time is at or below every lower bound.
struct Earliest {
  double t = kNaN;
  bool lower_bound = false;
  void offer(double candidate, bool candidate_is_lower_bound) {
    if (std::isnan(candidate)) return;
    if (std::isnan(t) || candidate < t) {
      t = candidate;
      lower_bound = candidate_is_lower_bound;
    } else if (candidate == t) {
      lower_bound = lower_bound && candidate_is_lower_bound;
    }
  }
};

// Isolation needs every fault in sight: each fault at the origin monitored itself or through a
// signal computed from it (a ps_1 fault through vtas_1). Without computed signals in play this is
// "every faulty signal is monitored", the rule before effects were scored.
bool every_fault_monitored(SignalMask faulty, SignalMask monitored) {
  const SignalMask origins = fault_origins(faulty);
  for (int s = 0; s < kSignalCount; ++s) {
    if ((origins & signal_bit(s)) && (with_effects(signal_bit(s)) & monitored) == 0) return false;
  }
  return true;
}

}  // namespace

double isolation_deadline_s(const FaultTruth& truth) {
  if (truth.fault_free()) return std::numeric_limits<double>::infinity();
  return truth.last_onset_s() + truth.max_detection_time_s;
}

RunOutcome combine_sensor_events(std::span<const SensorEvents> sensors, const RunContext& run) {
  RunOutcome o;
  o.fault_free = run.faulty_signals == 0;
  Earliest detect, false_alarm;
  SignalMask monitored = 0;
  for (const SensorEvents& s : sensors) {
    const SignalMask bit = signal_bit(s.signal);
    monitored |= bit;
    if (!std::isnan(s.t_false_alarm_s)) {
      ++o.false_alarm_sensors;
      false_alarm.offer(s.t_false_alarm_s, s.t_false_alarm_is_lower_bound);
    }
    if (run.faulty_signals & bit) detect.offer(s.t_detect_s, s.t_detect_is_lower_bound);
    if (s.flagged_by_deadline) o.isolated_signals |= bit;
  }
  o.detected = !std::isnan(detect.t);
  if (o.detected) {
    o.t_detect_s = detect.t;
    o.dtp = detection_time_performance(detect.t, run.t_onset_s, run.t_max_s);
  }
  o.missed = !o.fault_free && !o.detected;
  o.late = o.detected && o.dtp > 1.0;  // a lower-bound DTP above 1 is late for certain
  o.false_alarm = o.false_alarm_sensors > 0;
  o.t_false_alarm_s = false_alarm.t;
  o.isolation_correct = o.isolated_signals == (run.faulty_signals & monitored) &&
                        every_fault_monitored(run.faulty_signals, monitored);
  o.exact = !detect.lower_bound && !false_alarm.lower_bound;
  return o;
}

}  // namespace fdi
