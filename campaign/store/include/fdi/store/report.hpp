#pragma once
// The tables of a results database (fdibench report, and the end of fdibench run): computed from
// the database only, never from memory.
#include <string>
#include <vector>

#include "fdi/analysis/aggregate.hpp"
#include "fdi/analysis/estimation_table.hpp"
#include "fdi/analysis/failure_summary.hpp"
#include "fdi/store/results_store.hpp"

namespace fdi {

// One analysis record per stored run x estimator (a failed run: one failed record per estimator
// of the campaign), in run-key order.
std::vector<RunRecord> analysis_records(const ResultsStore& store);
// The rows of fdibench report: fault cases by name, the fault-free sets last; with `by_flight`,
// one block of them per flight, flights by name.
std::vector<TableRow> report_rows(const ResultsStore& store, bool by_flight = false);
// The stored runs that failed, their reasons grouped (put before the tables).
FailureSummary failure_summary(const ResultsStore& store);

// One estimation record per stored run x estimator (a failed run: one failed record per
// estimator), with the run's flight and its dispersed initial Mach (NaN when the Mach was not
// dispersed): the input of estimation_table (fdibench report --estimation-errors).
std::vector<EstimationRecord> estimation_records(const ResultsStore& store);

}  // namespace fdi
