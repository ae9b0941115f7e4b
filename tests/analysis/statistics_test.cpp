// Wilson score interval against published values and its closed forms; the percentile definition.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fdi/analysis/proportion_interval.hpp"
#include "fdi/analysis/sample_summary.hpp"

namespace fdi {
namespace statistics_test {

TEST(WilsonInterval, MatchesNewcombe1998TableII) {
  // R.G. Newcombe, Stat. Med. 17 (1998) 857-872, Table II, method 3 (score, no continuity
  // correction), printed to 4 decimals.
  struct Case {
    int x, n;
    double low, high;
  };
  for (const Case& c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605},
                        Case{0, 20, 0.0, 0.1611}, Case{1, 29, 0.0061, 0.1718}}) {
    const ProportionInterval ci = wilson_interval(c.x, c.n);
    EXPECT_NEAR(ci.low, c.low, 0.5e-4) << c.x << "/" << c.n;
    EXPECT_NEAR(ci.high, c.high, 0.5e-4) << c.x << "/" << c.n;
  }
}

TEST(WilsonInterval, AllOrNoneHaveClosedForms) {
  // x = n: [n / (n + z^2), 1]; x = 0: [0, z^2 / (n + z^2)] (Wilson 1927).
  const double z2 = kZ95 * kZ95;
  for (int n : {1, 10, 252}) {
    const ProportionInterval all = wilson_interval(n, n);
    EXPECT_NEAR(all.low, n / (n + z2), 1e-15);
    EXPECT_EQ(all.high, 1.0);
    const ProportionInterval none = wilson_interval(0, n);
    EXPECT_EQ(none.low, 0.0);
    EXPECT_NEAR(none.high, z2 / (n + z2), 1e-15);
  }
}

TEST(WilsonInterval, IsSymmetricInSuccessesAndFailuresAndContainsTheEstimate) {
  for (int n : {7, 100, 252}) {
    for (int x = 0; x <= n; ++x) {
      const ProportionInterval a = wilson_interval(x, n), b = wilson_interval(n - x, n);
      EXPECT_NEAR(a.low, 1.0 - b.high, 1e-14);
      EXPECT_NEAR(a.high, 1.0 - b.low, 1e-14);
      EXPECT_LE(a.low, static_cast<double>(x) / n);
      EXPECT_GE(a.high, static_cast<double>(x) / n);
    }
  }
  EXPECT_TRUE(std::isnan(wilson_interval(0, 0).low));
}

TEST(Percentile, InterpolatesLinearlyBetweenClosestRanks) {
  // On x_i = i the definition gives P(p) = (n - 1) p exactly.
  std::vector<double> ramp(11);
  for (int i = 0; i < 11; ++i) ramp[static_cast<std::size_t>(i)] = i;
  for (double p : {0.0, 0.05, 0.5, 0.95, 1.0}) EXPECT_NEAR(percentile_of_sorted(ramp, p), 10.0 * p, 1e-12);
  // Four values: h = 3 x 0.95 = 2.85, between x_2 = 3 and x_3 = 4.
  const std::vector<double> four = {1.0, 2.0, 3.0, 4.0};
  EXPECT_NEAR(percentile_of_sorted(four, 0.95), 3.0 + 0.85 * (4.0 - 3.0), 1e-12);
  EXPECT_NEAR(percentile_of_sorted(four, 0.5), 2.5, 1e-15);
  const std::vector<double> one = {0.3};
  EXPECT_EQ(percentile_of_sorted(one, 0.95), 0.3);
}

TEST(SampleSummary, SortsThenSummarises) {
  const SampleSummary s = summarize({0.4, 0.1, 0.3, 0.2, 1.0});
  EXPECT_EQ(s.count, 5);
  EXPECT_DOUBLE_EQ(s.mean, (0.4 + 0.1 + 0.3 + 0.2 + 1.0) / 5.0);
  EXPECT_EQ(s.min, 0.1);
  EXPECT_EQ(s.max, 1.0);
  EXPECT_EQ(s.median, 0.3);
  EXPECT_NEAR(s.p95, 0.4 + 0.8 * (1.0 - 0.4), 1e-15);  // h = 4 x 0.95 = 3.8
  const SampleSummary empty = summarize({});
  EXPECT_EQ(empty.count, 0);
  EXPECT_TRUE(std::isnan(empty.mean) && std::isnan(empty.p95));
}

}  // namespace statistics_test
}  // namespace fdi
