#include "fdi/analysis/tuning.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "fdi/analysis/threshold_sweep.hpp"

namespace fdi {
namespace {

using Group = std::vector<const TuningRun*>;

// The report's order (fdibench report): fault cases by name, the fault-free sets last.
bool table_order(const TuningRun* a, const TuningRun* b) {
  const bool fa = is_fault_free_case(a->fault_case), fb = is_fault_free_case(b->fault_case);
  if (fa != fb) return fb;
  return a->fault_case < b->fault_case;
}

std::vector<Group> groups_by_variant(std::span<const TuningRun> runs) {
  std::vector<std::string_view> names;
  std::vector<Group> groups;
  for (const TuningRun& r : runs) {
    const auto it = std::find(names.begin(), names.end(), r.variant);
    if (it == names.end()) {
      names.push_back(r.variant);
      groups.push_back({&r});
    } else {
      groups[static_cast<std::size_t>(it - names.begin())].push_back(&r);
    }
  }
  for (Group& g : groups) std::stable_sort(g.begin(), g.end(), table_order);
  return groups;
}

// N of "NAME[...,window=N,...]"; NaN when the name has no such key.
double window_of(const std::string& variant) {
  const auto open = variant.find('[');
  if (open == std::string::npos) return kNaN;
  for (auto at = variant.find("window=", open); at != std::string::npos; at = variant.find("window=", at + 1)) {
    const char before = variant[at - 1];
    if (before != '[' && before != ',') continue;
    const char* first = variant.data() + at + 7;
    double n = kNaN;
    const auto [end, ec] = std::from_chars(first, variant.data() + variant.size(), n);
    if (ec == std::errc() && (*end == ',' || *end == ']')) return n;
  }
  return kNaN;
}

bool is_faulty(const RunScore& s, int signal) { return (s.faulty_signals & signal_bit(signal)) != 0; }

// The running maximum of a healthy sensor's score before `t`, from its records; its largest
// healthy score when the records stop before t (an upper bound then).
double healthy_max_before(const SensorScoreTrace& tr, double t) {
  if (tr.healthy_records_complete_until_s < t) return tr.max_healthy_score;
  double m = SensorScoreTrace::kNone;
  for (const RecordPoint& p : tr.healthy_records) {
    if (p.t >= t) break;
    m = p.score;
  }
  return m;
}

HealthyPeak healthy_peak(const Group& runs) {
  HealthyPeak peak;
  for (const TuningRun* r : runs) {
    if (r->failed) continue;
    const double onset = r->score.t_onset_s;
    for (const SensorScoreTrace& tr : r->score.sensors) {
      // Fault-free: the whole run. A fault run: before its first onset (a faulty sensor's healthy
      // part ends at its own onset, which may be later).
      const double x = std::isnan(onset) ? tr.max_healthy_score
                       : tr.onset_s == onset ? tr.max_healthy_score
                                             : healthy_max_before(tr, onset);
      if (x > peak.score) peak = {x, r->run_key, tr.signal};
    }
  }
  return peak;
}

// A fault run is detected at T only if one of its faulty sensors scores above T at some point
// (after its onset, or before it and latched).
double detection_edge(const Group& runs) {
  double edge = kNaN;
  for (const TuningRun* r : runs) {
    if (r->failed || r->score.faulty_signals == 0) continue;
    double best = SensorScoreTrace::kNone;
    for (const SensorScoreTrace& tr : r->score.sensors)
      if (is_faulty(r->score, tr.signal)) best = std::max({best, tr.max_healthy_score, tr.max_score_after_onset});
    edge = std::isnan(edge) ? best : std::min(edge, best);
  }
  return edge;
}

std::vector<RunOutcome> outcomes_at(const Group& runs, double threshold) {
  std::vector<RunOutcome> out;
  out.reserve(runs.size());
  for (const TuningRun* r : runs) out.push_back(r->failed ? RunOutcome{} : outcome_at_threshold(r->score, threshold));
  return out;
}

// Sums the per-case rows of one variant.
void pool_rows(std::span<const TableRow> rows, TuningPoint& p) {
  double dtp_sum = 0.0;
  for (const TableRow& r : rows) {
    p.runs += r.runs;
    p.inexact += r.inexact;
    if (r.fault_free) continue;
    p.fault_runs += r.runs;
    p.detected += r.detected;
    p.missed += r.missed;
    p.late += r.late;
    if (r.dtp.count > 0) {
      p.dtp_count += r.dtp.count;
      dtp_sum += r.dtp.count * r.dtp.mean;
      p.dtp_max = std::isnan(p.dtp_max) ? r.dtp.max : std::max(p.dtp_max, r.dtp.max);
    }
  }
  if (p.fault_runs > 0) p.detection_pct = 100.0 * p.detected / p.fault_runs;
  if (p.dtp_count > 0) p.dtp_mean = dtp_sum / p.dtp_count;
}

bool acceptable(const TuningPoint& p) {
  return p.fault_runs > 0 && p.detected == p.fault_runs && p.false_alarm_runs == 0 && p.dtp_count > 0;
}

// 1, 2 or 5 times 10^exponent, rounded as the literal would be.
double one_two_five(int mantissa, int exponent) {
  return exponent >= 0 ? mantissa * std::pow(10.0, exponent) : mantissa / std::pow(10.0, -exponent);
}

// outcomes[i] is the verdict on runs[i].
TuningPoint point_of(double threshold, const Group& runs, std::span<const RunOutcome> outcomes,
                     std::vector<TableRow>* rows) {
  std::vector<std::size_t> order(runs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return table_order(runs[a], runs[b]); });
  TuningPoint p;
  p.threshold = threshold;
  std::vector<RunRecord> records;
  records.reserve(runs.size());
  for (std::size_t i : order) {
    const TuningRun& r = *runs[i];
    RunRecord rec;
    rec.fault_case = r.fault_case;
    rec.estimator = r.variant;
    rec.failed = r.failed;
    if (!r.failed) {
      const RunOutcome& o = outcomes[i];
      rec.outcome = o;
      rec.flight_time_s = r.score.flight_time_s();
      // Van Eykeren & Chu's false alarms: in a fault-free run, or before the onset. A lower-bound time
      // before the onset counts: the alarm may be before it.
      if (o.false_alarm) {
        if (o.fault_free || !(o.t_false_alarm_s >= r.score.t_onset_s))
          ++p.false_alarm_runs;
        else
          ++p.flagged_healthy_after_onset;
      }
    }
    records.push_back(std::move(rec));
  }
  std::vector<TableRow> table = aggregate(records);
  pool_rows(table, p);
  if (p.runs > 0) p.false_alarm_pct = 100.0 * p.false_alarm_runs / p.runs;
  if (rows) *rows = std::move(table);
  return p;
}

}  // namespace

TuningPoint tuning_point(double threshold, std::span<const TuningRun> runs, std::span<const RunOutcome> outcomes,
                         std::vector<TableRow>* rows) {
  Group group;
  for (const TuningRun& r : runs) group.push_back(&r);
  return point_of(threshold, group, outcomes, rows);
}

std::string estimator_base_name(const std::string& variant) { return variant.substr(0, variant.find('[')); }

bool selects_estimator(const std::string& request, const std::string& name) {
  return request.empty() || name == request || estimator_base_name(name) == request;
}

EstimatorTuning tune_estimator(const std::string& estimator, std::span<const TuningRun> runs,
                               std::span<const double> thresholds) {
  EstimatorTuning out;
  out.estimator = estimator;
  const std::vector<Group> groups = groups_by_variant(runs);
  for (const Group& g : groups) {
    VariantSweep v;
    v.variant = g.front()->variant;
    v.window = window_of(v.variant);
    v.healthy_peak = healthy_peak(g);
    v.detection_edge = detection_edge(g);
    for (double t : thresholds) v.points.push_back(point_of(t, g, outcomes_at(g, t), nullptr));
    out.variants.push_back(std::move(v));
  }
  // The smallest DTP mean; between equal means, the larger margin.
  for (std::size_t i = 0; i < out.variants.size(); ++i) {
    const VariantSweep& v = out.variants[i];
    for (std::size_t j = 0; j < v.points.size(); ++j) {
      const TuningPoint& p = v.points[j];
      if (!acceptable(p)) continue;
      const double margin = p.threshold - v.healthy_peak.score;
      if (out.recommended) {
        const TuningPoint& best = out.variants[out.recommended->variant].points[out.recommended->point];
        if (p.dtp_mean > best.dtp_mean || (p.dtp_mean == best.dtp_mean && margin <= out.recommended->margin)) continue;
      }
      out.recommended = TuningChoice{i, j, margin, {}};
    }
  }
  if (out.recommended) {
    TuningChoice& c = *out.recommended;
    const double t = out.variants[c.variant].points[c.point].threshold;
    point_of(t, groups[c.variant], outcomes_at(groups[c.variant], t), &c.rows);
  }
  return out;
}

bool has_health_scores(std::span<const TuningRun> runs) {
  for (const TuningRun& r : runs) {
    if (r.failed) continue;
    for (const SensorScoreTrace& tr : r.score.sensors)
      if (tr.max_healthy_score > SensorScoreTrace::kNone || tr.max_score_after_onset > SensorScoreTrace::kNone)
        return true;
  }
  return false;
}

std::vector<double> default_thresholds(std::span<const TuningRun> runs) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (const Group& g : groups_by_variant(runs)) {
    for (double x : {healthy_peak(g).score, detection_edge(g)}) {
      if (!(std::isfinite(x) && x > 0.0)) continue;
      lo = std::min(lo, x / 2.0);
      hi = std::max(hi, 2.0 * x);
    }
  }
  // No positive score to bracket: the scores' natural unit, 1, alone.
  if (hi == 0.0) return {1.0};
  std::vector<double> grid;
  for (int e = static_cast<int>(std::floor(std::log10(lo))); grid.empty() || grid.back() < hi; ++e) {
    for (int m : {1, 2, 5}) {
      const double t = one_two_five(m, e);
      const double next = m == 5 ? one_two_five(1, e + 1) : one_two_five(m == 1 ? 2 : 5, e);
      if (next <= lo) continue;  // start at the largest value at or below lo
      if (!grid.empty() && grid.back() >= hi) break;
      grid.push_back(t);
    }
  }
  return grid;
}

}  // namespace fdi
