#pragma once
// The report tables (docs/analysis.md, "Tables"; `fdibench report --format md|csv|latex|json`),
// written from plain rows (aggregate.hpp). Markdown and LaTeX print one block per estimator whose
// first columns are those of Van Eykeren & Chu Table 2 (#, Detection (%), DTP mean, DTP max, DTP min),
// numbers rounded as table_numbers.hpp says; CSV carries every column at full precision; JSON is a
// list with one object per row and exactly the keys fault_case, estimator, runs, detection_pct,
// detection_ci_low, detection_ci_high, dtp_mean, dtp_max, dtp_min, missed, late, false_alarms,
// isolation_pct, failed (null where a value does not apply). Rows split by flight (TableRow::flight)
// lead every format with the flight: a Flight column, a flight CSV column, a "flight" key.
// docs/analysis.md shows each layout.
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "fdi/analysis/aggregate.hpp"

namespace fdi {

enum class TableFormat { markdown, csv, latex, json };

// "md" (or "markdown"), "csv", "latex", "json".
std::optional<TableFormat> table_format_from_name(std::string_view name);

std::string markdown_table(std::span<const TableRow> rows);
std::string csv_table(std::span<const TableRow> rows);
std::string latex_table(std::span<const TableRow> rows);
std::string json_table(std::span<const TableRow> rows);

std::string write_table(std::span<const TableRow> rows, TableFormat format);

}  // namespace fdi
