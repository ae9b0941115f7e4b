#include <fmt/format.h>

#include "fdi/analysis/table_writers.hpp"
#include "table_columns.hpp"

namespace fdi {
namespace {

constexpr std::string_view kMissing = "--";

std::string escape_latex(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': case '%': case '$': case '#': case '_': case '{': case '}': out += '\\'; out += c; break;
      case '~': out += "\\textasciitilde{}"; break;
      case '^': out += "\\textasciicircum{}"; break;
      case '\\': out += "\\textbackslash{}"; break;
      case '|': out += "\\textbar{}"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

std::string latex_table(std::span<const TableRow> rows) {
  const auto columns = table::text_columns(rows);
  std::string out = "% fdibench report (needs \\usepackage{booktabs})\n\\begin{tabular}{";
  for (const auto& c : columns) out += c.text ? 'l' : 'r';
  out += "}\n\\toprule\n";
  for (std::size_t i = 0; i < columns.size(); ++i) {
    out += (i == 0 ? "" : " & ") + escape_latex(columns[i].header);
  }
  out += " \\\\\n";
  for (const auto& group : table::rows_by_estimator(rows)) {
    out += fmt::format("\\midrule\n\\multicolumn{{{}}}{{l}}{{\\textbf{{{}}}}} \\\\\n", columns.size(),
                       escape_latex(group.front()->estimator));
    for (const TableRow* r : group) {
      for (std::size_t i = 0; i < columns.size(); ++i) {
        out += (i == 0 ? "" : " & ") + escape_latex(columns[i].cell(*r, kMissing));
      }
      out += " \\\\\n";
    }
  }
  out += "\\bottomrule\n\\end{tabular}\n";
  return out;
}

}  // namespace fdi
