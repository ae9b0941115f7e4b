// Van Eykeren & Chu eqs. (5)-(9) against an independent route: Newton's law for the air-relative
// velocity in body axes (v_dot = A + g_body - omega x v) turned into V, alpha, beta rates, and
// the Euler rates from the quaternion rate.
#include <gtest/gtest.h>

#include <random>

#include "fdi/estimators/kinematic_model.hpp"
#include "fdi/models/attitude.hpp"

namespace fdi {
namespace kinematic_model_test {

TEST(KinematicModel, MatchesBodyAxisNewtonAndQuaternionKinematics) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double g = 9.80665;
  for (int k = 0; k < 200; ++k) {
    const double V = 150.0 + 100.0 * U(rng), a = 0.3 * U(rng), b = 0.2 * U(rng);
    const double phi = 1.0 * U(rng), theta = 0.6 * U(rng);
    const Vec3 A(3 * U(rng), 2 * U(rng), -9.81 + 3 * U(rng));
    const Vec3 w(0.3 * U(rng), 0.2 * U(rng), 0.2 * U(rng));
    KinematicState x;
    x << V, a, b, phi, theta;
    KinematicInput u;
    u << A.x(), A.y(), A.z(), w.x(), w.y(), w.z();
    const KinematicState d = kinematic_derivative(x, u, g);

    const Vec3 v(V * std::cos(a) * std::cos(b), V * std::sin(b), V * std::sin(a) * std::cos(b));
    const Vec4 q = quaternion_from_euler({phi, theta, 0.4});
    const Vec3 g_body = dcm_body_to_ned(q).transpose() * Vec3(0, 0, g);
    const Vec3 vd = A + g_body - w.cross(v);
    const double Vd = v.dot(vd) / V;
    const double ad = (v.x() * vd.z() - v.z() * vd.x()) / (v.x() * v.x() + v.z() * v.z());
    const double bd = (vd.y() * V - v.y() * Vd) / (V * std::sqrt(V * V - v.y() * v.y()));
    const EulerAngles er = euler_rates_from_quaternion(q, quaternion_rate(q, w));
    EXPECT_NEAR(d[kin::kV], Vd, 1e-11);
    EXPECT_NEAR(d[kin::kAlpha], ad, 1e-13);
    EXPECT_NEAR(d[kin::kBeta], bd, 1e-13);
    EXPECT_NEAR(d[kin::kPhi], er.phi, 1e-13);
    EXPECT_NEAR(d[kin::kTheta], er.theta, 1e-13);
  }
}

}  // namespace kinematic_model_test
}  // namespace fdi
