// RCAM trim against the published numbers (GARTEUR RCAM as ported by Lum; docs/aircraft-models.md),
// and the documented moment-transfer switch.
#include <gtest/gtest.h>

#include "fdi/models/constants.hpp"
#include "fdi/models/trim.hpp"
#include "flight_fixture.hpp"

namespace fdi {
namespace rcam_trim_test {

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

TEST(RcamTrim, ReproducesThePublishedTrimAt85mps) {
  const Aircraft ac(test::rcam_params());
  TrimRequest rq;
  rq.altitude_m = 0.0;
  rq.tas_mps = 85.0;
  const TrimResult r = trim(ac, test::rcam_environment(), rq);
  EXPECT_LT(rel(r.truth.v_body_mps.x(), 84.9905), 1e-4);
  EXPECT_LT(rel(r.truth.v_body_mps.z(), 1.27132), 1e-4);
  EXPECT_LT(rel(r.alpha, 0.0149573), 1e-4);
  EXPECT_LT(rel(r.theta, 0.0149573), 1e-4);
  EXPECT_LT(rel(r.commands.surfaces.elevator, -0.178008), 1e-4);
  EXPECT_LT(rel(r.commands.throttle[0], 0.0820834), 1e-4);
  EXPECT_LT(rel(r.commands.throttle[1], 0.0820834), 1e-4);
  // CL and CD are published to 4 decimals: within half a unit of the last one.
  EXPECT_NEAR(r.truth.lift_coefficient, 1.0206, 5e-5);
  EXPECT_NEAR(r.truth.drag_coefficient, 0.1679, 5e-5);
  EXPECT_NEAR(r.beta, 0.0, 1e-12);
  EXPECT_NEAR(r.commands.surfaces.aileron, 0.0, 1e-12);
  EXPECT_NEAR(r.commands.surfaces.rudder, 0.0, 1e-12);
  EXPECT_LE(r.residual, 1e-8);
}

// The two other published points, to the digits they are published with.
TEST(RcamTrim, ReproducesThePublishedTrimsAt80And70mps) {
  const Aircraft ac(test::rcam_params());
  struct Point {
    double tas, alpha_deg, elevator_deg, throttle;
  };
  for (const Point p : {Point{80.0, 2.212, -11.419, 0.079077}, Point{70.0, 5.790, -14.582, 0.077436}}) {
    SCOPED_TRACE(p.tas);
    TrimRequest rq;
    rq.altitude_m = 0.0;  // ISA density there is RCAM's 1.225
    rq.tas_mps = p.tas;
    const TrimResult r = trim(ac, test::rcam_environment(), rq);
    EXPECT_NEAR(r.alpha * kRadToDeg, p.alpha_deg, 5e-4);
    EXPECT_NEAR(r.commands.surfaces.elevator * kRadToDeg, p.elevator_deg, 5e-4);
    EXPECT_NEAR(r.commands.throttle[0], p.throttle, 5e-7);
    EXPECT_LE(r.residual, 1e-8);
  }
}

// With the consistent transfer the CG moment arm of the wing-body force changes sign: the same
// airspeed needs another tail setting, and the difference in pitching moment at a fixed state is
// exactly 2 r x F.
TEST(RcamTrim, MomentTransferSwitchIsTheDocumentedSignFlip) {
  AircraftParams ports = test::rcam_params();
  AircraftParams consistent = ports;
  std::get<RcamAeroParams>(consistent.aero).ports_moment_transfer = false;
  const Aircraft a(ports), b(consistent);
  EXPECT_TRUE(a.aero_moment_arm().isApprox(-b.aero_moment_arm(), 1e-15));
  // r_(cg->ac) in body axes (FRD): the AC lies 0.726 m ahead of and 0.66 m below the CG.
  EXPECT_TRUE(b.aero_moment_arm().isApprox(Vec3(0.726, 0.0, 0.66), 1e-12));

  TrimRequest rq;
  rq.altitude_m = 0.0;
  rq.tas_mps = 85.0;
  const TrimResult ra = trim(a, test::rcam_environment(), rq);
  const TrimResult rb = trim(b, test::rcam_environment(), rq);
  EXPECT_LE(rb.residual, 1e-8);
  EXPECT_GT(std::abs(ra.commands.surfaces.elevator - rb.commands.surfaces.elevator), 1e-3);
}

TEST(RcamTrim, IsaDensityMakesAltitudeMatterAndConstantDensityDoesNot) {
  const Aircraft ac(test::rcam_params());  // the file flies RCAM in ISA density
  TrimRequest low, high;
  low.altitude_m = 0.0;
  high.altitude_m = 3000.0;
  low.tas_mps = high.tas_mps = 85.0;
  const TrimResult rl = trim(ac, test::rcam_environment(), low);
  const TrimResult rh = trim(ac, test::rcam_environment(), high);
  // At sea level ISA density is RCAM's 1.225: the published trim again.
  EXPECT_LT(rel(rl.alpha, 0.0149573), 1e-4);
  // Thinner air needs more lift coefficient: CL scales with 1/rho at the same weight.
  EXPECT_NEAR(rh.truth.lift_coefficient / rl.truth.lift_coefficient,
              rl.truth.rho_kgpm3 / rh.truth.rho_kgpm3, 0.02);
  EXPECT_GT(rh.alpha, rl.alpha);

  // RCAM's own definition: a constant 1.225 kg/m^3, the same trim at any altitude.
  AircraftParams constant = test::rcam_params();
  std::get<RcamAeroParams>(constant.aero).fixed_density_kgpm3 = 1.225;
  const Aircraft ac_c(constant);
  const TrimResult ch = trim(ac_c, test::rcam_environment(), high);
  EXPECT_LT(rel(ch.alpha, 0.0149573), 1e-4);
  EXPECT_LT(rel(ch.commands.throttle[0], 0.0820834), 1e-4);
}

}  // namespace rcam_trim_test
}  // namespace fdi
