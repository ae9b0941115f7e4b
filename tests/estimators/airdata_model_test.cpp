// The observation functions of Alcalay et al. eq. (5) (airdata_model.hpp): every analytic Jacobian
// against central finite differences at several states, flight conditions and both aircraft
// models (the B747's ISA dynamic pressure, RCAM's constant density), above and below the
// tropopause; the pressure altitude against the simulator's own; the lift model against the
// aerodynamic model it tabulates.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <variant>
#include <vector>

#include "fdi/config/aircraft_file.hpp"
#include "fdi/estimators/airdata_lift_model.hpp"
#include "fdi/estimators/airdata_model.hpp"
#include "fdi/models/atmosphere.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/sensors/iru_misalignment.hpp"
#include "test_support.hpp"

namespace fdi {
namespace airdata_model_test {

using namespace airdata;

const AirdataLiftModel& b747_lift() {
  static const AirdataLiftModel m(load_aircraft_file(test::source_path("scenarios/aircraft/b747.yaml")));
  return m;
}
// RCAM as published, with its constant density (the shipped file flies it in ISA density).
const AirdataLiftModel& rcam_lift() {
  static const AirdataLiftModel m = [] {
    AircraftParams p = load_aircraft_file(test::source_path("scenarios/aircraft/rcam.yaml"));
    std::get<RcamAeroParams>(p.aero).fixed_density_kgpm3 = 1.225;
    return AirdataLiftModel(p);
  }();
  return m;
}

struct Case {
  AirdataState x;
  AirdataTrustedInputs z;
};

// Flight conditions from the runway to above the tropopause, with winds, offsets and rates.
std::vector<Case> cases() {
  std::vector<Case> out;
  auto add = [&](Vec3 wind, double b, double disa, double zc, EulerAngles e, Vec3 vg, Vec3 w, double nx, double h) {
    Case c;
    c.x << wind, b, disa, zc;
    c.z.c_bn = dcm_ned_to_body(e);
    c.z.v_ground_ned = vg;
    c.z.omega_body = w;
    c.z.n_x = nx;
    c.z.z_g_m = h;
    out.push_back(c);
  };
  const double d = kDegToRad;
  add({-4, 4, 0}, 0.02, -40, 900, {0.0, 12 * d, 80 * d}, {15, 70, -12}, {0.0, 0.02, 0.0}, 0.2, 20);
  add({-6, 7, 0.5}, -0.05, -40, 900, {15 * d, 8 * d, 95 * d}, {-5, 120, -9}, {0.05, 0.01, 0.03}, 0.1, 1500);
  add({2, 15, -0.3}, 0.01, 10, -200, {-5 * d, 3 * d, -30 * d}, {210, -90, -2}, {-0.02, 0.005, -0.01}, 0.02, 9500);
  add({20, -10, 1}, 0.0, 15, 300, {2 * d, 2.5 * d, 170 * d}, {-230, 20, 0.5}, {0.0, -0.01, 0.002}, 0.0, 11800);
  add({0, 0, 0}, 0.1, 0, 0, {30 * d, 5 * d, 0.0}, {80, 10, 1}, {0.1, 0.05, 0.08}, -0.05, 600);
  return out;
}

using Observe = std::function<AirdataObservation(const AirdataState&, const AirdataTrustedInputs&)>;

// Central differences of h over each state, against the analytic row.
void expect_jacobian(const char* what, const Observe& h) {
  const AirdataState step = (AirdataState() << 1e-4, 1e-4, 1e-4, 1e-6, 1e-4, 1e-3).finished();
  int n = 0;
  for (const Case& c : cases()) {
    const AirdataObservation o = h(c.x, c.z);
    ASSERT_TRUE(std::isfinite(o.value)) << what << " case " << n;
    for (int s = 0; s < kStates; ++s) {
      AirdataState xp = c.x, xm = c.x;
      xp[s] += step[s];
      xm[s] -= step[s];
      const double fd = (h(xp, c.z).value - h(xm, c.z).value) / (2 * step[s]);
      // Relative to the row's largest entry scaled by its state step (what one step changes).
      double scale = 0.0;
      for (int k = 0; k < kStates; ++k) scale = std::max(scale, std::abs(o.H[k]) * step[k] / step[s]);
      EXPECT_NEAR(o.H[s], fd, 1e-6 * scale + 1e-12) << what << " case " << n << " state " << s;
    }
    ++n;
  }
}

TEST(AirdataModel, JacobiansMatchCentralDifferences) {
  const Vec3 nose_vane(-27.0, -2.4, -0.5), beta_vane(-26.5, 0.3, -2.5);
  expect_jacobian("alpha", [](auto& x, auto& z) { return alpha_observation(airdata_point(x, z)); });
  expect_jacobian("alpha vane", [&](auto& x, auto& z) {
    return alpha_vane_observation(airdata_point(x, z), z.omega_body, nose_vane);
  });
  expect_jacobian("beta vane", [&](auto& x, auto& z) {
    return beta_vane_observation(airdata_point(x, z), z.omega_body, beta_vane);
  });
  expect_jacobian("Ps", [](auto& x, auto& z) { return static_pressure_observation(airdata_point(x, z)); });
  expect_jacobian("Pt", [](auto& x, auto& z) { return total_pressure_observation(airdata_point(x, z)); });
  expect_jacobian("Tt", [](auto& x, auto& z) { return total_temperature_observation(airdata_point(x, z), 1.0); });
  expect_jacobian("Tt r=0.97", [](auto& x, auto& z) { return total_temperature_observation(airdata_point(x, z), 0.97); });
  expect_jacobian("Mach", [](auto& x, auto& z) { return mach_observation(airdata_point(x, z)); });
  expect_jacobian("TAS", [](auto& x, auto& z) { return tas_observation(airdata_point(x, z)); });
  expect_jacobian("CAS", [](auto& x, auto& z) { return cas_observation(airdata_point(x, z)); });
  expect_jacobian("nz b747", [](auto& x, auto& z) {
    return load_factor_observation(airdata_point(x, z), x, z, b747_lift(), 9.80665);
  });
  expect_jacobian("nz rcam (constant density)", [](auto& x, auto& z) {
    return load_factor_observation(airdata_point(x, z), x, z, rcam_lift(), 9.81);
  });
}

// The filter's pressure altitude is the simulator's (eq. (4), continuous through z_TP), and its
// derivatives are those of the formula.
TEST(AirdataModel, PressureAltitudeIsTheSimulatorsAndItsDerivativesHold) {
  for (double h : {-300.0, 0.0, 5000.0, 10999.0, 11000.0, 11001.0, 15000.0}) {
    for (double disa : {-40.0, 0.0, 25.0}) {
      for (double zc : {-200.0, 900.0}) {
        const PressureAltitude p = airdata_pressure_altitude(h, disa, zc);
        EXPECT_NEAR(p.zp_m, pressure_altitude(h, {disa, zc}), 1e-9) << h;
        const double e = 1e-4;
        const double fd = (airdata_pressure_altitude(h, disa + e, zc).zp_m -
                           airdata_pressure_altitude(h, disa - e, zc).zp_m) / (2 * e);
        EXPECT_NEAR(p.dzp_ddisa, fd, 1e-6) << h;
        EXPECT_EQ(p.dzp_dzc, -1.0);
      }
    }
  }
  // Below the tropopause it is eq. (4) as printed.
  EXPECT_NEAR(airdata_pressure_altitude(8000.0, -40.0, 900.0).zp_m,
              pressure_altitude_alcalay_eq4(8000.0, {-40.0, 900.0}), 1e-9);
}

// Eq. (3) through the point: Ps is the ISA pressure at z_P, Ts the ISA temperature plus dISA, and
// Mach and TAS follow eq. (7).
TEST(AirdataModel, PointFollowsEquationsThreeToSeven) {
  for (const Case& c : cases()) {
    const AirdataPoint p = airdata_point(c.x, c.z);
    AirState air;
    ASSERT_TRUE(atmosphere(c.z.z_g_m, {c.x[kDeltaIsa], c.x[kZc]}, air));
    EXPECT_NEAR(p.ps_Pa, air.p_Pa, 1e-9 * air.p_Pa);
    EXPECT_NEAR(p.ts_K, air.T_K, 1e-12 * air.T_K);
    const Vec3 v = c.z.c_bn * (c.z.v_ground_ned - c.x.head<3>());
    EXPECT_NEAR(p.tas_mps, v.norm(), 1e-12 * v.norm());
    EXPECT_NEAR(p.mach, v.norm() / air.a_mps, 1e-12);
    EXPECT_NEAR(p.alpha, std::atan2(v.z(), v.x()), 1e-15);
  }
}

// The table reproduces the aerodynamic model: exactly at its nodes, closely between them, and
// its derivatives are those of the interpolant (central differences of lift() itself).
TEST(AirdataLiftModel, ReproducesTheNominalAerodynamicModel) {
  const AircraftParams params = load_aircraft_file(test::source_path("scenarios/aircraft/b747.yaml"));
  const Aircraft aircraft(params);
  const AirdataLiftModel& lift = b747_lift();
  ASSERT_EQ(lift.configuration_count(), 3);
  auto model = [&](double a, double m, double qh, double k) {
    AeroInput in;
    in.alpha = a;
    in.mach = m;
    in.q_hat = qh;
    in.configuration = k;
    return aircraft.aero().coefficients(in).lift;
  };
  double worst = 0.0;
  for (double k : {0.0, 0.37, 1.0, 1.5, 2.0}) {
    SCOPED_TRACE(k);
    for (double m = 0.15; m <= 0.9; m += 0.0137) {
      for (double a_deg = -4.0; a_deg <= 18.0; a_deg += 0.37) {
        const double a = a_deg * kDegToRad;
        worst = std::max(worst, std::abs(lift.lift(a, m, 0.0, k).cl - model(a, m, 0.0, k)));
        const LiftCoefficient c = lift.lift(a, m, 0.002, k);
        EXPECT_NEAR(c.cl, model(a, m, 0.002, k), 3e-3);
        const double ea = 1e-6, em = 1e-7, eq = 1e-4;
        EXPECT_NEAR(c.dcl_dalpha, (lift.lift(a + ea, m, 0.002, k).cl - lift.lift(a - ea, m, 0.002, k).cl) / (2 * ea),
                    1e-5);
        EXPECT_NEAR(c.dcl_dmach, (lift.lift(a, m + em, 0.002, k).cl - lift.lift(a, m - em, 0.002, k).cl) / (2 * em),
                    1e-5);
        EXPECT_NEAR(c.dcl_dqhat, (lift.lift(a, m, 0.002 + eq, k).cl - lift.lift(a, m, 0.002 - eq, k).cl) / (2 * eq),
                    1e-6);
      }
    }
  }
  EXPECT_LT(worst, 2e-3);  // linear in Mach over 0.01 across the smoothstep blends
  // At the nodes: the model itself, in every configuration and between two (the model's blend).
  for (double k : {0.0, 0.5, 1.0, 1.25, 2.0})
    for (double m : {0.25, 0.5, 0.8})
      for (double a_deg : {-2.0, 3.0, 9.0, 15.0})
        EXPECT_NEAR(lift.lift(a_deg * kDegToRad, m, 0.0, k).cl, model(a_deg * kDegToRad, m, 0.0, k), 1e-12);
  // The class from the zero-lift angle at M 0.25: flaps 20 and flaps 30 high lift, clean not, at
  // any Mach (the configuration, not the Mach, decides); moving flaps the higher of the two;
  // RCAM (an approach configuration) high-lift. At the Mach node 0.24 below FC 2 (M 0.249), whose
  // Mach term extrapolates: CL_M = -0.81.
  EXPECT_NEAR(lift.zero_lift_alpha(0.24, 1.0) * kRadToDeg, 5.70 - (1.11 - 0.81 * (0.24 - 0.249)) / 5.70 * kRadToDeg,
              1e-6);
  EXPECT_NEAR(lift.zero_lift_alpha(0.25, 0.0) * kRadToDeg, -1.7, 0.1);
  EXPECT_NEAR(lift.zero_lift_alpha(0.25, 2.0) * kRadToDeg, -8.7, 0.1);
  EXPECT_EQ(lift.high_lift_class(0.0), 0);
  EXPECT_EQ(lift.high_lift_class(0.3), 1);
  EXPECT_EQ(lift.high_lift_class(1.0), 1);
  EXPECT_EQ(lift.high_lift_class(2.0), 1);
  EXPECT_EQ(rcam_lift().high_lift_class(0.0), 1);
  // The nominal aircraft's constants.
  EXPECT_EQ(lift.mass_kg(), params.mass_kg);
  EXPECT_NEAR(lift.wing_area_m2(), 510.967, 1e-9);
  EXPECT_FALSE(lift.fixed_density_kgpm3().has_value());
  EXPECT_TRUE(rcam_lift().fixed_density_kgpm3().has_value());
}

}  // namespace airdata_model_test
}  // namespace fdi
