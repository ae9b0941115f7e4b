// Each fault type's signature, checked on the injector's output against a property computed
// independently of its equation: the slope of a ramp by finite differences, the period and peaks
// of a sine, the hold of a freeze, the pattern of an intermittent loss; onset, end and residual
// bias; several faults on one signal; the untouched signals.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fault_test_support.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/faults/fault_injector.hpp"

namespace fdi {
namespace fault_signature_test {

using test::fault_test_ranges;
using test::one_fault;
using test::run_constant;
using test::run_signal;

constexpr double kAoaRateHz = 16.0;  // the AoA vane's rate (docs/reference-data.md)
const int kAlpha1 = signal_index(Channel::alpha, 0);

FaultSpec alpha_fault(FaultType type, double onset_s = 10.0) {
  FaultSpec f;
  f.channel = Channel::alpha;
  f.sensors = {true, false, false};
  f.type = type;
  f.onset_s = onset_s;
  return f;
}

double ramp_truth(double t) { return (2.0 + 0.1 * t) * kDegToRad; }

TEST(FaultRunaway, SlopeIsTheRateFromOnset) {
  FaultSpec f = alpha_fault(FaultType::runaway);
  f.rate = 2.0 * kDegToRad;
  f.saturate = false;
  FaultInjector inj(one_fault(f), fault_test_ranges(), 1);
  const auto s = run_constant(inj, kAlpha1, 0.0, 20.0, kAoaRateHz, 3.0 * kDegToRad);
  for (std::size_t k = 1; k < s.size(); ++k) {
    if (s[k].t < 10.0) {
      EXPECT_EQ(s[k].value, 3.0 * kDegToRad) << "before onset, t = " << s[k].t;
    } else if (s[k - 1].t >= 10.0) {
      const double slope = (s[k].value - s[k - 1].value) / (s[k].t - s[k - 1].t);
      EXPECT_NEAR(slope, f.rate, 1e-9 * f.rate) << "t = " << s[k].t;
    }
  }
  // Anchored at the onset: the offset is rate x (t - onset), not rate x (t - first sample).
  EXPECT_NEAR(s.back().value - 3.0 * kDegToRad, f.rate * 10.0, 1e-12);
}

TEST(FaultRunaway, StopsAtTheRangeLimit) {
  const ChannelRanges ranges = fault_test_ranges();
  for (const double sign : {+1.0, -1.0}) {
    FaultSpec f = alpha_fault(FaultType::runaway);
    f.rate = sign * 10.0 * kDegToRad;
    FaultInjector inj(one_fault(f), ranges, 1);
    const auto s = run_constant(inj, kAlpha1, 0.0, 20.0, kAoaRateHz, 3.0 * kDegToRad);
    const double limit = sign > 0 ? ranges[0].max : ranges[0].min;
    // 3 deg runs to +30 deg in 2.7 s, to -10 deg in 1.3 s.
    const double t_limit = 10.0 + (limit - 3.0 * kDegToRad) / f.rate;
    for (const auto& x : s) {
      if (x.t >= t_limit + 1e-9) {
        EXPECT_EQ(x.value, limit) << "t = " << x.t;
      } else if (x.t >= 10.0) {
        EXPECT_GT(sign * (limit - x.value), -1e-15) << "t = " << x.t;
        EXPECT_NEAR(x.value, 3.0 * kDegToRad + f.rate * (x.t - 10.0), 1e-12);
      }
    }
  }
}

TEST(FaultDrift, IsNotSaturatedByTheFault) {
  FaultSpec f = alpha_fault(FaultType::drift);
  f.rate = 10.0 * kDegToRad;
  FaultInjector inj(one_fault(f), fault_test_ranges(), 1);
  const auto s = run_constant(inj, kAlpha1, 0.0, 20.0, kAoaRateHz, 3.0 * kDegToRad);
  EXPECT_NEAR(s.back().value, 103.0 * kDegToRad, 1e-12);  // beyond the 30 deg limit
}

TEST(FaultOscillation, LiquidAddsASineOfTheGivenPeriodAndAmplitude) {
  FaultSpec f = alpha_fault(FaultType::oscillation);
  f.amplitude = 1.0 * kDegToRad;
  f.frequency_hz = 0.5;  // period 2 s: 32 samples at 16 Hz, quarter period on a sample
  FaultInjector inj(one_fault(f), fault_test_ranges(), 1);
  const auto s = run_signal(inj, kAlpha1, 0.0, 20.0, kAoaRateHz, ramp_truth);
  const std::size_t period = 32;
  double peak = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double offset = s[k].value - ramp_truth(s[k].t);
    if (s[k].t < 10.0) {
      EXPECT_EQ(offset, 0.0);
      continue;
    }
    peak = std::max(peak, std::abs(offset));
    if (k + period < s.size()) {
      EXPECT_NEAR(s[k + period].value - ramp_truth(s[k + period].t), offset, 1e-12) << "t = " << s[k].t;
      // Half a period later: the opposite value.
      EXPECT_NEAR(s[k + period / 2].value - ramp_truth(s[k + period / 2].t), -offset, 1e-12);
    }
    const double tau = s[k].t - 10.0;
    if (std::abs(tau - 0.5) < 1e-9) { EXPECT_NEAR(offset, f.amplitude, 1e-12); }   // T/4
    if (std::abs(tau - 1.5) < 1e-9) { EXPECT_NEAR(offset, -f.amplitude, 1e-12); }  // 3T/4
    if (std::abs(tau) < 1e-9) { EXPECT_NEAR(offset, 0.0, 1e-15); }                // starts at 0
  }
  EXPECT_NEAR(peak, f.amplitude, 1e-12);
}

TEST(FaultOscillation, PhaseShiftsTheStart) {
  FaultSpec f = alpha_fault(FaultType::oscillation);
  f.amplitude = 1.0 * kDegToRad;
  f.frequency_hz = 0.5;
  f.phase_rad = kPi / 2;
  FaultInjector inj(one_fault(f), fault_test_ranges(), 1);
  bool valid = true;
  EXPECT_NEAR(inj.apply(kAlpha1, 10.0, 0.0, &valid), f.amplitude, 1e-15);  // cos: starts at +A
}

TEST(FaultOscillation, SolidReplacesTheSignalAroundItsValueAtOnset) {
  FaultSpec f = alpha_fault(FaultType::oscillation);
  f.amplitude = 1.0 * kDegToRad;
  f.frequency_hz = 0.5;
  f.solid = true;
  FaultInjector inj(one_fault(f), fault_test_ranges(), 1);
  const auto s = run_signal(inj, kAlpha1, 0.0, 20.0, kAoaRateHz, ramp_truth);
  const double at_onset = ramp_truth(10.0);
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s[k].t < 10.0) continue;
    // The live signal (a ramp) no longer shows: the output repeats exactly every period.
    if (k + 32 < s.size()) { EXPECT_NEAR(s[k + 32].value, s[k].value, 1e-12); }
    const double tau = s[k].t - 10.0;
    if (std::abs(tau) < 1e-9) { EXPECT_DOUBLE_EQ(s[k].value, at_onset); }
    if (std::abs(tau - 0.5) < 1e-9) { EXPECT_NEAR(s[k].value, at_onset + f.amplitude, 1e-12); }
  }
}

TEST(FaultStuck, HoldsTheValueAtOnset) {
  FaultInjector inj(one_fault(alpha_fault(FaultType::stuck, 10.0)), fault_test_ranges(), 1);
  const auto s = run_signal(inj, kAlpha1, 0.0, 20.0, kAoaRateHz, ramp_truth);
  for (const auto& x : s) EXPECT_EQ(x.value, ramp_truth(std::min(x.t, 10.0))) << "t = " << x.t;
}

TEST(FaultStuck, HoldsTheFirstSampleAfterAnOnsetBetweenSamples) {
  // Onset between two samples of the 16 Hz vane: the vane freezes at its next reading.
  FaultInjector inj(one_fault(alpha_fault(FaultType::stuck, 10.01)), fault_test_ranges(), 1);
  const auto s = run_signal(inj, kAlpha1, 0.0, 20.0, kAoaRateHz, ramp_truth);
  EXPECT_EQ(s.back().value, ramp_truth(10.0625));
}

TEST(FaultStuck, HoldsAGivenValue) {
  FaultSpec f = alpha_fault(FaultType::stuck);
  f.stuck_value = 4.2 * kDegToRad;  // Lufthansa 1829, AoA 1
  FaultInjector inj(one_fault(f), fault_test_ranges(), 1);
  const auto s = run_signal(inj, kAlpha1, 0.0, 20.0, kAoaRateHz, ramp_truth);
  for (const auto& x : s) EXPECT_EQ(x.value, x.t < 10.0 ? ramp_truth(x.t) : 4.2 * kDegToRad);
}

TEST(FaultBias, IsAJumpAtOnset) {
  FaultSpec f = alpha_fault(FaultType::bias);
  f.amplitude = -2.0 * kDegToRad;
  FaultInjector inj(one_fault(f), fault_test_ranges(), 1);
  const auto s = run_signal(inj, kAlpha1, 0.0, 20.0, kAoaRateHz, ramp_truth);
  for (const auto& x : s)
    EXPECT_NEAR(x.value - ramp_truth(x.t), x.t < 10.0 ? 0.0 : f.amplitude, 1e-15) << "t = " << x.t;
}

TEST(FaultScaleFactor, MultipliesTheSample) {
  FaultSpec f = alpha_fault(FaultType::scale_factor);
  f.scale = 1.05;
  FaultInjector inj(one_fault(f), fault_test_ranges(), 1);
  const auto s = run_signal(inj, kAlpha1, 0.0, 20.0, kAoaRateHz, ramp_truth);
  for (const auto& x : s) EXPECT_DOUBLE_EQ(x.value, (x.t < 10.0 ? 1.0 : 1.05) * ramp_truth(x.t));
}

TEST(FaultLoss, ClearsValidityAndGivesNaN) {
  FaultSpec f = alpha_fault(FaultType::loss);
  f.end_s = 15.0;
  FaultInjector inj(one_fault(f), fault_test_ranges(), 1);
  const auto s = run_constant(inj, kAlpha1, 0.0, 20.0, kAoaRateHz, 0.05);
  for (const auto& x : s) {
    const bool lost = x.t >= 10.0 && x.t < 15.0;
    EXPECT_EQ(x.valid, !lost) << "t = " << x.t;
    EXPECT_EQ(std::isnan(x.value), lost) << "t = " << x.t;
    if (!lost) { EXPECT_EQ(x.value, 0.05); }
  }
}

TEST(FaultIntermittent, LosesTheSampleOnItsOnOffPattern) {
  FaultSpec f = alpha_fault(FaultType::intermittent);
  f.on_s = 0.5;
  f.off_s = 1.5;
  FaultInjector inj(one_fault(f), fault_test_ranges(), 1);
  const auto s = run_constant(inj, kAlpha1, 0.0, 20.0, kAoaRateHz, 0.05);
  int lost = 0, after_onset = 0;
  for (const auto& x : s) {
    // Count the 1/16 s steps since onset: "on" for steps 0..7 of every 32.
    const long step = std::lround((x.t - 10.0) * kAoaRateHz);
    const bool on = x.t >= 10.0 && step % 32 < 8;
    EXPECT_EQ(x.valid, !on) << "t = " << x.t;
    EXPECT_EQ(std::isnan(x.value), on);
    after_onset += x.t >= 10.0;
    lost += !x.valid;
  }
  EXPECT_EQ(after_onset, 161);
  EXPECT_EQ(lost, 5 * 8 + 1);  // five full patterns and the first sample of a sixth
}

TEST(FaultRecovery, EndsWithTheResidualBias) {
  // Alcalay et al. section 4: "the P_t measurement is available again with a small bias".
  FaultSpec f;
  f.channel = Channel::pt;
  f.sensors = {true, true, true};
  f.type = FaultType::drift;
  f.rate = 10000.0;  // 100 hPa/s
  f.onset_s = 250.0;
  f.end_s = 260.0;
  f.residual_bias = 100.0;
  FaultInjector inj(one_fault(f), fault_test_ranges(), 1);
  for (int sensor = 0; sensor < 3; ++sensor) {
    const auto s = run_constant(inj, signal_index(Channel::pt, sensor), 240.0, 270.0, 8.0, 30000.0);
    for (const auto& x : s) {
      const double expected = x.t < 250.0   ? 30000.0
                              : x.t < 260.0 ? 30000.0 + 10000.0 * (x.t - 250.0)
                                            : 30100.0;
      EXPECT_NEAR(x.value, expected, 1e-9) << "sensor " << sensor + 1 << ", t = " << x.t;
    }
  }
}

TEST(FaultRecovery, FreezeReleasesAtTheEnd) {
  FaultSpec f = alpha_fault(FaultType::stuck);
  f.end_s = 15.0;
  FaultInjector inj(one_fault(f), fault_test_ranges(), 1);
  const auto s = run_signal(inj, kAlpha1, 0.0, 20.0, kAoaRateHz, ramp_truth);
  for (const auto& x : s) {
    const bool held = x.t >= 10.0 && x.t < 15.0;
    EXPECT_EQ(x.value, held ? ramp_truth(10.0) : ramp_truth(x.t)) << "t = " << x.t;
  }
}

TEST(FaultInjectorDispatch, TouchesOnlyTheSensorsOfTheFault) {
  FaultSpec f = alpha_fault(FaultType::bias, 0.0);
  f.sensors = {true, false, true};
  f.amplitude = 0.1;
  FaultInjector inj(one_fault(f), fault_test_ranges(), 1);
  for (int s = 0; s < kSignalCount; ++s) {
    const bool hit = s == signal_index(Channel::alpha, 0) || s == signal_index(Channel::alpha, 2);
    EXPECT_EQ(inj.affects(s), hit) << signal_name(s);
    bool valid = true;
    EXPECT_EQ(inj.apply(s, 1.0, 0.5, &valid), hit ? 0.6 : 0.5) << signal_name(s);
    EXPECT_TRUE(valid);
  }
  const FaultInjector none;
  for (int s = 0; s < kSignalCount; ++s) EXPECT_FALSE(none.affects(s));
}

TEST(FaultInjectorDispatch, FaultsOnOneSignalActInTheOrderOfTheCase) {
  FaultSpec bias = alpha_fault(FaultType::bias, 0.0);
  bias.amplitude = 0.1;
  FaultSpec scale = alpha_fault(FaultType::scale_factor, 0.0);
  scale.scale = 2.0;
  FaultCase c = one_fault(bias);
  c.faults.push_back(scale);
  FaultSpec other = bias;
  other.channel = Channel::beta;  // between them in signal order
  c.faults.insert(c.faults.begin() + 1, other);
  FaultInjector inj(c, fault_test_ranges(), 1);
  bool valid = true;
  EXPECT_DOUBLE_EQ(inj.apply(kAlpha1, 1.0, 0.5, &valid), (0.5 + 0.1) * 2.0);
  EXPECT_DOUBLE_EQ(inj.apply(signal_index(Channel::beta, 0), 1.0, 0.5, &valid), 0.6);
}

TEST(FaultInjectorDispatch, RefusesAnInvalidCase) {
  FaultSpec f = alpha_fault(FaultType::oscillation);  // no amplitude, no frequency
  EXPECT_THROW(FaultInjector(one_fault(f), fault_test_ranges(), 1), std::invalid_argument);
  FaultSpec r = alpha_fault(FaultType::runaway);
  r.rate = 1.0;
  r.channel = Channel::fx;  // no range given for fx: a saturating runaway cannot stop
  EXPECT_THROW(FaultInjector(one_fault(r), fault_test_ranges(), 1), std::invalid_argument);
}

}  // namespace fault_signature_test
}  // namespace fdi
