// The IRU: specific force at its own position from the run's CG (f_cg + wdot x r + w x (w x r)),
// inertial rates and attitude, and the misalignment of its case.
#include <gtest/gtest.h>

#include <cmath>

#include "fdi/models/attitude.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/sensors/iru_misalignment.hpp"
#include "fdi/models/sensors/sensor_suite.hpp"
#include "sensor_test_flight.hpp"

namespace fdi {
namespace iru_test {

// The rigid-body transfer written out by components, independently of Eigen's cross product.
Vec3 transfer(const TruthSample& s, const Vec3& r) {
  const double p = s.omega_body.x(), q = s.omega_body.y(), rr = s.omega_body.z();
  const double pd = s.omega_dot_body.x(), qd = s.omega_dot_body.y(), rd = s.omega_dot_body.z();
  const double x = r.x(), y = r.y(), z = r.z();
  const Vec3 wdot_x_r(qd * z - rd * y, rd * x - pd * z, pd * y - qd * x);
  const Vec3 w_x_r(q * z - rr * y, rr * x - p * z, p * y - q * x);
  const Vec3 w_x_w_x_r(q * w_x_r.z() - rr * w_x_r.y(), rr * w_x_r.x() - p * w_x_r.z(), p * w_x_r.y() - q * w_x_r.x());
  return s.f_cg_body + wdot_x_r + w_x_w_x_r;
}

TEST(Iru, SpecificForceIsTheTruthAtTheIruPosition) {
  const auto& f = test::sensor_test_flight();
  ASSERT_FALSE(f.truth.error) << f.truth.error->reason;
  const SensorGeometry g = sensor_geometry(f.spec.aircraft);
  EXPECT_NEAR((g.iru_arm_body_m - f.flight.aircraft->iru_arm()).norm(), 0.0, 1e-12);
  SensorSuite suite(test::ideal_sensors(), g, f.spec.rate_hz, 1);
  double largest_transfer = 0.0;
  for (const TruthSample& s : f.truth.samples) {
    const MeasurementFrame& m = suite.step(s);
    const Vec3 expected = transfer(s, g.iru_arm_body_m);
    for (int i = 0; i < 3; ++i) {
      const Channel c = static_cast<Channel>(static_cast<int>(Channel::fx) + i);
      EXPECT_NEAR(m(c), expected[i], 1e-12 * (1.0 + std::abs(expected[i])));
      EXPECT_NEAR(m(c), s.f_iru_body[i], 1e-12 * (1.0 + std::abs(expected[i])));  // the simulator's own
      EXPECT_TRUE(m.valid(c) && m.fresh(c));
    }
    largest_transfer = std::max(largest_transfer, (expected - s.f_cg_body).norm());
  }
  // The manoeuvres make the lever-arm terms matter (else the test would not see a wrong arm).
  EXPECT_GT(largest_transfer, 0.1);
}

// A dispersed CG moves the arm: the suite built from the dispersed aircraft senses at the same
// IRU point from the new CG.
TEST(Iru, ArmFollowsADispersedCg) {
  const auto& f = test::sensor_test_flight();
  AircraftParams dispersed = f.spec.aircraft;
  dispersed.cg_struct_m += Vec3(0.8, 0.0, -0.1);  // 0.8 m aft, 0.1 m lower (structural frame)
  const SensorGeometry g = sensor_geometry(dispersed);
  EXPECT_NEAR((g.iru_arm_body_m - (f.flight.aircraft->iru_arm() + Vec3(0.8, 0.0, -0.1))).norm(), 0.0, 1e-12);
  SensorSuite suite(test::ideal_sensors(), g, f.spec.rate_hz, 1);
  for (size_t k = 0; k < f.truth.samples.size(); k += 37) {
    const TruthSample& s = f.truth.samples[k];
    const MeasurementFrame& m = suite.step(s);
    const Vec3 expected = transfer(s, g.iru_arm_body_m);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(m.value[signal_index(Channel::fx) + i], expected[i], 1e-12 * (1.0 + std::abs(expected[i])));
  }
}

TEST(Iru, RatesAreInertialAndAttitudeIsTheTruthWhenIdeal) {
  const auto& f = test::sensor_test_flight();
  SensorSuite suite(test::ideal_sensors(), sensor_geometry(f.spec.aircraft), f.spec.rate_hz, 1);
  for (const TruthSample& s : f.truth.samples) {
    const MeasurementFrame& m = suite.step(s);
    EXPECT_EQ(m(Channel::p), s.omega_body.x());
    EXPECT_EQ(m(Channel::q), s.omega_body.y());
    EXPECT_EQ(m(Channel::r), s.omega_body.z());
    EXPECT_EQ(m(Channel::phi), s.phi);
    EXPECT_EQ(m(Channel::theta), s.theta);
    EXPECT_EQ(m(Channel::psi), s.psi);
  }
}

TEST(IruMisalignment, IsARotation) {
  const Mat3 c = misalignment_dcm(Vec3(1e-3, -2e-3, 0.5e-3));
  EXPECT_NEAR((c * c.transpose() - Mat3::Identity()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(c.determinant(), 1.0, 1e-15);
  // To first order C = I - [a x]: the case axes turned by a, coordinates by the opposite.
  const Vec3 a(1e-3, -2e-3, 0.5e-3);
  Mat3 skew;
  skew << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  EXPECT_NEAR((c - (Mat3::Identity() - skew)).norm(), 0.0, a.squaredNorm());  // second order
  EXPECT_EQ(misalignment_dcm(Vec3::Zero()), Mat3::Identity());
}

TEST(IruMisalignment, DcmAndEulerAgreeWithTheQuaternionRoute) {
  for (const EulerAngles e : {EulerAngles{0.3, -0.2, 2.9}, EulerAngles{-1.2, 0.8, -0.4}, EulerAngles{0.0, 0.0, 0.0}}) {
    const Mat3 c = dcm_ned_to_body(e);
    const Mat3 via_q = dcm_body_to_ned(quaternion_from_euler(e)).transpose();  // attitude.cpp
    EXPECT_NEAR((c - via_q).norm(), 0.0, 1e-15);
    const EulerAngles back = euler_from_dcm(c);
    EXPECT_NEAR(back.phi, e.phi, 1e-14);
    EXPECT_NEAR(back.theta, e.theta, 1e-14);
    EXPECT_NEAR(back.psi, e.psi, 1e-14);
  }
}

// A case rolled by d about the body x axis (C_case<-body = R1(d)) reports phi + d, the same theta
// and psi: R1(d) R1(phi) R2(theta) R3(psi) = R1(phi + d) R2(theta) R3(psi), exactly.
TEST(IruMisalignment, ARollOfTheCaseAddsToPhi) {
  const double d = 0.01;
  Mat3 r1;
  r1 << 1, 0, 0, 0, std::cos(d), std::sin(d), 0, -std::sin(d), std::cos(d);
  const EulerAngles e{0.2, 0.1, -1.0};
  const EulerAngles m = misaligned_attitude(e, r1);
  EXPECT_NEAR(m.phi, e.phi + d, 1e-15);
  EXPECT_NEAR(m.theta, e.theta, 1e-15);
  EXPECT_NEAR(m.psi, e.psi, 1e-15);
}

// In the suite: one rotation per run, drawn from the run seed, applied to force and rates.
TEST(IruMisalignment, RotatesWhatTheIruSensesByTheRunsDraw) {
  const auto& f = test::sensor_test_flight();
  SensorSuiteSpec spec = test::ideal_sensors();
  spec.iru.misalignment_sigma_rad = 1e-3;
  const SensorGeometry g = sensor_geometry(f.spec.aircraft);
  SensorSuite a(spec, g, 100.0, 5), b(spec, g, 100.0, 5), other(spec, g, 100.0, 6);
  EXPECT_EQ(a.iru_misalignment(), b.iru_misalignment());
  EXPECT_NE(a.iru_misalignment(), other.iru_misalignment());
  EXPECT_GT((a.iru_misalignment() - Mat3::Identity()).norm(), 1e-4);
  const TruthSample& s = f.truth.samples[300];
  const MeasurementFrame& m = a.step(s);
  const Vec3 fm = a.iru_misalignment() * transfer(s, g.iru_arm_body_m);
  const Vec3 wm = a.iru_misalignment() * s.omega_body;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(m.value[signal_index(Channel::fx) + i], fm[i], 1e-12);
    EXPECT_NEAR(m.value[signal_index(Channel::p) + i], wm[i], 1e-15);
  }
  const EulerAngles e = misaligned_attitude({s.phi, s.theta, s.psi}, a.iru_misalignment());
  EXPECT_NEAR(m(Channel::phi), e.phi, 1e-15);
  EXPECT_NEAR(m(Channel::theta), e.theta, 1e-15);
  EXPECT_NEAR(m(Channel::psi), e.psi, 1e-15);
}

}  // namespace iru_test
}  // namespace fdi
