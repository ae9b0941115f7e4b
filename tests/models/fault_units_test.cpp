// Magnitudes in % of the channel's operational range: pct_range is % of the span (max - min),
// pct_max % of the upper limit (Van Eykeren & Chu Table 1, "% of alpha_max"); both reach the output.
#include <gtest/gtest.h>

#include "fault_test_support.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/faults/fault_injector.hpp"
#include "fdi/models/faults/fault_units.hpp"

namespace fdi {
namespace fault_units_test {

using test::fault_test_ranges;
using test::one_fault;

TEST(FaultUnits, PercentOfSpanAndOfMaximum) {
  const ChannelRange alpha = fault_test_ranges()[static_cast<int>(Channel::alpha)];  // -10..30 deg
  EXPECT_DOUBLE_EQ(fault_unit_scale(FaultUnit::si, alpha), 1.0);
  EXPECT_NEAR(fault_unit_scale(FaultUnit::pct_range, alpha), 0.40 * kDegToRad, 1e-15);
  EXPECT_NEAR(fault_unit_scale(FaultUnit::pct_max, alpha), 0.30 * kDegToRad, 1e-15);
  // A range from 0 (a pressure): the two agree.
  const ChannelRange ps = fault_test_ranges()[static_cast<int>(Channel::ps)];
  EXPECT_DOUBLE_EQ(fault_unit_scale(FaultUnit::pct_range, ps), fault_unit_scale(FaultUnit::pct_max, ps));
}

TEST(FaultUnits, EveryMagnitudeIsConverted) {
  FaultSpec f;
  f.unit = FaultUnit::pct_range;
  f.amplitude = 4.0;
  f.spike_amplitude_min = 1.0;
  f.rate = 9.0;
  f.sigma = 2.0;
  f.residual_bias = 0.5;
  f.stuck_value = 0.07;  // a level: stays SI
  const FaultSpec si = fault_in_si(f, {-10.0 * kDegToRad, 30.0 * kDegToRad});
  EXPECT_EQ(si.unit, FaultUnit::si);
  EXPECT_NEAR(si.amplitude, 1.6 * kDegToRad, 1e-15);
  EXPECT_NEAR(si.spike_amplitude_min, 0.4 * kDegToRad, 1e-15);
  EXPECT_NEAR(si.rate, 3.6 * kDegToRad, 1e-15);
  EXPECT_NEAR(si.sigma, 0.8 * kDegToRad, 1e-15);
  EXPECT_NEAR(si.residual_bias, 0.2 * kDegToRad, 1e-15);
  EXPECT_EQ(si.stuck_value, 0.07);
}

TEST(FaultUnits, RunawayInPercentOfAlphaMaxPerSecond) {
  // Van Eykeren & Chu case 4: 33 % of alpha_max per second, 30 deg here: 9.9 deg/s.
  FaultSpec f;
  f.channel = Channel::alpha;
  f.sensors = {true, true, false};
  f.type = FaultType::runaway;
  f.unit = FaultUnit::pct_max;
  f.rate = 33.0;
  f.saturate = false;
  f.onset_s = 30.0;
  FaultInjector inj(one_fault(f), fault_test_ranges(), 1);
  bool valid = true;
  for (int s = 0; s < 2; ++s)
    EXPECT_NEAR(inj.apply(signal_index(Channel::alpha, s), 31.0, 0.0, &valid), 9.9 * kDegToRad, 1e-14);
  f.unit = FaultUnit::pct_range;  // 33 % of the 40 deg span
  FaultInjector by_span(one_fault(f), fault_test_ranges(), 1);
  EXPECT_NEAR(by_span.apply(signal_index(Channel::alpha, 0), 31.0, 0.0, &valid), 13.2 * kDegToRad, 1e-14);
}

TEST(FaultUnits, PercentNeedsARange) {
  const ChannelRange none{};
  EXPECT_THROW(fault_unit_scale(FaultUnit::pct_range, none), std::invalid_argument);
  EXPECT_THROW(fault_unit_scale(FaultUnit::pct_max, {-2.0, 0.0}), std::invalid_argument);
  EXPECT_NO_THROW(fault_unit_scale(FaultUnit::si, none));
}

}  // namespace fault_units_test
}  // namespace fdi
