#include <cmath>

#include <nlohmann/json.hpp>

#include "fdi/analysis/table_writers.hpp"
#include "json_text.hpp"

namespace fdi {
namespace {

nlohmann::ordered_json number_or_null(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

}  // namespace

std::string json_table(std::span<const TableRow> rows) {
  const bool by_flight = has_flight_rows(rows);
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const TableRow& r : rows) {
    // Rows split by flight lead with it; the others keep exactly their keys.
    nlohmann::ordered_json row = by_flight ? nlohmann::ordered_json{{"flight", r.flight}} : nlohmann::ordered_json::object();
    const nlohmann::ordered_json counts = {
        {"fault_case", r.fault_case},
        {"estimator", r.estimator},
        {"runs", r.runs},
        {"detection_pct", number_or_null(r.detection_pct)},
        {"detection_ci_low", number_or_null(r.detection_ci_low)},
        {"detection_ci_high", number_or_null(r.detection_ci_high)},
        {"dtp_mean", number_or_null(r.dtp.mean)},
        {"dtp_max", number_or_null(r.dtp.max)},
        {"dtp_min", number_or_null(r.dtp.min)},
        {"missed", r.missed},
        {"late", r.late},
        {"false_alarms", r.false_alarms},
        {"isolation_pct", number_or_null(r.isolation_pct)},
        {"failed", r.failed},
    };
    for (const auto& [key, value] : counts.items()) row[key] = value;
    list.push_back(std::move(row));
  }
  return json_text(list);
}

}  // namespace fdi
