// Alcalay et al. eqs. (9.1)-(9.3), (10) and Table 1 against independent computations: a consistent air
// state is built from a chosen Mach with the models' own air-data and atmosphere formulas (which
// the FDI code does not use for eqs. 9), then each measured quantity is perturbed in turn.
#include <gtest/gtest.h>

#include <cmath>

#include "fdi/estimators/airdata_fdi_residuals.hpp"
#include "fdi/models/air_data.hpp"
#include "fdi/models/atmosphere.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {
namespace airdata_fdi_residuals_test {

// A transport at cruise: the measured quantities of eqs. (9) all consistent with Mach M.
struct Point {
  double mach = 0.78, z_g = 10000.0, disa = -5.0, z_c = 150.0;
  double alpha = 2.5 * kDegToRad, nx = 0.04;
  double cl0 = 0.25, cl_alpha = 5.5;  // the test's lift model C_L(alpha)
  double mass = 280000.0, S = 511.0;
  double ps = 0, pt = 0, ts = 0, tt = 0, nz = 0, lift_scale = 0;

  double cl(double a) const { return cl0 + cl_alpha * a; }
  explicit Point(double m = 0.78) : mach(m) {
    ps = isa_pressure(pressure_altitude_alcalay_eq4(z_g, {disa, z_c}));
    ts = isa_temperature(z_g) + disa;
    pt = total_pressure(ps, mach);
    tt = total_temperature(ts, mach);
    lift_scale = 2.0 * mass * kStandardGravity / (kGammaAir * S);
    // eq. (5): n_z = gamma S Ps M^2 C_L / (2 m g cos(alpha)) + n_x tan(alpha)
    nz = ps * mach * mach * cl(alpha) / (lift_scale * std::cos(alpha)) + nx * std::tan(alpha);
  }
  AirdataMachSquared m2(double pt_m, double ps_m, double tt_m, double alpha_m) const {
    return {airdata_fdi_mach_squared_from_pressures(pt_m, ps_m), airdata_fdi_mach_squared_from_temperature(tt_m, ts),
            airdata_fdi_mach_squared_from_lift(lift_scale, alpha_m, nz, nx, ps_m, cl(alpha_m))};
  }
};

TEST(AirdataFdiResiduals, ThreeMachSquaredAgreeOnAConsistentPoint) {
  for (double mach : {0.2, 0.45, 0.78, 0.86}) {
    const Point q(mach);
    const AirdataMachSquared m2 = q.m2(q.pt, q.ps, q.tt, q.alpha);
    EXPECT_NEAR(m2.p, mach * mach, 1e-12) << mach;
    EXPECT_NEAR(m2.t, mach * mach, 1e-12) << mach;
    EXPECT_NEAR(m2.l, mach * mach, 1e-12) << mach;
    const AirdataMachResiduals e = airdata_fdi_residuals(m2);
    EXPECT_NEAR(e.pt, 0.0, 1e-12);
    EXPECT_NEAR(e.pl, 0.0, 1e-12);
    EXPECT_NEAR(e.tl, 0.0, 1e-12);
  }
}

TEST(AirdataFdiResiduals, MachFromPressuresMatchesTheAirDataComputer) {
  // eq. (9.1) against the models' own inverse of Pt(Ps, M) (air_data.cpp), off the grid above.
  for (double m : {0.05, 0.3, 0.55, 0.95}) {
    const double ps = 35000.0, pt = total_pressure(ps, m);
    EXPECT_NEAR(std::sqrt(airdata_fdi_mach_squared_from_pressures(pt, ps)), mach_from_pressures(pt, ps), 1e-12);
  }
  // Not clamped: Pt below Ps gives a negative M^2 (a residual like any other).
  EXPECT_LT(airdata_fdi_mach_squared_from_pressures(99000.0, 100000.0), 0.0);
}

TEST(AirdataFdiResiduals, ResidualsAreThePairwiseDifferences) {
  const AirdataMachResiduals e = airdata_fdi_residuals({0.5, 0.3, 0.2});
  EXPECT_DOUBLE_EQ(e.pt, 0.2);
  EXPECT_DOUBLE_EQ(e.pl, 0.3);
  EXPECT_DOUBLE_EQ(e.tl, 0.1);
}

// The signature each perturbed quantity leaves, read through Table 1 with one threshold J for
// all three residuals (the table's logic, independent of the threshold design).
AirdataTable1Row signature(const AirdataMachSquared& m2, double j) {
  const AirdataMachResiduals e = airdata_fdi_residuals(m2);
  return airdata_fdi_table1(std::abs(e.pt) > j, std::abs(e.pl) > j, std::abs(e.tl) > j);
}

TEST(AirdataFdiResiduals, EachPerturbedQuantityGivesItsTable1Row) {
  const Point p;
  const double j = 0.01;
  EXPECT_EQ(signature(p.m2(p.pt, p.ps, p.tt, p.alpha), j), AirdataTable1Row::none);
  // Pt: M_P^2 alone moves -> eps_PT, eps_PL.
  EXPECT_EQ(signature(p.m2(p.pt * 1.03, p.ps, p.tt, p.alpha), j), AirdataTable1Row::pt);
  // Ps: M_P^2 and M_L^2 move, by different amounts -> all three.
  EXPECT_EQ(signature(p.m2(p.pt, p.ps * 0.94, p.tt, p.alpha), j), AirdataTable1Row::ps);
  // alpha: M_L^2 alone -> eps_PL, eps_TL.
  EXPECT_EQ(signature(p.m2(p.pt, p.ps, p.tt, p.alpha + 1.0 * kDegToRad), j), AirdataTable1Row::alpha);
  // Tt: M_T^2 alone -> eps_PT, eps_TL (the "Ps or Tt" row).
  EXPECT_EQ(signature(p.m2(p.pt, p.ps, p.tt + 2.0, p.alpha), j), AirdataTable1Row::ps_or_tt);
  // The fourth row's Ps case: M_P^2 and M_L^2 moved alike leave eps_PL under its threshold.
  // Scaling Ps and Pt together moves M_L^2 only (M_P^2 depends on Pt/Ps): not that; instead a
  // Ps error with an AoA error that compensates it in M_L^2.
  const double dps = 0.97;
  AirdataMachSquared m2 = p.m2(p.pt, p.ps * dps, p.tt, p.alpha);
  m2.l = m2.p;  // eps_PL = 0 by construction
  EXPECT_EQ(signature(m2, j), AirdataTable1Row::ps_or_tt);
}

TEST(AirdataFdiResiduals, Table1Lookup) {
  EXPECT_EQ(airdata_fdi_table1(false, false, false), AirdataTable1Row::none);
  EXPECT_EQ(airdata_fdi_table1(true, true, false), AirdataTable1Row::pt);
  EXPECT_EQ(airdata_fdi_table1(true, true, true), AirdataTable1Row::ps);
  EXPECT_EQ(airdata_fdi_table1(false, true, true), AirdataTable1Row::alpha);
  EXPECT_EQ(airdata_fdi_table1(true, false, true), AirdataTable1Row::ps_or_tt);
  EXPECT_EQ(airdata_fdi_table1(true, false, false), AirdataTable1Row::no_match);
  EXPECT_EQ(airdata_fdi_table1(false, true, false), AirdataTable1Row::no_match);
  EXPECT_EQ(airdata_fdi_table1(false, false, true), AirdataTable1Row::no_match);
  EXPECT_STREQ(airdata_table1_row_name(AirdataTable1Row::ps_or_tt), "ps_or_tt");
}

// The thresholds are n sigma of each residual; the sigmas of M_P^2 and M_T^2 against central
// differences of eqs. (9.1)-(9.2), that of M_L^2 from its relative errors.
TEST(AirdataFdiResiduals, ThresholdsPropagateTheInputErrors) {
  const Point p;
  AirdataFdiResidualParams rp;
  auto fd = [](auto f, double x, double h) { return (f(x + h) - f(x - h)) / (2.0 * h); };
  const double dpt = fd([&](double x) { return airdata_fdi_mach_squared_from_pressures(x, p.ps); }, p.pt, 1.0);
  const double dps = fd([&](double x) { return airdata_fdi_mach_squared_from_pressures(p.pt, x); }, p.ps, 1.0);
  const double dtt = fd([&](double x) { return airdata_fdi_mach_squared_from_temperature(x, p.ts); }, p.tt, 1e-3);
  const double dts = fd([&](double x) { return airdata_fdi_mach_squared_from_temperature(p.tt, x); }, p.ts, 1e-3);
  const double s_p = std::hypot(dpt, dps) * rp.pressure_error_Pa;
  const double s_t = std::hypot(dtt * rp.tt_error_K, dts * rp.ts_error_K);
  const double m2 = p.mach * p.mach;
  const double nz_eff = p.nz - p.nx * std::tan(p.alpha);
  const double s_l = m2 * std::hypot(rp.lift_relative_error, rp.nz_error / nz_eff);
  const AirdataMachResiduals j = airdata_fdi_residual_thresholds(p.pt, p.ps, p.tt, p.ts, m2, nz_eff, rp);
  EXPECT_NEAR(j.pt, rp.sigmas * std::hypot(s_p, s_t), 1e-6 * j.pt);
  EXPECT_NEAR(j.pl, rp.sigmas * std::hypot(s_p, s_l), 1e-6 * j.pl);
  EXPECT_NEAR(j.tl, rp.sigmas * std::hypot(s_t, s_l), 1e-6 * j.tl);
  // What the design implies at cruise (C_L 0.49): an AoA error of 2 deg moves C_L by 39 % and
  // M_L^2 beyond J_PL, one of 0.5 deg (10 %) does not; a Tt error of 2 K stays under J_PT (eq.
  // 9.2 is the weak one: Tt - Ts is only 26 K at M 0.78).
  const AirdataMachSquared a = p.m2(p.pt, p.ps, p.tt, p.alpha + 2.0 * kDegToRad);
  EXPECT_GT(std::abs(airdata_fdi_residuals(a).pl), j.pl);
  const AirdataMachSquared a_small = p.m2(p.pt, p.ps, p.tt, p.alpha + 0.5 * kDegToRad);
  EXPECT_LT(std::abs(airdata_fdi_residuals(a_small).pl), j.pl);
  const AirdataMachSquared t = p.m2(p.pt, p.ps, p.tt + 2.0, p.alpha);
  EXPECT_LT(std::abs(airdata_fdi_residuals(t).pt), j.pt);
}

TEST(AirdataFdiResiduals, ParamsValidation) {
  AirdataFdiResidualParams p;
  std::string why;
  EXPECT_TRUE(p.is_valid(&why)) << why;
  p.sigmas = 0.0;
  EXPECT_FALSE(p.is_valid(&why));
  EXPECT_EQ(why, "residuals.sigmas must be a positive number, got 0");
  p = {};
  p.ts_error_K = -1.0;
  EXPECT_FALSE(p.is_valid(&why));
  EXPECT_EQ(why, "residuals.ts_error_K must be >= 0, got -1");
}

}  // namespace airdata_fdi_residuals_test
}  // namespace fdi
