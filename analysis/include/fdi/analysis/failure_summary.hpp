#pragma once
// The failed runs of a campaign, put before its tables (fdibench run and report): how many, and
// why, the reasons grouped so that eighteen runs that left the atmosphere at eighteen different
// times read as one line. A failed run is not scored: the tables count it in their Failed column
// only, which is easy to miss at the end of a wide row.
#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace fdi {

struct FailureGroup {
  std::string reason;     // failure_reason_pattern of the runs' errors
  std::size_t runs = 0;
  std::string first_run;  // the first of them in run-key order (fdibench replay, list)
};

struct FailureSummary {
  std::size_t runs = 0;    // every run counted, failed or not
  std::size_t failed = 0;
  std::vector<FailureGroup> groups;  // most runs first; equal counts by reason
  double failed_pct() const { return runs == 0 ? 0.0 : 100.0 * static_cast<double>(failed) / static_cast<double>(runs); }
};

// The error with every decimal number written "…": the time a simulation failed, the throttle a
// trim needed, differ from run to run; integers (a file's line and column, a model's stated
// range) are kept, so that the pattern still says where and which limit.
std::string failure_reason_pattern(std::string_view error);

// Counts runs as they are read (a campaign of millions is never held whole).
class FailureTally {
 public:
  void add(std::string_view run_key, bool ok, std::string_view error);
  FailureSummary summary() const;

 private:
  std::size_t runs_ = 0, failed_ = 0;
  std::map<std::string, FailureGroup, std::less<>> groups_;
};

// A Markdown section ("## Failed runs: F of N (P %)" and a table of reasons); empty when none failed.
std::string failure_summary_markdown(const FailureSummary& s);
// The same as plain lines for standard error, at most `max_groups` reasons; empty when none failed.
std::string failure_summary_text(const FailureSummary& s, std::size_t max_groups = 10);

}  // namespace fdi
