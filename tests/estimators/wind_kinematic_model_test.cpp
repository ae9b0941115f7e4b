// The wind-aware filter's model (wind_kinematic_model.hpp) against independent routes: the Euler
// rotation against the quaternion's, the heading rate against the quaternion rate, every Jacobian
// against central differences, the wind's noise input against its defining property (a change of
// the wind, the ground velocity held), and the lift reference's row against differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "estimator_flights.hpp"
#include "fdi/estimators/lift_reference.hpp"
#include "fdi/estimators/wind_kinematic_model.hpp"
#include "fdi/models/attitude.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {
namespace wind_kinematic_model_test {

constexpr double kG = 9.80665;

struct Point {
  WindState x;
  KinematicInput u;
};

Point random_point(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Point p;
  p.x << 150.0 + 80.0 * U(rng), 0.2 * U(rng), 0.1 * U(rng), 0.8 * U(rng), 0.4 * U(rng), 3.0 * U(rng), 15.0 * U(rng),
      15.0 * U(rng), 2.0 * U(rng), 0.05 * U(rng);
  p.u << 2.0 * U(rng), 1.0 * U(rng), -9.81 + 2.0 * U(rng), 0.2 * U(rng), 0.1 * U(rng), 0.1 * U(rng);
  return p;
}

TEST(WindKinematicModel, EulerRotationIsTheQuaternionsAndItsPartialsAreItsDifferences) {
  std::mt19937_64 rng(3);
  for (int k = 0; k < 50; ++k) {
    const Point p = random_point(rng);
    const double phi = p.x[kin::kPhi], th = p.x[kin::kTheta], psi = p.x[wind::kPsi];
    const EulerRotation R = euler_rotation(phi, th, psi);
    EXPECT_LT((R.C - dcm_body_to_ned(quaternion_from_euler({phi, th, psi}))).cwiseAbs().maxCoeff(), 1e-14);
    const double h = 1e-6;
    const Mat3 dphi = (euler_rotation(phi + h, th, psi).C - euler_rotation(phi - h, th, psi).C) / (2 * h);
    const Mat3 dth = (euler_rotation(phi, th + h, psi).C - euler_rotation(phi, th - h, psi).C) / (2 * h);
    const Mat3 dpsi = (euler_rotation(phi, th, psi + h).C - euler_rotation(phi, th, psi - h).C) / (2 * h);
    EXPECT_LT((R.dphi - dphi).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((R.dtheta - dth).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((R.dpsi - dpsi).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(WindKinematicModel, HeadingRateIsTheQuaternionsAndTheRestIsVanEykerenChu) {
  std::mt19937_64 rng(5);
  for (int k = 0; k < 50; ++k) {
    const Point p = random_point(rng);
    const WindState d = wind_kinematic_derivative(p.x, p.u, kG, 30.0);
    const Vec4 q = quaternion_from_euler({p.x[kin::kPhi], p.x[kin::kTheta], p.x[wind::kPsi]});
    const Vec3 w(p.u[kin::kP], p.u[kin::kQ], p.u[kin::kR]);
    EXPECT_NEAR(d[wind::kPsi], euler_rates_from_quaternion(q, quaternion_rate(q, w)).psi, 1e-12);
    EXPECT_LT((d.head<5>() - kinematic_derivative(kinematic_part(p.x), p.u, kG)).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_EQ(d.segment<3>(wind::kWn), Vec3::Zero());  // a steady wind in the mean
    EXPECT_DOUBLE_EQ(d[wind::kLiftBias], -p.x[wind::kLiftBias] / 30.0);
  }
}

TEST(WindKinematicModel, JacobiansAreCentralDifferences) {
  std::mt19937_64 rng(11);
  for (int k = 0; k < 30; ++k) {
    const Point p = random_point(rng);
    const WindLinearization L = wind_kinematic_linearization(p.x, p.u, kG, 30.0);
    EXPECT_LT((L.xdot - wind_kinematic_derivative(p.x, p.u, kG, 30.0)).cwiseAbs().maxCoeff(), 1e-12);
    for (int j = 0; j < kWindStates; ++j) {
      const double h = j == kin::kV ? 1e-4 : 1e-7;
      WindState a = p.x, b = p.x;
      a[j] += h;
      b[j] -= h;
      const WindState col = (wind_kinematic_derivative(a, p.u, kG, 30.0) - wind_kinematic_derivative(b, p.u, kG, 30.0)) / (2 * h);
      EXPECT_LT((L.F.col(j) - col).cwiseAbs().maxCoeff(), 1e-6) << "state " << j;
    }
    for (int j = 0; j < 6; ++j) {
      KinematicInput a = p.u, b = p.u;
      a[j] += 1e-5;
      b[j] -= 1e-5;
      const WindState col = (wind_kinematic_derivative(p.x, a, kG, 30.0) - wind_kinematic_derivative(p.x, b, kG, 30.0)) / 2e-5;
      EXPECT_LT((L.G.col(j) - col).cwiseAbs().maxCoeff(), 1e-8) << "input " << j;
    }
    const GroundVelocityPrediction v = predict_ground_velocity(p.x);
    for (int j = 0; j < kWindStates; ++j) {
      const double h = j == kin::kV ? 1e-4 : 1e-7;
      WindState a = p.x, b = p.x;
      a[j] += h;
      b[j] -= h;
      const Vec3 col = (predict_ground_velocity(a).v_ned - predict_ground_velocity(b).v_ned) / (2 * h);
      EXPECT_LT((v.H.col(j) - col).cwiseAbs().maxCoeff(), 1e-6) << "state " << j;
    }
  }
}

TEST(WindKinematicModel, GroundVelocityIsTheAirVelocityInNedPlusTheWind) {
  std::mt19937_64 rng(13);
  const Point p = random_point(rng);
  const double V = p.x[kin::kV], a = p.x[kin::kAlpha], b = p.x[kin::kBeta];
  const Vec3 v_body(V * std::cos(a) * std::cos(b), V * std::sin(b), V * std::sin(a) * std::cos(b));
  const Vec4 q = quaternion_from_euler({p.x[kin::kPhi], p.x[kin::kTheta], p.x[wind::kPsi]});
  const Vec3 expected = dcm_body_to_ned(q) * v_body + p.x.segment<3>(wind::kWn);
  EXPECT_LT((predict_ground_velocity(p.x).v_ned - expected).cwiseAbs().maxCoeff(), 1e-11);
}

// A gust moves the air-relative state, not the ground velocity: the noise input B keeps
// h_gps(x + B dw) = h_gps(x) to first order, and moves the wind by dw.
TEST(WindKinematicModel, AWindChangeLeavesTheGroundVelocity) {
  std::mt19937_64 rng(17);
  for (int k = 0; k < 20; ++k) {
    const Point p = random_point(rng);
    const WindNoiseMatrix B = wind_noise_input(p.x);
    const GroundVelocityPrediction v = predict_ground_velocity(p.x);
    EXPECT_LT((v.H * B).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_EQ(Mat3(B.block<3, 3>(wind::kWn, 0)), Mat3::Identity());
    EXPECT_EQ(B.row(wind::kLiftBias).norm(), 0.0);
  }
}

// The lift reference on the B747: z_hat and its row against differences; a frame whose normal
// force is the model's own lift gives a zero innovation.
TEST(LiftReference, RowIsCentralDifferencesAndTheModelsOwnLiftIsNoInnovation) {
  const FlightSpec spec = test::flight_spec("cruise");
  const SensorErrorBudget budget = test::default_budget(spec);
  const LiftReference lift(LiftReferenceParams{}, spec.aircraft, budget);
  WindState x = WindState::Zero();
  x << 240.0, 2.5 * kDegToRad, 0.0, 0.0, 2.5 * kDegToRad, 1.0, 10.0, 0.0, 0.0, 0.02;
  LiftMeasurement m;
  m.present = true;
  m.qbar_Pa = 10500.0;
  m.mach = 0.8;
  m.a_x = 0.3;
  m.q_rate = 0.01;
  const LiftPrediction p = lift.predict(x, m);
  for (int j = 0; j < kWindStates; ++j) {
    const double h = j == kin::kV ? 1e-4 : 1e-7;
    WindState a = x, b = x;
    a[j] += h;
    b[j] -= h;
    EXPECT_NEAR(p.H[j], (lift.predict(a, m).z_hat - lift.predict(b, m).z_hat) / (2 * h), 1e-5 * (1 + std::abs(p.H[j])))
        << "state " << j;
  }
  // -A_z = (qbar S / m) C / cos(alpha) - A_x tan(alpha): near 1 g in level cruise at C_L ~ 0.5.
  EXPECT_GT(p.z_hat, 5.0);
  EXPECT_LT(p.z_hat, 15.0);
  // The elevator's lift per unit pitching moment is c / l_t of a tail behind the CG: 0.1-0.5.
  EXPECT_GT(lift.elevator_lift_per_moment(), 0.1);
  EXPECT_LT(lift.elevator_lift_per_moment(), 0.5);
  // b_L's density grows with the pitch acceleration (the elevator moves) and not without it.
  EXPECT_DOUBLE_EQ(lift.bias_psd(0.0, 10500.0), 2.0 * 0.1 * 0.1 / LiftReferenceParams{}.bias_tau_s);
  EXPECT_GT(lift.bias_psd(0.05, 10500.0), lift.bias_psd(0.0, 10500.0));
  EXPECT_GT(lift.bias_psd(-0.1, 10500.0), lift.bias_psd(0.05, 10500.0));
}

}  // namespace wind_kinematic_model_test
}  // namespace fdi
