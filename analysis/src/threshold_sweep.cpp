#include "fdi/analysis/threshold_sweep.hpp"

#include <algorithm>

namespace fdi {
namespace {

struct EventTime {
  double t = kNaN;
  bool lower_bound = false;
};

// The first record with score > threshold, given that the running maximum exceeds it. Record
// scores increase strictly, so a binary search finds it; a list that stops before it bounds the
// time from below.
EventTime first_record_above(const std::vector<RecordPoint>& records, double complete_until_s,
                             double threshold) {
  const auto it = std::upper_bound(records.begin(), records.end(), threshold,
                                   [](double T, const RecordPoint& p) { return T < p.score; });
  if (it != records.end()) return {it->t, false};
  return {complete_until_s, true};
}

SensorEvents sensor_events_at(const SensorScoreTrace& tr, bool faulty, double threshold) {
  SensorEvents ev;
  ev.signal = tr.signal;
  const bool flagged_while_healthy = tr.max_healthy_score > threshold;
  if (flagged_while_healthy) {
    const EventTime fa =
        first_record_above(tr.healthy_records, tr.healthy_records_complete_until_s, threshold);
    ev.t_false_alarm_s = fa.t;
    ev.t_false_alarm_is_lower_bound = fa.lower_bound;
  }
  if (faulty) {
    if (flagged_while_healthy) {
      ev.t_detect_s = tr.t_first_after_onset_s;  // the latched flag is up when the fault begins
    } else if (tr.max_score_after_onset > threshold) {
      const EventTime d =
          first_record_above(tr.fault_records, tr.fault_records_complete_until_s, threshold);
      ev.t_detect_s = d.t;
      ev.t_detect_is_lower_bound = d.lower_bound;
    }
  }
  ev.flagged_by_deadline =
      tr.max_healthy_score_to_deadline > threshold || tr.max_score_after_onset_to_deadline > threshold;
  return ev;
}

}  // namespace

RunOutcome outcome_at_threshold(const RunScore& score, double threshold) {
  std::vector<SensorEvents> events;
  events.reserve(score.sensors.size());
  for (const SensorScoreTrace& tr : score.sensors) {
    const bool faulty = (score.faulty_signals & signal_bit(tr.signal)) != 0;
    events.push_back(sensor_events_at(tr, faulty, threshold));
  }
  RunOutcome o = combine_sensor_events(events, {score.faulty_signals, score.t_onset_s, score.t_max_s});
  // The model failure is the estimator's own verdict at its own threshold (run_outcome.hpp).
  o.model_failure = score.outcome.model_failure;
  o.t_model_failure_s = score.outcome.t_model_failure_s;
  o.model_failure_recorded = score.outcome.model_failure_recorded;
  return o;
}

std::vector<RunOutcome> threshold_sweep(std::span<const RunScore> scores, double threshold) {
  std::vector<RunOutcome> out;
  out.reserve(scores.size());
  for (const RunScore& s : scores) out.push_back(outcome_at_threshold(s, threshold));
  return out;
}

}  // namespace fdi
