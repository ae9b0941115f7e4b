#include "fdi/analysis/failure_summary.hpp"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "table_columns.hpp"

namespace fdi {
namespace {

bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// The length of the decimal number at s[i] (digits, '.', digits, an exponent), 0 if none is there.
std::size_t decimal_length(std::string_view s, std::size_t i) {
  std::size_t j = i;
  while (j < s.size() && digit(s[j])) ++j;
  if (j == i || j + 1 >= s.size() || s[j] != '.' || !digit(s[j + 1])) return 0;
  ++j;
  while (j < s.size() && digit(s[j])) ++j;
  if (j + 1 < s.size() && (s[j] == 'e' || s[j] == 'E')) {
    std::size_t k = j + 1;
    if (s[k] == '+' || s[k] == '-') ++k;
    if (k < s.size() && digit(s[k])) {
      while (k < s.size() && digit(s[k])) ++k;
      j = k;
    }
  }
  return j - i;
}

}  // namespace

std::string failure_reason_pattern(std::string_view error) {
  std::string out;
  for (std::size_t i = 0; i < error.size();) {
    const bool starts_number = i == 0 || !(digit(error[i - 1]) || error[i - 1] == '.');
    const std::size_t n = starts_number ? decimal_length(error, i) : 0;
    if (n > 0) {
      out += "…";
      i += n;
    } else {
      out += error[i++];
    }
  }
  return out;
}

void FailureTally::add(std::string_view run_key, bool ok, std::string_view error) {
  ++runs_;
  if (ok) return;
  ++failed_;
  std::string reason = failure_reason_pattern(error);
  auto it = groups_.find(reason);
  if (it == groups_.end()) it = groups_.emplace(reason, FailureGroup{reason, 0, std::string(run_key)}).first;
  ++it->second.runs;
  if (run_key < it->second.first_run) it->second.first_run = std::string(run_key);
}

FailureSummary FailureTally::summary() const {
  FailureSummary s;
  s.runs = runs_;
  s.failed = failed_;
  for (const auto& [reason, g] : groups_) s.groups.push_back(g);
  std::stable_sort(s.groups.begin(), s.groups.end(),
                   [](const FailureGroup& a, const FailureGroup& b) { return a.runs > b.runs; });
  return s;
}

std::string failure_summary_markdown(const FailureSummary& s) {
  if (s.failed == 0) return "";
  std::string out = fmt::format(
      "## Failed runs: {} of {} ({:.1f} %)\n\nNot scored: the tables below count them in their Failed column only.\n\n"
      "| Runs | Reason (decimal numbers as …) | First run |\n|---:|---|---|\n",
      s.failed, s.runs, s.failed_pct());
  for (const FailureGroup& g : s.groups) {
    out += fmt::format("| {} | {} | {} |\n", g.runs, table::escape_markdown_cell(g.reason),
                       table::escape_markdown_cell(g.first_run));
  }
  return out + '\n';
}

std::string failure_summary_text(const FailureSummary& s, std::size_t max_groups) {
  if (s.failed == 0) return "";
  std::string out = fmt::format("failed runs: {} of {} ({:.1f} %), not scored; why:\n", s.failed, s.runs, s.failed_pct());
  const std::size_t shown = std::min(max_groups, s.groups.size());
  for (std::size_t i = 0; i < shown; ++i) {
    const FailureGroup& g = s.groups[i];
    out += fmt::format("  {:>6} x {} (first: {})\n", g.runs, g.reason, g.first_run);
  }
  if (shown < s.groups.size()) {
    out += fmt::format("  and {} other reasons (fdibench report DB lists them all)\n", s.groups.size() - shown);
  }
  return out;
}

}  // namespace fdi
