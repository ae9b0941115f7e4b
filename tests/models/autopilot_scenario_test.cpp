// scenarios/flights/rcam-manoeuvres.yaml: the file loads as written and its flight shows the
// headline numbers (peak alpha of the pull-up, peak beta of the sideslip with its rudder doublet,
// the banks, the captured altitude).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <variant>

#include "fdi/config/flight_file.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/simulation.hpp"
#include "test_support.hpp"

namespace fdi {
namespace autopilot_scenario_test {

const char* kFile = "scenarios/flights/rcam-manoeuvres.yaml";

TEST(RcamManoeuvresFlight, LoadsAsWritten) {
  const FlightSpec f = load_flight_file(test::source_path(kFile));
  ASSERT_TRUE(f.autopilot.has_value());
  EXPECT_TRUE(f.autopilot->altitude_hold && f.autopilot->speed_hold && f.autopilot->heading_hold);
  ASSERT_EQ(f.manoeuvres.size(), 5u);
  const auto& p = std::get<PitchUp>(f.manoeuvres[0]);
  EXPECT_DOUBLE_EQ(p.start_s, 10.0);
  EXPECT_DOUBLE_EQ(*p.target_alpha_rad, 10.0 * kDegToRad);
  EXPECT_FALSE(p.target_load_factor.has_value());
  EXPECT_DOUBLE_EQ(p.hold_s, 3.0);
  EXPECT_FALSE(p.transition_s.has_value());
  EXPECT_DOUBLE_EQ(std::get<Sideslip>(f.manoeuvres[1]).target_beta_rad, 5.0 * kDegToRad);
  EXPECT_DOUBLE_EQ(*std::get<Turn>(f.manoeuvres[2]).bank_rad, 25.0 * kDegToRad);
  const auto& b = std::get<BankToBank>(f.manoeuvres[3]);
  EXPECT_DOUBLE_EQ(b.period_s, 30.0);
  EXPECT_EQ(b.cycles, 1);
  EXPECT_DOUBLE_EQ(*b.transition_s, 5.0);
  const auto& c = std::get<Climb>(f.manoeuvres[4]);
  EXPECT_DOUBLE_EQ(*c.gamma_rad, 3.0 * kDegToRad);
  EXPECT_DOUBLE_EQ(c.target_altitude_m, 750.0);
  ASSERT_EQ(f.inputs.size(), 1u);
  EXPECT_EQ(f.inputs[0].channel, ControlChannel::rudder);
}

TEST(RcamManoeuvresFlight, HeadlineNumbers) {
  const PreparedFlight f = prepare_flight(load_flight_file(test::source_path(kFile)));
  const Trajectory tr = simulate(f.setup);
  ASSERT_FALSE(tr.error) << tr.error->reason;
  ASSERT_EQ(tr.samples.size(), 30001u);
  auto peak = [&](double t0, double t1, auto get) {
    double m = -1e300;
    for (const TruthSample& s : tr.samples)
      if (s.t >= t0 && s.t <= t1) m = std::max(m, get(s));
    return m;
  };
  const double alpha = peak(0, 300, [](const TruthSample& s) { return s.alpha; }) * kRadToDeg;
  const double beta = peak(0, 300, [](const TruthSample& s) { return s.beta; }) * kRadToDeg;
  const double bank = peak(140, 170, [](const TruthSample& s) { return s.phi; }) * kRadToDeg;
  const double rolls = peak(180, 215, [](const TruthSample& s) { return std::abs(s.phi); }) * kRadToDeg;
  EXPECT_NEAR(alpha, 10.0, 0.5);  // measured 10.16
  EXPECT_NEAR(beta, 5.0, 0.5);    // measured 5.32: the doublet on top of the 5 deg
  EXPECT_NEAR(bank, 25.0, 1.0);   // measured 25.8 at the roll-in
  EXPECT_NEAR(rolls, 30.0, 1.0);  // measured 30.7
  const TruthSample& last = tr.samples.back();
  EXPECT_NEAR(last.altitude_m, 750.0, 0.5);
  EXPECT_NEAR(last.tas_mps, 80.0, 0.1);
}

}  // namespace autopilot_scenario_test
}  // namespace fdi
