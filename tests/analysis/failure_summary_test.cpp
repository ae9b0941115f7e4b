// The failed runs put before the tables: reasons grouped by their pattern (decimal numbers
// varying from run to run, integers kept), the largest group first, each with its first run.
#include <gtest/gtest.h>

#include "fdi/analysis/failure_summary.hpp"

namespace fdi {
namespace failure_summary_test {

TEST(FailureReasonPattern, DecimalsVaryIntegersStay) {
  EXPECT_EQ(failure_reason_pattern("simulation failed at t = 53.4100 s: altitude outside the atmosphere model "
                                   "(-1000 to 20000 m)"),
            "simulation failed at t = … s: altitude outside the atmosphere model (-1000 to 20000 m)");
  EXPECT_EQ(failure_reason_pattern("f.yaml:9:10: needs throttle 1.0416 (180.3 kN), max 1.0000"),
            "f.yaml:9:10: needs throttle … (… kN), max …");
  EXPECT_EQ(failure_reason_pattern("P = 1.5e-05, then 2.5E+3 and 7.25e"), "P = …, then … and …e");
  // A decimal has digits on both sides of its point ("3." and ".5" are kept); one after a letter is one too.
  EXPECT_EQ(failure_reason_pattern("a.b 3. .5 x1.25"), "a.b 3. .5 x…");
  EXPECT_EQ(failure_reason_pattern(""), "");
}

TEST(FailureTally, GroupsByPatternLargestFirstWithTheFirstRun) {
  FailureTally t;
  t.add("cruise/mc003/case-1", false, "left at t = 2.5 s");
  t.add("cruise/mc001/case-1", false, "left at t = 9.75 s");
  t.add("cruise/mc000/case-1", true, "");
  t.add("cruise/mc002/case-1", false, "cannot be trimmed");
  t.add("cruise/mc004/case-1", false, "left at t = 1.0 s");
  const FailureSummary s = t.summary();
  EXPECT_EQ(s.runs, 5u);
  EXPECT_EQ(s.failed, 4u);
  EXPECT_DOUBLE_EQ(s.failed_pct(), 80.0);
  ASSERT_EQ(s.groups.size(), 2u);
  EXPECT_EQ(s.groups[0].reason, "left at t = … s");
  EXPECT_EQ(s.groups[0].runs, 3u);
  EXPECT_EQ(s.groups[0].first_run, "cruise/mc001/case-1");
  EXPECT_EQ(s.groups[1].reason, "cannot be trimmed");
  EXPECT_EQ(s.groups[1].runs, 1u);
}

TEST(FailureSummaryWriters, NothingWhenNoneFailed) {
  FailureTally t;
  t.add("a", true, "");
  EXPECT_EQ(failure_summary_markdown(t.summary()), "");
  EXPECT_EQ(failure_summary_text(t.summary()), "");
}

TEST(FailureSummaryWriters, MarkdownSectionAndTextLines) {
  FailureTally t;
  t.add("k1", false, "option {a | b} at 1.5");
  t.add("k2", true, "");
  EXPECT_EQ(failure_summary_markdown(t.summary()),
            "## Failed runs: 1 of 2 (50.0 %)\n\nNot scored: the tables below count them in their Failed column only.\n\n"
            "| Runs | Reason (decimal numbers as …) | First run |\n|---:|---|---|\n"
            "| 1 | option {a \\| b} at … | k1 |\n\n");
  EXPECT_EQ(failure_summary_text(t.summary()),
            "failed runs: 1 of 2 (50.0 %), not scored; why:\n       1 x option {a | b} at … (first: k1)\n");
  t.add("k3", false, "other");
  t.add("k4", false, "third");
  EXPECT_EQ(failure_summary_text(t.summary(), 1),
            "failed runs: 3 of 4 (75.0 %), not scored; why:\n       1 x option {a | b} at … (first: k1)\n"
            "  and 2 other reasons (fdibench report DB lists them all)\n");
}

}  // namespace failure_summary_test
}  // namespace fdi
