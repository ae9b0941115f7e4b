// R from the budget: V_TAS's variance propagated from ps, pt, tt against the sensor suite's own
// propagation (adiru_speed_sigmas), the lag's noise factor against white noise run through the
// simulated lag (models' FirstOrderLag), and the sum of the terms.
#include <gtest/gtest.h>

#include <cmath>

#include "fdi/estimators/measurement_noise.hpp"
#include "fdi/models/random.hpp"
#include "fdi/models/sensors/error_budget.hpp"
#include "fdi/models/sensors/first_order_lag.hpp"

namespace fdi {
namespace measurement_noise_test {

TEST(MeasurementNoise, VtasVarianceMatchesTheSuitesPropagation) {
  AirDataSpec spec;  // the default suite's probes
  spec.tt.lag_s = 0.0;
  SensorErrorBudget b;
  b.channel[static_cast<int>(Channel::ps)].noise_sigma = spec.ps.noise_sigma;
  b.channel[static_cast<int>(Channel::pt)].noise_sigma = spec.pt.noise_sigma;
  b.channel[static_cast<int>(Channel::tt)].noise_sigma = spec.tt.noise_sigma;
  for (const auto& [ps, pt, tt] : {std::tuple{23842.0, 36343.0, 246.8}, std::tuple{84307.0, 89800.0, 285.0}}) {
    const double s = adiru_speed_sigmas(spec, ps, pt, tt).vtas_mps;
    EXPECT_NEAR(std::sqrt(vtas_variance(b, ps, pt, tt)), s, 1e-6 * s) << ps;
  }
}

TEST(MeasurementNoise, VarianceSumsNoiseBiasScaleQuantisationAndMisalignment) {
  ChannelErrorSpec s;
  s.noise_sigma = 0.1;
  s.bias_sigma = 0.2;
  s.scale_sigma = 0.01;
  s.quantum = 0.3;
  s.misalignment_rad = 0.05;
  EXPECT_NEAR(measurement_variance(s, 10.0), 0.01 + 0.04 + 0.01 + 0.09 / 12, 1e-15);
  EXPECT_NEAR(measurement_variance(s, 10.0, true), 0.01 + 0.04 + 0.01 + 0.09 / 12 + 0.0025, 1e-15);
}

TEST(MeasurementNoise, LagFactorMatchesWhiteNoiseThroughTheSimulatedLag) {
  for (const auto& [rate, lag] : {std::pair{2.0, 0.5}, std::pair{16.0, 0.05}, std::pair{8.0, 1.0}}) {
    ChannelErrorSpec s;
    s.rate_hz = rate;
    s.lag_s = lag;
    FirstOrderLag f{lag};
    Rng rng(derive_seed(9, "lag"));
    f.start(0.0);
    const int n = 200000;
    double sum2 = 0.0;
    for (int k = 0; k < n; ++k) {
      const double y = f.step(rng.normal(), 1.0 / rate);
      if (k > 100) sum2 += y * y;
    }
    const double var = sum2 / (n - 101);
    // the output is correlated: 5 % is many standard errors of its variance here
    EXPECT_NEAR(var, lag_noise_factor(s), 0.05 * lag_noise_factor(s)) << rate << " Hz, " << lag << " s";
  }
  EXPECT_EQ(lag_noise_factor(ChannelErrorSpec{}), 1.0);
}

}  // namespace measurement_noise_test
}  // namespace fdi
