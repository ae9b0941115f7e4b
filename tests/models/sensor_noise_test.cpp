// The random stages of a sensor channel, statistically: white noise (mean, sigma, lag-1
// autocorrelation), the Gauss-Markov bias (steady-state sigma at any step, correlation time), the
// per-run draws (turn-on bias, scale factor), and the streams (same seed -> same stream, another
// seed -> another).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fdi/models/random.hpp"
#include "fdi/models/sensors/channel_pipeline.hpp"
#include "fdi/models/sensors/gauss_markov.hpp"

namespace fdi {
namespace sensor_noise_test {

struct Moments {
  double mean = 0.0, sigma = 0.0, rho1 = 0.0;  // rho1: lag-1 autocorrelation
};

Moments moments(const std::vector<double>& x) {
  Moments m;
  const double n = static_cast<double>(x.size());
  for (double v : x) m.mean += v / n;
  double var = 0.0, cov = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    var += (x[i] - m.mean) * (x[i] - m.mean);
    if (i > 0) cov += (x[i] - m.mean) * (x[i - 1] - m.mean);
  }
  m.sigma = std::sqrt(var / (n - 1.0));
  m.rho1 = cov / var;
  return m;
}

ChannelSpec noise_only(double sigma) {
  ChannelSpec c;
  c.rate_hz = 100.0;
  c.noise_sigma = sigma;
  c.range = {-1e9, 1e9};
  return c;
}

std::vector<double> run(const ChannelSpec& c, std::uint64_t seed, int n, double ideal = 0.0, double dt = 0.01) {
  ChannelPipeline p(c, false, seed);
  std::vector<double> out(static_cast<size_t>(n));
  bool ok = false;
  for (int k = 0; k < n; ++k) out[static_cast<size_t>(k)] = p.sample(ideal, k ? dt : 0.0, NoFault{}, &ok);
  return out;
}

TEST(WhiteNoise, HasItsMeanSigmaAndNoCorrelation) {
  const int n = 200000;
  const double sigma = 0.1, ideal = 3.0;
  const Moments m = moments(run(noise_only(sigma), 7, n, ideal));
  EXPECT_NEAR(m.mean, ideal, 5.0 * sigma / std::sqrt(n));
  EXPECT_NEAR(m.sigma, sigma, 0.05 * sigma);
  EXPECT_NEAR(m.sigma, sigma, 5.0 * sigma / std::sqrt(2.0 * n));  // the standard error of s
  EXPECT_NEAR(m.rho1, 0.0, 5.0 / std::sqrt(n));
}

TEST(WhiteNoise, SameSeedSameStreamOtherSeedOtherStream) {
  const ChannelSpec c = noise_only(1.0);
  const auto a = run(c, 11, 1000), b = run(c, 11, 1000), other = run(c, 12, 1000);
  EXPECT_EQ(a, b);
  int equal = 0;
  double cross = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    equal += a[i] == other[i];
    cross += a[i] * other[i] / 1000.0;
  }
  EXPECT_EQ(equal, 0);
  EXPECT_NEAR(cross, 0.0, 5.0 / std::sqrt(1000.0));  // uncorrelated streams
}

// Changing one error of a channel leaves the draws of the others unchanged (each has its own
// child stream): a bias added to a spec does not change its noise realisation.
TEST(WhiteNoise, IsTheSameRealisationWhateverTheOtherErrors) {
  ChannelSpec a = noise_only(1.0), b = noise_only(1.0);
  b.gm_sigma = 0.5;
  b.gm_tau_s = 10.0;
  ChannelPipeline pa(a, false, 5), pb(b, false, 5);
  bool ok = false;
  for (int k = 0; k < 100; ++k) {
    const double dt = k ? 0.01 : 0.0;
    const double ya = pa.sample(0.0, dt, NoFault{}, &ok), yb = pb.sample(0.0, dt, NoFault{}, &ok);
    EXPECT_NEAR(yb - ya, pb.gauss_markov_bias(), 1e-12);
  }
}

TEST(GaussMarkov, KeepsItsSteadyStateSigmaAndCorrelationTime) {
  const double sigma = 2.0, tau = 1.0, dt = 0.1;
  const int n = 200000;
  GaussMarkov gm{sigma, tau};
  Rng rng(3);
  gm.start(rng);
  std::vector<double> x(n);
  for (int k = 0; k < n; ++k) x[static_cast<size_t>(k)] = gm.step(dt, rng);
  const Moments m = moments(x);
  const double phi = std::exp(-dt / tau);
  // AR(1): effective sample count of the mean and of the variance.
  const double n_mean = n * (1.0 - phi) / (1.0 + phi), n_var = n * (1.0 - phi * phi) / (1.0 + phi * phi);
  EXPECT_NEAR(m.mean, 0.0, 5.0 * sigma / std::sqrt(n_mean));
  EXPECT_NEAR(m.sigma, sigma, 0.05 * sigma);
  EXPECT_NEAR(m.sigma, sigma, 5.0 * sigma / std::sqrt(2.0 * n_var));
  // Correlation time from the lag-1 autocorrelation: rho1 = exp(-dt / tau).
  const double tau_est = -dt / std::log(m.rho1);
  EXPECT_NEAR(tau_est, tau, 0.05 * tau);
  EXPECT_NEAR(m.rho1, phi, 5.0 * std::sqrt((1.0 - phi * phi) / n));
}

// The exact discretisation: the steady-state sigma does not depend on the step, even an irregular
// one (the 6- and 7-tick intervals of a 16 Hz channel on a 100 Hz base), and starts there.
TEST(GaussMarkov, IsStationaryAtAnyStep) {
  const double sigma = 1.0, tau = 0.5;
  const int runs = 20000;
  for (const double dt : {0.06, 0.07, 1.3}) {
    double var_start = 0.0, var_end = 0.0;
    for (int r = 0; r < runs; ++r) {
      GaussMarkov gm{sigma, tau};
      Rng rng(derive_seed(99, static_cast<std::uint64_t>(r)));
      gm.start(rng);
      var_start += gm.x * gm.x / runs;
      for (int k = 0; k < 5; ++k) gm.step(dt, rng);
      var_end += gm.x * gm.x / runs;
    }
    // The standard error of a variance from n normal draws is sigma^2 sqrt(2 / n).
    EXPECT_NEAR(var_start, sigma * sigma, 5.0 * std::sqrt(2.0 / runs)) << dt;
    EXPECT_NEAR(var_end, sigma * sigma, 5.0 * std::sqrt(2.0 / runs)) << dt;
  }
}

// The turn-on bias and the scale-factor error are one draw per run: across runs, their spread is
// the spec's sigma; within a run, constant.
TEST(PerRunDraws, HaveTheSpecSigmaAcrossRuns) {
  ChannelSpec c = noise_only(0.0);
  c.bias_sigma = 0.3;
  c.scale_sigma = 0.01;
  const int runs = 20000;
  std::vector<double> bias(runs), scale(runs);
  for (int r = 0; r < runs; ++r) {
    const ChannelPipeline p(c, false, derive_seed(1234, static_cast<std::uint64_t>(r)));
    bias[static_cast<size_t>(r)] = p.turn_on_bias();
    scale[static_cast<size_t>(r)] = p.scale_error();
  }
  const Moments b = moments(bias), s = moments(scale);
  EXPECT_NEAR(b.mean, 0.0, 5.0 * 0.3 / std::sqrt(runs));
  EXPECT_NEAR(b.sigma, 0.3, 0.05 * 0.3);
  EXPECT_NEAR(s.mean, 0.0, 5.0 * 0.01 / std::sqrt(runs));
  EXPECT_NEAR(s.sigma, 0.01, 0.05 * 0.01);
  // Independent of each other (their own streams).
  double cross = 0.0;
  for (int r = 0; r < runs; ++r) cross += bias[static_cast<size_t>(r)] * scale[static_cast<size_t>(r)] / (0.3 * 0.01 * runs);
  EXPECT_NEAR(cross, 0.0, 5.0 / std::sqrt(runs));
  ChannelPipeline p(c, false, 77);
  bool ok = false;
  const double y0 = p.sample(2.0, 0.0, NoFault{}, &ok);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(p.sample(2.0, 0.01, NoFault{}, &ok), y0);
  EXPECT_DOUBLE_EQ(y0, 2.0 * (1.0 + p.scale_error()) + p.turn_on_bias());
}

}  // namespace sensor_noise_test
}  // namespace fdi
