// The tabulated sum of sinusoids: the sum itself against closed forms, the table against the sum
// (with the septic Hermite error bound as the independent yardstick), the slope as the value's
// own derivative, continuity across nodes, and the fallback beyond the table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "fdi/models/constants.hpp"
#include "fdi/models/turbulence_table.hpp"

namespace fdi {
namespace turbulence_table_test {

std::vector<Sinusoid> three_terms() {
  return {{0.7, 0.3, 1.2, -0.4}, {3.1, 2.0, 0.0, 0.5}, {11.0, -1.0, 0.05, 0.02}};
}

TEST(SumSinusoids, IsTheClosedForm) {
  const std::vector<Sinusoid> t = three_terms();
  for (double x : {-2.0, 0.0, 0.37, 15.5}) {
    double v = 0.0, d = 0.0;
    for (const Sinusoid& s : t) {
      // a cos(th) + b sin(th) = R cos(th - atan2(b, a)), R = hypot(a, b).
      const double r = std::hypot(s.cos_coef, s.sin_coef), lag = std::atan2(s.sin_coef, s.cos_coef);
      v += r * std::cos(s.omega * x + s.phase - lag);
      d -= r * s.omega * std::sin(s.omega * x + s.phase - lag);
    }
    const ProcessPoint p = sum_sinusoids(t, x);
    EXPECT_NEAR(p.value, v, 1e-14);
    EXPECT_NEAR(p.slope, d, 1e-13);
  }
}

// The septic Hermite interpolant of f on a cell of width h errs by at most
// h^8 max|f^(8)| / (2^8 8!) (the Hermite remainder with four-fold nodes at both ends); for one
// term of amplitude R and frequency omega, max|f^(8)| = R omega^8.
TEST(TabulatedSinusoids, StaysWithinTheHermiteErrorBound) {
  for (double omega_h : {0.5, 1.0, 1.5}) {
    SCOPED_TRACE(omega_h);
    const double omega = 7.0, step = omega_h / omega;
    const TabulatedSinusoids f({{omega, 0.4, 1.0, 0.0}}, 0.0, 50.0, step);
    const double bound = std::pow(omega_h, 8) / (256.0 * 40320.0);
    double worst = 0.0, worst_slope = 0.0;
    for (int i = 0; i < 20000; ++i) {
      const double x = 0.0025 * i + 1e-4;
      ASSERT_TRUE(f.tabulated(x));
      worst = std::max(worst, std::abs(f(x).value - f.direct(x).value));
      worst_slope = std::max(worst_slope, std::abs(f(x).slope - f.direct(x).slope));
    }
    EXPECT_LE(worst, bound);
    EXPECT_GT(worst, 0.01 * bound);  // the bound is not vacuous: the table does interpolate
    // The slope loses one order: the remainder's derivative is at most about
    // 0.015 h^7 max|f^(8)| / 8! (the largest slope of u^4 (1 - u)^4 on [0, 1]), plus an f^(9) term
    // about omega h / 9 times smaller; h^7 omega^8 R / (2^7 7!) allows four times that.
    EXPECT_LE(worst_slope, std::pow(omega_h, 7) * omega / (128.0 * 5040.0));
  }
}

TEST(TabulatedSinusoids, SlopeIsTheDerivativeOfTheValue) {
  const TabulatedSinusoids f(three_terms(), -1.0, 30.0, 1.0 / 11.0);
  for (double x : {-0.5, 0.04, 3.3, 17.77, 29.0}) {
    const double d = 1e-6;
    const double fd = (f(x + d).value - f(x - d).value) / (2 * d);
    EXPECT_NEAR(f(x).slope, fd, 1e-8) << x;
  }
}

TEST(TabulatedSinusoids, MatchesTheSumAtTheNodesAndIsContinuousAcrossThem) {
  const double step = 1.0 / 11.0;
  const TabulatedSinusoids f(three_terms(), -1.0, 30.0, step);
  EXPECT_EQ(f.cell_count(), static_cast<std::size_t>(std::ceil(31.0 / step)));
  EXPECT_EQ(f.table_bytes(), f.cell_count() * 8 * sizeof(double));
  // Nodes reached by the angle-addition recurrence, far from its reseeds, agree with the sum.
  for (long n : {0L, 63L, 64L, 127L, 300L}) {
    const double x = -1.0 + n * step;
    EXPECT_NEAR(f(x).value, f.direct(x).value, 1e-13) << n;
    EXPECT_NEAR(f(x).slope, f.direct(x).slope, 1e-12) << n;
    EXPECT_EQ(f.value(x), f(x).value);
    if (n > 0) {
      // Just left and right of the node: the two cells' polynomials meet (value and slope).
      const double e = 1e-9;
      EXPECT_NEAR(f(x - e).value, f(x + e).value, 1e-8);
      EXPECT_NEAR(f(x - e).slope, f(x + e).slope, 1e-7);
    }
  }
}

TEST(TabulatedSinusoids, FallsBackToTheSumOutsideTheTable) {
  const std::vector<Sinusoid> t = three_terms();
  const TabulatedSinusoids f(t, 0.0, 10.0, 0.05);
  for (double x : {-0.01, -5.0, 10.0 + 0.06, 1e4}) {
    EXPECT_FALSE(f.tabulated(x)) << x;
    EXPECT_EQ(f(x).value, sum_sinusoids(t, x).value);
    EXPECT_EQ(f(x).slope, sum_sinusoids(t, x).slope);
  }
  EXPECT_TRUE(f.tabulated(0.0));
  EXPECT_TRUE(f.tabulated(9.99));
  const TabulatedSinusoids none(t, 5.0, 5.0, 0.05);  // no extent: no table
  EXPECT_EQ(none.table_bytes(), 0u);
  EXPECT_FALSE(none.tabulated(5.0));
  EXPECT_EQ(none(5.0).value, sum_sinusoids(t, 5.0).value);
  EXPECT_THROW(TabulatedSinusoids(t, 0.0, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(TabulatedSinusoids(t, 0.0, 1.0, NAN), std::invalid_argument);
}

}  // namespace turbulence_table_test
}  // namespace fdi
