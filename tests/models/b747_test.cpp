// The Boeing 747-100 model (scenarios/aircraft/b747.yaml) against the numbers it was built from:
// trim at each tabulated CR-2144 condition, the modes of the linearised model against CR-2144's
// transfer-function denominators (and Etkin & Reid at FC 9), the shape of the lift curve, the
// continuity of the Mach schedule, and a cruise flight with an elevator doublet.
// Published values: docs/b747-data.md (sections in the comments).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fdi/models/b747_aero.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/linearization.hpp"
#include "fdi/models/simulation.hpp"
#include "fdi/models/trim.hpp"
#include "flight_fixture.hpp"

namespace fdi {
namespace b747_test {

AircraftParams b747_params() { return load_aircraft_file(test::source_path("scenarios/aircraft/b747.yaml")); }

const B747AeroParams& aero_of(const AircraftParams& p) { return std::get<B747AeroParams>(p.aero); }

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

// A tabulated flight condition and what the sources print for it.
struct Published {
  const char* name;
  double altitude_m, mach;
  bool approach_mass;      // CR-2144 Table IX-3 FC 1-2 mass and inertia instead of FC 3-10
  int configuration;       // of b747.yaml: 0 clean, 1 flaps 20, 2 flaps 30 gear down
  double alpha_deg, cl;    // trim (gamma = 0, so theta = alpha)
  // How far the trim may differ (B747Trim below says why), in alpha (deg), in CL (relative) and
  // the elevator's reach (deg).
  double alpha_tol_deg, cl_tol, elevator_max_deg;
  // CR-2144 Table IX-5 (elevator transfer-function denominators) and IX-9 (aileron), via the
  // T2 transcription (FC 9 also via T1): data doc sect. 4.
  double sp_wn, sp_zeta, ph_wn, ph_zeta, dr_wn, dr_zeta, roll_inv_t, spiral_inv_t;
};

// CL: FC 1 Table IX-1, FC 2 Table IX-2 (Caughey the same), FC 6 Roskam CL1, FC 9 Caughey Table 5.3 (W/q S from
// Table IX-3 is 0.654), FC 10 Roskam (Caughey 0.521). Altitudes 0, 20 000 and 40 000 ft.
const Published kConditions[] = {
    // FC 1: the phugoid damping is the eigenvalue of CR-2144's own derivative tables, 0.0387 (data
    // doc sect. 4, cross-check 1), which the model is built from; the printed factor is 0.0417.
    {"FC 1 landing", 0.0, 0.198, true, 2, 8.5, 1.76, 0.7, 0.03, 3.5,  //
     0.771, 0.616, 0.152, 0.0387, 0.735, 0.0878, 1.11, 0.0427},
    {"FC 2 power approach", 0.0, 0.249, true, 1, 5.70, 1.11, 0.5, 0.02, 1.5,  //
     0.910, 0.629, 0.127, 0.0228, 0.746, 0.107, 1.23, 0.0465},
    {"FC 6 cruise low", 6096.0, 0.65, false, 0, 2.5, 0.40, 0.5, 0.02, 1.5,  //
     1.26, 0.473, 0.0653, 0.0264, 1.07, 0.0823, 0.913, 0.0108},
    {"FC 9 cruise", 12192.0, 0.80, false, 0, 4.60, 0.660, 0.5, 0.02, 1.5,  //
     0.964, 0.387, 0.0673, 0.0489, 0.947, 0.0349, 0.562, 0.00730},
    {"FC 10 cruise high", 12192.0, 0.90, false, 0, 2.4, 0.52, 0.5, 0.02, 1.5,  //
     1.35, 0.351, 0.0311, 0.304, 1.02, 0.0929, 0.478, -0.00777},
};

Aircraft aircraft_for(const Published& c) {
  AircraftParams p = b747_params();
  if (c.approach_mass) {
    // CR-2144 Table IX-3 FC 1 and 2: W 564 032 lb; Ix 14.2, Iy 32.3, Iz 45.4 x 10^6, Ixz 870 050 slug ft^2.
    p.mass_kg = 255840.6;
    p.ixx_kgm2 = 19252615;
    p.iyy_kgm2 = 43792920;
    p.izz_kgm2 = 61554135;
    p.ixz_kgm2 = 1179629;
  }
  return Aircraft(p);
}

TrimResult trim_at(const Aircraft& ac, const Published& c) {
  TrimRequest rq;
  rq.altitude_m = c.altitude_m;
  rq.mach = c.mach;
  rq.configuration = c.configuration;
  return trim(ac, Environment{}, rq);
}

// Every tabulated condition with its configuration.
struct Tabulated {
  int configuration;
  const B747FlightCondition* c;
};
std::vector<Tabulated> tabulated(const B747AeroParams& a) {
  std::vector<Tabulated> out;
  for (size_t k = 0; k < a.configurations.size(); ++k)
    for (const auto& c : a.configurations[k].conditions) out.push_back({static_cast<int>(k), &c});
  return out;
}

TEST(B747File, LoadsWithItsValues) {
  const AircraftParams a = b747_params();
  EXPECT_EQ(a.name, "b747");
  EXPECT_DOUBLE_EQ(a.mass_kg, 288773.0);
  EXPECT_DOUBLE_EQ(a.ixz_kgm2, 1315219.0);
  EXPECT_FALSE(a.gravity_mps2.has_value());
  ASSERT_EQ(a.engines.size(), 4u);
  for (const auto& e : a.engines) {
    EXPECT_DOUBLE_EQ(e.thrust_per_throttle_N, 193498.0);
    EXPECT_DOUBLE_EQ(e.density_lapse_exponent, 0.75);
    // 2.5 deg nose-up: the thrust has an upward (-z) body component.
    EXPECT_NEAR(e.thrust_axis_body.x(), std::cos(2.5 * kDegToRad), 1e-15);
    EXPECT_NEAR(e.thrust_axis_body.z(), -std::sin(2.5 * kDegToRad), 1e-15);
  }
  EXPECT_DOUBLE_EQ(a.aileron.max_rad, 40.0 * kDegToRad);
  const B747AeroParams& aero = aero_of(a);
  ASSERT_EQ(aero.configurations.size(), 3u);
  EXPECT_EQ(aero.configurations[0].name, "clean");
  EXPECT_EQ(aero.configurations[1].name, "flaps_20");
  EXPECT_EQ(aero.configurations[2].name, "landing");
  EXPECT_DOUBLE_EQ(aero.configuration_travel_s, 20.0);
  const auto& clean = aero.configurations[0].conditions;
  ASSERT_EQ(clean.size(), 3u);
  const double machs[] = {0.65, 0.80, 0.90};
  for (size_t i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(clean[i].mach, machs[i]);
  ASSERT_EQ(aero.configurations[1].conditions.size(), 1u);
  EXPECT_DOUBLE_EQ(aero.configurations[1].conditions[0].mach, 0.249);
  ASSERT_EQ(aero.configurations[2].conditions.size(), 1u);
  const B747FlightCondition& fc1 = aero.configurations[2].conditions[0];
  EXPECT_DOUBLE_EQ(fc1.mach, 0.198);
  EXPECT_DOUBLE_EQ(fc1.cl_trim, 1.76);
  EXPECT_DOUBLE_EQ(fc1.croll_aileron, -0.0530);  // Etkin's sign
  const B747FlightCondition& fc9 = clean[1];
  EXPECT_EQ(fc9.name, "cruise (CR-2144 FC 9)");
  EXPECT_DOUBLE_EQ(fc9.alpha_trim_rad, 4.60 * kDegToRad);
  EXPECT_DOUBLE_EQ(fc9.cm_alphadot, -6.314);
  EXPECT_DOUBLE_EQ(fc9.cn_r, -0.2737);
  EXPECT_DOUBLE_EQ(fc9.croll_aileron, -0.01368);  // Etkin's sign
  EXPECT_DOUBLE_EQ(fc9.alpha_break_rad, 7.0 * kDegToRad);
  std::string why;
  EXPECT_TRUE(a.is_valid(&why)) << why;
}

// Acceptance of the model: trim attitude within 0.5 deg and CL within 2 % at each tabulated
// condition. The differences that remain come from ISA density (CR-2144's q-bar at 40 000 ft
// implies 1 % denser air), the thrust's share of the lift, and the elevator that balances the
// thrust moment. At FC 1 (flaps 30, gear down, CD 0.263) the thrust is 1.6 times FC 2's: its
// component across the path carries 2.8 % of the weight (the lift 2.3 % below W / q S, alpha
// 0.6 deg lower) and its moment below the CG takes 3 deg of elevator, hence its wider bounds.
TEST(B747Trim, ReproducesTheTabulatedTrimAtEachCondition) {
  for (const Published& c : kConditions) {
    SCOPED_TRACE(c.name);
    const Aircraft ac = aircraft_for(c);
    const TrimResult r = trim_at(ac, c);
    EXPECT_LE(r.residual, 1e-8);
    EXPECT_NEAR(r.alpha * kRadToDeg, c.alpha_deg, c.alpha_tol_deg);
    EXPECT_NEAR(r.theta * kRadToDeg, c.alpha_deg, c.alpha_tol_deg);
    EXPECT_LT(rel(r.truth.lift_coefficient, c.cl), c.cl_tol);
    // Trimmed with the stabiliser's trim setting: the elevator stays within a degree and a half
    // (FC 1: three and a half).
    EXPECT_LT(std::abs(r.commands.surfaces.elevator), c.elevator_max_deg * kDegToRad);
    EXPECT_NEAR(r.commands.surfaces.aileron, 0.0, 1e-9);
    EXPECT_NEAR(r.commands.surfaces.rudder, 0.0, 1e-9);
    EXPECT_LT(r.commands.throttle[0], 1.0);
  }
}

// Acceptance of the model: short-period and Dutch-roll frequency and damping within 10 % of
// CR-2144's Tables IX-5 and IX-9. Expected differences (scenarios/aircraft/b747.yaml): Cm_alphadot
// folded into Cm_q (+1.5 to +2.5 % in SP frequency, the same less damping), CL_alphadot left out
// (-0.3 to -1.7 %), ISA instead of CR-2144's density. The other modes are checked with the margin
// they achieve: the phugoid rests on the Mach derivatives read from plots and on a thrust that does
// not vary with speed, so it is held to 10 % in frequency and 15 % in damping.
TEST(B747Modes, MatchCr2144AtEachCondition) {
  for (const Published& c : kConditions) {
    SCOPED_TRACE(c.name);
    const Aircraft ac = aircraft_for(c);
    const LinearModel lm = linearize(ac, Environment{}, trim_at(ac, c));
    const LongitudinalModes lon = longitudinal_modes(lm.longitudinal);
    const LateralModes lat = lateral_modes(lm.lateral);
    ASSERT_TRUE(lon.short_period && lon.phugoid && lat.dutch_roll && lat.roll && lat.spiral);
    EXPECT_LT(rel(lon.short_period->omega_n_radps, c.sp_wn), 0.10);
    EXPECT_LT(rel(lon.short_period->zeta, c.sp_zeta), 0.10);
    EXPECT_LT(rel(lat.dutch_roll->omega_n_radps, c.dr_wn), 0.10);
    EXPECT_LT(rel(lat.dutch_roll->zeta, c.dr_zeta), 0.10);
    EXPECT_LT(rel(-lat.roll->eigenvalue, c.roll_inv_t), 0.10);
    EXPECT_LT(rel(-lat.spiral->eigenvalue, c.spiral_inv_t), 0.10);  // FC 10: divergent in both
    EXPECT_LT(rel(lon.phugoid->omega_n_radps, c.ph_wn), 0.10);
    EXPECT_LT(rel(lon.phugoid->zeta, c.ph_zeta), 0.15) << lon.phugoid->zeta;
  }
}

// Etkin & Reid ch. 6 at FC 9: the longitudinal eigenvalues printed by the Stanford AA271a code
// ("Etkin and Reid page 166"), -0.37168 +- 0.88692 i and -3.2889e-3 +- 6.7202e-2 i; the lateral
// ones computed in the data doc (sect. 4) from Etkin's data as transcribed in the MIT 16.333 code.
TEST(B747Modes, MatchEtkinAtFc9) {
  const Published& c = kConditions[3];
  const Aircraft ac = aircraft_for(c);
  const LinearModel lm = linearize(ac, Environment{}, trim_at(ac, c));
  const LongitudinalModes lon = longitudinal_modes(lm.longitudinal);
  const LateralModes lat = lateral_modes(lm.lateral);
  ASSERT_TRUE(lon.short_period && lon.phugoid && lat.dutch_roll && lat.roll && lat.spiral);
  EXPECT_LT(rel(lon.short_period->omega_n_radps, 0.96166), 0.10);
  EXPECT_LT(rel(lon.short_period->zeta, 0.38650), 0.10);
  EXPECT_LT(rel(lon.phugoid->omega_n_radps, 0.06728), 0.10);
  EXPECT_LT(rel(lon.phugoid->zeta, 0.04888), 0.10);
  EXPECT_LT(rel(lat.dutch_roll->omega_n_radps, 0.9476), 0.10);
  EXPECT_LT(rel(lat.dutch_roll->zeta, 0.0349), 0.10);
  EXPECT_LT(rel(-lat.roll->eigenvalue, 0.5633), 0.10);
  EXPECT_LT(rel(-lat.spiral->eigenvalue, 0.00726), 0.10);
}

AeroInput at(double alpha, double mach, double configuration = 0.0) {
  AeroInput in;
  in.alpha = alpha;
  in.mach = mach;
  in.configuration = configuration;
  in.tas = 200.0;
  return in;
}

// At a tabulated Mach the model is that condition's local model: the trim values and the
// derivatives come back exactly, the Mach derivatives included (the blend's weight has zero slope
// there).
TEST(B747Aero, ReturnsTheTabulatedValuesAndDerivativesAtEachCondition) {
  const AircraftParams p = b747_params();
  const B747Aero aero(aero_of(p));
  for (const Tabulated& t : tabulated(aero_of(p))) {
    const B747FlightCondition& c = *t.c;
    const double configuration = t.configuration;
    SCOPED_TRACE(c.name);
    const AeroCoefficients k = aero.coefficients(at(c.alpha_trim_rad, c.mach, configuration));
    EXPECT_NEAR(k.lift, c.cl_trim, 1e-12);
    EXPECT_NEAR(k.drag, c.cd_trim, 1e-12);
    EXPECT_NEAR(k.moment_body.y(), c.cm_trim, 1e-12);
    // Steps: the blend's weight grows as 3 (h / dM)^2 on one side, an O(h) error in a central
    // difference of Mach; 1e-7 keeps it near 1e-6.
    const double h = 1e-6, hm = 1e-7;
    auto d_dmach = [&](auto f) {
      return (f(aero.coefficients(at(c.alpha_trim_rad, c.mach + hm, configuration))) -
              f(aero.coefficients(at(c.alpha_trim_rad, c.mach - hm, configuration)))) / (2 * hm);
    };
    auto d_dalpha = [&](auto f) {
      return (f(aero.coefficients(at(c.alpha_trim_rad + h, c.mach, configuration))) -
              f(aero.coefficients(at(c.alpha_trim_rad - h, c.mach, configuration)))) / (2 * h);
    };
    const auto lift = [](const AeroCoefficients& x) { return x.lift; };
    const auto drag = [](const AeroCoefficients& x) { return x.drag; };
    const auto pitch = [](const AeroCoefficients& x) { return x.moment_body.y(); };
    EXPECT_NEAR(d_dalpha(lift), c.cl_alpha, 1e-6);
    EXPECT_NEAR(d_dalpha(drag), c.cd_alpha, 1e-6);
    EXPECT_NEAR(d_dalpha(pitch), c.cm_alpha, 1e-6);
    EXPECT_NEAR(d_dmach(lift), c.cl_mach, 1e-5);
    EXPECT_NEAR(d_dmach(drag), c.cd_mach, 1e-5);
    EXPECT_NEAR(d_dmach(pitch), c.cm_mach, 1e-5);
    // Stability-axis moments at the trim alpha: a pure stability-axis yaw rate r_s, i.e. body rates
    // (p, r) = r_s (-sin alpha, cos alpha), gives Cl_r and Cn_r.
    AeroInput in = at(c.alpha_trim_rad, c.mach, configuration);
    in.p_hat = -0.01 * std::sin(c.alpha_trim_rad);
    in.r_hat = 0.01 * std::cos(c.alpha_trim_rad);
    const AeroCoefficients kr = aero.coefficients(in);
    const double ca = std::cos(c.alpha_trim_rad), sa = std::sin(c.alpha_trim_rad);
    const double cl_s = kr.moment_body.x() * ca + kr.moment_body.z() * sa;
    const double cn_s = kr.moment_body.z() * ca - kr.moment_body.x() * sa;
    EXPECT_NEAR(cl_s, 0.01 * c.croll_r, 1e-12);
    EXPECT_NEAR(cn_s, 0.01 * c.cn_r, 1e-12);
  }
}

// The effector signs the file's comments promise: positive elevator (trailing edge down) pitches
// nose down, positive aileron (right aileron down, Etkin's and RCAM's sign) rolls left, positive
// rudder (trailing edge left) yaws nose left with a side force to the right.
TEST(B747Aero, EffectorSignsAreTheSimulatorsConvention) {
  const AircraftParams p = b747_params();
  const B747Aero aero(aero_of(p));
  for (const Tabulated& t : tabulated(aero_of(p))) {
    const B747FlightCondition& c = *t.c;
    const double configuration = t.configuration;
    SCOPED_TRACE(c.name);
    const AeroCoefficients k0 = aero.coefficients(at(c.alpha_trim_rad, c.mach, configuration));
    auto with = [&](SurfacePositions s) {
      AeroInput in = at(c.alpha_trim_rad, c.mach, configuration);
      in.surfaces = s;
      return aero.coefficients(in);
    };
    const double d = 0.01;
    EXPECT_LT(with({d, 0, 0}).moment_body.y(), k0.moment_body.y());
    EXPECT_GT(with({d, 0, 0}).lift, k0.lift);
    EXPECT_LT(with({0, d, 0}).moment_body.x(), 0.0);
    EXPECT_LT(with({0, 0, d}).moment_body.z(), 0.0);
    EXPECT_GT(with({0, 0, d}).force_body.y(), 0.0);
    // Sideslip: weathercock stability and dihedral effect.
    AeroInput in = at(c.alpha_trim_rad, c.mach, configuration);
    in.beta = d;
    EXPECT_GT(aero.coefficients(in).moment_body.z(), 0.0);
    EXPECT_LT(aero.coefficients(in).moment_body.x(), 0.0);
  }
}

TEST(B747Aero, LiftCurveIsC1AtTheBreakAndPeaksAtClMax) {
  const AircraftParams p = b747_params();
  const B747Aero aero(aero_of(p));
  for (const Tabulated& t : tabulated(aero_of(p))) {
    const B747FlightCondition& c = *t.c;
    const double configuration = t.configuration;
    SCOPED_TRACE(c.name);
    auto cl = [&](double a) { return aero.coefficients(at(a, c.mach, configuration)).lift; };
    const double ab = c.alpha_break_rad, as = c.alpha_stall_rad(), e = 1e-7, h = 1e-5;
    EXPECT_GT(as, ab);
    // Continuous, and one slope on both sides of the break: CL_alpha.
    EXPECT_NEAR((cl(ab + e) - cl(ab - e)) / (2 * e), c.cl_alpha, 1e-5);
    EXPECT_NEAR((cl(ab) - cl(ab - h)) / h, c.cl_alpha, 1e-6);
    EXPECT_NEAR((cl(ab + h) - cl(ab)) / h, c.cl_alpha, 1e-3);  // the parabola's curvature: O(h)
    // Straight below the break.
    EXPECT_NEAR(cl(ab - 0.05), c.cl_trim + c.cl_alpha * (ab - 0.05 - c.alpha_trim_rad), 1e-12);
    // The maximum is CL_max, reached at the stall angle with zero slope, and held beyond.
    EXPECT_NEAR(cl(as), c.cl_max, 1e-12);
    EXPECT_NEAR((cl(as) - cl(as - h)) / h, 0.0, 1e-3);
    EXPECT_DOUBLE_EQ(cl(as + 0.1), c.cl_max);
    double peak = -1.0;
    for (double a = ab - 0.1; a < as + 0.2; a += 1e-4) peak = std::max(peak, cl(a));
    EXPECT_NEAR(peak, c.cl_max, 1e-12);
    // Past the break the drag keeps rising (separated flow), the lift does not.
    const double cd_b = aero.coefficients(at(ab, c.mach, configuration)).drag;
    EXPECT_GT(aero.coefficients(at(as + 0.1, c.mach, configuration)).drag, cd_b);
  }
  // Trim may use the lift curve up to the latest stall (flaps 30, gear down: 19.6 deg).
  EXPECT_NEAR(aero.alpha_max() * kRadToDeg, 19.6, 0.05);
  EXPECT_DOUBLE_EQ(aero.alpha_max(), aero_of(p).configurations[2].conditions[0].alpha_stall_rad());
}

// Forces, moments, lift and drag at a non-trivial state where every derivative contributes.
Eigen::Matrix<double, 8, 1> coefficient_vector(const B747Aero& aero, double mach, double configuration) {
  AeroInput in = at(4.0 * kDegToRad, mach, configuration);
  in.beta = 0.02;
  in.p_hat = 0.003;
  in.q_hat = 0.002;
  in.r_hat = -0.002;
  in.surfaces = {0.02, -0.05, 0.03};
  const AeroCoefficients k = aero.coefficients(in);
  Eigen::Matrix<double, 8, 1> v;
  v.head<3>() = k.force_body;
  v.segment<3>(3) = k.moment_body;
  v[6] = k.lift;
  v[7] = k.drag;
  return v;
}

// Every coefficient of a configuration is continuous in Mach, with a continuous slope, across its
// tabulated conditions and at the ends of its schedule.
TEST(B747Aero, MachScheduleIsContinuous) {
  const AircraftParams p = b747_params();
  const B747Aero aero(aero_of(p));
  for (int k = 0; k < aero.configuration_count(); ++k) {
    SCOPED_TRACE(aero.configuration_name(k));
    std::vector<double> machs = {0.2};
    for (const auto& c : aero_of(p).configurations[static_cast<size_t>(k)].conditions) machs.push_back(c.mach);
    machs.push_back(0.95);
    const double e = 1e-9, h = 1e-5;
    for (double m : machs) {
      SCOPED_TRACE(m);
      EXPECT_LT((coefficient_vector(aero, m + e, k) - coefficient_vector(aero, m - e, k)).lpNorm<Eigen::Infinity>(), 1e-7);
      // Left and right slopes agree (to the O(h) of one-sided differences).
      // eval(): an Eigen expression held by auto would refer to the temporaries it was made of.
      const auto left = ((coefficient_vector(aero, m, k) - coefficient_vector(aero, m - h, k)) / h).eval();
      const auto right = ((coefficient_vector(aero, m + h, k) - coefficient_vector(aero, m, k)) / h).eval();
      EXPECT_LT((left - right).lpNorm<Eigen::Infinity>(), 1e-3);
    }
    // No jump anywhere: a fine sweep changes no coefficient by more than a bounded slope allows.
    for (double m = 0.2; m < 0.95; m += 1e-3)
      EXPECT_LT((coefficient_vector(aero, m + 1e-3, k) - coefficient_vector(aero, m, k)).lpNorm<Eigen::Infinity>(), 5e-3)
          << m;
  }
  // The blend weight of the clean conditions: 0 at a condition, 1/2 halfway, the ends held.
  const auto& c = aero_of(p).configurations[0].conditions;
  EXPECT_EQ(aero.blend(c[1].mach).lower, 1);
  EXPECT_DOUBLE_EQ(aero.blend(c[1].mach).weight, 0.0);
  EXPECT_NEAR(aero.blend(0.5 * (c[1].mach + c[2].mach)).weight, 0.5, 1e-12);
  EXPECT_EQ(aero.blend(0.1).lower, 0);
  EXPECT_DOUBLE_EQ(aero.blend(0.1).weight, 0.0);
  EXPECT_EQ(aero.blend(0.99).lower, 2);
  EXPECT_DOUBLE_EQ(aero.blend(0.99).weight, 0.0);
}

// Between two configurations the coefficients are the blend of the two, continuous with a
// continuous slope in the flaps' position: at a setting exactly that configuration's, halfway
// the mean of the two (smoothstep(1/2) = 1/2), and no slope at either setting.
TEST(B747Aero, ConfigurationBlendIsContinuous) {
  const AircraftParams p = b747_params();
  const B747Aero aero(aero_of(p));
  const double m = 0.3, h = 1e-6;
  for (int k = 0; k + 1 < aero.configuration_count(); ++k) {
    SCOPED_TRACE(k);
    const auto lo = coefficient_vector(aero, m, k), hi = coefficient_vector(aero, m, k + 1);
    EXPECT_LT((coefficient_vector(aero, m, k + 0.5) - 0.5 * (lo + hi)).lpNorm<Eigen::Infinity>(), 1e-12);
    EXPECT_LT((coefficient_vector(aero, m, k + h) - lo).lpNorm<Eigen::Infinity>(), 1e-9);
    EXPECT_LT((coefficient_vector(aero, m, k + 1 - h) - hi).lpNorm<Eigen::Infinity>(), 1e-9);
    for (double x = k; x < k + 1; x += 0.01)
      EXPECT_LT((coefficient_vector(aero, m, x + 0.01) - coefficient_vector(aero, m, x)).lpNorm<Eigen::Infinity>(),
                0.02 * (hi - lo).lpNorm<Eigen::Infinity>() + 1e-12)
          << x;
  }
  // Beyond the ends: the end configuration.
  EXPECT_LT((coefficient_vector(aero, m, -1.0) - coefficient_vector(aero, m, 0.0)).lpNorm<Eigen::Infinity>(), 1e-15);
  EXPECT_LT((coefficient_vector(aero, m, 5.0) - coefficient_vector(aero, m, 2.0)).lpNorm<Eigen::Infinity>(), 1e-15);
}

// Cruise (M 0.8 at 35 000 ft) with an elevator doublet, open loop for 60 s: the short period
// settles, the lightly damped phugoid stays small, nothing diverges.
TEST(B747Flight, CruiseDoubletStaysBounded) {
  const Aircraft ac(b747_params());
  TrimRequest rq;
  rq.altitude_m = 10668.0;
  rq.mach = 0.8;
  const TrimResult r = trim(ac, Environment{}, rq);
  ASSERT_LE(r.residual, 1e-8);
  ControlInput doublet;
  doublet.channel = ControlChannel::elevator;
  doublet.shape = InputShape::doublet;
  doublet.start_s = 5.0;
  doublet.width_s = 2.0;
  doublet.amplitude = 1.0 * kDegToRad;
  SimulationSetup s;
  s.aircraft = &ac;
  s.initial_state = r.state;
  s.commands = std::make_shared<OpenLoopCommands>(ControlSchedule(r.commands, {doublet}, ac.engine_count()));
  s.duration_s = 60.0;
  s.rate_hz = 20.0;
  const Trajectory tr = simulate(s);
  ASSERT_FALSE(tr.error) << tr.error->reason;
  ASSERT_EQ(tr.samples.size(), 1201u);
  double q_peak = 0, q_late = 0, da = 0, dh = 0, dv = 0, dphi = 0;
  for (const TruthSample& x : tr.samples) {
    const double q = std::abs(x.omega_body.y());
    q_peak = std::max(q_peak, q);
    if (x.t > 40.0) q_late = std::max(q_late, q);
    da = std::max(da, std::abs(x.alpha - r.alpha));
    dh = std::max(dh, std::abs(x.altitude_m - rq.altitude_m));
    dv = std::max(dv, std::abs(x.tas_mps - r.tas_mps));
    dphi = std::max(dphi, std::abs(x.phi));
  }
  // Measured: q peaks at 1.7 deg/s, alpha moves by 1.3 deg, the phugoid by 8 m and 0.4 m/s.
  EXPECT_GT(q_peak, 1.0 * kDegToRad);  // the doublet does excite the short period
  EXPECT_LT(q_late, 0.05 * q_peak);    // ... which has settled 30 s after it
  EXPECT_LT(da, 2.0 * kDegToRad);
  EXPECT_LT(dh, 30.0);
  EXPECT_LT(dv, 2.0);
  EXPECT_LT(dphi, 1e-9);  // symmetric: no lateral motion
}

}  // namespace b747_test
}  // namespace fdi
