// dISA and z_C by altitude (AtmosphereProfile): the interpolation against values worked by hand,
// and the profile reaching the truth of a simulated climb (Ps and Ts at every sample from the
// offsets at the sample's own altitude) and the autopilot (the speed schedule's CAS flown in it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fdi/models/air_data.hpp"
#include "fdi/models/atmosphere_profile.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/environment.hpp"
#include "fdi/models/simulation.hpp"
#include "flight_fixture.hpp"

namespace fdi {
namespace atmosphere_profile_test {

AtmosphereProfile steep_profile() {
  AtmosphereProfile p;
  p.table = {{0.0, {-40.0, 200.0}}, {1000.0, {-30.0, 600.0}}, {3000.0, {-45.0, 900.0}}};
  return p;
}

TEST(AtmosphereProfile, InterpolatesLinearlyHoldsBeyondItsEndsAndAddsTheConstants) {
  const AtmosphereProfile p = steep_profile();
  const AtmosphereOffsets none{};
  // At a row, its values; a quarter of the way from 1000 to 3000 m: -30 + 0.25 (-15) = -33.75 K,
  // 600 + 0.25 300 = 675 m.
  EXPECT_DOUBLE_EQ(p.at(1000.0, none).delta_isa_K, -30.0);
  EXPECT_DOUBLE_EQ(p.at(1000.0, none).baro_correction_m, 600.0);
  EXPECT_NEAR(p.at(1500.0, none).delta_isa_K, -33.75, 1e-12);
  EXPECT_NEAR(p.at(1500.0, none).baro_correction_m, 675.0, 1e-12);
  EXPECT_NEAR(p.at(500.0, none).delta_isa_K, -35.0, 1e-12);
  // Held beyond the ends.
  EXPECT_DOUBLE_EQ(p.at(-500.0, none).baro_correction_m, 200.0);
  EXPECT_DOUBLE_EQ(p.at(12000.0, none).delta_isa_K, -45.0);
  // Constants are added (a dispersed delta_isa_K shifts the whole profile).
  const AtmosphereOffsets shift{5.0, -100.0};
  EXPECT_NEAR(p.at(1500.0, shift).delta_isa_K, -28.75, 1e-12);
  EXPECT_NEAR(p.at(1500.0, shift).baro_correction_m, 575.0, 1e-12);
  // No table: the constants alone.
  EXPECT_DOUBLE_EQ(AtmosphereProfile{}.at(1500.0, shift).delta_isa_K, 5.0);
  EXPECT_DOUBLE_EQ(AtmosphereProfile{}.at(1500.0, shift).baro_correction_m, -100.0);
}

TEST(AtmosphereProfile, RefusesUnorderedOrNonFiniteRowsAndAnOffsetBeyondTheModel) {
  std::string why;
  AtmosphereProfile p = steep_profile();
  p.table[2].altitude_m = 1000.0;
  EXPECT_FALSE(p.is_valid(&why));
  EXPECT_EQ(why, "atmosphere table altitudes must increase strictly");
  p = steep_profile();
  p.table[1].offsets.baro_correction_m = std::nan("");
  EXPECT_FALSE(p.is_valid(&why));
  EXPECT_EQ(why, "atmosphere table values must be finite");
  Environment env;
  env.atmosphere_profile = steep_profile();
  EXPECT_TRUE(env.is_valid(&why)) << why;
  env.atmosphere.delta_isa_K = -60.0;  // -105 K at the 3000 m row
  EXPECT_FALSE(env.is_valid(&why));
  EXPECT_EQ(why, "dISA must lie within +-100 K");
}

// The 747's lift-off climb (takeoff-climb.yaml, calm) in the steep profile instead of its
// constants. Without the profile in the right-hand side the truth's Ps would be ISA's at
// -40 K / 900 m; without it in the autopilot the schedule's 160 and 250 kt would be flown as TAS
// for the constants' air (0 K, 0 m here): 8 % off in the speed of sound alone.
TEST(AtmosphereProfile, ReachesTheTruthAtEverySampleAndTheAutopilotFliesTheScheduleInIt) {
  FlightSpec spec = load_flight_file(test::source_path("scenarios/flights/takeoff-climb.yaml"));
  spec.turbulence.reset();
  spec.environment.atmosphere = {};
  spec.environment.atmosphere_profile = steep_profile();
  // Lift-off on the schedule's 160 kt in this air (the file's TAS is for its constants).
  AirState air0;
  ASSERT_TRUE(atmosphere(spec.initial.altitude_m, steep_profile().at(spec.initial.altitude_m, {}), air0));
  spec.initial.tas_mps.reset();
  spec.initial.mach = mach_from_cas(160.0 * kKtToMps, air0.p_Pa);
  spec.duration_s = 300.0;
  spec.rate_hz = 2.0;
  const PreparedFlight f = prepare_flight(spec);
  const Trajectory tr = simulate(f.setup);
  ASSERT_FALSE(tr.error) << tr.error->reason;
  ASSERT_EQ(tr.samples.size(), 601u);
  const AtmosphereProfile p = steep_profile();
  double h_max = 0.0, cas_v2_err = 0.0, cas_250_err = 0.0;
  int n_v2 = 0, n_250 = 0;
  for (const TruthSample& s : tr.samples) {
    const double h = s.altitude_m;
    // The offsets at h, from the rows by hand (h stays within 0 .. 3000 m here).
    const double f01 = std::clamp(h / 1000.0, 0.0, 1.0), f12 = std::clamp((h - 1000.0) / 2000.0, 0.0, 1.0);
    const double d = h < 1000.0 ? -40.0 + 10.0 * f01 : -30.0 - 15.0 * f12;
    const double zc = h < 1000.0 ? 200.0 + 400.0 * f01 : 600.0 + 300.0 * f12;
    const double T = kIsaT0 - kIsaLapse * h + d;                          // Alcalay et al. eq. (3)
    const double zp = h / (1.0 + d / kIsaT0) - zc;                        // eq. (4)
    const double ps = kIsaP0 * std::pow(1.0 - kIsaLapse * zp / kIsaT0,  // eq. (3)
                                        kStandardGravity / (kGasConstantAir * kIsaLapse));
    ASSERT_NEAR(s.T_static_K, T, 1e-9 * T) << s.t;
    ASSERT_NEAR(s.p_static_Pa, ps, 1e-9 * ps) << s.t;
    h_max = std::max(h_max, h);
    const double h_ft = h / kFtToM, cas_kt = s.cas_mps / kKtToMps;
    if (s.t > 5 && h_ft < 1400) cas_v2_err = std::max(cas_v2_err, std::abs(cas_kt - 160.0)), ++n_v2;
    if (h_ft > 3600 && h_ft < 9000) cas_250_err = std::max(cas_250_err, std::abs(cas_kt - 250.0)), ++n_250;
  }
  // The climb crosses the rows (0, 1000 m) and reaches the last one's segment.
  EXPECT_GT(h_max, 2000.0);
  EXPECT_GT(n_v2, 20);
  EXPECT_GT(n_250, 20);
  // Measured in the file's constants (autopilot_climb_test): within 0.4 kt at V2 + 10 and 2.9 kt
  // after the flaps' retraction at 230 kt; here the profile's gradients add their share to the
  // speed-on-pitch loop's integral (measured 2.4 kt).
  EXPECT_LT(cas_v2_err, 1.0);
  EXPECT_LT(cas_250_err, 3.5);
  // The trim is in the profile too: the lift-off at the 160 kt asked in the profile's air.
  EXPECT_NEAR(tr.samples.front().cas_mps / kKtToMps, 160.0, 0.2);
}

}  // namespace atmosphere_profile_test
}  // namespace fdi
