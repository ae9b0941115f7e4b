#include "fdi/analysis/aggregate.hpp"

#include <map>
#include <tuple>
#include <utility>

#include "fdi/analysis/proportion_interval.hpp"

namespace fdi {
namespace {

double percent(int count, int total) { return total > 0 ? 100.0 * count / total : kNaN; }

// One record into the counts of its row (and its DTP into the row's list).
void count(TableRow& row, std::vector<double>& dtps, const RunRecord& r) {
  if (r.failed) {
    ++row.failed;
    return;
  }
  const RunOutcome& o = r.outcome;
  ++row.runs;
  row.flight_hours += r.flight_time_s / 3600.0;
  if (o.false_alarm) ++row.false_alarms;
  if (!o.model_failure_recorded) ++row.model_failures_unrecorded;
  else if (o.model_failure) ++row.model_failures;
  row.false_alarm_sensors += o.false_alarm_sensors;
  if (!o.exact) ++row.inexact;
  if (row.fault_free) return;
  if (o.detected && !o.late) ++row.detected;
  if (o.missed) ++row.missed;
  if (o.late) ++row.late;
  if (o.isolation_correct) ++row.isolated;
  if (o.detected && o.exact) dtps.push_back(o.dtp);
}

// The rates and the DTP statistics of a row from its counts.
TableRow finish(TableRow row, std::vector<double> dtps) {
  if (row.fault_free) {
    if (row.flight_hours > 0.0) row.false_alarms_per_flight_hour = row.false_alarm_sensors / row.flight_hours;
  } else {
    row.detection_pct = percent(row.detected, row.runs);
    if (row.runs > 0) {
      const ProportionInterval ci = wilson_interval(row.detected, row.runs);
      row.detection_ci_low = 100.0 * ci.low;
      row.detection_ci_high = 100.0 * ci.high;
    }
    row.isolation_pct = percent(row.isolated, row.runs);
  }
  row.dtp = summarize(std::move(dtps));
  return row;
}

}  // namespace

bool is_fault_free_case(std::string_view fault_case) { return fault_case.starts_with("fault-free"); }

void RowAggregator::add(const RunRecord& r) {
  const std::string flight = by_flight_ ? r.flight : std::string();
  const auto [it, added] = index_.try_emplace({flight, r.fault_case, r.estimator}, counts_.size());
  if (added) {
    TableRow row;
    row.flight = flight;
    row.fault_case = r.fault_case;
    row.estimator = r.estimator;
    row.fault_free = is_fault_free_case(row.fault_case);
    counts_.push_back(std::move(row));
    dtps_.emplace_back();
  }
  count(counts_[it->second], dtps_[it->second], r);
}

std::vector<TableRow> RowAggregator::rows() const {
  std::vector<TableRow> rows;
  rows.reserve(counts_.size());
  for (std::size_t i = 0; i < counts_.size(); ++i) rows.push_back(finish(counts_[i], dtps_[i]));
  return rows;
}

bool has_flight_rows(std::span<const TableRow> rows) {
  for (const TableRow& r : rows)
    if (!r.flight.empty()) return true;
  return false;
}

std::vector<TableRow> aggregate(std::span<const RunRecord> runs, bool by_flight) {
  RowAggregator a(by_flight);
  for (const RunRecord& r : runs) a.add(r);
  return a.rows();
}

}  // namespace fdi
