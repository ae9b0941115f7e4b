// The deterministic stages of a sensor channel, each alone: first-order lag, pure delay,
// quantisation, saturation and wrapping, the sample clock, and their order in the pipeline.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "fdi/models/constants.hpp"
#include "fdi/models/sensors/channel_pipeline.hpp"
#include "fdi/models/sensors/first_order_lag.hpp"
#include "fdi/models/sensors/pure_delay.hpp"
#include "fdi/models/sensors/quantise_saturate.hpp"
#include "fdi/models/sensors/sample_clock.hpp"

namespace fdi {
namespace sensor_stages_test {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A ramp u = c t is followed, from equilibrium at u(0) = 0, by y = c (t - T (1 - e^{-t/T})): the
// ODE's closed-form solution, which the first-order-hold discretisation must give exactly, at any
// step, also an irregular one.
TEST(FirstOrderLag, FollowsARampExactlyAtAnyStep) {
  const double T = 0.5, c = 3.0;
  FirstOrderLag lag{T};
  lag.start(0.0);
  double t = 0.0;
  for (double dt : {0.0625, 0.0625, 0.07, 0.3, 0.01, 1.0, 0.125}) {
    t += dt;
    const double y = lag.step(c * t, dt);
    EXPECT_NEAR(y, c * (t - T * (1.0 - std::exp(-t / T))), 1e-12) << "t = " << t;
  }
}

// A constant input after a jump: the step response 1 - e^{-t/T} once the jump is behind (the
// first interval sees the jump as a ramp over one sample, by construction of the hold).
TEST(FirstOrderLag, ConvergesToAConstantWithItsTimeConstant) {
  const double T = 0.2, dt = 0.01;
  FirstOrderLag lag{T};
  lag.start(0.0);
  lag.step(1.0, dt);
  const double y1 = lag.y;
  EXPECT_NEAR(y1, 1.0 - T * (1.0 - std::exp(-dt / T)) / dt, 1e-14);
  double y = y1;
  for (int k = 1; k <= 50; ++k) {
    y = lag.step(1.0, dt);
    EXPECT_NEAR(1.0 - y, (1.0 - y1) * std::exp(-k * dt / T), 1e-14);
  }
  FirstOrderLag held{T};
  held.start(2.5);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(held.step(2.5, dt), 2.5);
}

TEST(PureDelay, ReturnsTheSamplePushedNSamplesEarlier) {
  PureDelay d(3);
  std::vector<double> out;
  for (int k = 0; k < 8; ++k) out.push_back(d.push({static_cast<double>(k + 10), k != 5}).value);
  // Before the line has filled, the first value is repeated.
  EXPECT_EQ(out, (std::vector<double>{10, 10, 10, 10, 11, 12, 13, 14}));
  PureDelay v(2);
  bool valid[6];
  for (int k = 0; k < 6; ++k) valid[k] = v.push({1.0, k != 1}).valid;
  EXPECT_TRUE(valid[0] && valid[1] && valid[2] && valid[4] && valid[5]);
  EXPECT_FALSE(valid[3]);  // the lost sample 1 comes out two pushes later
  PureDelay none(0);
  EXPECT_EQ(none.push({7.0, true}).value, 7.0);
}

TEST(Quantise, RoundsToTheNearestStepHalfEven) {
  EXPECT_EQ(quantise(0.26, 0.1), 0.1 * 3);
  EXPECT_EQ(quantise(-0.26, 0.1), -0.1 * 3);
  EXPECT_EQ(quantise(2.5, 1.0), 2.0);
  EXPECT_EQ(quantise(3.5, 1.0), 4.0);
  EXPECT_EQ(quantise(1.234567, 0.0), 1.234567);
  EXPECT_TRUE(std::isnan(quantise(kNaN, 0.1)));
  // The error is at most half a step.
  for (double x = -3.0; x < 3.0; x += 0.0137) EXPECT_LE(std::abs(quantise(x, 0.25) - x), 0.125 + 1e-15);
}

TEST(Saturate, ClampsToTheRangeAndKeepsNaN) {
  const ChannelRange r{-1.0, 2.0};
  EXPECT_EQ(saturate(5.0, r), 2.0);
  EXPECT_EQ(saturate(-5.0, r), -1.0);
  EXPECT_EQ(saturate(0.5, r), 0.5);
  EXPECT_TRUE(std::isnan(saturate(kNaN, r)));
}

TEST(WrapAngle, MapsOntoMinusPiPi) {
  EXPECT_EQ(wrap_angle(0.3), 0.3);
  EXPECT_EQ(wrap_angle(kPi), kPi);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-15);
  EXPECT_NEAR(wrap_angle(kPi + 0.1), -kPi + 0.1, 1e-14);
  EXPECT_NEAR(wrap_angle(-kPi - 0.1), kPi - 0.1, 1e-14);
  EXPECT_NEAR(wrap_angle(7 * kPi + 0.2), -kPi + 0.2, 1e-13);
  EXPECT_TRUE(std::isnan(wrap_angle(kNaN)));
}

// Ticks of a 100 Hz base as k / 100.
std::vector<int> sample_ticks(double rate_hz, int ticks, std::vector<double>* intervals = nullptr) {
  SampleClock clock(rate_hz);
  std::vector<int> out;
  for (int k = 0; k < ticks; ++k) {
    if (clock.due(k / 100.0)) {
      out.push_back(k);
      if (intervals) intervals->push_back(clock.interval_s());
    }
  }
  return out;
}

TEST(SampleClock, TakesEachSampleAtTheFirstTickAtOrAfterItsInstant) {
  // 16 Hz on 100 Hz: sample n at ceil(6.25 n) ticks: 0, 7, 13, 19, 25, 32, ...
  const auto ticks = sample_ticks(16.0, 101);
  ASSERT_EQ(ticks.size(), 17u);  // one second, both ends included
  for (size_t n = 0; n < ticks.size(); ++n)
    EXPECT_EQ(ticks[n], static_cast<int>(std::ceil(6.25 * static_cast<double>(n)))) << n;
  EXPECT_EQ(sample_ticks(50.0, 10), (std::vector<int>{0, 2, 4, 6, 8}));
  EXPECT_EQ(sample_ticks(100.0, 4), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(sample_ticks(2.0, 120), (std::vector<int>{0, 50, 100}));
  std::vector<double> dt;
  sample_ticks(8.0, 30, &dt);
  // 8 Hz: ticks 0, 13, 25 -> intervals 0, 0.13, 0.12 s.
  ASSERT_EQ(dt.size(), 3u);
  EXPECT_EQ(dt[0], 0.0);
  EXPECT_NEAR(dt[1], 0.13, 1e-12);
  EXPECT_NEAR(dt[2], 0.12, 1e-12);
}

// Ticks written as decimal text are slightly off their instants; the clock must not slip a tick.
TEST(SampleClock, ToleratesTicksOffByRounding) {
  SampleClock clock(50.0);
  int samples = 0;
  for (int k = 0; k < 1000; ++k) {
    const double t = k * 0.01 + ((k % 2) ? 1e-13 : -1e-13);
    samples += clock.due(t);
  }
  EXPECT_EQ(samples, 500);
}

ChannelSpec plain_channel() {
  ChannelSpec c;
  c.rate_hz = 100.0;
  c.range = {-100.0, 100.0};
  return c;
}

// Scale, then the bias, then the fault, then quantisation and saturation: checked on one channel
// with a known scale error and turn-on bias read back from the pipeline.
TEST(ChannelPipeline, AppliesTheStagesInOrder) {
  ChannelSpec c = plain_channel();
  c.scale_sigma = 0.01;
  c.bias_sigma = 0.5;
  c.quantum = 0.25;
  ChannelPipeline p(c, false, 42);
  const double k = p.scale_error(), b = p.turn_on_bias();
  ASSERT_NE(k, 0.0);
  ASSERT_NE(b, 0.0);
  bool ok = false;
  const double x = 10.0;
  double seen_by_fault = kNaN;
  const double y = p.sample(x, 0.0, [&](double v, bool*) { seen_by_fault = v; return 2.0 * v; }, &ok);
  EXPECT_TRUE(ok);
  EXPECT_DOUBLE_EQ(seen_by_fault, x * (1.0 + k) + b);  // the fault sees scale and bias
  EXPECT_EQ(y, quantise(2.0 * (x * (1.0 + k) + b), 0.25));
  // Beyond the range: saturated after quantisation, and still valid (a real sensor reads full scale).
  EXPECT_EQ(p.sample(1e6, 0.01, NoFault{}, &ok), 100.0);
  EXPECT_TRUE(ok);
}

TEST(ChannelPipeline, LostSamplesAreNaNAndTheLagResumesWhereItWas) {
  ChannelSpec c = plain_channel();
  c.lag_s = 0.1;
  ChannelPipeline p(c, false, 1);
  FirstOrderLag reference{0.1};
  reference.start(1.0);
  bool ok = false;
  EXPECT_EQ(p.sample(1.0, 0.0, NoFault{}, &ok), 1.0);
  EXPECT_NEAR(p.sample(2.0, 0.01, NoFault{}, &ok), reference.step(2.0, 0.01), 1e-15);
  auto lose = [](double, bool* valid) {
    *valid = false;
    return kNaN;
  };
  EXPECT_TRUE(std::isnan(p.sample(3.0, 0.01, lose, &ok)));
  EXPECT_FALSE(ok);
  EXPECT_TRUE(std::isnan(p.sample(4.0, 0.01, lose, &ok)));
  // Back: the lag steps once over the 0.03 s since its last valid input.
  EXPECT_NEAR(p.sample(5.0, 0.01, NoFault{}, &ok), reference.step(5.0, 0.03), 1e-15);
  EXPECT_TRUE(ok);
  // A NaN from upstream (a lost probe feeding a computed speed) is a lost sample too.
  EXPECT_TRUE(std::isnan(p.sample(kNaN, 0.01, NoFault{}, &ok)));
  EXPECT_FALSE(ok);
}

TEST(ChannelPipeline, DelaysByWholeSamplesOfItsOwnRate) {
  ChannelSpec c = plain_channel();
  c.rate_hz = 16.0;
  c.delay_s = 0.13;  // 2.08 samples -> 2
  EXPECT_EQ(delay_samples(c), 2);
  ChannelPipeline p(c, false, 1);
  bool ok = false;
  std::vector<double> out;
  for (int k = 0; k < 5; ++k) out.push_back(p.sample(k, 0.0625, NoFault{}, &ok));
  EXPECT_EQ(out, (std::vector<double>{0, 0, 0, 1, 2}));
}

TEST(ChannelPipeline, CircularChannelsWrapInsteadOfSaturating) {
  ChannelSpec c = plain_channel();
  c.range = {-kPi / 2, kPi / 2};
  ChannelPipeline heading(c, true, 1), pitch(c, false, 1);
  bool ok = false;
  EXPECT_NEAR(heading.sample(kPi + 0.1, 0.0, NoFault{}, &ok), -kPi + 0.1, 1e-14);
  EXPECT_EQ(pitch.sample(kPi + 0.1, 0.0, NoFault{}, &ok), kPi / 2);
}

TEST(ChannelSpec, RefusesWhatThePipelineCannotRun) {
  std::string why;
  ChannelSpec c = plain_channel();
  EXPECT_TRUE(c.is_valid(&why)) << why;
  c.gm_sigma = 1.0;
  EXPECT_FALSE(c.is_valid(&why));
  EXPECT_EQ(why, "a Gauss-Markov bias (gm_sigma > 0) needs a correlation time gm_tau_s > 0");
  c = plain_channel();
  c.delay_s = 1.0;  // 100 samples
  EXPECT_FALSE(c.is_valid(&why));
  EXPECT_EQ(why, "delay_s = 1 is 100 samples at 100 Hz; at most 64 are held");
  c = plain_channel();
  c.range = {1.0, 1.0};
  EXPECT_FALSE(c.is_valid(&why));
  c = plain_channel();
  c.noise_sigma = -1.0;
  EXPECT_FALSE(c.is_valid(&why));
  EXPECT_EQ(why, "noise_sigma must be finite and >= 0, got -1");
  c = plain_channel();
  c.rate_hz = 0.0;
  EXPECT_FALSE(c.is_valid(&why));
}

}  // namespace sensor_stages_test
}  // namespace fdi
