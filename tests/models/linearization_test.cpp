// Linearisation and modes against systems with a known answer: hand-built matrices with chosen
// eigenvalues, the kinematic and gravity entries every rigid body shares, and the nonlinear
// response to a small perturbation, which the linear model must predict.
#include <gtest/gtest.h>

#include <cmath>

#include "fdi/models/constants.hpp"
#include "fdi/models/linearization.hpp"
#include "fdi/models/rigid_body.hpp"
#include "fdi/models/simulation.hpp"
#include "fdi/models/trim.hpp"
#include "flight_fixture.hpp"

namespace fdi {
namespace linearization_test {

// A 2x2 block with eigenvalues -zeta w +- i w sqrt(1 - zeta^2).
Eigen::Matrix2d oscillator(double omega, double zeta) {
  Eigen::Matrix2d b;
  b << 0.0, 1.0, -omega * omega, -2.0 * zeta * omega;
  return b;
}

// A fixed, well-conditioned, non-trivial change of coordinates: the modes must not depend on it.
Eigen::Matrix4d mixed(const Eigen::Matrix4d& diagonal_form) {
  Eigen::Matrix4d t;
  t << 1.0, 0.3, -0.2, 0.1,  //
      0.5, 2.0, 0.1, -0.4,   //
      -0.3, 0.2, 1.5, 0.6,   //
      0.2, -0.1, 0.4, 0.8;
  return t * diagonal_form * t.inverse();
}

Eigen::Matrix4d two_oscillators(double w1, double z1, double w2, double z2) {
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  a.block<2, 2>(0, 0) = oscillator(w1, z1);
  a.block<2, 2>(2, 2) = oscillator(w2, z2);
  return mixed(a);
}

Eigen::Matrix4d oscillator_and_roots(double w, double z, double l1, double l2) {
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  a.block<2, 2>(0, 0) = oscillator(w, z);
  a(2, 2) = l1;
  a(3, 3) = l2;
  return mixed(a);
}

TEST(Modes, ShortPeriodAndPhugoidOfAHandBuiltSystem) {
  // Given in the slow-first order: the classification sorts by frequency.
  const LongitudinalModes m = longitudinal_modes(two_oscillators(0.07, 0.05, 1.2, 0.45));
  ASSERT_TRUE(m.short_period && m.phugoid);
  EXPECT_NEAR(m.short_period->omega_n_radps, 1.2, 1e-12);
  EXPECT_NEAR(m.short_period->zeta, 0.45, 1e-12);
  EXPECT_NEAR(m.phugoid->omega_n_radps, 0.07, 1e-12);
  EXPECT_NEAR(m.phugoid->zeta, 0.05, 1e-10);
  EXPECT_GT(m.short_period->eigenvalue.imag(), 0.0);
  EXPECT_NEAR(m.phugoid->period_s(), 2.0 * kPi / (0.07 * std::sqrt(1.0 - 0.05 * 0.05)), 1e-8);
  EXPECT_TRUE(m.spectrum.real_roots.empty());
}

TEST(Modes, AnOverdampedPhugoidLeavesTheShortPeriod) {
  const LongitudinalModes m = longitudinal_modes(oscillator_and_roots(1.3, 0.35, -0.05, 0.01));
  ASSERT_TRUE(m.short_period);
  EXPECT_FALSE(m.phugoid);
  EXPECT_NEAR(m.short_period->omega_n_radps, 1.3, 1e-12);
  ASSERT_EQ(m.spectrum.real_roots.size(), 2u);
  EXPECT_NEAR(m.spectrum.real_roots[0].eigenvalue, -0.05, 1e-12);  // by decreasing magnitude
  EXPECT_NEAR(m.spectrum.real_roots[1].eigenvalue, 0.01, 1e-12);
}

TEST(Modes, AnOverdampedShortPeriodLeavesThePhugoid) {
  const LongitudinalModes m = longitudinal_modes(oscillator_and_roots(0.06, 0.1, -2.0, -0.6));
  EXPECT_FALSE(m.short_period);
  ASSERT_TRUE(m.phugoid);
  EXPECT_NEAR(m.phugoid->omega_n_radps, 0.06, 1e-12);
}

TEST(Modes, DutchRollRollAndSpiralOfAHandBuiltSystem) {
  // A divergent spiral (positive root), as at CR-2144 FC 10.
  const LateralModes m = lateral_modes(oscillator_and_roots(0.95, 0.035, 0.0078, -0.56));
  ASSERT_TRUE(m.dutch_roll && m.roll && m.spiral);
  EXPECT_NEAR(m.dutch_roll->omega_n_radps, 0.95, 1e-12);
  EXPECT_NEAR(m.dutch_roll->zeta, 0.035, 1e-11);
  EXPECT_NEAR(m.roll->eigenvalue, -0.56, 1e-12);
  EXPECT_NEAR(m.roll->time_constant_s(), 1.0 / 0.56, 1e-10);
  EXPECT_NEAR(m.spiral->eigenvalue, 0.0078, 1e-12);
  EXPECT_LT(m.spiral->time_constant_s(), 0.0);  // divergent
}

TEST(Modes, CoupledRollAndSpiralAreNotReportedAsSuch) {
  const LateralModes m = lateral_modes(two_oscillators(0.3, 0.6, 1.0, 0.1));
  ASSERT_TRUE(m.dutch_roll);
  EXPECT_NEAR(m.dutch_roll->omega_n_radps, 1.0, 1e-12);
  EXPECT_FALSE(m.roll);
  EXPECT_FALSE(m.spiral);
  EXPECT_EQ(m.spectrum.oscillations.size(), 2u);
}

// RCAM with its original constant density: the aerodynamics then do not depend on the altitude,
// so the 4-state models (which hold it) are exact linearisations of an autonomous system.
AircraftParams rcam_constant_density() {
  AircraftParams p = test::rcam_params();
  std::get<RcamAeroParams>(p.aero).fixed_density_kgpm3 = 1.225;
  return p;
}

TrimResult rcam_trim(double gamma_deg) {
  const Aircraft ac(rcam_constant_density());
  TrimRequest rq;
  rq.altitude_m = 600.0;
  rq.tas_mps = 80.0;
  rq.gamma_rad = gamma_deg * kDegToRad;
  return trim(ac, test::rcam_environment(), rq);
}

// Entries that follow from kinematics and gravity alone, whatever the aerodynamics: in a climb
// (theta != 0) on the flat Earth, with phi = 0.
TEST(Linearize, KinematicAndGravityEntriesAreExact) {
  const Aircraft ac(rcam_constant_density());
  const Environment env = test::rcam_environment();
  const TrimResult r = rcam_trim(3.0);
  const LinearModel lm = linearize(ac, env, r);
  const double g = env.gravity_mps2, th = r.theta;
  const double u0 = r.truth.v_body_mps.x(), w0 = r.truth.v_body_mps.z();
  const Eigen::Matrix4d& lon = lm.longitudinal;
  const Eigen::Matrix4d& lat = lm.lateral;
  // u-dot = X/m - g sin(theta) - q w + r v;  w-dot = Z/m + g cos(theta) + q u - p v.
  EXPECT_NEAR(lon(0, 3), -g * std::cos(th), 1e-7);
  EXPECT_NEAR(lon(1, 3), -g * std::sin(th), 1e-7);
  // theta-dot = q cos(phi) - r sin(phi).
  EXPECT_NEAR((lon.row(3) - Eigen::RowVector4d(0, 0, 1, 0)).norm(), 0.0, 1e-8);
  // v-dot = Y/m + g sin(phi) cos(theta) - r u + p w.
  EXPECT_NEAR(lat(0, 3), g * std::cos(th), 1e-7);
  // phi-dot = p + tan(theta) (q sin(phi) + r cos(phi)).
  EXPECT_NEAR((lat.row(3) - Eigen::RowVector4d(0, 1, std::tan(th), 0)).norm(), 0.0, 1e-8);
  // Moments do not depend on the attitude.
  EXPECT_NEAR(lon(2, 3), 0.0, 1e-9);
  EXPECT_NEAR(lat(1, 3), 0.0, 1e-9);
  EXPECT_NEAR(lat(2, 3), 0.0, 1e-9);
  // d(w-dot)/dq = u0 + Z_q / m and d(u-dot)/dq = -w0 + X_q / m: the kinematic term dominates
  // (RCAM's tail lift makes Z_q a few per cent of it, and X_q its tilt by alpha).
  EXPECT_NEAR(lon(1, 2) / u0, 1.0, 0.1);
  EXPECT_NEAR(lon(0, 2), -w0, 0.1 * u0 * std::abs(std::sin(r.alpha)) + 1e-3);
}

// Integrates x' = A x with classical RK4 (a 4x4 system: a fine step costs nothing).
Eigen::Vector4d propagate(const Eigen::Matrix4d& a, Eigen::Vector4d x, double t_end) {
  const int n = 20000;
  const double h = t_end / n;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector4d k1 = a * x, k2 = a * (x + 0.5 * h * k1), k3 = a * (x + 0.5 * h * k2),
                          k4 = a * (x + h * k3);
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

// The nonlinear simulator's state after `duration_s` from the trim state plus a perturbation
// (tight tolerance: the integration error must stay below the second-order differences).
TruthSample fly_perturbed(const Aircraft& ac, const TrimResult& r, const Eigen::Vector4d& dlon,
                          const Eigen::Vector4d& dlat, double duration_s) {
  std::vector<double> y0 = r.state;
  y0[state::kVel + 0] += dlon[0];
  y0[state::kVel + 2] += dlon[1];
  y0[state::kOmega + 1] += dlon[2];
  y0[state::kVel + 1] += dlat[0];
  y0[state::kOmega + 0] += dlat[1];
  y0[state::kOmega + 2] += dlat[2];
  SimulationSetup s;
  s.aircraft = &ac;
  s.environment = test::rcam_environment();
  s.initial_state = y0;
  s.commands = std::make_shared<OpenLoopCommands>(ControlSchedule(r.commands, {}, ac.engine_count()));
  s.duration_s = duration_s;
  s.rate_hz = 10.0;
  s.integrator.rtol = 1e-11;
  const Trajectory tr = simulate(s);
  EXPECT_FALSE(tr.error);
  return tr.samples.back();
}

// The known answer for the whole chain: a small perturbation of the trim, flown by the nonlinear
// simulator, against the linear model's prediction. With RCAM's constant density the altitude
// drops out, so the difference is exactly of higher order in the perturbation: it must be small,
// and shrink faster than the perturbation (second order longitudinally; third order laterally,
// where the symmetry of the airframe removes the second-order terms).
// One axis at a time: the products of longitudinal and lateral perturbations (p w in v-dot, say)
// are second order too, but they are not what is being checked.
TEST(Linearize, PredictsTheNonlinearResponseToASmallPerturbation) {
  const Aircraft ac(rcam_constant_density());
  const TrimResult r = rcam_trim(0.0);
  const LinearModel lm = linearize(ac, test::rcam_environment(), r);
  const double t_end = 4.0;
  const Eigen::Vector4d dlon(0.5, 0.3, 0.0, 0.0);   // u + 0.5 m/s, w + 0.3 m/s
  const Eigen::Vector4d dlat(0.3, 0.01, 0.0, 0.0);  // v + 0.3 m/s, p + 0.01 rad/s
  // m/s, rad/s and rad live on different scales.
  const Eigen::Vector4d scale_lon(0.3, 0.3, 0.01, 0.01), scale_lat(0.3, 0.01, 0.01, 0.01);
  const TruthSample& ref = r.truth;
  struct Errors {
    double lon, lat;
  };
  auto relative_errors = [&](double k) {
    const TruthSample a = fly_perturbed(ac, r, k * dlon, Eigen::Vector4d::Zero(), t_end);
    const TruthSample b = fly_perturbed(ac, r, Eigen::Vector4d::Zero(), k * dlat, t_end);
    const Eigen::Vector4d nl_lon(a.v_body_mps.x() - ref.v_body_mps.x(),
                                 a.v_body_mps.z() - ref.v_body_mps.z(), a.omega_body.y(),
                                 a.theta - ref.theta);
    const Eigen::Vector4d nl_lat(b.v_body_mps.y(), b.omega_body.x(), b.omega_body.z(), b.phi);
    const Eigen::Vector4d lin_lon = propagate(lm.longitudinal, k * dlon, t_end).cwiseQuotient(scale_lon);
    const Eigen::Vector4d lin_lat = propagate(lm.lateral, k * dlat, t_end).cwiseQuotient(scale_lat);
    // The responses are not trivial: the rates and angles have moved.
    EXPECT_GT(lin_lon.tail<2>().lpNorm<Eigen::Infinity>(), 0.01 * k);
    EXPECT_GT(lin_lat.tail<3>().lpNorm<Eigen::Infinity>(), 0.05 * k);
    return Errors{(nl_lon.cwiseQuotient(scale_lon) - lin_lon).norm() / lin_lon.norm(),
                  (nl_lat.cwiseQuotient(scale_lat) - lin_lat).norm() / lin_lat.norm()};
  };
  const Errors full = relative_errors(1.0), half = relative_errors(0.5);
  EXPECT_LT(full.lon, 0.01);
  EXPECT_LT(full.lat, 0.01);
  EXPECT_NEAR(full.lon / half.lon, 2.0, 0.3);  // relative error ~ perturbation: absolute ~ its square
  EXPECT_NEAR(full.lat / half.lat, 4.0, 0.6);  // ~ its square: absolute ~ its cube
}

TEST(Linearize, AStateTheRightHandSideRefusesIsAnError) {
  const Aircraft ac(rcam_constant_density());
  TrimResult r = rcam_trim(0.0);
  for (int i = 0; i < 3; ++i) r.state[state::kVel + i] = 0.0;  // no airspeed
  EXPECT_THROW(linearize(ac, test::rcam_environment(), r), LinearizationError);
  EXPECT_THROW(linearize(ac, test::rcam_environment(), std::span<const double>(r.state).first(5), r.commands),
               LinearizationError);
}

}  // namespace linearization_test
}  // namespace fdi
