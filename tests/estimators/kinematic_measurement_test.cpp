// The vane measurement models against models/'s own local-flow formulas (local_flow.hpp, what the
// sensor suite simulates), their rows H against central differences, the lag term, and the angle
// wrap of innovations.
#include <gtest/gtest.h>

#include <cmath>

#include "fdi/estimators/kinematic_measurement.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/random.hpp"
#include "fdi/models/sensors/local_flow.hpp"

namespace fdi {
namespace kinematic_measurement_test {

constexpr double kG = 9.80665;

struct Case {
  KinematicState x;
  KinematicInput u;
};
Case random_case(Rng& rng) {
  auto U = [&] { return 2.0 * rng.uniform01() - 1.0; };
  Case c;
  c.x << 150 + 90 * U(), 0.25 * U(), 0.15 * U(), 0.8 * U(), 0.4 * U();
  c.u << 2 * U(), 1 * U(), -9.81 + 2 * U(), 0.3 * U(), 0.2 * U(), 0.2 * U();
  return c;
}

MeasurementPrediction predict(const MeasurementModel& m, const KinematicState& x, const KinematicInput& u) {
  const KinematicLinearization L = kinematic_linearization(x, u, kG);
  return predict_measurement(m, x, u, L.xdot, L.F);
}

TEST(KinematicMeasurement, VanesMatchTheSimulatedLocalFlow) {
  Rng rng(derive_seed(3, "vanes"));
  const Vec3 arm(28.0, -2.4, 0.5);
  MeasurementModel a{kin::kAlpha, MeasurementKind::alpha_vane, arm, 0.0, true};
  MeasurementModel b{kin::kBeta, MeasurementKind::beta_vane, arm, 0.0, true};
  for (int k = 0; k < 100; ++k) {
    const Case c = random_case(rng);
    const double V = c.x[kin::kV], al = c.x[kin::kAlpha], be = c.x[kin::kBeta];
    const Vec3 v_air(V * std::cos(al) * std::cos(be), V * std::sin(be), V * std::sin(al) * std::cos(be));
    const Vec3 local = local_air_velocity(v_air, Vec3(c.u[3], c.u[4], c.u[5]), arm);
    EXPECT_NEAR(predict(a, c.x, c.u).z_hat, local_alpha(local), 1e-14);
    EXPECT_NEAR(predict(b, c.x, c.u).z_hat, local_beta(local), 1e-14);
  }
}

TEST(KinematicMeasurement, RowsMatchCentralDifferences) {
  Rng rng(derive_seed(3, "rows"));
  const Vec3 arm(28.0, 2.4, -0.5);
  const MeasurementModel models[] = {
      {kin::kV, MeasurementKind::state, Vec3::Zero(), 0.0, false},
      {kin::kAlpha, MeasurementKind::alpha_vane, arm, 0.0, true},
      {kin::kBeta, MeasurementKind::beta_vane, arm, 0.0, true},
      {kin::kAlpha, MeasurementKind::alpha_vane, arm, 0.08, true},  // with a lag
      {kin::kTheta, MeasurementKind::state, Vec3::Zero(), 0.05, true},
  };
  const double h[5] = {1e-3, 1e-6, 1e-6, 1e-6, 1e-6};
  for (int k = 0; k < 50; ++k) {
    const Case c = random_case(rng);
    for (const MeasurementModel& m : models) {
      const KinematicRow H = predict(m, c.x, c.u).H;
      for (int j = 0; j < 5; ++j) {
        KinematicState p = c.x, q = c.x;
        p[j] += h[j];
        q[j] -= h[j];
        const double d = (predict(m, p, c.u).z_hat - predict(m, q, c.u).z_hat) / (2 * h[j]);
        EXPECT_NEAR(H[j], d, 1e-6 * (1.0 + std::abs(d))) << "state " << m.state << " column " << j;
      }
    }
  }
}

// A lag tau makes the sensor read its input tau seconds late, to first order: h - tau x_dot.
TEST(KinematicMeasurement, LagTermIsTheStateRateTimesTau) {
  Rng rng(derive_seed(3, "lag"));
  const Case c = random_case(rng);
  const KinematicLinearization L = kinematic_linearization(c.x, c.u, kG);
  const MeasurementModel m{kin::kTheta, MeasurementKind::state, Vec3::Zero(), 0.1, true};
  EXPECT_NEAR(predict_measurement(m, c.x, c.u, L.xdot, L.F).z_hat, c.x[kin::kTheta] - 0.1 * L.xdot[kin::kTheta], 1e-15);
}

TEST(KinematicMeasurement, AngleInnovationsWrap) {
  const MeasurementModel phi{kin::kPhi, MeasurementKind::state, Vec3::Zero(), 0.0, true};
  const MeasurementModel v{kin::kV, MeasurementKind::state, Vec3::Zero(), 0.0, false};
  EXPECT_NEAR(measurement_innovation(phi, -kPi + 0.01, kPi - 0.01), 0.02, 1e-12);
  EXPECT_NEAR(measurement_innovation(phi, 0.3, 0.1), 0.2, 1e-15);
  EXPECT_NEAR(measurement_innovation(v, 10.0, 3.0), 7.0, 0.0);
}

}  // namespace kinematic_measurement_test
}  // namespace fdi
