#pragma once
// Per fault case x estimator statistics of scored runs: the rows of the report tables
// (docs/analysis.md, "Tables"). Input and output are plain structs: the campaign fills RunRecords
// from its results database, the table writers (table_writers.hpp) print the rows.
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "fdi/analysis/run_outcome.hpp"
#include "fdi/analysis/sample_summary.hpp"

namespace fdi {

struct RunRecord {
  std::string fault_case;
  std::string estimator;
  bool failed = false;  // the simulation or the estimator failed: `outcome` is not used
  RunOutcome outcome;
  double flight_time_s = 0.0;
  std::string flight;  // the run's flight (its name in the campaign)
};

struct TableRow {
  std::string flight;  // the rows split by flight (fdibench report --by flight); empty: every flight
  std::string fault_case;
  std::string estimator;
  bool fault_free = false;  // is_fault_free_case(fault_case)
  int runs = 0;             // scored runs; failed runs are counted apart
  int failed = 0;
  // Fault rows. Detection counts timely detections (neither missed nor late), as Van Eykeren & Chu reads
  // its 100 %: "no missed detections and no late detections". Percentages in %, NaN when
  // runs == 0 or on the fault-free row.
  int detected = 0;
  double detection_pct = kNaN;
  double detection_ci_low = kNaN;   // 95 % Wilson score interval, in %
  double detection_ci_high = kNaN;
  SampleSummary dtp;  // over every detected run, late ones included (exact outcomes only)
  int missed = 0;
  int late = 0;
  int isolated = 0;
  double isolation_pct = kNaN;
  // Every row.
  int false_alarms = 0;         // runs with at least one false alarm
  int model_failures = 0;       // runs where the estimator reported its model failed
  int model_failures_unrecorded = 0;  // runs read from a database that does not record them
  // Every run of the row recorded its model failures: the count means something.
  bool model_failures_known() const { return model_failures_unrecorded == 0; }
  int false_alarm_sensors = 0;  // sensors flagged while healthy, summed over the runs
  double flight_hours = 0.0;
  double false_alarms_per_flight_hour = kNaN;  // fault-free row: false_alarm_sensors / flight_hours
  int inexact = 0;  // sweep outcomes with lower-bound times, left out of `dtp`
};

// The fault-free set: a fault case whose name starts with "fault-free".
bool is_fault_free_case(std::string_view fault_case);

// One row per (fault case, estimator), in the order the pairs first appear in `runs`; with
// `by_flight`, one per (flight, fault case, estimator): a table averaged over flights hides a
// failure in one phase of flight.
std::vector<TableRow> aggregate(std::span<const RunRecord> runs, bool by_flight = false);

// Rows split by flight: does any row name one?
bool has_flight_rows(std::span<const TableRow> rows);

// The same rows, one record at a time: a report streamed from a results database keeps the
// counts of each row and the DTP of each detected run, not the records (memory stays flat as a
// campaign grows).
class RowAggregator {
 public:
  explicit RowAggregator(bool by_flight = false) : by_flight_(by_flight) {}
  void add(const RunRecord& r);
  std::vector<TableRow> rows() const;  // = aggregate() of the records added, in their order

 private:
  bool by_flight_ = false;
  std::map<std::tuple<std::string, std::string, std::string>, std::size_t> index_;  // (flight, case, estimator)
  std::vector<TableRow> counts_;           // the counts so far, of each row
  std::vector<std::vector<double>> dtps_;  // of each row
};

}  // namespace fdi
