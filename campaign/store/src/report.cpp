#include "fdi/store/report.hpp"

#include <algorithm>
#include <functional>
#include <optional>

#include <nlohmann/json.hpp>

#include "fdi/store/score_json.hpp"

namespace fdi {

namespace {

// Every analysis record of the store, handed over one at a time in run-key order, without the
// histories: memory stays flat however many runs the database holds. A failed run counts once
// per estimator of the campaign (the names in the order first stored).
void for_each_record(const ResultsStore& store, const std::function<void(const RunRecord&)>& visit) {
  std::optional<std::vector<std::string>> estimators;  // read at the first failed run
  store.for_each_run(
      [&](const StoredRun& r) {
        if (!r.ok) {
          if (!estimators) estimators = store.estimator_names();
          for (const std::string& name : *estimators) {
            RunRecord rec;
            rec.flight = r.flight;
            rec.fault_case = r.fault_case;
            rec.estimator = name;
            rec.failed = true;
            visit(rec);
          }
          return;
        }
        for (const auto& e : r.estimators) {
          const RunScore score = stored_score(store.path(), r, e);
          RunRecord rec;
          rec.flight = r.flight;
          rec.fault_case = r.fault_case;
          rec.estimator = e.estimator;
          rec.outcome = score.outcome;
          rec.flight_time_s = score.flight_time_s();
          visit(rec);
        }
      },
      false);
}

}  // namespace

std::vector<RunRecord> analysis_records(const ResultsStore& store) {
  std::vector<RunRecord> out;
  out.reserve(store.score_count());
  for_each_record(store, [&](const RunRecord& r) { out.push_back(r); });
  return out;
}

std::vector<TableRow> report_rows(const ResultsStore& store, bool by_flight) {
  // The records are streamed into the rows' counts, never kept (bench/README.md, peak_rss).
  RowAggregator rows(by_flight);
  for_each_record(store, [&](const RunRecord& r) { rows.add(r); });
  std::vector<TableRow> out = rows.rows();
  // Fault cases by name, the fault-free sets last; estimators in the campaign's order. Sorting
  // the rows (stable: in the order their pairs first appear) gives the rows of the records sorted.
  std::stable_sort(out.begin(), out.end(), [](const TableRow& a, const TableRow& b) {
    if (a.flight != b.flight) return a.flight < b.flight;
    const bool fa = is_fault_free_case(a.fault_case), fb = is_fault_free_case(b.fault_case);
    if (fa != fb) return fb;
    return a.fault_case < b.fault_case;
  });
  return out;
}

FailureSummary failure_summary(const ResultsStore& store) {
  FailureTally tally;
  store.for_each_run([&](const StoredRun& r) { tally.add(r.run_key, r.ok, r.error); }, false);
  return tally.summary();
}

std::vector<EstimationRecord> estimation_records(const ResultsStore& store) {
  std::vector<std::string> estimators;  // of the campaign, for the failed runs
  std::vector<EstimationRecord> out;
  std::vector<EstimationRecord> failed;
  store.for_each_run(
      [&](const StoredRun& r) {
        EstimationRecord base;
        base.flight = r.flight;
        base.fault_case = r.fault_case;
        const auto params = nlohmann::json::parse(r.parameters_json, nullptr, false);
        if (params.is_object() && params.contains("mach") && params["mach"].is_number())
          base.mach = params["mach"].get<double>();
        if (!r.ok) {
          base.failed = true;
          failed.push_back(base);
          return;
        }
        for (const auto& e : r.estimators) {
          if (std::find(estimators.begin(), estimators.end(), e.estimator) == estimators.end())
            estimators.push_back(e.estimator);
          EstimationRecord rec = base;
          rec.estimator = e.estimator;
          rec.errors = stored_score(store.path(), r, e).estimation;
          out.push_back(std::move(rec));
        }
      },
      false);
  for (const EstimationRecord& f : failed)
    for (const std::string& name : estimators) {
      EstimationRecord rec = f;
      rec.estimator = name;
      out.push_back(rec);
    }
  return out;
}

}  // namespace fdi
