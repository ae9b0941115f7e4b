// The flap lever and the flaps' travel (configuration.hpp): the blend weight, the triggers, the
// position in time, and the plan's checks.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fdi/models/configuration.hpp"

namespace fdi {
namespace configuration_test {

ConfigurationChange at_time(double t, int setting) {
  ConfigurationChange c;
  c.at_s = t;
  c.setting = setting;
  return c;
}

ConfigurationChange above(double cas, int setting) {
  ConfigurationChange c;
  c.cas_above_mps = cas;
  c.setting = setting;
  return c;
}

TEST(ConfigurationBlend, IsTheSmoothstepOfTheFractionClampedToTheSettings) {
  EXPECT_EQ(configuration_blend(0.0, 3).lower, 0);
  EXPECT_DOUBLE_EQ(configuration_blend(0.0, 3).weight, 0.0);
  EXPECT_EQ(configuration_blend(1.5, 3).lower, 1);
  EXPECT_DOUBLE_EQ(configuration_blend(1.5, 3).weight, 0.5);
  EXPECT_DOUBLE_EQ(configuration_blend(1.25, 3).weight, 0.25 * 0.25 * (3.0 - 0.5));
  EXPECT_EQ(configuration_blend(2.0, 3).lower, 2);
  EXPECT_DOUBLE_EQ(configuration_blend(2.0, 3).weight, 0.0);
  EXPECT_EQ(configuration_blend(7.0, 3).lower, 2);
  EXPECT_EQ(configuration_blend(-1.0, 3).lower, 0);
  // A model with one configuration: always it.
  EXPECT_EQ(configuration_blend(1.7, 1).lower, 0);
  EXPECT_DOUBLE_EQ(configuration_blend(1.7, 1).weight, 0.0);
}

// The crew retracts the flaps when the CAS passes the trigger: the lever moves at that sample,
// the flaps leave their setting there with zero rate and reach the next one a travel time later,
// also with zero rate (C1 for the integrator).
TEST(ConfigurationSchedule, MovesFromTheSampleWhereTheTriggerHolds) {
  ConfigurationPlan plan;
  plan.initial = 1;
  plan.changes = {above(100.0, 0)};
  ConfigurationSchedule s(plan, 20.0);
  EXPECT_FALSE(s.update(0.0, 90.0));
  EXPECT_FALSE(s.update(5.0, 100.0));  // not above yet
  EXPECT_DOUBLE_EQ(s.position(5.0), 1.0);
  EXPECT_TRUE(s.update(10.0, 100.5));
  EXPECT_EQ(s.lever(), 0);
  EXPECT_DOUBLE_EQ(s.position(10.0), 1.0);
  EXPECT_DOUBLE_EQ(s.position(20.0), 0.5);  // halfway in time, halfway in position
  EXPECT_DOUBLE_EQ(s.position(30.0), 0.0);
  EXPECT_DOUBLE_EQ(s.position(100.0), 0.0);
  const double h = 1e-4;
  EXPECT_NEAR((s.position(10.0 + h) - s.position(10.0)) / h, 0.0, 1e-4);
  EXPECT_NEAR((s.position(30.0) - s.position(30.0 - h)) / h, 0.0, 1e-4);
  // The peak rate: smoothstep's 1.5 over the travel.
  EXPECT_NEAR((s.position(20.0 + h) - s.position(20.0 - h)) / (2 * h), -1.5 / 20.0, 1e-8);
  // Nothing more to fire.
  EXPECT_FALSE(s.update(40.0, 50.0));
}

// The changes fire in order: a later one waits for the one before it even when its own trigger
// already holds; two settings away take two travel times.
TEST(ConfigurationSchedule, ChangesFireInOrderAndTravelBySetting) {
  ConfigurationPlan plan;
  plan.initial = 0;
  ConfigurationChange slow;
  slow.cas_below_mps = 80.0;
  slow.setting = 2;
  plan.changes = {at_time(50.0, 1), slow};
  ConfigurationSchedule s(plan, 10.0);
  EXPECT_FALSE(s.update(10.0, 70.0));  // the second's trigger holds; the first's not yet
  EXPECT_DOUBLE_EQ(s.position(10.0), 0.0);
  EXPECT_TRUE(s.update(50.0, 70.0));
  EXPECT_EQ(s.lever(), 1);
  EXPECT_TRUE(s.update(50.01, 70.0));  // the flaps are still near 0: the move to 2 starts there
  EXPECT_EQ(s.lever(), 2);
  const double from = s.position(50.01);
  EXPECT_NEAR(from, 0.0, 1e-5);
  // From ~0 to 2: two settings, 20 s.
  const double travel = 10.0 * (2.0 - from);
  EXPECT_NEAR(s.position(50.01 + 0.5 * travel), 0.5 * (from + 2.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.position(50.01 + travel + 1e-9), 2.0);
}

TEST(ConfigurationPlan, RefusesSettingsTheAircraftDoesNotHaveAndTwoTriggers) {
  ConfigurationPlan plan;
  std::string why;
  plan.initial = 3;
  EXPECT_FALSE(plan.is_valid(3, &why));
  EXPECT_EQ(why, "the initial setting 3 is not one of the aircraft's 3 configurations");
  plan.initial = 0;
  plan.changes = {above(100.0, 1)};
  plan.changes[0].at_s = 5.0;
  EXPECT_FALSE(plan.is_valid(3, &why));
  EXPECT_EQ(why, "change 0: give exactly one trigger: a time (at_s), cas_above_kt or cas_below_kt");
  plan.changes = {above(100.0, 4)};
  EXPECT_FALSE(plan.is_valid(3, &why));
  EXPECT_EQ(why, "change 0: setting 4 is not one of the aircraft's 3 configurations");
  plan.changes = {above(100.0, 2), at_time(9.0, 1)};
  EXPECT_TRUE(plan.is_valid(3, &why)) << why;
  EXPECT_EQ(plan.lowest(), 0);
  EXPECT_EQ(plan.highest(), 2);
}

}  // namespace configuration_test
}  // namespace fdi
