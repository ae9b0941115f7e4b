#include <fmt/format.h>

#include "fdi/analysis/table_writers.hpp"
#include "table_columns.hpp"

namespace fdi {
namespace {

constexpr std::string_view kMissing = "—";

}  // namespace

std::string markdown_table(std::span<const TableRow> rows) {
  const auto columns = table::text_columns(rows);
  std::string out;
  bool first = true;
  for (const auto& group : table::rows_by_estimator(rows)) {
    if (!first) out += '\n';
    first = false;
    out += fmt::format("### {}\n\n|", table::escape_markdown_cell(group.front()->estimator));
    for (const auto& c : columns) out += fmt::format(" {} |", c.header);
    out += "\n|";
    for (const auto& c : columns) out += c.text ? "---|" : "---:|";
    out += '\n';
    for (const TableRow* r : group) {
      out += '|';
      for (const auto& c : columns) out += fmt::format(" {} |", table::escape_markdown_cell(c.cell(*r, kMissing)));
      out += '\n';
    }
  }
  return out;
}

}  // namespace fdi
