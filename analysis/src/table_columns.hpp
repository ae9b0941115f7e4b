#pragma once
// The columns of the human-readable tables (Markdown, LaTeX): one list, so both formats show the
// same cells in the same order. The first five are Van Eykeren & Chu Table 2's; rows split by
// flight have a Flight column before them.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fdi/analysis/aggregate.hpp"

namespace fdi::table {

struct TextColumn {
  std::string_view header;
  std::string (*cell)(const TableRow& row, std::string_view missing);
  bool text = false;  // a name, left-aligned (Flight, #); numbers are right-aligned
};

std::vector<TextColumn> text_columns(std::span<const TableRow> rows);

// The estimators of `rows` in the order they first appear, each with its rows.
std::vector<std::vector<const TableRow*>> rows_by_estimator(std::span<const TableRow> rows);

// A Markdown table cell: '|' escaped, so that a name or a reason holding one keeps its column.
std::string escape_markdown_cell(std::string_view s);

}  // namespace fdi::table
