// The chi-square quantile of the ekf_chi2 test against printed table values (Abramowitz & Stegun
// table 26.8; NIST/SEMATECH e-Handbook 1.3.6.7.4), its CDF against closed forms, and the stated
// error of the Wilson-Hilferty approximation alone.
#include <gtest/gtest.h>

#include <cmath>

#include "fdi/estimators/chi_square.hpp"

namespace fdi {
namespace chi_square_test {

struct TableValue {
  double p, dof, x;
};
constexpr TableValue kTable[] = {
    {0.95, 1, 3.841459}, {0.99, 1, 6.634897}, {0.95, 2, 5.991465},   {0.999, 5, 20.515006},
    {0.95, 10, 18.307038}, {0.05, 10, 3.940299}, {0.975, 30, 46.979242}, {0.025, 100, 74.221927},
    {0.5, 100, 99.334129}, {0.95, 100, 124.342113}, {0.975, 100, 129.561197}, {0.999, 100, 149.449252},
};

TEST(ChiSquare, QuantileMatchesTables) {
  for (const auto& v : kTable) {
    EXPECT_NEAR(chi_square_quantile(v.p, v.dof), v.x, 2e-6 * v.x) << "p " << v.p << " dof " << v.dof;
  }
}

TEST(ChiSquare, QuantileInvertsTheCdf) {
  for (double dof : {1.0, 3.0, 50.0, 400.0}) {
    for (double p : {1e-4, 0.1, 0.5, 0.9, 0.999, 1 - 1e-6}) {
      EXPECT_NEAR(chi_square_cdf(chi_square_quantile(p, dof), dof), p, 1e-12) << dof << " " << p;
    }
  }
}

TEST(ChiSquare, CdfMatchesClosedForms) {
  for (double x : {0.1, 1.0, 4.0, 20.0}) {
    EXPECT_NEAR(chi_square_cdf(x, 2), 1.0 - std::exp(-x / 2), 1e-14);        // exponential
    EXPECT_NEAR(chi_square_cdf(x, 1), std::erf(std::sqrt(x / 2)), 1e-14);    // |N(0,1)|^2
  }
}

TEST(ChiSquare, WilsonHilfertyAloneIsWithinItsStatedError) {
  for (const auto& v : kTable) {
    const double rel = std::abs(chi_square_quantile_wilson_hilferty(v.p, v.dof) - v.x) / v.x;
    EXPECT_LT(rel, v.dof >= 10 ? 3e-3 : 0.03) << "p " << v.p << " dof " << v.dof;
  }
}

TEST(ChiSquare, NormalQuantileMatchesTables) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-14);
  EXPECT_NEAR(normal_quantile(0.999), 3.090232306167814, 1e-13);
  EXPECT_NEAR(normal_quantile(1e-6), -4.753424308822899, 1e-12);
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-16);
}

}  // namespace chi_square_test
}  // namespace fdi
