// Actuators, engines and the open-loop schedule: each a small pure function, tested alone.
#include <gtest/gtest.h>

#include "fdi/models/actuator.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/control_schedule.hpp"
#include "fdi/models/engine.hpp"

namespace fdi {
namespace effectors_test {

TEST(Actuator, IsAFirstOrderLagWithinItsLimits) {
  const ActuatorParams a{-0.4, 0.2, 0.3, 0.15};
  EXPECT_DOUBLE_EQ(actuator_rate(0.0, 0.01, a), 0.01 / 0.15);
  EXPECT_DOUBLE_EQ(actuator_rate(0.0, 0.1, a), 0.3);     // rate limited
  EXPECT_DOUBLE_EQ(actuator_rate(0.0, -1.0, a), -0.3);   // rate limited
  EXPECT_DOUBLE_EQ(actuator_rate(0.19, 5.0, a), (0.2 - 0.19) / 0.15);  // command clamped at max
  EXPECT_DOUBLE_EQ(clamp_command(-2.0, a), -0.4);
  std::string why;
  EXPECT_FALSE((ActuatorParams{0.1, -0.1, 1, 1}).is_valid(&why));
  EXPECT_EQ(why, "min must be below max");
}

TEST(Engine, ThrustFollowsThrottleDensityAndLag) {
  EngineParams e;
  e.thrust_per_throttle_N = 1000.0;
  e.throttle_min = 0.1;
  e.throttle_max = 0.9;
  e.time_constant_s = 2.0;
  EXPECT_DOUBLE_EQ(thrust_command(0.5, 0.5, e), 500.0);  // no lapse by default
  EXPECT_DOUBLE_EQ(thrust_command(1.5, 1.225, e), 900.0);
  EXPECT_DOUBLE_EQ(thrust_command(0.0, 1.225, e), 100.0);
  e.density_lapse_exponent = 0.7;
  EXPECT_NEAR(thrust_command(0.5, 0.6125, e), 500.0 * std::pow(0.5, 0.7), 1e-12);
  EXPECT_DOUBLE_EQ(thrust_rate(100.0, 500.0, e), 200.0);
}

TEST(ControlSchedule, ShapesAndBreakpoints) {
  ControlCommands base;
  base.surfaces.elevator = -0.2;
  base.throttle = {0.08, 0.08, 0.0, 0.0};
  const std::vector<ControlInput> in = {
      {ControlChannel::elevator, InputShape::doublet, 10.0, 1.5, 0.05, -1},
      {ControlChannel::aileron, InputShape::pulse, 20.0, 2.0, 0.1, -1},
      {ControlChannel::rudder, InputShape::ramp, 30.0, 4.0, 0.08, -1},
      {ControlChannel::throttle, InputShape::step, 40.0, 0.0, 0.01, 1},
  };
  const ControlSchedule s(base, in, 2);
  EXPECT_DOUBLE_EQ(s.commands(9.9).surfaces.elevator, -0.2);
  EXPECT_DOUBLE_EQ(s.commands(10.5).surfaces.elevator, -0.15);
  EXPECT_DOUBLE_EQ(s.commands(12.0).surfaces.elevator, -0.25);
  EXPECT_DOUBLE_EQ(s.commands(13.1).surfaces.elevator, -0.2);
  EXPECT_DOUBLE_EQ(s.commands(21.0).surfaces.aileron, 0.1);
  EXPECT_DOUBLE_EQ(s.commands(22.0).surfaces.aileron, 0.0);
  EXPECT_DOUBLE_EQ(s.commands(31.0).surfaces.rudder, 0.02);
  EXPECT_DOUBLE_EQ(s.commands(50.0).surfaces.rudder, 0.08);
  EXPECT_DOUBLE_EQ(s.commands(41.0).throttle[0], 0.08);  // only engine 2 steps
  EXPECT_DOUBLE_EQ(s.commands(41.0).throttle[1], 0.09);
  // At a jump, the hint picks the side: the left limit inside the segment before it.
  EXPECT_DOUBLE_EQ(s.commands(11.5, 11.0).surfaces.elevator, -0.15);
  EXPECT_DOUBLE_EQ(s.commands(11.5, 12.0).surfaces.elevator, -0.25);
  EXPECT_EQ(s.breakpoints(0.0, 100.0),
            (std::vector<double>{10.0, 11.5, 13.0, 20.0, 22.0, 30.0, 34.0, 40.0}));
  EXPECT_EQ(s.breakpoints(11.0, 21.0), (std::vector<double>{11.5, 13.0, 20.0}));
}

}  // namespace effectors_test
}  // namespace fdi
