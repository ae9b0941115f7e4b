// ISA against the ICAO standard-atmosphere table (Doc 7488, geopotential altitudes), the
// offsets of Alcalay et al. eqs. (3)-(4), hydrostatic balance, and the air-data round trips.
#include <gtest/gtest.h>

#include <cmath>

#include "fdi/models/air_data.hpp"
#include "fdi/models/atmosphere.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {
namespace atmosphere_test {

struct IcaoRow {
  double h_m, T_K, p_Pa, rho;
};

// ICAO Doc 7488 (geopotential altitude), 5-6 significant digits.
constexpr IcaoRow kIcao[] = {
    {0.0, 288.15, 101325.0, 1.22500},   {1000.0, 281.65, 89874.6, 1.11164},
    {5000.0, 255.65, 54019.9, 0.736116}, {11000.0, 216.65, 22632.1, 0.363918},
    {15000.0, 216.65, 12044.6, 0.193674}, {20000.0, 216.65, 5474.89, 0.0880349},
};

TEST(Atmosphere, MatchesTheIcaoTable) {
  for (const IcaoRow& row : kIcao) {
    SCOPED_TRACE(row.h_m);
    AirState a;
    ASSERT_TRUE(atmosphere(row.h_m, {}, a));
    EXPECT_NEAR(a.T_K, row.T_K, 1e-9);
    EXPECT_NEAR(a.p_Pa / row.p_Pa, 1.0, 1e-5);
    EXPECT_NEAR(a.rho_kgpm3 / row.rho, 1.0, 1e-5);
    EXPECT_DOUBLE_EQ(a.pressure_altitude_m, row.h_m);
  }
  AirState sl;
  ASSERT_TRUE(atmosphere(0.0, {}, sl));
  EXPECT_NEAR(sl.a_mps, 340.294, 1e-3);
}

TEST(Atmosphere, RefusesAltitudesOutsideTheModel) {
  AirState a;
  EXPECT_FALSE(atmosphere(20000.1, {}, a));
  EXPECT_FALSE(atmosphere(-1000.1, {}, a));
  EXPECT_FALSE(atmosphere(std::nan(""), {}, a));
  EXPECT_TRUE(atmosphere(-1000.0, {}, a));
}

TEST(Atmosphere, PressureAltitudeRoundTrips) {
  for (double zp = -1000.0; zp <= 20000.0; zp += 250.0)
    EXPECT_NEAR(isa_pressure_altitude(isa_pressure(zp)), zp, 1e-7) << zp;
}

TEST(Atmosphere, TemperatureOffsetFollowsAlcalayEq3) {
  const AtmosphereOffsets hot{15.0, 0.0};
  for (double h : {0.0, 3000.0, 10999.0, 12000.0, 19000.0}) {
    AirState a;
    ASSERT_TRUE(atmosphere(h, hot, a));
    EXPECT_NEAR(a.T_K, isa_temperature(h) + 15.0, 1e-12) << h;
  }
}

TEST(Atmosphere, PressureAltitudeIsAlcalayEq4BelowTheTropopause) {
  const AtmosphereOffsets o{-12.0, 150.0};
  for (double h : {0.0, 2500.0, 8000.0, 10999.0}) {
    EXPECT_NEAR(pressure_altitude(h, o), pressure_altitude_alcalay_eq4(h, o), 1e-9) << h;
    EXPECT_NEAR(pressure_altitude_alcalay_eq4(h, o), h / (1.0 - 12.0 / 288.15) - 150.0, 1e-9);
  }
  // Above it, eq. (4) as printed jumps; the simulator's form stays continuous.
  const double below = pressure_altitude(kIsaTropopause - 1e-6, o);
  const double above = pressure_altitude(kIsaTropopause + 1e-6, o);
  EXPECT_NEAR(below, above, 1e-5);
  EXPECT_GT(std::abs(pressure_altitude_alcalay_eq4(kIsaTropopause - 1e-6, o) -
                     pressure_altitude_alcalay_eq4(kIsaTropopause + 1e-6, o)),
            10.0);
}

TEST(Atmosphere, BarometricCorrectionShiftsPressureAltitude) {
  AirState a, b;
  ASSERT_TRUE(atmosphere(1500.0, {}, a));
  ASSERT_TRUE(atmosphere(1500.0, {0.0, 100.0}, b));
  EXPECT_NEAR(b.pressure_altitude_m, 1400.0, 1e-9);
  EXPECT_NEAR(b.p_Pa, isa_pressure(1400.0), 1e-9);
  EXPECT_GT(b.p_Pa, a.p_Pa);
}

// dp/dh = -rho g: with a temperature offset the atmosphere is hydrostatic where the pressure layer
// and the temperature layer agree (everywhere but the thin band between the two tropopauses). A
// barometric correction z_C is not: eq. (4) shifts the pressure altitude, which departs from
// hydrostatic balance by about G_Z z_C / T (0.45 % for 200 m); that is Alcalay et al.'s model.
TEST(Atmosphere, IsHydrostaticWithOffsets) {
  for (const AtmosphereOffsets o : {AtmosphereOffsets{0, 0}, AtmosphereOffsets{20, 0},
                                    AtmosphereOffsets{-25, 0}}) {
    for (double h : {100.0, 4000.0, 9000.0, 13000.0, 18000.0}) {
      AirState lo, mid, hi;
      const double dh = 0.5;
      ASSERT_TRUE(atmosphere(h - dh, o, lo));
      ASSERT_TRUE(atmosphere(h, o, mid));
      ASSERT_TRUE(atmosphere(h + dh, o, hi));
      const double dpdh = (hi.p_Pa - lo.p_Pa) / (2 * dh);
      EXPECT_NEAR(dpdh / (-mid.rho_kgpm3 * kStandardGravity), 1.0, 1e-6)
          << "h=" << h << " dISA=" << o.delta_isa_K;
    }
  }
}

TEST(AirData, CasEqualsTasAtSeaLevelIsa) {
  for (double tas : {50.0, 120.0, 250.0}) {
    const double mach = mach_from_tas(tas, kIsaT0);
    EXPECT_NEAR(cas_from_mach(mach, kIsaP0), tas, 1e-9);
  }
}

TEST(AirData, RoundTrips) {
  for (double mach : {0.05, 0.3, 0.6, 0.85, 0.98}) {
    for (double ps : {101325.0, 54019.9, 22632.1, 5474.89}) {
      const double pt = total_pressure(ps, mach);
      EXPECT_NEAR(mach_from_pressures(pt, ps), mach, 1e-12);
      const double cas = cas_from_pressures(pt, ps);
      EXPECT_NEAR(mach_from_cas(cas, ps), mach, 1e-12);
      EXPECT_NEAR(impact_pressure_from_cas(cas), pt - ps, 1e-8 * ps);
    }
    EXPECT_NEAR(static_temperature(total_temperature(216.65, mach), mach), 216.65, 1e-12);
    EXPECT_NEAR(mach_from_tas(tas_from_mach(mach, 250.0), 250.0), mach, 1e-14);
  }
}

// At low speed the impact pressure tends to the incompressible 1/2 rho V^2 (+ V^4 terms).
TEST(AirData, ImpactPressureTendsToDynamicPressureAtLowSpeed) {
  const double v = 20.0;
  const double qc = impact_pressure_from_cas(v);
  const double q = 0.5 * kIsaRho0 * v * v;
  const double m = v / speed_of_sound(kIsaT0);
  EXPECT_NEAR(qc / q, 1.0 + m * m / 4.0, 1e-5);
}

}  // namespace atmosphere_test
}  // namespace fdi
