// The climb speed schedule: CAS by altitude with smooth accelerations, the Mach cap above the
// crossover, and the scheduled TAS with its rate in altitude, against independent values (the
// blend's own numbers, ICAO air data, the analytic lapse of the speed of sound).
#include <gtest/gtest.h>

#include <cmath>

#include "fdi/models/air_data.hpp"
#include "fdi/models/atmosphere.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/speed_schedule.hpp"

namespace fdi {
namespace speed_schedule_test {

constexpr double kt = kKtToMps, ft = kFtToM;

// 160 kt to 1 500 ft, 250 kt to 10 000 ft, then 300 kt; Mach 0.80; accelerations over 2 000 ft.
SpeedSchedule airliner() {
  SpeedSchedule s;
  s.cas = {{160 * kt, 1500 * ft}, {250 * kt, 10000 * ft}, {300 * kt}};
  s.mach = 0.80;
  s.acceleration_height_m = 2000 * ft;
  return s;
}

TEST(SpeedSchedule, CasHoldsToEachCeilingThenBlendsOverTheAccelerationHeight) {
  const SpeedSchedule s = airliner();
  EXPECT_DOUBLE_EQ(scheduled_cas(s, 0.0), 160 * kt);
  EXPECT_DOUBLE_EQ(scheduled_cas(s, 1500 * ft), 160 * kt);
  // Halfway up the acceleration the smootherstep is at 1/2; a quarter up, at 10/64 - 15/256 + 6/1024.
  EXPECT_NEAR(scheduled_cas(s, 2500 * ft), 205 * kt, 1e-12);
  const double u = 0.25, w = u * u * u * (10 - 15 * u + 6 * u * u);
  EXPECT_NEAR(scheduled_cas(s, 2000 * ft), (160 + 90 * w) * kt, 1e-12);
  EXPECT_DOUBLE_EQ(scheduled_cas(s, 3500 * ft), 250 * kt);
  EXPECT_DOUBLE_EQ(scheduled_cas(s, 10000 * ft), 250 * kt);
  EXPECT_NEAR(scheduled_cas(s, 11000 * ft), 275 * kt, 1e-12);
  EXPECT_DOUBLE_EQ(scheduled_cas(s, 40000 * ft), 300 * kt);
  // Smooth: no step anywhere (the largest slope is 15/8 of the mean one, at mid-band).
  for (double h = 0; h < 13000 * ft; h += 0.5) {
    const double slope = (scheduled_cas(s, h + 0.5) - scheduled_cas(s, h)) / 0.5;
    EXPECT_LE(slope, 1.875 * 90 * kt / (2000 * ft) * 1.001) << h;
    EXPECT_GE(slope, 0.0) << h;
  }
}

// ISA: 300 kt CAS is Mach 0.80 at 29 284 Pa (impact pressure 15 355 Pa; closed forms of Alcalay et al.
// eq. (8) and (9.1)), pressure altitude 30 595 ft.
TEST(SpeedSchedule, MachCapsTheCasAboveTheCrossover) {
  const SpeedSchedule s = airliner();
  const AtmosphereOffsets isa;
  AirState low, at, high;
  ASSERT_TRUE(atmosphere(25000 * ft, isa, low));
  ASSERT_TRUE(atmosphere(35000 * ft, isa, high));
  const double crossover_p = isa_pressure(30595 * ft);
  EXPECT_NEAR(mach_from_cas(300 * kt, crossover_p), 0.80, 2e-4);
  ASSERT_TRUE(atmosphere(30595 * ft, isa, at));
  // Below: the CAS's Mach (the smooth minimum departs from it by band^2 / (4 distance)).
  const double m_low = mach_from_cas(300 * kt, low.p_Pa);
  EXPECT_LT(m_low, 0.75);
  const double smoothing = kCrossoverMachBand * kCrossoverMachBand / (4 * (0.8 - m_low));
  EXPECT_NEAR(scheduled_mach(s, 25000 * ft, low.p_Pa), m_low, 1.01 * smoothing);
  EXPECT_NEAR(scheduled_mach(s, 30595 * ft, at.p_Pa), 0.80 - kCrossoverMachBand / 2, 2e-4);
  EXPECT_NEAR(scheduled_mach(s, 35000 * ft, high.p_Pa), 0.80, 1e-4);
  // A Mach alone is a Mach everywhere; a CAS alone has no cap.
  SpeedSchedule mach_only;
  mach_only.mach = 0.78;
  EXPECT_EQ(scheduled_mach(mach_only, 1000.0, 90000.0), 0.78);
  SpeedSchedule cas_only;
  cas_only.cas = {{300 * kt}};
  EXPECT_DOUBLE_EQ(scheduled_mach(cas_only, 35000 * ft, high.p_Pa), mach_from_cas(300 * kt, high.p_Pa));
}

TEST(SpeedSchedule, TasAndItsRateWithAltitude) {
  SpeedSchedule mach_only;
  mach_only.mach = 0.80;
  for (const AtmosphereOffsets air : {AtmosphereOffsets{}, AtmosphereOffsets{-40.0, 900.0}}) {
    // Constant Mach: TAS = M a(T), d(TAS)/dh = -M a G_Z / (2 T) in the troposphere, 0 above.
    ScheduledSpeed v;
    AirState a;
    ASSERT_TRUE(scheduled_tas(mach_only, air, 8000.0, v));
    ASSERT_TRUE(atmosphere(8000.0, air, a));
    EXPECT_NEAR(v.tas_mps, 0.80 * a.a_mps, 1e-9);
    EXPECT_NEAR(v.tas_per_m, -0.80 * a.a_mps * kIsaLapse / (2 * a.T_K), 1e-8);
    ASSERT_TRUE(scheduled_tas(mach_only, air, 13000.0, v));
    EXPECT_NEAR(v.tas_per_m, 0.0, 1e-12);
  }
  // Constant CAS: TAS rises with height; its rate against a difference over 200 m of the TAS
  // from ICAO air data at the two heights.
  SpeedSchedule cas_only;
  cas_only.cas = {{250 * kt}};
  const AtmosphereOffsets air{-40.0, 900.0};
  auto tas = [&](double h) {
    AirState a;
    EXPECT_TRUE(atmosphere(h, air, a));
    return mach_from_cas(250 * kt, a.p_Pa) * a.a_mps;
  };
  ScheduledSpeed v;
  ASSERT_TRUE(scheduled_tas(cas_only, air, 2500.0, v));
  EXPECT_NEAR(v.tas_mps, tas(2500.0), 1e-9);
  EXPECT_NEAR(v.tas_per_m, (tas(2600.0) - tas(2400.0)) / 200.0, 1e-7);
  EXPECT_GT(v.tas_per_m, 0.004);  // 1.5 % of TAS per 1 000 ft, about
  // Outside the atmosphere model's formulas there is no speed.
  EXPECT_FALSE(scheduled_tas(cas_only, air, 40000.0, v));
}

TEST(SpeedSchedule, RefusesWhatItCannotMean) {
  std::string why;
  EXPECT_TRUE(airliner().is_valid(&why)) << why;
  SpeedSchedule s;
  EXPECT_FALSE(s.is_valid(&why));
  EXPECT_EQ(why, "a speed schedule needs a CAS or a Mach");
  s = airliner();
  s.mach = 1.0;
  EXPECT_FALSE(s.is_valid(&why));
  EXPECT_EQ(why, "the Mach must lie in (0, 1)");
  s = airliner();
  s.cas[1].up_to_altitude_m = 3000 * ft;  // 1 500 ft + 2 000 ft of acceleration is 3 500 ft
  EXPECT_FALSE(s.is_valid(&why));
  EXPECT_EQ(why, "CAS 1 must hold up to at least 1066.8 m (the previous ceiling plus the acceleration height)");
  s = airliner();
  s.cas[2].up_to_altitude_m = 12000.0;
  EXPECT_FALSE(s.is_valid(&why));
  EXPECT_EQ(why, "the last CAS holds to the top: it has no ceiling");
  s = airliner();
  s.cas[0].cas_mps = 10.0;
  EXPECT_FALSE(s.is_valid(&why));
  EXPECT_EQ(why, "CAS 0 must lie in [20, 206] m/s");
}

}  // namespace speed_schedule_test
}  // namespace fdi
