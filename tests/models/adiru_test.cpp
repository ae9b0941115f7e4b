// The three ADIRUs: the local flow at each vane, each unit's own speeds from its own probes (equal
// to the truth when the probes are ideal; a pressure fault shows in that unit's speeds only), and
// the noise those speeds inherit from the probes.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fdi/models/air_data.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/sensors/adiru_air_data.hpp"
#include "fdi/models/sensors/error_budget.hpp"
#include "fdi/models/sensors/local_flow.hpp"
#include "fdi/models/sensors/sensor_suite.hpp"
#include "sensor_test_flight.hpp"

namespace fdi {
namespace adiru_test {

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

TEST(LocalFlow, IsTheAirVelocityOfTheVanePoint) {
  const Vec3 v_air(80.0, 2.0, 4.0), w(0.05, 0.1, -0.03), r(20.0, -1.9, 0.66);
  const Vec3 v = local_air_velocity(v_air, w, r);
  // u' = u + q z - r y, v' = v + r x - p z, w' = w + p y - q x.
  EXPECT_NEAR(v.x(), 80.0 + 0.1 * 0.66 - (-0.03) * (-1.9), 1e-12);
  EXPECT_NEAR(v.y(), 2.0 + (-0.03) * 20.0 - 0.05 * 0.66, 1e-12);
  EXPECT_NEAR(v.z(), 4.0 + 0.05 * (-1.9) - 0.1 * 20.0, 1e-12);
  EXPECT_NEAR(local_alpha(v), std::atan2(v.z(), v.x()), 1e-15);
  EXPECT_NEAR(local_beta(v), std::atan(v.y() / std::hypot(v.x(), v.z())), 1e-15);
}

// A vane x ahead of the CG: alpha' = alpha - q x / V to first order in q x / V.
TEST(LocalFlow, PitchRateLowersTheAngleAtAVaneAhead) {
  const double V = 80.0, alpha = 0.05, x = 20.0;
  const Vec3 v_air(V * std::cos(alpha), 0.0, V * std::sin(alpha));
  for (const double q : {1e-3, 1e-2, 0.1}) {
    const double a = local_alpha(local_air_velocity(v_air, Vec3(0.0, q, 0.0), Vec3(x, 0.0, 0.0)));
    const double e = q * x / V;
    EXPECT_NEAR(a, alpha - e * std::cos(alpha), e * e) << q;  // second-order remainder
  }
  const double r = 0.05;
  const double b = local_beta(local_air_velocity(v_air, Vec3(0.0, 0.0, r), Vec3(x, 0.0, 0.0)));
  EXPECT_NEAR(b, r * x / V, (r * x / V) * (r * x / V));
}

// Noise-free probes at the base rate: each unit's V_TAS, CAS and Mach equal the truth to 1e-9
// relative, also with a recovery factor below 1 (the unit corrects with its probe's own factor).
TEST(Adiru, IdealProbesGiveTheTruthSpeeds) {
  const auto& f = test::sensor_test_flight();
  for (const double recovery : {1.0, 0.97}) {
    SensorSuiteSpec spec = test::ideal_sensors();
    spec.air_data.tat_recovery_factor = recovery;
    SensorSuite suite(spec, sensor_geometry(f.spec.aircraft), f.spec.rate_hz, 1);
    for (const TruthSample& s : f.truth.samples) {
      const MeasurementFrame& m = suite.step(s);
      for (int u = 0; u < kAdiruCount; ++u) {
        EXPECT_LT(rel(m(Channel::vtas, u), s.tas_mps), 1e-9);
        EXPECT_LT(rel(m(Channel::cas, u), s.cas_mps), 1e-9);
        EXPECT_LT(rel(m(Channel::mach, u), s.mach), 1e-9);
        EXPECT_EQ(m(Channel::ps, u), s.p_static_Pa);
        EXPECT_EQ(m(Channel::pt, u), s.p_total_Pa);
        EXPECT_NEAR(m(Channel::tt, u), s.T_static_K * (1.0 + recovery * 0.2 * s.mach * s.mach), 1e-12);
        EXPECT_TRUE(m.valid(Channel::vtas, u) && m.valid(Channel::cas, u) && m.valid(Channel::mach, u));
      }
    }
  }
}

// Each unit's vanes at their own positions (the RCAM file's): the angles of the local flow,
// with omega relative to the air (no Earth rate on this flat-Earth flight), and the calibration.
TEST(Adiru, VanesReadTheLocalFlowAtTheirOwnPositions) {
  const auto& f = test::sensor_test_flight();
  const SensorGeometry g = sensor_geometry(f.spec.aircraft);
  ASSERT_TRUE(f.spec.aircraft.aoa_vanes_struct_m.has_value());
  EXPECT_NEAR(g.aoa_vane_arm_body_m[0].x(), 1.518 + 19.0, 1e-12);  // 20.5 m ahead of the CG
  SensorSuiteSpec spec = test::ideal_sensors();
  spec.air_data.alpha_calibration = {1.02, 0.001};
  SensorSuite suite(spec, g, f.spec.rate_hz, 1);
  double largest_effect = 0.0;
  for (const TruthSample& s : f.truth.samples) {
    const MeasurementFrame& m = suite.step(s);
    const double p = s.omega_body.x(), q = s.omega_body.y(), r = s.omega_body.z();
    for (int u = 0; u < kAdiruCount; ++u) {
      const Vec3& a = g.aoa_vane_arm_body_m[u];
      const double u_l = s.v_air_body_mps.x() + q * a.z() - r * a.y();
      const double w_l = s.v_air_body_mps.z() + p * a.y() - q * a.x();
      EXPECT_NEAR(m(Channel::alpha, u), 1.02 * std::atan2(w_l, u_l) + 0.001, 1e-13);
      const Vec3& b = g.sideslip_vane_arm_body_m[u];
      const Vec3 vb(s.v_air_body_mps.x() + q * b.z() - r * b.y(), s.v_air_body_mps.y() + r * b.x() - p * b.z(),
                    s.v_air_body_mps.z() + p * b.y() - q * b.x());
      EXPECT_NEAR(m(Channel::beta, u), std::asin(vb.y() / vb.norm()), 1e-13);
      largest_effect = std::max(largest_effect, std::abs(std::atan2(w_l, u_l) - s.alpha));
    }
  }
  EXPECT_GT(largest_effect, 0.1 * kDegToRad);  // the doublet's pitch rate shows at the vanes
}

TEST(Adiru, VanesAtTheCgReadTheTruth) {
  const auto& f = test::sensor_test_flight();
  SensorSuite suite(test::ideal_sensors(), SensorGeometry{}, f.spec.rate_hz, 1);
  for (const TruthSample& s : f.truth.samples) {
    const MeasurementFrame& m = suite.step(s);
    for (int u = 0; u < kAdiruCount; ++u) {
      EXPECT_NEAR(m(Channel::alpha, u), s.alpha, 1e-15);
      EXPECT_NEAR(m(Channel::beta, u), s.beta, 1e-15);
    }
  }
}

// A static-pressure fault on unit 1 shows in unit 1's speeds and nowhere else; a fault on a
// computed speed acts after the computation, on that speed only.
TEST(Adiru, APressureFaultShowsInThatUnitsSpeedsOnly) {
  const auto& f = test::sensor_test_flight();
  FaultSpec ps_bias;
  ps_bias.channel = Channel::ps;
  ps_bias.sensors = {true, false, false};
  ps_bias.type = FaultType::bias;
  ps_bias.amplitude = 500.0;
  ps_bias.onset_s = 2.0;
  FaultSpec vtas_bias = ps_bias;
  vtas_bias.channel = Channel::vtas;
  vtas_bias.sensors = {false, false, true};
  vtas_bias.amplitude = 3.0;
  FaultCase fc;
  fc.name = "ps1-and-vtas3";
  fc.max_detection_time_s = 1.0;
  fc.faults = {ps_bias, vtas_bias};
  const SensorGeometry g = sensor_geometry(f.spec.aircraft);
  SensorSuite faulty(test::ideal_sensors(), g, 100.0, 1, fc), clean(test::ideal_sensors(), g, 100.0, 1);
  for (const TruthSample& s : f.truth.samples) {
    const MeasurementFrame m = faulty.step(s);
    const MeasurementFrame& c = clean.step(s);
    const bool on = s.t >= 2.0;
    EXPECT_NEAR(m(Channel::ps, 0) - c(Channel::ps, 0), on ? 500.0 : 0.0, 1e-9);
    // Higher Ps, same Pt: lower impact pressure, lower CAS and Mach in unit 1.
    if (on) {
      const AdiruSpeeds expect = adiru_speeds(s.p_static_Pa + 500.0, s.p_total_Pa, s.T_total_K, 1.0);
      EXPECT_NEAR(m(Channel::cas, 0), expect.cas_mps, 1e-9);
      EXPECT_NEAR(m(Channel::mach, 0), expect.mach, 1e-12);
      EXPECT_NEAR(m(Channel::vtas, 0), expect.vtas_mps, 1e-9);
      EXPECT_LT(m(Channel::cas, 0), c(Channel::cas, 0) - 1.0);
      EXPECT_NEAR(m(Channel::vtas, 2) - c(Channel::vtas, 2), 3.0, 1e-9);
    } else {
      EXPECT_EQ(m(Channel::cas, 0), c(Channel::cas, 0));
      EXPECT_EQ(m(Channel::vtas, 2), c(Channel::vtas, 2));
    }
    for (int sig = 0; sig < kSignalCount; ++sig) {
      const Channel ch = signal_channel(sig);
      const int u = signal_sensor(sig);
      const bool unit1_air = u == 0 && (ch == Channel::ps || ch == Channel::vtas || ch == Channel::cas || ch == Channel::mach);
      const bool vtas3 = u == 2 && ch == Channel::vtas;
      if (!unit1_air && !vtas3) {
        EXPECT_EQ(m.value[sig], c.value[sig]) << signal_name(sig) << " t " << s.t;
      }
    }
  }
}

// The computed speeds inherit the probes' noise: their sigma is the first-order propagation of
// adiru_speed_sigmas, checked statistically at one steady operating point (all at 100 Hz).
TEST(Adiru, SpeedNoiseIsThePropagatedProbeNoise) {
  const auto& f = test::sensor_test_flight();
  TruthSample s = f.truth.samples.front();
  SensorSuiteSpec spec = test::ideal_sensors();
  spec.air_data.ps.noise_sigma = 5.0;
  spec.air_data.pt.noise_sigma = 5.0;
  spec.air_data.tt.noise_sigma = 0.2;
  const AdiruSpeeds sigma = adiru_speed_sigmas(spec.air_data, s.p_static_Pa, s.p_total_Pa, s.T_total_K);
  SensorSuite suite(spec, SensorGeometry{}, 100.0, 3);
  const int n = 20000;
  double sum[3] = {0, 0, 0}, sum2[3] = {0, 0, 0};
  const double truth[3] = {s.tas_mps, s.cas_mps, s.mach};
  for (int k = 0; k < n; ++k) {
    s.t = k * 0.01;
    const MeasurementFrame& m = suite.step(s);
    const double v[3] = {m(Channel::vtas, 1), m(Channel::cas, 1), m(Channel::mach, 1)};
    for (int j = 0; j < 3; ++j) {
      sum[j] += v[j] - truth[j];
      sum2[j] += (v[j] - truth[j]) * (v[j] - truth[j]);
    }
  }
  const double expected[3] = {sigma.vtas_mps, sigma.cas_mps, sigma.mach};
  for (int j = 0; j < 3; ++j) {
    const double mean = sum[j] / n, sd = std::sqrt(sum2[j] / n - mean * mean);
    EXPECT_NEAR(mean, 0.0, 5.0 * expected[j] / std::sqrt(n)) << j;
    EXPECT_NEAR(sd, expected[j], 0.05 * expected[j]) << j;
  }
  // The default suite's choice: about the reference's 0.1 m/s on V_TAS at this approach point.
  EXPECT_NEAR(adiru_speed_sigmas(SensorSuiteSpec{}.air_data, s.p_static_Pa, s.p_total_Pa, s.T_total_K).vtas_mps,
              0.1, 0.04);
}

}  // namespace adiru_test
}  // namespace fdi
