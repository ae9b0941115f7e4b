// MovingMean against the direct mean of the last N values: while the window fills, and over a
// million pushes with the error of the running sum bounded (it must not grow with the stream).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numeric>

#include "fdi/estimators/moving_mean.hpp"
#include "fdi/models/random.hpp"

namespace fdi {
namespace moving_mean_test {

double direct_mean(const std::deque<double>& w) {
  return std::accumulate(w.begin(), w.end(), 0.0) / static_cast<double>(w.size());
}

TEST(MovingMean, IsTheMeanOfTheValuesSoFarWhileTheWindowFills) {
  MovingMean m(5);
  EXPECT_EQ(m.count(), 0u);
  EXPECT_EQ(m.mean(), 0.0);
  EXPECT_FALSE(m.full());
  const double x[] = {3.0, -1.0, 4.0, 1.5, 9.0, 2.0, 6.0};
  const double expected[] = {3.0, 1.0, 2.0, 1.875, 3.3, 3.1, 4.5};  // (-1+4+1.5+9+2)/5, ...
  for (int k = 0; k < 7; ++k) {
    m.push(x[k]);
    EXPECT_EQ(m.count(), static_cast<std::size_t>(std::min(k + 1, 5)));
    EXPECT_EQ(m.full(), k >= 4);
    EXPECT_NEAR(m.mean(), expected[k], 1e-15) << "after push " << k;
  }
  EXPECT_EQ(m.window(), 5u);
}

TEST(MovingMean, ClearStartsAnEmptyWindow) {
  MovingMean m(3);
  for (double v : {10.0, 20.0, 30.0, 40.0}) m.push(v);
  m.clear();
  EXPECT_EQ(m.count(), 0u);
  EXPECT_EQ(m.mean(), 0.0);
  m.push(7.0);
  EXPECT_EQ(m.mean(), 7.0);  // nothing of the values before clear() is left
}

TEST(MovingMean, WindowOfOneIsTheLastValue) {
  MovingMean m(1);
  Rng rng(3);
  for (int k = 0; k < 1000; ++k) {
    const double v = rng.normal();
    m.push(v);
    ASSERT_EQ(m.mean(), v);
  }
}

// A long random stream with a large offset (the worst case for subtract-the-oldest: each update
// cancels large terms), optionally with rare outliers, against the direct mean at every push.
// The bound is one rounding error of the largest window sum of magnitudes: the rebuilt sum stays
// well inside it (measured: 2e-11 for an offset of 1e4 and N = 100), while a running sum that is
// never rebuilt drifts past it within the million pushes (measured: 6e-10 against a bound of 2e-10).
void check_long_stream(int window, double offset, double outlier) {
  MovingMean m(window);
  std::deque<double> w;
  Rng rng(derive_seed(20240601, static_cast<std::uint64_t>(window)));
  constexpr int kPushes = 1'000'000;
  double largest = 0.0, largest_late = 0.0, largest_abs_sum = 0.0;
  for (int k = 0; k < kPushes; ++k) {
    double v = offset + rng.normal();
    if (outlier > 0.0 && rng.uniform01() < 1e-3) v += outlier * (rng.uniform01() - 0.5);
    m.push(v);
    w.push_back(v);
    if (static_cast<int>(w.size()) > window) w.pop_front();
    double abs_sum = 0.0;
    for (double x : w) abs_sum += std::abs(x);
    largest_abs_sum = std::max(largest_abs_sum, abs_sum);
    const double err = std::abs(m.mean() - direct_mean(w));
    largest = std::max(largest, err);
    if (k >= kPushes - kPushes / 10) largest_late = std::max(largest_late, err);
  }
  const double bound = std::numeric_limits<double>::epsilon() * largest_abs_sum;
  EXPECT_LT(largest, bound) << "window " << window;
  EXPECT_LT(largest_late, bound) << "window " << window;
  EXPECT_EQ(m.count(), static_cast<std::size_t>(window));
}

TEST(MovingMean, MatchesTheDirectMeanOverAMillionPushesWithoutDrift) {
  check_long_stream(100, 1.0e4, 0.0);
}

TEST(MovingMean, RecoversFromOutliersInAWindowThatIsNoPowerOfTwo) {
  check_long_stream(37, 1.0e4, 1.0e6);
}

}  // namespace moving_mean_test
}  // namespace fdi
