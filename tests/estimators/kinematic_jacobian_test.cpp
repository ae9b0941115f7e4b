// The analytic Jacobian F of Van Eykeren & Chu eq. (13) and the input matrix G of eq. (1), against central
// differences of the independent implementation of eqs. (5)-(9) (kinematic_derivative), over
// random points of the whole envelope.
#include <gtest/gtest.h>

#include "fdi/estimators/kinematic_model.hpp"
#include "fdi/models/random.hpp"

namespace fdi {
namespace kinematic_jacobian_test {

struct Point {
  KinematicState x;
  KinematicInput u;
};

Point random_point(Rng& rng) {
  auto U = [&] { return 2.0 * rng.uniform01() - 1.0; };
  Point p;
  p.x << 150.0 + 100.0 * U(), 0.3 * U(), 0.2 * U(), 1.0 * U(), 0.6 * U();
  p.u << 3 * U(), 2 * U(), -9.81 + 3 * U(), 0.3 * U(), 0.2 * U(), 0.2 * U();
  return p;
}

constexpr double kG = 9.80665;

TEST(KinematicJacobian, RateEqualsTheIndependentEquations) {
  Rng rng(derive_seed(11, "jacobian.rate"));
  for (int k = 0; k < 200; ++k) {
    const Point p = random_point(rng);
    const KinematicLinearization L = kinematic_linearization(p.x, p.u, kG);
    const KinematicState d = kinematic_derivative(p.x, p.u, kG);
    for (int i = 0; i < 5; ++i) EXPECT_NEAR(L.xdot[i], d[i], 1e-12 * (1.0 + std::abs(d[i]))) << i;
  }
}

TEST(KinematicJacobian, FMatchesCentralDifferences) {
  Rng rng(derive_seed(11, "jacobian.F"));
  const double h[5] = {1e-3, 1e-6, 1e-6, 1e-6, 1e-6};  // V in m/s, angles in rad
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Point p = random_point(rng);
    const KinematicMatrix F = kinematic_linearization(p.x, p.u, kG).F;
    for (int j = 0; j < 5; ++j) {
      KinematicState a = p.x, b = p.x;
      a[j] += h[j];
      b[j] -= h[j];
      const KinematicState col = (kinematic_derivative(a, p.u, kG) - kinematic_derivative(b, p.u, kG)) / (2 * h[j]);
      for (int i = 0; i < 5; ++i) {
        const double err = std::abs(F(i, j) - col[i]) / (1.0 + std::abs(col[i]));
        worst = std::max(worst, err);
        EXPECT_LT(err, 1e-7) << "F(" << i << "," << j << ") = " << F(i, j) << " vs " << col[i];
      }
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

// x_dot is affine in u: G's columns are exact differences of the rate in each input.
TEST(KinematicJacobian, GIsTheExactInputDerivative) {
  Rng rng(derive_seed(11, "jacobian.G"));
  for (int k = 0; k < 200; ++k) {
    const Point p = random_point(rng);
    const KinematicInputMatrix G = kinematic_input_matrix(p.x);
    EXPECT_LT((G - kinematic_linearization(p.x, p.u, kG).G).norm(), 1e-15);
    for (int j = 0; j < 6; ++j) {
      KinematicInput a = p.u;
      a[j] += 1.0;
      const KinematicState col = kinematic_derivative(p.x, a, kG) - kinematic_derivative(p.x, p.u, kG);
      for (int i = 0; i < 5; ++i) EXPECT_NEAR(G(i, j), col[i], 1e-12) << i << "," << j;
    }
  }
}

}  // namespace kinematic_jacobian_test
}  // namespace fdi
