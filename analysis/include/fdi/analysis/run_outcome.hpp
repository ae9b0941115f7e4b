#pragma once
// The verdict on one run of one estimator, and the one function that turns per-sensor flag events
// into it. RunScorer feeds it the events it saw in the estimator's flags; the threshold sweep feeds
// it the events it reconstructs from the stored scores; the rules therefore live here only.
// docs/analysis.md ("Scoring rules") states each rule and the choices behind it.
#include <span>

#include "fdi/analysis/fault_truth.hpp"

namespace fdi {

struct RunOutcome {
  bool fault_free = true;
  bool detected = false;       // a faulty sensor was flagged at or after its onset
  double t_detect_s = kNaN;    // the first such flag
  double dtp = kNaN;           // (t_detect - t_onset) / t_max
  bool missed = false;         // fault run, no detection by the end of the run
  bool late = false;           // detected with DTP > 1
  bool false_alarm = false;    // a flag on a sensor while it was healthy
  double t_false_alarm_s = kNaN;
  int false_alarm_sensors = 0;     // sensors flagged while healthy
  SignalMask isolated_signals = 0; // sensors flagged at any step up to the isolation deadline
  // isolated_signals == the faulty signals it monitors, and every fault monitored (itself or
  // through a signal computed from it: signal_effects.hpp)
  bool isolation_correct = false;
  // The estimator said its model failed (ChannelEstimate::model_failure: every admitted sensor of
  // a channel beyond its threshold at once, the model wrong rather than three faults): an outcome
  // of its own, neither a detection nor a false alarm. The estimator's verdict at its own
  // threshold: a threshold sweep keeps it. Not recorded by databases written before it existed.
  bool model_failure = false;
  double t_model_failure_s = kNaN;  // its first report
  bool model_failure_recorded = true;
  // False only for a threshold sweep whose stored record lists stop before the answer: then
  // t_detect_s, dtp and t_false_alarm_s are lower bounds, and `late` is set only when the bound
  // already says so; every other field stays exact.
  bool exact = true;
};

// What happened to one monitored sensor, in the terms of the rules.
struct SensorEvents {
  int signal = -1;
  double t_false_alarm_s = kNaN;  // first flag while healthy (a faulty sensor: before its onset)
  double t_detect_s = kNaN;       // faulty sensors: first flag at or after its onset
  bool flagged_by_deadline = false;
  // Sweep only (see RunOutcome::exact): the time is known to be at or after the value given.
  bool t_false_alarm_is_lower_bound = false;
  bool t_detect_is_lower_bound = false;
};

// What the rules need to know about the run besides the events.
struct RunContext {
  SignalMask faulty_signals = 0;  // with the faults' effects (signal_effects.hpp)
  double t_onset_s = kNaN;  // the first onset of the run
  double t_max_s = 0.0;
};

// Van Eykeren & Chu section 4: DTP is the detection time over the maximal allowed detection time.
inline double detection_time_performance(double t_detect_s, double t_onset_s, double t_max_s) {
  return (t_detect_s - t_onset_s) / t_max_s;
}

// Isolation is judged on the flags raised up to t_max after the last onset; a fault-free run is
// judged on its whole length.
double isolation_deadline_s(const FaultTruth& truth);

RunOutcome combine_sensor_events(std::span<const SensorEvents> sensors, const RunContext& run);

}  // namespace fdi
