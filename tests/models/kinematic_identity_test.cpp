// Van Eykeren & Chu eqs. (5)-(9), evaluated on the simulator's truth (specific force at the CG, rates,
// attitude, air data), equal the simulator's own derivatives of V, alpha, beta, phi, theta. The
// simulator's derivatives come from Newton's law in body axes and the quaternion rate; the
// kinematic relations are a separate implementation (estimators/): this pins every sign and frame.
#include <gtest/gtest.h>

#include <algorithm>

#include "fdi/estimators/kinematic_model.hpp"
#include "fdi/models/attitude.hpp"
#include "fdi/models/rigid_body.hpp"
#include "fdi/models/simulation.hpp"
#include "fdi/models/constants.hpp"
#include "flight_fixture.hpp"
#include "kinematic_residual.hpp"

namespace fdi {
namespace kinematic_identity_test {

struct Worst {
  double rel[5] = {0, 0, 0, 0, 0};
};

// |kinematic - simulator| relative to the larger of the derivative itself and the natural scale of
// its terms (g for V-dot, g/V for the angle rates): a zero derivative has no relative error.
Worst check(const std::vector<TruthSample>& samples, double g) {
  Worst w;
  for (const TruthSample& s : samples) {
    KinematicState x;
    x << s.tas_mps, s.alpha, s.beta, s.phi, s.theta;
    KinematicInput u;
    u << s.f_cg_body.x(), s.f_cg_body.y(), s.f_cg_body.z(), s.omega_body.x(), s.omega_body.y(),
        s.omega_body.z();
    const KinematicState d = kinematic_derivative(x, u, g);
    const double truth[5] = {s.tas_dot, s.alpha_dot, s.beta_dot, s.phi_dot, s.theta_dot};
    const double scale[5] = {g, g / s.tas_mps, g / s.tas_mps, g / s.tas_mps, g / s.tas_mps};
    for (int i = 0; i < 5; ++i)
      w.rel[i] = std::max(w.rel[i], std::abs(d[i] - truth[i]) / std::max(std::abs(truth[i]), scale[i]));
  }
  return w;
}

TEST(KinematicIdentity, HoldsAtEverySampleOfTheDoubletFlightInStillAir) {
  const FlightSpec spec = test::approach_spec();
  PreparedFlight f = prepare_flight(spec);
  const Trajectory tr = simulate(f.setup);
  ASSERT_FALSE(tr.error);
  ASSERT_EQ(tr.samples.size(), 12001u);
  // The doublets really excite every axis: the identity is checked on a moving state.
  double max_p = 0, max_beta = 0, max_q = 0;
  for (const auto& s : tr.samples) {
    max_p = std::max(max_p, std::abs(s.omega_body.x()));
    max_q = std::max(max_q, std::abs(s.omega_body.y()));
    max_beta = std::max(max_beta, std::abs(s.beta));
  }
  EXPECT_GT(max_p, 0.02);
  EXPECT_GT(max_q, 0.01);
  EXPECT_GT(max_beta, 0.005);
  const Worst w = check(tr.samples, spec.environment.gravity_mps2);
  const char* names[5] = {"V_dot", "alpha_dot", "beta_dot", "phi_dot", "theta_dot"};
  for (int i = 0; i < 5; ++i) EXPECT_LE(w.rel[i], 1e-9) << names[i];
}

// A uniform, steady wind does not break the relations (the air-relative velocity obeys the same
// equation as the ground-relative one).
TEST(KinematicIdentity, HoldsInAConstantWind) {
  FlightSpec spec = test::approach_spec();
  spec.environment.wind.constant_ned_mps = Vec3(-12.0, 7.0, 1.5);
  spec.duration_s = 60.0;
  PreparedFlight f = prepare_flight(spec);
  const Trajectory tr = simulate(f.setup);
  ASSERT_FALSE(tr.error);
  EXPECT_NEAR(tr.samples.front().wind_ned_mps.x(), -12.0, 0.0);
  const Worst w = check(tr.samples, spec.environment.gravity_mps2);
  for (double r : w.rel) EXPECT_LE(r, 1e-9);
}

// In a wind that changes with altitude the relations miss exactly one term: the rate of change of
// the wind along the path, which enters like an extra specific force -C_bn dw/dt. Added to the
// input, the identity holds again to 1e-9.
TEST(KinematicIdentity, InWindShearTheResidualIsTheWindGradientTerm) {
  FlightSpec spec = test::approach_spec();
  spec.initial.gamma_rad = 3.0 * kDegToRad;  // climbing through the shear: dh/dt = 4.2 m/s
  spec.environment.wind.shear_ned_per_m = Vec3(0.02, -0.01, 0.0);
  spec.environment.wind.shear_reference_altitude_m = 600.0;
  spec.environment.wind.table = {{500.0, Vec3(0, 0, 0)}, {700.0, Vec3(3.0, 1.0, 0.0)},
                                 {900.0, Vec3(0.0, 4.0, 0.0)}};
  spec.duration_s = 60.0;
  PreparedFlight f = prepare_flight(spec);
  const Trajectory tr = simulate(f.setup);
  ASSERT_FALSE(tr.error);
  const double g = spec.environment.gravity_mps2;
  double uncorrected = 0.0, corrected = 0.0;
  for (const TruthSample& s : tr.samples) {
    KinematicState x;
    x << s.tas_mps, s.alpha, s.beta, s.phi, s.theta;
    const Vec4 q = quaternion_from_euler({s.phi, s.theta, s.psi});
    const Vec3 extra = -(dcm_body_to_ned(q).transpose() * s.wind_dot_ned_mps2);
    for (const bool fix : {false, true}) {
      const Vec3 a = s.f_cg_body + (fix ? extra : Vec3::Zero());
      KinematicInput u;
      u << a.x(), a.y(), a.z(), s.omega_body.x(), s.omega_body.y(), s.omega_body.z();
      const KinematicState d = kinematic_derivative(x, u, g);
      const double err = std::max({std::abs(d[0] - s.tas_dot) / g,
                                   std::abs(d[1] - s.alpha_dot) * s.tas_mps / g,
                                   std::abs(d[2] - s.beta_dot) * s.tas_mps / g});
      (fix ? corrected : uncorrected) = std::max(fix ? corrected : uncorrected, err);
    }
  }
  EXPECT_GT(uncorrected, 1e-3);  // the shear is felt
  EXPECT_LE(corrected, 1e-9);
  // The truth carries the same term.
  for (const TruthSample& s : tr.samples) {
    const Vec4 q = quaternion_from_euler({s.phi, s.theta, s.psi});
    const Vec3 extra = -(dcm_body_to_ned(q).transpose() * s.wind_dot_ned_mps2);
    ASSERT_LT((s.kinematic_accel_correction_body - extra).norm(), 1e-12);
  }
}

// In Dryden turbulence the air mass is no longer uniform: the relations miss the rate of change
// of the gust along the path, which the truth carries (kinematic_accel_correction_body); with it
// they are exact again. The turbulence is real: the gusts reach their MIL-F-8785C size.
TEST(KinematicIdentity, InTurbulenceTheResidualIsTheGustRateTerm) {
  FlightSpec spec = test::approach_spec();
  spec.duration_s = 60.0;
  DrydenSpec d;
  d.intensity = TurbulenceIntensity::moderate;
  d.seed = 7;
  PreparedFlight f = prepare_flight(spec);
  f.setup.environment.turbulence = std::make_shared<const DrydenField>(d);
  const StateLayout layout = make_layout(*f.aircraft, f.setup.environment, *f.setup.commands);
  f.setup.initial_state = full_state(f.trim.state, layout, {});
  const Trajectory tr = simulate(f.setup);
  ASSERT_FALSE(tr.error) << tr.error->reason;
  double uncorrected = 0.0, corrected = 0.0, max_gust = 0.0;
  for (const TruthSample& s : tr.samples) {
    max_gust = std::max(max_gust, s.wind_ned_mps.norm());
    uncorrected = std::max(uncorrected, test::kinematic_residual(s, false));
    corrected = std::max(corrected, test::kinematic_residual(s, true));
  }
  EXPECT_GT(max_gust, 1.0);       // m/s: moderate turbulence at 600 m
  EXPECT_GT(uncorrected, 1e-3);
  EXPECT_LE(corrected, 1e-9);
}

// On the rotating Earth the gyros sense the Earth rate and the transport rate, and the
// velocity equation carries a Coriolis term: the relations miss -Omega_ie x v_air in the
// acceleration and the frame rate in the Euler rates. With the truth's two correction terms
// they are exact again; without them they are off by about Omega V (an eastbound flight).
TEST(KinematicIdentity, OnTheRotatingEarthTheResidualIsTheEarthRateTerms) {
  FlightSpec spec = test::approach_spec();
  spec.environment.earth.kind = EarthKind::rotating;
  spec.environment.earth.latitude0_rad = 50.0 * kDegToRad;
  spec.environment.earth.longitude0_rad = 5.0 * kDegToRad;
  spec.initial.heading_rad = 90.0 * kDegToRad;  // eastbound: the Eotvos case
  spec.duration_s = 60.0;
  PreparedFlight f = prepare_flight(spec);
  EXPECT_LE(f.trim.residual, 1e-8);
  const Trajectory tr = simulate(f.setup);
  ASSERT_FALSE(tr.error);
  double uncorrected = 0.0, corrected = 0.0;
  for (const TruthSample& s : tr.samples) {
    uncorrected = std::max(uncorrected, test::kinematic_residual(s, false));
    corrected = std::max(corrected, test::kinematic_residual(s, true));
  }
  EXPECT_GT(uncorrected, 1e-4);  // Omega V / g ~ 4e-4 at 80 m/s
  EXPECT_LE(corrected, 1e-9);
  // What an IRU senses in steady level flight: the Earth rate plus the transport rate.
  const TruthSample& s0 = tr.samples.front();
  EXPECT_NEAR(s0.omega_body.norm(), (s0.navigation_rate_body).norm(), 1e-12);
  EXPECT_NEAR(s0.earth_rate_body.norm(), kWgs84Omega, 1e-15);
  // WGS-84 normal gravity at 50 deg, 600 m.
  EXPECT_NEAR(s0.gravity_mps2, 9.810701 - 3.086e-6 * 600.0, 2e-5);  // Somigliana at 50 deg, free-air gradient
  // Flying east, the longitude grows and the latitude stays put.
  EXPECT_GT(tr.samples.back().longitude_rad, s0.longitude_rad);
  EXPECT_NEAR(tr.samples.back().latitude_rad, s0.latitude_rad, 2e-5);
}

// The Eotvos effect: flying east at latitude L the aircraft needs less lift than flying west, by
// 2 * 2 Omega V cos L per unit mass (the Coriolis term changes sign; V^2/R is the same both ways).
TEST(RotatingEarth, EastboundNeedsLessLiftThanWestbound) {
  FlightSpec spec = test::approach_spec();
  spec.environment.earth.kind = EarthKind::rotating;
  spec.environment.earth.latitude0_rad = 50.0 * kDegToRad;
  auto lift_accel = [&](double heading_deg) {
    FlightSpec s = spec;
    s.initial.heading_rad = heading_deg * kDegToRad;
    return prepare_flight(s).trim.truth.f_cg_body.norm();
  };
  const double expected = 4.0 * kWgs84Omega * 80.0 * std::cos(50.0 * kDegToRad);  // 0.0150 m/s^2
  EXPECT_NEAR((lift_accel(270.0) - lift_accel(90.0)) / expected, 1.0, 0.05);
}

// The IRU's specific force is the acceleration of the IRU point minus gravity: checked by
// differencing the sampled position of that point twice (an independent route through the
// integrated trajectory, good to O(h^2)).
TEST(KinematicIdentity, IruSpecificForceIsTheAccelerationOfTheIruPoint) {
  const FlightSpec spec = test::approach_spec();
  PreparedFlight f = prepare_flight(spec);
  const Trajectory tr = simulate(f.setup);
  ASSERT_FALSE(tr.error);
  const Vec3 r = f.aircraft->iru_arm();
  ASSERT_GT(r.norm(), 10.0);
  auto iru_pos = [&](const TruthSample& s) {
    const Vec4 q = quaternion_from_euler({s.phi, s.theta, s.psi});
    return Vec3(s.pos_ned_m + dcm_body_to_ned(q) * r);
  };
  const double h = 1.0 / spec.rate_hz;
  double worst = 0.0;
  for (size_t k = 1; k + 1 < tr.samples.size(); k += 7) {
    const TruthSample& s = tr.samples[k];
    if (std::abs(s.t - 10.0) < 0.05 || std::abs(s.t - 11.5) < 0.05 || std::abs(s.t - 13.0) < 0.05)
      continue;  // the elevator jumps: the second difference straddles a kink in the rates
    const Vec3 acc = (iru_pos(tr.samples[k + 1]) - 2.0 * iru_pos(s) + iru_pos(tr.samples[k - 1])) / (h * h);
    const Vec4 q = quaternion_from_euler({s.phi, s.theta, s.psi});
    const Vec3 f_ned = dcm_body_to_ned(q) * s.f_iru_body + Vec3(0, 0, spec.environment.gravity_mps2);
    worst = std::max(worst, (acc - f_ned).norm());
  }
  EXPECT_LT(worst, 2e-3);  // m/s^2, against accelerations of order 1
}

}  // namespace kinematic_identity_test
}  // namespace fdi
