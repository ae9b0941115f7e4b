// RCAM's coefficients at an asymmetric state (sideslip, all three rates, all three surfaces)
// against values computed by hand from the equations of GARTEUR TP-088-3 as listed in
// docs/aircraft-models.md (independently of this code: a short Python evaluation). The published
// trims are symmetric and cannot pin the lateral-directional terms; this does.
#include <gtest/gtest.h>

#include "fdi/models/rcam_aero.hpp"
#include "fdi/models/rigid_body.hpp"
#include "flight_fixture.hpp"

namespace fdi {
namespace rcam_coefficients_test {

TEST(RcamCoefficients, MatchHandComputedValuesAtAnAsymmetricState) {
  const RcamAero aero(RcamAeroParams{});
  AeroInput in;
  in.alpha = 0.1;
  in.beta = 0.05;
  in.tas = 80.0;
  const double p = 0.05, q = -0.02, r = 0.03, c = 6.6;
  in.p_hat = p * c / (2 * in.tas);  // RCAM's span is its chord
  in.q_hat = q * c / (2 * in.tas);
  in.r_hat = r * c / (2 * in.tas);
  in.surfaces = {-0.1, 0.05, 0.03};  // elevator (stabilizer), aileron, rudder
  const AeroCoefficients k = aero.coefficients(in);
  EXPECT_NEAR(k.lift, 1.590403590142661, 1e-12);
  EXPECT_NEAR(k.drag, 0.23147312000000003, 1e-12);
  EXPECT_NEAR(k.force_body.x(), -0.07154129429857672, 1e-12);
  EXPECT_NEAR(k.force_body.y(), -0.0728, 1e-12);
  EXPECT_NEAR(k.force_body.z(), -1.6055669490965752, 1e-12);
  EXPECT_NEAR(k.moment_body.x(), -0.12639999999999998, 1e-12);
  EXPECT_NEAR(k.moment_body.y(), -0.3513294528416571, 1e-12);
  EXPECT_NEAR(k.moment_body.z(), -0.00944859317102744, 1e-12);
}

TEST(RcamCoefficients, InertiaMatrixCarriesTheProductWithItsSign) {
  const Aircraft ac(test::rcam_params());
  const double m = 120000.0;
  EXPECT_NEAR(ac.inertia()(0, 0), 40.07 * m, 1e-6);
  EXPECT_NEAR(ac.inertia()(1, 1), 64.0 * m, 1e-6);
  EXPECT_NEAR(ac.inertia()(2, 2), 99.92 * m, 1e-6);
  EXPECT_NEAR(ac.inertia()(0, 2), -2.0923 * m, 1e-6);  // RCAM's I_b entry
  EXPECT_NEAR(ac.inertia()(2, 0), -2.0923 * m, 1e-6);
  EXPECT_EQ(ac.inertia()(0, 1), 0.0);
}

// The sign of each lateral effector on the aircraft, from the trimmed state: RCAM's positive
// aileron rolls left (dCl/d(delta_A) = -0.6), positive rudder yaws left (-0.63) and pushes right
// (CY = +0.24 delta_R), and more thrust on the left engine yaws right.
TEST(RcamCoefficients, LateralEffectorsActWithTheirDocumentedSigns) {
  const Aircraft ac(test::rcam_params());
  TrimRequest rq;
  rq.altitude_m = 0.0;
  rq.tas_mps = 85.0;
  const Environment env = test::rcam_environment();
  const TrimResult t = trim(ac, env, rq);
  auto accel = [&](auto&& change) {
    std::vector<double> y = t.state, yd(y.size());
    change(y);
    TruthSample s;
    EXPECT_EQ(rigid_body_derivative(ac, env, 0.0, y, t.commands, yd, &s), RhsStatus::ok);
    return s;
  };
  const TruthSample aileron = accel([](std::vector<double>& y) { y[state::kSurf + 1] += 0.05; });
  EXPECT_LT(aileron.omega_dot_body.x(), -0.01);
  const TruthSample rudder = accel([](std::vector<double>& y) { y[state::kSurf + 2] += 0.05; });
  EXPECT_LT(rudder.omega_dot_body.z(), -0.01);
  EXPECT_GT(rudder.f_cg_body.y(), 0.01);
  const TruthSample engines = accel([](std::vector<double>& y) {
    y[state::kThrust + 0] += 20000.0;  // engine 1, left
    y[state::kThrust + 1] -= 20000.0;
  });
  EXPECT_NEAR(engines.omega_dot_body.z(),
              (ac.inertia_inverse() * Vec3(0.0, 0.0, 7.94 * 40000.0))(2), 1e-9);
  EXPECT_GT(engines.omega_dot_body.z(), 0.0);
}

}  // namespace rcam_coefficients_test
}  // namespace fdi
