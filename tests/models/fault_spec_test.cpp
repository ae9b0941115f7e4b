// FaultSpec::is_valid and FaultCase::is_valid say what is wrong.
#include <gtest/gtest.h>

#include <string>

#include "fdi/models/faults/fault_spec.hpp"

namespace fdi {
namespace fault_spec_test {

std::string why_invalid(const FaultSpec& f) {
  std::string why;
  return f.is_valid(&why) ? "(valid)" : why;
}

TEST(FaultSpecValidation, SaysWhatIsWrong) {
  FaultSpec f;
  f.amplitude = 0.1;  // a valid bias on alpha_1
  EXPECT_EQ(why_invalid(f), "(valid)");
  FaultSpec g = f;
  g.sensors = {false, false, false};
  EXPECT_EQ(why_invalid(g), "a fault needs at least one sensor");
  g = f;
  g.channel = Channel::q;
  g.sensors = {true, true, false};
  EXPECT_EQ(why_invalid(g), "channel q has a single sensor (1)");
  g = f;
  g.end_s = -1.0;
  EXPECT_EQ(why_invalid(g), "end must come after onset");
  g = f;
  g.residual_bias = 0.01;
  EXPECT_EQ(why_invalid(g), "a residual bias needs an end (the recovery)");
  g = f;
  g.type = FaultType::extra_noise;
  EXPECT_EQ(why_invalid(g), "extra noise sigma must be > 0");
  g.type = FaultType::intermittent;
  g.on_s = 1.0;
  EXPECT_EQ(why_invalid(g), "intermittent on and off durations must be > 0");
  g.type = FaultType::spikes;
  g.spike_rate_hz = 1.0;
  g.spike_amplitude_min = 0.2;
  EXPECT_EQ(why_invalid(g), "smallest spike must lie in [0, amplitude]");
  g.type = FaultType::loss;
  EXPECT_EQ(why_invalid(g), "(valid)");
}

TEST(FaultCaseValidation, FaultFreeHasNoDetectionTime) {
  FaultCase c;
  c.name = "fault-free";
  std::string why;
  EXPECT_TRUE(c.is_valid(&why)) << why;
  c.max_detection_time_s = 4.0;
  EXPECT_FALSE(c.is_valid(&why));
  EXPECT_EQ(why, "a fault-free case has no maximal detection time");
  FaultSpec f;
  f.type = FaultType::oscillation;
  c.faults = {f};
  EXPECT_FALSE(c.is_valid(&why));
  EXPECT_EQ(why, "fault 1: oscillation amplitude must be > 0");
}

TEST(FaultTypeNames, RoundTrip) {
  for (int i = 0; i < kFaultTypeCount; ++i) {
    const auto t = static_cast<FaultType>(i);
    EXPECT_EQ(fault_type_from_name(fault_type_name(t)), t);
  }
  EXPECT_FALSE(fault_type_from_name("wobble"));
}

}  // namespace fault_spec_test
}  // namespace fdi
