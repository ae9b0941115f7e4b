// The whole suite on a flight: each channel's own rate with sample-and-hold and the fresh flag,
// validity, reproducibility from the run seed (same seed -> same frames, a fault case changes only
// its signals), the error budget, and the refusal of a suite that cannot run.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>

#include "fdi/models/constants.hpp"
#include "fdi/models/sensors/error_budget.hpp"
#include "fdi/models/sensors/sensor_suite.hpp"
#include "sensor_test_flight.hpp"

namespace fdi {
namespace sensor_suite_test {

TEST(SensorSuite, EachChannelRefreshesAtItsOwnRateAndHoldsInBetween) {
  const auto& f = test::sensor_test_flight();
  const SensorSuiteSpec spec;  // the default suite: 50, 16, 8, 5 and 2 Hz channels on 100 Hz
  SensorSuite suite(spec, sensor_geometry(f.spec.aircraft), f.spec.rate_hz, 1);
  std::array<int, kSignalCount> fresh{};
  MeasurementFrame previous;
  bool first = true;
  int ticks = 0;
  ASSERT_FALSE(f.truth.samples.empty());
  EXPECT_EQ(f.truth.samples.front().t, 0.0);
  for (const TruthSample& s : f.truth.samples) {
    if (s.t > 5.0 + 1e-9) break;
    const MeasurementFrame& m = suite.step(s);
    ++ticks;
    EXPECT_EQ(m.t, s.t);
    for (int sig = 0; sig < kSignalCount; ++sig) {
      EXPECT_TRUE(m.flags[sig] & kValid) << signal_name(sig);
      if (m.flags[sig] & kFresh) {
        ++fresh[sig];
      } else {
        ASSERT_FALSE(first) << "every channel delivers a sample on the first tick";
        EXPECT_EQ(m.value[sig], previous.value[sig]) << signal_name(sig) << " is held";
      }
    }
    previous = m;
    first = false;
  }
  ASSERT_EQ(ticks, 501);
  for (int sig = 0; sig < kSignalCount; ++sig) {
    const double rate = spec.channel(signal_channel(sig)).rate_hz;
    EXPECT_EQ(fresh[sig], static_cast<int>(std::lround(5.0 * rate)) + 1) << signal_name(sig);
  }
}

TEST(SensorSuite, SameSeedSameFramesOtherSeedOtherFrames) {
  const auto& f = test::sensor_test_flight();
  const SensorGeometry g = sensor_geometry(f.spec.aircraft);
  const SensorSuiteSpec spec;
  SensorSuite a(spec, g, 100.0, 2024), b(spec, g, 100.0, 2024), c(spec, g, 100.0, 2025);
  std::array<int, kSignalCount> differ{};
  for (const TruthSample& s : f.truth.samples) {
    const MeasurementFrame fa = a.step(s);
    const MeasurementFrame& fb = b.step(s);
    const MeasurementFrame& fc = c.step(s);
    EXPECT_EQ(fa.value, fb.value);
    EXPECT_EQ(fa.flags, fb.flags);
    for (int sig = 0; sig < kSignalCount; ++sig) differ[sig] += fa.value[sig] != fc.value[sig];
  }
  // Every signal has a random error in the default suite (the speeds through their probes).
  for (int sig = 0; sig < kSignalCount; ++sig) EXPECT_GT(differ[sig], 0) << signal_name(sig);
}

// Common random numbers: the fault streams hang from their own seed, so a faulty run and its
// fault-free twin share every sensor draw and differ only where the fault acts.
TEST(SensorSuite, AFaultChangesOnlyItsOwnSignals) {
  const auto& f = test::sensor_test_flight();
  const SensorGeometry g = sensor_geometry(f.spec.aircraft);
  FaultSpec noise;
  noise.channel = Channel::alpha;
  noise.sensors = {false, true, false};
  noise.type = FaultType::extra_noise;
  noise.sigma = 0.01;
  noise.onset_s = 1.0;
  FaultCase fc;
  fc.name = "alpha2-noise";
  fc.max_detection_time_s = 1.0;
  fc.faults = {noise};
  SensorSuite faulty({}, g, 100.0, 9, fc), clean({}, g, 100.0, 9);
  int changed = 0;
  for (const TruthSample& s : f.truth.samples) {
    const MeasurementFrame m = faulty.step(s);
    const MeasurementFrame& c = clean.step(s);
    for (int sig = 0; sig < kSignalCount; ++sig) {
      if (sig == signal_index(Channel::alpha, 1) && s.t >= 1.0) {
        changed += m.value[sig] != c.value[sig];
        continue;
      }
      EXPECT_EQ(m.value[sig], c.value[sig]) << signal_name(sig) << " at " << s.t;
    }
  }
  EXPECT_GT(changed, 100);
}

// A lost sample: NaN, kValid cleared, still flagged fresh (a new, invalid sample arrived); the
// unit's computed speeds follow their lost probe.
TEST(SensorSuite, ALostProbeIsInvalidAndSoAreItsUnitsSpeeds) {
  const auto& f = test::sensor_test_flight();
  FaultSpec loss;
  loss.channel = Channel::pt;
  loss.sensors = {false, false, true};
  loss.type = FaultType::loss;
  loss.onset_s = 3.0;
  loss.end_s = 4.0;
  FaultCase fc;
  fc.name = "pt3-lost";
  fc.max_detection_time_s = 1.0;
  fc.faults = {loss};
  SensorSuite suite({}, sensor_geometry(f.spec.aircraft), 100.0, 1, fc);
  for (const TruthSample& s : f.truth.samples) {
    const MeasurementFrame& m = suite.step(s);
    const int pt3 = signal_index(Channel::pt, 2);
    // Pt refreshes at 8 Hz: it is lost from its first sample at or after 3 s to its first after 4 s.
    const bool lost = std::isnan(m.value[pt3]);
    EXPECT_EQ(lost, !(m.flags[pt3] & kValid));
    if (s.t < 3.0 || s.t > 4.2) {
      EXPECT_FALSE(lost) << s.t;
    }
    if (s.t > 3.2 && s.t < 4.0) {
      EXPECT_TRUE(lost) << s.t;
      for (const Channel c : {Channel::vtas, Channel::cas, Channel::mach}) {
        EXPECT_FALSE(m.valid(c, 2)) << channel_name(c);
        EXPECT_TRUE(m.valid(c, 0) && m.valid(c, 1));
      }
    }
    if (m.fresh(Channel::pt, 2) && s.t > 3.0 && s.t < 4.0) {
      EXPECT_TRUE(lost);
    }
  }
}

TEST(SensorSuite, RefusesASpecItCannotRun) {
  SensorSuiteSpec spec;
  spec.air_data.alpha.rate_hz = 200.0;
  try {
    SensorSuite suite(spec, SensorGeometry{}, 100.0, 1);
    FAIL() << "a 200 Hz channel on a 100 Hz base was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "sensor suite: alpha samples at 200 Hz, above the base rate of 100 Hz");
  }
  spec = SensorSuiteSpec{};
  spec.iru.gyro.rate_hz = 100.0;
  std::string why;
  EXPECT_FALSE(spec.is_valid(&why));
  EXPECT_EQ(why, "iru: the accelerometers (50 Hz) and the gyros (100 Hz) of one IRU sample together");
  spec = SensorSuiteSpec{};
  spec.air_data.tt.gm_sigma = 1.0;
  EXPECT_FALSE(spec.is_valid(&why));
  EXPECT_EQ(why, "air_data.tt: a Gauss-Markov bias (gm_sigma > 0) needs a correlation time gm_tau_s > 0");
  EXPECT_TRUE(SensorSuiteSpec{}.is_valid(&why)) << why;
}

TEST(SensorSuiteSpec, MapsEveryChannelToItsGroup) {
  SensorSuiteSpec spec;
  EXPECT_EQ(&spec.channel(Channel::fy), &spec.iru.accelerometer);
  EXPECT_EQ(&spec.channel(Channel::r), &spec.iru.gyro);
  EXPECT_EQ(&spec.channel(Channel::theta), &spec.iru.attitude);
  EXPECT_EQ(&spec.channel(Channel::gps_vd), &spec.gps.velocity);
  EXPECT_EQ(&spec.channel(Channel::gps_h), &spec.gps.altitude);
  EXPECT_EQ(&spec.channel(Channel::eng_mach), &spec.engine.mach);
  EXPECT_EQ(&spec.channel(Channel::cas), &spec.air_data.cas);
  const ChannelRanges r = spec.ranges();
  EXPECT_EQ(r[static_cast<int>(Channel::psi)].max, kPi);
  EXPECT_EQ(r[static_cast<int>(Channel::theta)].max, spec.iru.attitude.range.max);
  EXPECT_EQ(r[static_cast<int>(Channel::alpha)].max, 30.0 * kDegToRad);
}

TEST(ErrorBudget, CarriesTheSimulatedNumbersAndTheNominalArms) {
  const auto& f = test::sensor_test_flight();
  const SensorSuiteSpec spec;
  const SensorGeometry g = sensor_geometry(f.spec.aircraft);
  const SensorErrorBudget b = error_budget(spec, g, 100.0);
  EXPECT_EQ(b.base_rate_hz, 100.0);
  EXPECT_EQ(b[Channel::alpha].noise_sigma, spec.air_data.alpha.noise_sigma);
  EXPECT_EQ(b[Channel::alpha].rate_hz, 16.0);
  EXPECT_EQ(b[Channel::fx].bias_sigma, std::hypot(spec.iru.accelerometer.bias_sigma, spec.iru.accelerometer.gm_sigma));
  EXPECT_EQ(b[Channel::fx].bias_tau_s, 600.0);
  EXPECT_EQ(b[Channel::ps].bias_tau_s, 0.0);  // a constant bias
  EXPECT_EQ(b[Channel::q].misalignment_rad, spec.iru.misalignment_sigma_rad);
  EXPECT_EQ(b[Channel::alpha].misalignment_rad, 0.0);
  EXPECT_EQ(b[Channel::tt].lag_s, 0.5);
  EXPECT_EQ(b[Channel::gps_h].bias_sigma, 10.0);
  EXPECT_EQ(b.range[static_cast<int>(Channel::pt)].max, 200000.0);
  EXPECT_EQ(b.iru_arm_body_m, g.iru_arm_body_m);
  EXPECT_EQ(b.aoa_vane_arms_body_m[1], g.aoa_vane_arm_body_m[1]);
  EXPECT_NEAR((b.aoa_vane_arm_body_m - (g.aoa_vane_arm_body_m[0] + g.aoa_vane_arm_body_m[1] + g.aoa_vane_arm_body_m[2]) / 3.0).norm(), 0.0, 1e-12);
  EXPECT_EQ(b.tat_recovery_factor, 1.0);
  SensorSuiteSpec delayed;
  delayed.gps.velocity.delay_s = 0.25;  // 1.25 samples at 5 Hz -> 1, as simulated
  EXPECT_DOUBLE_EQ(error_budget(delayed, g, 100.0)[Channel::gps_vn].delay_s, 0.2);
}

}  // namespace sensor_suite_test
}  // namespace fdi
