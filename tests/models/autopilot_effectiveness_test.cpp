// The autopilot's gain schedule: effectiveness measured at one trim and referred to another's
// dynamic pressure, speed and density agrees with the one measured there when only the altitude
// differs (the scaling laws), and the schedule interpolates linearly in Mach.
#include <gtest/gtest.h>

#include <cmath>

#include "fdi/models/autopilot_effectiveness.hpp"
#include "fdi/models/constants.hpp"
#include "flight_fixture.hpp"

namespace fdi {
namespace autopilot_effectiveness_test {

// Relative agreement of two numbers.
double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(a), std::abs(b)); }

// The 747 at Mach 0.80 at 31 000 and 37 000 ft: the same aerodynamic data (a Mach schedule),
// dynamic pressure 1.35 times, density 1.28 times. Referred to the lower one, the higher one's
// numbers are the lower one's up to what alpha changes (4.0 against 5.6 deg here).
TEST(AutopilotEffectiveness, ReferredToAnotherAltitudeTheNumbersAgree) {
  const AircraftParams p = load_aircraft_file(test::source_path("scenarios/aircraft/b747.yaml"));
  const Aircraft ac(p);
  Environment env;
  env.gravity_mps2 = default_gravity(p);
  TrimRequest low, high;
  low.altitude_m = 31000 * kFtToM;
  high.altitude_m = 37000 * kFtToM;
  low.mach = high.mach = 0.80;
  const TrimResult a = trim(ac, env, low), b = trim(ac, env, high);
  ASSERT_GT(a.truth.dynamic_pressure_Pa / b.truth.dynamic_pressure_Pa, 1.3);
  const ControlEffectiveness ea = control_effectiveness(ac, env, a);
  const ControlEffectiveness raw = control_effectiveness(ac, env, b);
  const ControlEffectiveness eb = refer_to(raw, b.truth, a.truth, p.engines[0].density_lapse_exponent);
  EXPECT_EQ(eb.dynamic_pressure_Pa, ea.dynamic_pressure_Pa);
  // Unreferred they differ by the dynamic pressure (35 %); referred, by a few percent at most.
  EXPECT_GT(rel(raw.pitch_per_elevator, ea.pitch_per_elevator), 0.2);
  EXPECT_LT(rel(eb.pitch_per_elevator, ea.pitch_per_elevator), 0.02);
  EXPECT_LT(rel(eb.lateral(0, 0), ea.lateral(0, 0)), 0.02);
  EXPECT_LT(rel(eb.lateral(1, 1), ea.lateral(1, 1)), 0.02);
  EXPECT_LT(rel(eb.load_factor_per_alpha, ea.load_factor_per_alpha), 0.02);
  EXPECT_LT(rel(eb.pitch_per_alpha, ea.pitch_per_alpha), 0.05);
  EXPECT_LT(rel(eb.pitch_per_pitch_rate, ea.pitch_per_pitch_rate), 0.02);
  EXPECT_LT(rel(eb.alpha_rate_per_alpha, ea.alpha_rate_per_alpha), 0.03);
  EXPECT_LT(rel(eb.beta_rate_per_beta, ea.beta_rate_per_beta), 0.03);
  EXPECT_LT(rel(eb.lateral_per_beta.y(), ea.lateral_per_beta.y()), 0.08);  // measured 0.052
  EXPECT_LT(rel(eb.lateral_per_rates(0, 0), ea.lateral_per_rates(0, 0)), 0.03);
  // The thrust per throttle scales with the density lapse alone, up to the thrust line's angle to
  // the path, which turns with alpha (measured 0.27 %).
  EXPECT_GT(rel(raw.speed_per_throttle, ea.speed_per_throttle), 0.1);
  EXPECT_LT(rel(eb.speed_per_throttle, ea.speed_per_throttle), 5e-3);
  EXPECT_LT(rel(eb.pitch_per_thrust, ea.pitch_per_thrust), 1e-3);
}

TEST(AutopilotEffectiveness, ScheduleInterpolatesInMachAndHoldsBeyondItsEnds) {
  ControlEffectiveness a, b;
  a.pitch_per_elevator = -1.0;
  b.pitch_per_elevator = -3.0;
  a.lateral << 1, 2, 3, 4;
  b.lateral << 5, 6, 7, 8;
  EffectivenessSchedule s(a, 0.4);
  s.add(0.8, b, 0.01);
  s.add(0.805, b, 0.01);  // too close to a point: ignored
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.at(0.4).pitch_per_elevator, -1.0);
  EXPECT_EQ(s.at(0.8).pitch_per_elevator, -3.0);
  EXPECT_DOUBLE_EQ(s.at(0.5).pitch_per_elevator, -1.5);
  EXPECT_DOUBLE_EQ(s.at(0.7).lateral(1, 0), 6.0);
  EXPECT_EQ(s.at(0.2).pitch_per_elevator, -1.0);
  EXPECT_EQ(s.at(0.95).pitch_per_elevator, -3.0);
  // Points may come in any order.
  s.add(0.6, a, 0.01);
  EXPECT_EQ(s.mach(1), 0.6);
  EXPECT_DOUBLE_EQ(s.at(0.7).pitch_per_elevator, -2.0);
}

}  // namespace autopilot_effectiveness_test
}  // namespace fdi
