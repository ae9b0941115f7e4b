#include <array>

#include <fmt/format.h>

#include "fdi/analysis/csv_field.hpp"
#include "fdi/analysis/table_numbers.hpp"
#include "fdi/analysis/table_writers.hpp"

namespace fdi {
namespace {

std::string count(int n) { return fmt::format("{}", n); }

struct CsvColumn {
  std::string_view name;
  std::string (*cell)(const TableRow&);
};

const std::array<CsvColumn, 18> kColumns{{
    {"fault_case", [](const TableRow& r) { return csv_field(r.fault_case); }},
    {"estimator", [](const TableRow& r) { return csv_field(r.estimator); }},
    {"runs", [](const TableRow& r) { return count(r.runs); }},
    {"failed", [](const TableRow& r) { return count(r.failed); }},
    {"detection_pct", [](const TableRow& r) { return format_exact(r.detection_pct); }},
    {"detection_ci_low", [](const TableRow& r) { return format_exact(r.detection_ci_low); }},
    {"detection_ci_high", [](const TableRow& r) { return format_exact(r.detection_ci_high); }},
    {"dtp_mean", [](const TableRow& r) { return format_exact(r.dtp.mean); }},
    {"dtp_max", [](const TableRow& r) { return format_exact(r.dtp.max); }},
    {"dtp_min", [](const TableRow& r) { return format_exact(r.dtp.min); }},
    {"dtp_median", [](const TableRow& r) { return format_exact(r.dtp.median); }},
    {"dtp_p95", [](const TableRow& r) { return format_exact(r.dtp.p95); }},
    {"missed", [](const TableRow& r) { return count(r.missed); }},
    {"late", [](const TableRow& r) { return count(r.late); }},
    {"false_alarms", [](const TableRow& r) { return count(r.false_alarms); }},
    {"false_alarms_per_flight_hour", [](const TableRow& r) { return format_exact(r.false_alarms_per_flight_hour); }},
    {"model_failures",
     [](const TableRow& r) { return r.model_failures_known() ? count(r.model_failures) : std::string(); }},
    {"isolation_pct", [](const TableRow& r) { return format_exact(r.isolation_pct); }},
}};

}  // namespace

std::string csv_table(std::span<const TableRow> rows) {
  // Rows split by flight lead with a flight column; the others keep the columns they always had.
  const bool by_flight = has_flight_rows(rows);
  std::string out = by_flight ? "flight," : "";
  for (std::size_t i = 0; i < kColumns.size(); ++i) out += fmt::format("{}{}", i == 0 ? "" : ",", kColumns[i].name);
  out += '\n';
  for (const TableRow& r : rows) {
    if (by_flight) out += csv_field(r.flight) + ",";
    for (std::size_t i = 0; i < kColumns.size(); ++i) out += fmt::format("{}{}", i == 0 ? "" : ",", kColumns[i].cell(r));
    out += '\n';
  }
  return out;
}

}  // namespace fdi
