// The observation functions of Alcalay et al. eq. (5) against the 6-DOF truth, on the first 150 s of
// scenarios/flights/takeoff-climb.yaml (B747 after lift-off: winds, moderate turbulence,
// dISA -40 K, z_C 900 m):
//  - with the truth's own state (its wind, dISA, z_C) and inputs, h(X, Z) IS the truth's alpha,
//    Mach, TAS, Ps, Pt, Tt and CAS, to rounding; and with b_CL set to what the truth's lift and
//    thrust make it, the lift equation gives the truth's n_z (this pins the sign of its n_x term);
//  - through a noise-free sensor suite and the filter's own input conditioning (lever arm, GPS
//    carried between fixes), h reproduces every probe within a fraction of the default suite's
//    noise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "estimator_flights.hpp"
#include "fdi/estimators/airdata_aekf_inputs.hpp"
#include "fdi/estimators/airdata_model.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/sensors/iru_misalignment.hpp"
#include "fdi/models/sensors/local_flow.hpp"

namespace fdi {
namespace airdata_truth_test {

using namespace airdata;

AirdataState true_state(const FlightSpec& spec, const TruthSample& s, double b_cl) {
  const AtmosphereOffsets o = spec.environment.atmosphere_at(s.altitude_m);
  AirdataState x;
  x << s.wind_ned_mps, b_cl, o.delta_isa_K, o.baro_correction_m;
  return x;
}

AirdataTrustedInputs true_inputs(const TruthSample& s, double g) {
  AirdataTrustedInputs z;
  z.c_bn = dcm_ned_to_body({s.phi, s.theta, s.psi});
  z.v_ground_ned = s.v_ned_mps;
  z.omega_body = s.omega_body;
  z.n_x = s.f_cg_body.x() / g;
  z.z_g_m = s.altitude_m;
  z.configuration = s.configuration;
  return z;
}

// b_CL that the truth implies: its C_L plus the thrust's component along the lift direction,
// minus the filter's nominal C_L at the same point.
double true_b_cl(const PreparedFlight& f, const TruthSample& s, const AirdataLiftModel& lift) {
  const Vec3 e_lift(std::sin(s.alpha), 0.0, -std::cos(s.alpha));
  double t_lift = 0.0;
  for (int i = 0; i < s.engine_count; ++i) t_lift += s.thrust_N[i] * f.aircraft->engine(i).thrust_axis_body.dot(e_lift);
  const double q_hat = s.omega_body.y() * lift.chord_m() / (2.0 * s.tas_mps);
  return s.lift_coefficient + t_lift / (s.dynamic_pressure_Pa * lift.wing_area_m2()) -
         lift.lift(s.alpha, s.mach, q_hat, s.configuration).cl;
}

TEST(AirdataTruth, ObservationsAreTheTruthsAirData) {
  const FlightSpec spec = test::flight_spec("takeoff-climb", 150.0);
  const PreparedFlight f = prepare_flight(spec);
  const AirdataLiftModel lift(spec.aircraft);
  const double g = spec.environment.gravity_mps2;
  double worst_rel = 0.0, worst_alpha = 0.0, worst_nz = 0.0, b_min = 1e9, b_max = -1e9;
  int n = 0;
  const auto err = simulate(f.setup, [&](const TruthSample& s) {
    const double b = true_b_cl(f, s, lift);
    const AirdataState x = true_state(spec, s, b);
    const AirdataTrustedInputs z = true_inputs(s, g);
    const AirdataPoint p = airdata_point(x, z);
    auto rel = [&](double model, double truth) { worst_rel = std::max(worst_rel, std::abs(model / truth - 1.0)); };
    rel(p.tas_mps, s.tas_mps);
    rel(mach_observation(p).value, s.mach);
    rel(static_pressure_observation(p).value, s.p_static_Pa);
    rel(total_pressure_observation(p).value, s.p_total_Pa);
    rel(total_temperature_observation(p, 1.0).value, s.T_total_K);
    rel(cas_observation(p).value, s.cas_mps);
    worst_alpha = std::max(worst_alpha, std::abs(alpha_observation(p).value - s.alpha));
    worst_alpha = std::max(worst_alpha, std::abs(alpha_vane_observation(p, z.omega_body, Vec3::Zero()).value - s.alpha));
    worst_alpha = std::max(worst_alpha, std::abs(beta_vane_observation(p, z.omega_body, Vec3::Zero()).value - s.beta));
    worst_nz = std::max(worst_nz, std::abs(load_factor_observation(p, x, z, lift, g).value + s.f_cg_body.z() / g));
    b_min = std::min(b_min, b);
    b_max = std::max(b_max, b);
    ++n;
    return true;
  });
  ASSERT_FALSE(err);
  EXPECT_EQ(n, 15001);
  EXPECT_LT(worst_rel, 1e-9);
  EXPECT_LT(worst_alpha, 1e-12);
  EXPECT_LT(worst_nz, 1e-9);
  // The nominal lift model is the truth's (no dispersion here): b_CL is the elevator's lift, the
  // thrust's (largest at lift-off) and the rotational gusts' pitch rate, a few hundredths.
  EXPECT_GT(b_min, -0.15);
  EXPECT_LT(b_max, 0.15);
  std::printf("[          ] b_CL of the truth over 150 s after lift-off: %.4f to %.4f\n", b_min, b_max);
}

// A suite without any error: the frames are the truth at each sensor's place and rate. Through
// the filter's input conditioning, with the true state, the model reproduces every probe.
TEST(AirdataTruth, NoiseFreeProbesAreReproducedThroughTheInputConditioning) {
  const FlightSpec spec = test::flight_spec("takeoff-climb", 150.0);
  SensorSuiteSpec exact;
  for (int c = 0; c < kChannelCount; ++c) {
    ChannelSpec& ch = exact.channel(static_cast<Channel>(c));
    ch = ChannelSpec{.rate_hz = ch.rate_hz, .range = ch.range};
  }
  exact.iru.misalignment_sigma_rad = 0.0;
  const SensorGeometry geometry = sensor_geometry(spec.aircraft);
  const SensorErrorBudget budget = error_budget(exact, geometry, spec.rate_hz);
  const AirdataAekfParams params;
  AirdataInputConditioner cond(budget, params);
  const AirdataLiftModel lift(spec.aircraft);
  PreparedFlight f = prepare_flight(spec);
  SensorSuite suite(exact, geometry, spec.rate_hz, 1);
  double worst[6] = {0, 0, 0, 0, 0, 0};  // alpha, Ps, Pt, Tt, CAS, n_z
  double sum2[6] = {0, 0, 0, 0, 0, 0};
  int count[6] = {0, 0, 0, 0, 0, 0};
  bool started = false;
  const auto err = simulate(f.setup, [&](const TruthSample& s) {
    const MeasurementFrame& fr = suite.step(s);
    if (!started) {
      cond.reset(fr);
      started = true;
      return true;
    }
    cond.update(fr);
    // The rate differentiator's window and the first GPS fixes; and below 300 m the static
    // pressure of this day (z_C 900 m, dISA -40 K: 112 kPa at the runway) is above the Ps
    // probes' range (110 kPa): they saturate.
    if (s.altitude_m < 300.0) return true;
    const AirdataState x = true_state(spec, s, true_b_cl(f, s, lift));
    const AirdataTrustedInputs& z = cond.z();
    const AirdataPoint p = airdata_point(x, z);
    auto track = [&](int k, double e) {
      worst[k] = std::max(worst[k], std::abs(e));
      sum2[k] += e * e;
      ++count[k];
    };
    for (int i = 0; i < kAdiruCount; ++i) {
      if (fr.fresh(Channel::alpha, i))
        track(0, fr(Channel::alpha, i) - alpha_vane_observation(p, z.omega_body, budget.aoa_vane_arms_body_m[i]).value);
      if (fr.fresh(Channel::ps, i)) track(1, fr(Channel::ps, i) - static_pressure_observation(p).value);
      if (fr.fresh(Channel::pt, i)) track(2, fr(Channel::pt, i) - total_pressure_observation(p).value);
      if (fr.fresh(Channel::tt, i)) track(3, fr(Channel::tt, i) - total_temperature_observation(p, 1.0).value);
      if (fr.fresh(Channel::cas, i)) track(4, fr(Channel::cas, i) - cas_observation(p).value);
    }
    if (cond.force_fresh()) track(5, cond.n_z() - load_factor_observation(p, x, z, lift, params.gravity_mps2).value);
    return true;
  });
  ASSERT_FALSE(err);
  std::printf("[          ] largest |probe - h(X_true, Z)|: alpha %.4f deg, Ps %.2f Pa, Pt %.2f Pa, Tt %.4f K, "
              "CAS %.4f m/s, n_z %.5f\n",
              worst[0] * kRadToDeg, worst[1], worst[2], worst[3], worst[4], worst[5]);
  std::printf("[          ] rms: alpha %.4f deg, Ps %.2f Pa, Pt %.2f Pa, Tt %.4f K, CAS %.4f m/s, n_z %.5f\n",
              std::sqrt(sum2[0] / count[0]) * kRadToDeg, std::sqrt(sum2[1] / count[1]), std::sqrt(sum2[2] / count[2]),
              std::sqrt(sum2[3] / count[3]), std::sqrt(sum2[4] / count[4]), std::sqrt(sum2[5] / count[5]));
  // Within a fraction of the default suite's noise (0.1 deg, 5 Pa, 5 Pa, 0.2 K; CAS ~0.1 m/s from
  // the pressures). n_z: the pitch acceleration that moves f_z at the IRU 22 m ahead of the CG
  // comes from the causal differentiator, 70 ms late: in moderate turbulence that leaves about
  // 0.1 m/s^2 RMS (b_CL absorbs it with the lift model's other fast errors).
  EXPECT_LT(worst[0] * kRadToDeg, 0.05);
  EXPECT_LT(worst[1], 2.5);
  EXPECT_LT(worst[2], 2.5);
  EXPECT_LT(worst[3], 0.1);
  EXPECT_LT(worst[4], 0.1);
  EXPECT_LT(std::sqrt(sum2[5] / count[5]), 0.015);
  EXPECT_LT(worst[5], 0.06);
}

}  // namespace airdata_truth_test
}  // namespace fdi
