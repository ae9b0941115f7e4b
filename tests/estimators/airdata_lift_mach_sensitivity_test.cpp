// Why the common Pt drift of Alcalay et al. section 4 reaches J_CL late on fdibench's B747 climb
// (docs/airdata-fdi.md, "The common Pt drift of section 4"): b_CL sees a Mach error dM through the
// lift equation of eq. (5) as db_CL = -(2 C_L / M + dC_L/dM) dM at fixed alpha, and between
// M 0.249 and 0.65 the B747 model blends its flaps-20 data into the clean data with Mach, so the
// filter's own lift model (the nominal aircraft's) has dC_L/dM < 0 there: the lift equation sees
// less than half of a Mach-independent C_L's excursion. Where the model is clean it sees more.
// Checked against a central difference of the lift model and against the blend worked by hand
// from the two conditions of scenarios/aircraft/b747.yaml.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fdi/config/aircraft_file.hpp"
#include "fdi/estimators/airdata_lift_model.hpp"
#include "fdi/models/constants.hpp"
#include "test_support.hpp"

namespace fdi {
namespace airdata_lift_mach_sensitivity_test {

const AirdataLiftModel& b747() {
  static const AirdataLiftModel m(load_aircraft_file(test::source_path("scenarios/aircraft/b747.yaml")));
  return m;
}

// The alpha at which the model's C_L is `cl` at Mach `mach` (Newton on the model's own slope).
double alpha_for(double cl, double mach) {
  double a = 3.0 * kDegToRad;
  for (int k = 0; k < 30; ++k) {
    const LiftCoefficient c = b747().lift(a, mach, 0.0);
    a += (cl - c.cl) / c.dcl_dalpha;
  }
  return a;
}

// b_CL's excursion per unit Mach error, over that of a Mach-independent C_L.
double lift_equation_mach_share(double cl, double mach) {
  const LiftCoefficient c = b747().lift(alpha_for(cl, mach), mach, 0.0);
  return (2.0 * c.cl / mach + c.dcl_dmach) / (2.0 * c.cl / mach);
}

// The table is linear in Mach between nodes 0.01 apart: mid-segment, the central difference of
// C_L within the segment is its slope.
TEST(AirdataLiftMachSensitivity, MachSlopeIsTheCentralDifferenceOfTheModel) {
  for (double mach : {0.355, 0.405, 0.455, 0.755, 0.805}) {
    const double a = alpha_for(0.52, mach);
    const double h = 0.002;
    const double fd = (b747().lift(a, mach + h, 0.0).cl - b747().lift(a, mach - h, 0.0).cl) / (2.0 * h);
    EXPECT_NEAR(b747().lift(a, mach, 0.0).dcl_dmach, fd, 1e-6) << mach;
  }
}

// By hand: C_L = (1 - w) C_L,FC2 + w C_L,FC6, w the smoothstep 3x^2 - 2x^3 of
// x = (M - 0.249) / (0.65 - 0.249); FC 2: 1.11 + 5.70 (alpha - 5.70 deg) - 0.81 (M - 0.249),
// FC 6: 0.40 + 4.4 (alpha - 2.5 deg) + 0.200 (M - 0.65) (b747.yaml, per rad).
TEST(AirdataLiftMachSensitivity, BlendSlopeMatchesTheTwoConditionsWorkedByHand) {
  auto by_hand = [](double alpha, double mach) {
    const double x = (mach - 0.249) / (0.65 - 0.249);
    const double w = 3.0 * x * x - 2.0 * x * x * x;
    const double fc2 = 1.11 + 5.70 * (alpha - 5.70 * kDegToRad) - 0.81 * (mach - 0.249);
    const double fc6 = 0.40 + 4.4 * (alpha - 2.5 * kDegToRad) + 0.200 * (mach - 0.65);
    return (1.0 - w) * fc2 + w * fc6;
  };
  const double mach = 0.405, a = alpha_for(0.52, mach), h = 0.002;
  const double slope = (by_hand(a, mach + h) - by_hand(a, mach - h)) / (2.0 * h);
  EXPECT_LT(slope, -1.2);
  EXPECT_NEAR(b747().lift(a, mach, 0.0).dcl_dmach, slope, 0.1);
}

TEST(AirdataLiftMachSensitivity, BlendedClimbSeesLessThanHalfOfAMachError) {
  // Section 4's Pt drift starts at M 0.40, C_L 0.52 on the climb-cruise flight.
  EXPECT_LT(lift_equation_mach_share(0.52, 0.35), 0.6);
  EXPECT_LT(lift_equation_mach_share(0.52, 0.40), 0.5);
  EXPECT_LT(lift_equation_mach_share(0.52, 0.45), 0.6);
  // Clean (M >= 0.65): at least the whole of it (the Mach terms of FC 6 and FC 9 are positive).
  EXPECT_GT(lift_equation_mach_share(0.45, 0.73), 1.0);
  EXPECT_GT(lift_equation_mach_share(0.50, 0.80), 1.0);
  std::printf("[          ] lift-equation share of a Mach error: M 0.35 %.2f, 0.40 %.2f, 0.45 %.2f, 0.73 %.2f, 0.80 %.2f\n",
              lift_equation_mach_share(0.52, 0.35), lift_equation_mach_share(0.52, 0.40),
              lift_equation_mach_share(0.52, 0.45), lift_equation_mach_share(0.45, 0.73),
              lift_equation_mach_share(0.50, 0.80));
}

}  // namespace airdata_lift_mach_sensitivity_test
}  // namespace fdi
