// Quaternion <-> Euler 3-2-1, the DCM, and the Euler rates derived from the quaternion rate,
// against finite differences.
#include <gtest/gtest.h>

#include "fdi/models/attitude.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {
namespace attitude_test {

TEST(Attitude, EulerRoundTripsThroughTheQuaternion) {
  for (double phi : {-2.5, -0.4, 0.0, 0.7, 3.0})
    for (double theta : {-1.4, -0.2, 0.0, 0.5, 1.3})
      for (double psi : {-3.0, -1.0, 0.0, 0.3, 2.9}) {
        const EulerAngles e = euler_from_quaternion(quaternion_from_euler({phi, theta, psi}));
        EXPECT_NEAR(e.phi, phi, 1e-12);
        EXPECT_NEAR(e.theta, theta, 1e-12);
        EXPECT_NEAR(e.psi, psi, 1e-12);
      }
}

TEST(Attitude, DcmIsOrthonormalForAnyQuaternionScale) {
  const Vec4 q = quaternion_from_euler({0.3, -0.2, 1.1}) * 1.003;
  const Mat3 c = dcm_body_to_ned(q);
  EXPECT_LT((c * c.transpose() - Mat3::Identity()).norm(), 1e-14);
  EXPECT_NEAR(c.determinant(), 1.0, 1e-14);
}

// The body x axis of an aircraft pitched up by theta and heading psi points along
// (cos theta cos psi, cos theta sin psi, -sin theta) in NED.
TEST(Attitude, DcmMapsTheBodyNoseAxis) {
  const double theta = 0.2, psi = 0.9;
  const Vec3 nose = dcm_body_to_ned(quaternion_from_euler({0.4, theta, psi})) * Vec3::UnitX();
  EXPECT_NEAR(nose.x(), std::cos(theta) * std::cos(psi), 1e-14);
  EXPECT_NEAR(nose.y(), std::cos(theta) * std::sin(psi), 1e-14);
  EXPECT_NEAR(nose.z(), -std::sin(theta), 1e-14);
}

TEST(Attitude, EulerRatesMatchFiniteDifferences) {
  const Vec4 q = quaternion_from_euler({0.5, 0.3, -0.8}) * 0.999;  // slightly off unit norm
  const Vec3 w(0.1, -0.05, 0.2);
  const Vec4 qd = quaternion_rate(q, w);
  const EulerAngles rates = euler_rates_from_quaternion(q, qd);
  const double h = 1e-6;
  const EulerAngles a = euler_from_quaternion(q + h * qd);
  const EulerAngles b = euler_from_quaternion(q - h * qd);
  EXPECT_NEAR(rates.phi, (a.phi - b.phi) / (2 * h), 1e-8);
  EXPECT_NEAR(rates.theta, (a.theta - b.theta) / (2 * h), 1e-8);
  EXPECT_NEAR(rates.psi, (a.psi - b.psi) / (2 * h), 1e-8);
}

TEST(Attitude, NormCorrectionIsRadialAndLeavesTheAttitudeAlone) {
  const Vec4 q = quaternion_from_euler({0.2, 0.1, 0.3}) * 1.01;
  const Vec4 with = quaternion_rate(q, Vec3(0.1, 0.2, 0.3), 1.0);
  const Vec4 without = quaternion_rate(q, Vec3(0.1, 0.2, 0.3), 0.0);
  const Vec4 radial = with - without;
  EXPECT_LT((radial - radial.dot(q) / q.squaredNorm() * q).norm(), 1e-15);
  EXPECT_LT(radial.dot(q), 0.0);  // pulls |q| back toward 1
  const EulerAngles r1 = euler_rates_from_quaternion(q, with);
  const EulerAngles r0 = euler_rates_from_quaternion(q, without);
  EXPECT_NEAR(r1.phi, r0.phi, 1e-14);
  EXPECT_NEAR(r1.theta, r0.theta, 1e-14);
  EXPECT_NEAR(r1.psi, r0.psi, 1e-14);
}

}  // namespace attitude_test
}  // namespace fdi
