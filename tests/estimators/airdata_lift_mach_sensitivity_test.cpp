// How the lift equation of Alcalay et al. eq. (5) sees a Mach error (the common Pt drift of
// section 4, docs/airdata-fdi.md): b_CL moves by db_CL = -(2 C_L / M + dC_L/dM) dM at fixed alpha,
// so the filter's own dC_L/dM sets the share of a Mach-independent C_L's excursion it sees.
// Before the B747 model had a configuration input it blended its flaps-20 data into the clean
// data with Mach between M 0.249 and 0.65 (dC_L/dM -1.4 to -1.6 there, the cause of the late Pt
// detection); with the flaps an input, dC_L/dM within a configuration is that configuration's own
// Mach derivative (scenarios/aircraft/b747.yaml: flaps 20 CL_M -0.81, clean CL_M +0.200 from
// FC 6). Checked against a central difference of the lift model and against the file's numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fdi/config/aircraft_file.hpp"
#include "fdi/estimators/airdata_lift_model.hpp"
#include "fdi/models/constants.hpp"
#include "test_support.hpp"

namespace fdi {
namespace airdata_lift_mach_sensitivity_test {

constexpr double kClean = 0.0, kFlaps20 = 1.0;

const AirdataLiftModel& b747() {
  static const AirdataLiftModel m(load_aircraft_file(test::source_path("scenarios/aircraft/b747.yaml")));
  return m;
}

// The alpha at which the model's C_L is `cl` (Newton on the model's own slope).
double alpha_for(double cl, double mach, double configuration) {
  double a = 3.0 * kDegToRad;
  for (int k = 0; k < 30; ++k) {
    const LiftCoefficient c = b747().lift(a, mach, 0.0, configuration);
    a += (cl - c.cl) / c.dcl_dalpha;
  }
  return a;
}

// b_CL's excursion per unit Mach error, over that of a Mach-independent C_L.
double lift_equation_mach_share(double cl, double mach, double configuration) {
  const LiftCoefficient c = b747().lift(alpha_for(cl, mach, configuration), mach, 0.0, configuration);
  return (2.0 * c.cl / mach + c.dcl_dmach) / (2.0 * c.cl / mach);
}

// The table is linear in Mach between nodes 0.01 apart: mid-segment, the central difference of
// C_L within the segment is its slope.
TEST(AirdataLiftMachSensitivity, MachSlopeIsTheCentralDifferenceOfTheModel) {
  for (double k : {kClean, kFlaps20})
    for (double mach : {0.355, 0.405, 0.455, 0.755, 0.805}) {
      const double a = alpha_for(0.52, mach, k);
      const double h = 0.002;
      const double fd =
          (b747().lift(a, mach + h, 0.0, k).cl - b747().lift(a, mach - h, 0.0, k).cl) / (2.0 * h);
      EXPECT_NEAR(b747().lift(a, mach, 0.0, k).dcl_dmach, fd, 1e-6) << mach << " in " << k;
    }
}

// Below M 0.65 each configuration has one condition, whose Mach term extrapolates linearly: the
// slope is that condition's CL_M (b747.yaml, per unit Mach), not the secant of two
// configurations.
TEST(AirdataLiftMachSensitivity, WithinAConfigurationTheMachSlopeIsItsOwn) {
  for (double mach : {0.30, 0.40, 0.50}) {
    EXPECT_NEAR(b747().lift(alpha_for(0.8, mach, kFlaps20), mach, 0.0, kFlaps20).dcl_dmach, -0.81, 1e-9) << mach;
    EXPECT_NEAR(b747().lift(alpha_for(0.52, mach, kClean), mach, 0.0, kClean).dcl_dmach, 0.200, 1e-9) << mach;
  }
}

TEST(AirdataLiftMachSensitivity, TheCleanClimbSeesTheWholeMachError) {
  // Section 4's Pt drift starts at M 0.40, C_L 0.52 on the climb-cruise flight, clean since the
  // flaps came up at 230 kt: more than the whole excursion (CL_M > 0), where the Mach blend saw
  // less than half of it.
  EXPECT_GT(lift_equation_mach_share(0.52, 0.40, kClean), 1.0);
  EXPECT_GT(lift_equation_mach_share(0.50, 0.80, kClean), 1.0);
  // With flaps 20 (the lift-off), CL_M -0.81 against 2 C_L / M of 6 to 8: most of it.
  EXPECT_GT(lift_equation_mach_share(1.0, 0.30, kFlaps20), 0.85);
  std::printf("[          ] lift-equation share of a Mach error: clean M 0.40 %.2f, 0.80 %.2f; flaps 20 M 0.30 %.2f\n",
              lift_equation_mach_share(0.52, 0.40, kClean), lift_equation_mach_share(0.50, 0.80, kClean),
              lift_equation_mach_share(1.0, 0.30, kFlaps20));
}

}  // namespace airdata_lift_mach_sensitivity_test
}  // namespace fdi
