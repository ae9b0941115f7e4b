#include "fdi/campaign/report.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "fdi/campaign/score_json.hpp"

namespace fdi {

std::vector<RunRecord> analysis_records(const ResultsStore& store) {
  // One run at a time, without its history: memory follows the records, not the database.
  std::vector<std::string> estimators;  // in the order first stored
  std::vector<RunRecord> out;
  out.reserve(store.score_count());  // no doubling: the records are most of the report's memory
  std::vector<std::size_t> failed;   // a placeholder per failed run, expanded at the end
  store.for_each_run(
      [&](const StoredRun& r) {
        if (!r.ok) {
          RunRecord rec;
          rec.fault_case = r.fault_case;
          rec.failed = true;
          failed.push_back(out.size());
          out.push_back(rec);
          return;
        }
        for (const auto& e : r.estimators) {
          if (std::find(estimators.begin(), estimators.end(), e.estimator) == estimators.end())
            estimators.push_back(e.estimator);
          const RunScore score = score_from_json(e.score_json);
          RunRecord rec;
          rec.fault_case = r.fault_case;
          rec.estimator = e.estimator;
          rec.outcome = score.outcome;
          rec.flight_time_s = score.flight_time_s();
          out.push_back(rec);
        }
      },
      false);
  if (failed.empty()) return out;
  // A failed run counts once per estimator of the campaign.
  std::vector<RunRecord> expanded;
  expanded.reserve(out.size() + failed.size() * estimators.size());
  std::size_t next = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (next < failed.size() && failed[next] == i) {
      ++next;
      for (const auto& name : estimators) {
        RunRecord rec = out[i];
        rec.estimator = name;
        expanded.push_back(rec);
      }
    } else {
      expanded.push_back(std::move(out[i]));
    }
  }
  return expanded;
}

std::vector<TableRow> report_rows(const ResultsStore& store) {
  std::vector<RunRecord> records = analysis_records(store);
  // Fault cases by name, the fault-free sets last; estimators in the campaign's order.
  std::stable_sort(records.begin(), records.end(), [](const RunRecord& a, const RunRecord& b) {
    const bool fa = is_fault_free_case(a.fault_case), fb = is_fault_free_case(b.fault_case);
    if (fa != fb) return fb;
    return a.fault_case < b.fault_case;
  });
  return aggregate(records);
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
          rec.errors = score_from_json(e.score_json).estimation;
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
