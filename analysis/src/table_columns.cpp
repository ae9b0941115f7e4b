#include "table_columns.hpp"

#include <array>
#include <cmath>

#include <fmt/format.h>

#include "fdi/analysis/table_numbers.hpp"

namespace fdi::table {
namespace {

constexpr int kDtpDigits = 2;     // Van Eykeren & Chu Table 2: 0.0063, 0.16
constexpr int kPercentDecimals = 1;

std::string pct(double x, std::string_view missing) { return format_fixed(x, kPercentDecimals, missing); }
std::string dtp(double x, std::string_view missing) { return format_significant(x, kDtpDigits, missing); }

const std::array<TextColumn, 16> kColumns{{
    {"#", [](const TableRow& r, std::string_view) { return r.fault_case; }, true},
    {"Detection (%)", [](const TableRow& r, std::string_view m) { return pct(r.detection_pct, m); }},
    {"DTP mean", [](const TableRow& r, std::string_view m) { return dtp(r.dtp.mean, m); }},
    {"DTP max", [](const TableRow& r, std::string_view m) { return dtp(r.dtp.max, m); }},
    {"DTP min", [](const TableRow& r, std::string_view m) { return dtp(r.dtp.min, m); }},
    {"DTP median", [](const TableRow& r, std::string_view m) { return dtp(r.dtp.median, m); }},
    {"DTP p95", [](const TableRow& r, std::string_view m) { return dtp(r.dtp.p95, m); }},
    {"Detection 95 % CI (%)",
     [](const TableRow& r, std::string_view m) {
       if (std::isnan(r.detection_ci_low)) return std::string(m);
       return fmt::format("[{}, {}]", pct(r.detection_ci_low, m), pct(r.detection_ci_high, m));
     }},
    {"Missed", [](const TableRow& r, std::string_view) { return fmt::format("{}", r.missed); }},
    {"Late", [](const TableRow& r, std::string_view) { return fmt::format("{}", r.late); }},
    {"False alarms", [](const TableRow& r, std::string_view) { return fmt::format("{}", r.false_alarms); }},
    {"False alarms per flight hour",
     [](const TableRow& r, std::string_view m) { return format_significant(r.false_alarms_per_flight_hour, 2, m); }},
    {"Model failures",
     [](const TableRow& r, std::string_view m) {
       return r.model_failures_known() ? fmt::format("{}", r.model_failures) : std::string(m);
     }},
    {"Isolation (%)", [](const TableRow& r, std::string_view m) { return pct(r.isolation_pct, m); }},
    {"Runs", [](const TableRow& r, std::string_view) { return fmt::format("{}", r.runs); }},
    {"Failed", [](const TableRow& r, std::string_view) { return fmt::format("{}", r.failed); }},
}};

}  // namespace

std::vector<TextColumn> text_columns(std::span<const TableRow> rows) {
  std::vector<TextColumn> columns;
  if (has_flight_rows(rows)) columns.push_back({"Flight", [](const TableRow& r, std::string_view) { return r.flight; }, true});
  columns.insert(columns.end(), kColumns.begin(), kColumns.end());
  return columns;
}

std::vector<std::vector<const TableRow*>> rows_by_estimator(std::span<const TableRow> rows) {
  std::vector<std::vector<const TableRow*>> groups;
  std::vector<std::string_view> names;
  for (const TableRow& r : rows) {
    std::size_t i = 0;
    while (i < names.size() && names[i] != r.estimator) ++i;
    if (i == names.size()) {
      names.push_back(r.estimator);
      groups.emplace_back();
    }
    groups[i].push_back(&r);
  }
  return groups;
}

std::string escape_markdown_cell(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace fdi::table
