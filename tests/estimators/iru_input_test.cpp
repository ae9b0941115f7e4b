// The IRU input of the kinematic filters in the pitch-up (scenarios/flights/pitch-up.yaml, where
// w_dot x r and w x (w x r) reach ~1 m/s^2 at the B747's IRU, 22 m ahead of the CG): from the
// IRU's exact specific force and rates at 50 Hz, the conditioner's A is the truth's specific force
// at the CG, up to the differentiator's delay; without the correction it is off by the arm terms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "estimator_flights.hpp"
#include "fdi/estimators/iru_input.hpp"

namespace fdi {
namespace iru_input_test {

TEST(IruInput, LeverArmCorrectionRecoversTheSpecificForceAtTheCg) {
  const FlightSpec spec = test::flight_spec("pitch-up", 40.0);
  const Vec3 arm = test::default_budget(spec).iru_arm_body_m;
  ASSERT_GT(arm.norm(), 20.0);
  PreparedFlight f = prepare_flight(spec);
  IruInputConditioner on(arm, true, 8), off(arm, false, 8);
  double worst_on = 0.0, worst_off = 0.0, worst_wdot = 0.0, max_wdot = 0.0;
  long k = 0;
  std::vector<Vec3> wdot_history;
  simulate(f.setup, [&](const TruthSample& s) {
    MeasurementFrame fr;
    fr.t = s.t;
    const bool fresh = k++ % 2 == 0;  // 50 Hz IRU, held at 100 Hz
    const Vec3 fi = specific_force_at(s, arm);
    const Channel ch[6] = {Channel::fx, Channel::fy, Channel::fz, Channel::p, Channel::q, Channel::r};
    const double v[6] = {fi.x(), fi.y(), fi.z(), s.omega_body.x(), s.omega_body.y(), s.omega_body.z()};
    for (int i = 0; i < 6; ++i) {
      fr.value[signal_index(ch[i])] = v[i];
      fr.flags[signal_index(ch[i])] = fresh ? (kValid | kFresh) : kValid;
    }
    if (!fresh) return true;
    on.update(fr);
    off.update(fr);
    wdot_history.push_back(s.omega_dot_body);
    if (s.t < 1.0) return true;
    worst_on = std::max(worst_on, (on.input().head<3>() - s.f_cg_body).norm());
    worst_off = std::max(worst_off, (off.input().head<3>() - s.f_cg_body).norm());
    max_wdot = std::max(max_wdot, s.omega_dot_body.norm());
    // the differentiator refers to 3.5 samples ago: compare with the truth there (mean of 3 and 4)
    const std::size_t n = wdot_history.size();
    const Vec3 delayed = 0.5 * (wdot_history[n - 4] + wdot_history[n - 5]);
    worst_wdot = std::max(worst_wdot, (on.omega_dot() - delayed).norm());
    return true;
  });
  std::printf("pitch-up: max |A - f_cg| %.3f m/s^2 corrected, %.3f uncorrected; max |w_dot| %.3f rad/s^2, "
              "max delayed w_dot error %.4f\n", worst_on, worst_off, max_wdot, worst_wdot);
  EXPECT_GT(worst_off, 0.5);             // the arm terms are large in this manoeuvre
  EXPECT_LT(worst_on, 0.25 * worst_off);  // what is left is the differentiator's delay
  EXPECT_LT(worst_wdot, 0.05 * max_wdot);
}

}  // namespace iru_input_test
}  // namespace fdi
