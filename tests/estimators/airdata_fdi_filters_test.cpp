// The signal-processing blocks of Alcalay et al.'s FDI logic against their analytic responses: the
// first-order high-pass tau s / (1 + tau s), the pseudo-derivative s / (1 + tau s) and the
// time-based debounce.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fdi/estimators/debounce.hpp"
#include "fdi/estimators/high_pass_filter.hpp"
#include "fdi/estimators/median3_filter.hpp"
#include "fdi/estimators/pseudo_derivative.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/random.hpp"

namespace fdi {
namespace airdata_fdi_filters_test {

TEST(HighPassFilter, TimeConstantFromCutoff) {
  HighPassFilter hp(0.05);
  EXPECT_NEAR(hp.time_constant_s(), 1.0 / (2.0 * kPi * 0.05), 1e-12);
}

TEST(HighPassFilter, FirstSampleStartsInEquilibrium) {
  HighPassFilter hp(0.1);
  EXPECT_EQ(hp.update(3.0, 1234.5), 0.0);
  EXPECT_NEAR(hp.update(3.1, 1234.5), 0.0, 1e-12);  // a constant is no variation
}

// A ramp r t from t = 0: the continuous filter's output is r tau (1 - exp(-t / tau)), exactly at
// every sample of the discretisation, at any (irregular) sampling.
TEST(HighPassFilter, RampResponseIsExactAtIrregularSamples) {
  const double tau = 1.0 / (2.0 * kPi * 0.05);
  const double r = 0.37;
  HighPassFilter hp(0.05);
  Rng rng(7);
  double t = 0.0;
  hp.update(t, 0.0);
  double worst = 0.0;
  while (t < 30.0) {
    t += 0.02 + 0.2 * rng.uniform01();
    const double y = hp.update(t, r * t);
    worst = std::max(worst, std::abs(y - r * tau * (1.0 - std::exp(-t / tau))));
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_NEAR(hp.output(), r * tau, 1e-3 * r * tau);  // 30 s = 9.4 tau: the steady r tau
}

// A step A between two samples dt apart is read as a ramp over dt: afterwards the output decays
// as (tau / dt)(1 - exp(-dt / tau)) A exp(-(t - t1) / tau), the continuous response to that ramp;
// for dt << tau this is the textbook A exp(-t / tau).
TEST(HighPassFilter, StepResponseDecaysWithTau) {
  const double fc = 0.1, tau = 1.0 / (2.0 * kPi * fc), dt = 0.125, A = 2.5;
  HighPassFilter hp(fc);
  hp.update(0.0, 0.0);
  const double t1 = dt;
  const double y1 = hp.update(t1, A);
  const double gain = tau / dt * (1.0 - std::exp(-dt / tau));
  EXPECT_NEAR(y1, gain * A, 1e-12);
  for (int k = 2; k < 200; ++k) {
    const double t = k * dt;
    EXPECT_NEAR(hp.update(t, A), gain * A * std::exp(-(t - t1) / tau), 1e-12) << t;
  }
  EXPECT_NEAR(gain, 1.0, dt / (2.0 * tau) + 1e-3);
}

// |H(j omega_c)| = 1/sqrt(2) at the cut-off, and the phase lead is 45 degrees; one decade above,
// 10/sqrt(101); one decade below, 0.1/sqrt(1.01).
TEST(HighPassFilter, FrequencyResponseMagnitude) {
  const double fc = 0.05;
  for (double ratio : {0.1, 1.0, 10.0}) {
    const double f = ratio * fc, w = 2.0 * kPi * f;
    HighPassFilter hp(fc);
    const double dt = 1.0 / (200.0 * std::max(f, fc));  // finely sampled: FOH error negligible
    const double settle = 10.0 / (2.0 * kPi * fc) + 5.0 / f;
    double amp = 0.0;
    double t = 0.0;
    hp.update(t, 0.0);
    while (t < settle + 2.0 / f) {
      t += dt;
      const double y = hp.update(t, std::sin(w * t));
      if (t > settle) amp = std::max(amp, std::abs(y));
    }
    EXPECT_NEAR(amp, ratio / std::sqrt(1.0 + ratio * ratio), 2e-3) << "f/fc = " << ratio;
  }
}

TEST(HighPassFilter, ResetForgetsTheLevel) {
  HighPassFilter hp(0.05);
  hp.update(0.0, 0.0);
  hp.update(1.0, 10.0);
  EXPECT_GT(hp.output(), 5.0);
  hp.reset();
  EXPECT_EQ(hp.update(2.0, 50.0), 0.0);
  EXPECT_NEAR(hp.update(3.0, 50.0), 0.0, 1e-12);
}

// White noise sampled at 8 Hz through a 0.05 Hz high-pass keeps nearly all its variance:
// var(y) = c^2 2 sigma^2 / (1 + a) with c = tau (1 - a) / dt (the recursion's stationary
// variance), which is sigma^2 (1 + O(dt / tau)). Statistical: sigma within 5 %.
TEST(HighPassFilter, WhiteNoisePassesWithItsVariance) {
  const double fc = 0.05, dt = 0.125, tau = 1.0 / (2.0 * kPi * fc), sigma = 3.0;
  const double a = std::exp(-dt / tau), c = tau * (1.0 - a) / dt;
  const double expected = sigma * c * std::sqrt(2.0 / (1.0 + a));
  HighPassFilter hp(fc);
  Rng rng(derive_seed(11, "hp.noise"));
  double s2 = 0.0;
  const int n = 200000;
  for (int k = 0; k < n + 1000; ++k) {
    const double y = hp.update(k * dt, sigma * rng.normal());
    if (k >= 1000) s2 += y * y;
  }
  EXPECT_NEAR(std::sqrt(s2 / n), expected, 0.05 * expected);
}

TEST(PseudoDerivative, RampGivesItsSlopeAfterTheTransient) {
  const double tau = 1.0, r = -0.0123;
  PseudoDerivative pd(tau);
  EXPECT_NEAR(pd.time_constant_s(), tau, 1e-12);
  double t = 0.0;
  pd.update(t, 5.0);
  Rng rng(3);
  while (t < 12.0) {
    t += 0.005 + 0.03 * rng.uniform01();
    const double y = pd.update(t, 5.0 + r * t);
    // The analytic transient of s / (1 + tau s) on a ramp.
    EXPECT_NEAR(y, r * (1.0 - std::exp(-t / tau)), 1e-12);
  }
  EXPECT_NEAR(pd.output(), r, 1e-5 * std::abs(r));
}

// The pseudo-derivative of a Gauss-Markov noise (sigma, correlation time T) has the standard
// deviation sigma / sqrt(tau (tau + T)) (the integral of its spectrum through |H|^2): the figure
// I_SL's time constant is chosen by. Statistical: sigma within 5 %.
TEST(PseudoDerivative, GaussMarkovNoiseThroughIt) {
  const double sigma = 0.002, T = 2.0, tau = 3.0, dt = 0.01;
  PseudoDerivative pd(tau);
  Rng rng(derive_seed(5, "pd.noise"));
  const double phi = std::exp(-dt / T);
  double x = sigma * rng.normal(), s2 = 0.0;
  const int n = 2000000, warm = 5000;
  for (int k = 0; k < n + warm; ++k) {
    x = phi * x + sigma * std::sqrt(1.0 - phi * phi) * rng.normal();
    const double y = pd.update(k * dt, x);
    if (k >= warm) s2 += y * y;
  }
  const double expected = sigma / std::sqrt(tau * (tau + T));
  EXPECT_NEAR(std::sqrt(s2 / n), expected, 0.05 * expected);
}

TEST(PseudoDerivative, ConstantGivesZero) {
  PseudoDerivative pd(2.0);
  for (int k = 0; k < 100; ++k) pd.update(0.01 * k, 0.7);
  EXPECT_NEAR(pd.output(), 0.0, 1e-14);
}

TEST(Median3Filter, RemovesASingleSampleSpikeAndDelaysARampByOneSample) {
  Median3Filter m;
  EXPECT_EQ(m.update(1.0), 1.0);  // fewer than three: the latest
  EXPECT_EQ(m.update(2.0), 2.0);
  EXPECT_EQ(m.update(3.0), 2.0);  // a ramp, one sample late
  EXPECT_EQ(m.update(4.0), 3.0);
  Median3Filter s;
  const double x[] = {5.0, 5.0, 90.0, 5.0, 5.0, -40.0, 5.0};
  for (double v : x) EXPECT_EQ(s.update(v), 5.0) << v;
  // Two samples in a row are a step, not a spike: it passes, one sample late.
  Median3Filter t;
  t.update(0.0);
  t.update(0.0);
  EXPECT_EQ(t.update(7.0), 0.0);
  EXPECT_EQ(t.update(7.0), 7.0);
  EXPECT_EQ(median_of_three(3.0, -1.0, 2.0), 2.0);
  EXPECT_EQ(median_of_three(-1.0, 3.0, 3.0), 3.0);
}

TEST(Debounce, ConfirmsAfterTheConfirmationTime) {
  Debounce d(0.3, 0.0);
  EXPECT_FALSE(d.update(0.00, true));
  EXPECT_FALSE(d.update(0.10, true));
  EXPECT_FALSE(d.update(0.29, true));
  EXPECT_TRUE(d.update(0.30, true));
  EXPECT_FALSE(d.update(0.31, false));  // no hold: gone at once
}

TEST(Debounce, AShortRunNeverConfirms) {
  Debounce d(0.3, 10.0);
  for (int k = 0; k < 12; ++k) EXPECT_FALSE(d.update(0.01 * k, true));  // 0.11 s: one 8 Hz sample
  for (int k = 12; k < 100; ++k) EXPECT_FALSE(d.update(0.01 * k, false));
}

TEST(Debounce, HoldsAfterTheRawConditionEnds) {
  Debounce d(0.2, 1.0);
  for (int k = 0; k <= 30; ++k) d.update(0.01 * k, true);  // confirmed at 0.2, last at 0.3
  EXPECT_TRUE(d.active());
  EXPECT_TRUE(d.update(1.29, false));
  EXPECT_FALSE(d.update(1.30, false));
  // A new run shorter than the confirmation time does not bring it back.
  EXPECT_FALSE(d.update(1.40, true));
  EXPECT_FALSE(d.update(1.50, true));
}

TEST(Debounce, ShortRunsInsideTheHoldDoNotExtendIt) {
  Debounce d(0.2, 1.0);
  d.update(0.0, true);
  d.update(0.2, true);  // confirmed, last active raw at 0.2
  d.update(0.3, false);
  EXPECT_TRUE(d.update(1.1, true));    // a new short run, inside the hold
  EXPECT_FALSE(d.update(1.25, true));  // hold from 0.2 ended at 1.2; the run is 0.15 s old
  EXPECT_TRUE(d.update(1.3, true));    // the new run confirms at 0.2 s
}

}  // namespace airdata_fdi_filters_test
}  // namespace fdi
