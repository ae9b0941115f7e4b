// The causal least-squares slope: exact on ramps, the stated delay on a smooth signal, the stated
// noise gain on white noise (statistically).
#include <gtest/gtest.h>

#include <cmath>

#include "fdi/estimators/rate_differentiator.hpp"
#include "fdi/models/random.hpp"

namespace fdi {
namespace rate_differentiator_test {

TEST(RateDifferentiator, ExactOnARamp) {
  RateDifferentiator d(8);
  for (int k = 0; k < 20; ++k) {
    const double t = 100.0 + 0.02 * k;  // 50 Hz, far from t = 0
    d.push(t, Vec3(0.1 * t, -2.0 * t + 1.0, 3.0));
    if (k >= 1) {
      EXPECT_NEAR(d.derivative().x(), 0.1, 1e-9);
      EXPECT_NEAR(d.derivative().y(), -2.0, 1e-9);
      EXPECT_NEAR(d.derivative().z(), 0.0, 1e-9);
    }
  }
}

// On a sinusoid the slope is the derivative (n - 1)/2 samples ago (to second order in w dt n).
TEST(RateDifferentiator, RefersToTheMiddleOfItsWindow) {
  const double f = 50.0, w = 2.0;
  RateDifferentiator d(8);
  double worst_now = 0.0, worst_delayed = 0.0;
  for (int k = 0; k < 500; ++k) {
    const double t = k / f;
    d.push(t, Vec3::Constant(std::sin(w * t)));
    if (k < 10) continue;
    worst_now = std::max(worst_now, std::abs(d.derivative().x() - w * std::cos(w * t)));
    worst_delayed = std::max(worst_delayed, std::abs(d.derivative().x() - w * std::cos(w * (t - d.delay_s(f)))));
  }
  EXPECT_NEAR(d.delay_s(f), 0.07, 1e-15);
  EXPECT_GT(worst_now, 0.2);     // 0.07 s late at 2 rad/s: ~0.28
  EXPECT_LT(worst_delayed, 0.01);
}

TEST(RateDifferentiator, NoiseGainIsTheStatedOne) {
  const double f = 50.0, sigma = 1.7e-4;
  RateDifferentiator d(8);
  Rng rng(derive_seed(1, "diff"));
  const int n = 40000;
  double sum = 0.0, sum2 = 0.0;
  int m = 0;
  for (int k = 0; k < n; ++k) {
    d.push(k / f, Vec3::Constant(sigma * rng.normal()));
    if (k < 8 || k % 8) continue;  // non-overlapping windows: independent outputs
    const double y = d.derivative().x();
    sum += y;
    sum2 += y * y;
    ++m;
  }
  const double expected = d.noise_gain(f) * sigma;
  EXPECT_NEAR(d.noise_gain(f), f * std::sqrt(12.0 / (8 * 63)), 1e-12);
  EXPECT_NEAR(sum / m, 0.0, 5.0 * expected / std::sqrt(m));
  EXPECT_NEAR(std::sqrt(sum2 / m), expected, 0.05 * expected);
}

}  // namespace rate_differentiator_test
}  // namespace fdi
