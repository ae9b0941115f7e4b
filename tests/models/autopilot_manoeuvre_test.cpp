// Manoeuvres flown by the autopilot on RCAM at approach conditions (80 m/s, 600 m; stall 18 deg,
// elevator -25..+10 deg): each reaches its target within the stated tolerance and returns to the
// holds. Also the same law, same default gains, on the Boeing 747 at cruise (35 000 ft, Mach 0.8).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "fdi/models/autopilot.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/manoeuvre.hpp"
#include "fdi/models/simulation.hpp"
#include "flight_fixture.hpp"
#include "test_support.hpp"

namespace fdi {
namespace autopilot_manoeuvre_test {

Trajectory fly(std::vector<Manoeuvre> ms, double duration_s, std::vector<ControlInput> inputs = {},
               FlightSpec spec = test::approach_spec()) {
  spec.inputs = std::move(inputs);
  spec.autopilot = AutopilotParams{};
  spec.manoeuvres = std::move(ms);
  spec.duration_s = duration_s;
  const PreparedFlight f = prepare_flight(spec);
  Trajectory tr = simulate(f.setup);
  EXPECT_FALSE(tr.error) << tr.error->reason;
  return tr;
}

// Extremes of a quantity over [t0, t1].
struct Extremes {
  double lo = 1e300, hi = -1e300;
};
Extremes over(const Trajectory& tr, double t0, double t1, const std::function<double(const TruthSample&)>& f) {
  Extremes r;
  for (const TruthSample& s : tr.samples)
    if (s.t >= t0 - 1e-9 && s.t <= t1 + 1e-9) {
      r.lo = std::min(r.lo, f(s));
      r.hi = std::max(r.hi, f(s));
    }
  return r;
}

double deg(double rad) { return rad * kRadToDeg; }

TEST(ManoeuvreTimeline, WeightsBlendSmoothlyAndBreakAtTheirEnds) {
  const AutopilotParams ap;
  Turn t;
  t.start_s = 10.0;
  t.bank_rad = 0.4;
  t.hold_s = 5.0;
  const ManoeuvreWindow w = manoeuvre_window(Manoeuvre(t), ap);  // roll transition 4 s
  EXPECT_DOUBLE_EQ(w.entry_end, 14.0);
  EXPECT_DOUBLE_EQ(w.exit_start, 19.0);
  EXPECT_DOUBLE_EQ(w.end, 23.0);
  EXPECT_EQ(w.weight(10.0), 0.0);
  EXPECT_DOUBLE_EQ(w.weight(12.0), 0.5);
  EXPECT_EQ(w.weight(16.0), 1.0);
  EXPECT_EQ(w.weight(23.0), 0.0);
  // Slope and curvature vanish at the ends of each ramp: no jump in a command that feeds them.
  for (double x : {10.0, 14.0, 19.0, 23.0}) {
    EXPECT_NEAR(w.weight_rate(x), 0.0, 1e-12);
    EXPECT_NEAR(w.weight_acceleration(x), 0.0, 1e-12);
  }
  // The slope is the derivative of the weight.
  EXPECT_NEAR(w.weight_rate(11.3), (w.weight(11.3 + 1e-6) - w.weight(11.3 - 1e-6)) / 2e-6, 1e-8);
  EXPECT_NEAR(w.weight_acceleration(20.1), (w.weight_rate(20.1 + 1e-6) - w.weight_rate(20.1 - 1e-6)) / 2e-6, 1e-7);
  EXPECT_EQ(manoeuvre_breakpoints(Manoeuvre(t), ap, 0.0, 100.0), (std::vector<double>{10, 14, 19, 23}));

  BankToBank b;
  b.start_s = 0.0;
  b.bank_rad = 0.5;
  b.period_s = 20.0;
  b.cycles = 1;
  b.transition_s = 4.0;
  EXPECT_DOUBLE_EQ(bank_to_bank_command(b, 4.0, 5.0), 0.5);
  EXPECT_DOUBLE_EQ(bank_to_bank_command(b, 4.0, 10.0), 0.0);  // mid-reversal
  EXPECT_DOUBLE_EQ(bank_to_bank_command(b, 4.0, 15.0), -0.5);
  EXPECT_EQ(manoeuvre_breakpoints(Manoeuvre(b), ap, -1.0, 100.0), (std::vector<double>{0, 4, 6, 14, 16, 20}));
  std::string why;
  b.period_s = 15.0;  // a reversal (8 s) does not fit in a half period
  EXPECT_FALSE(manoeuvre_is_valid(Manoeuvre(b), ap, &why));
  EXPECT_EQ(why, "the period (15 s) must be at least 4 transitions (16 s)");
}

TEST(ManoeuvreTimeline, OverlapsOnOneAxisAreFound) {
  const AutopilotParams ap;
  Turn t;
  t.start_s = 10.0;
  t.bank_rad = 0.4;
  t.hold_s = 5.0;  // lateral until 23 s
  Sideslip s;
  s.start_s = 23.0;
  s.target_beta_rad = 0.05;
  PitchUp p;
  p.start_s = 12.0;
  p.target_alpha_rad = 0.15;
  EXPECT_FALSE(find_manoeuvre_overlap({t, s, p}, ap));  // end to start, and another axis
  s.start_s = 22.0;
  const auto o = find_manoeuvre_overlap({t, p, s}, ap);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->first, 0u);
  EXPECT_EQ(o->second, 2u);
  EXPECT_DOUBLE_EQ(o->first_end, 23.0);
  // Climbs hold the altitude axis for good; only their transitions may not overlap.
  Climb c1, c2;
  c1.start_s = 10.0;
  c1.gamma_rad = 0.05;
  c1.target_altitude_m = 700.0;
  c2 = c1;
  c2.start_s = 13.0;  // the first one's transition (3 s) is over
  EXPECT_FALSE(find_manoeuvre_overlap({c1, c2}, ap));
  c2.start_s = 12.0;
  EXPECT_TRUE(find_manoeuvre_overlap({c1, c2}, ap));
}

// Pull-up to 10 deg of alpha held 3 s (entry 2 s): alpha within 0.5 deg of the target from the
// end of the entry on, then the altitude and speed holds take the aircraft back.
TEST(AutopilotManoeuvres, PitchUpReachesItsAlphaAndRecovers) {
  PitchUp p;
  p.start_s = 5.0;
  p.target_alpha_rad = 10.0 * kDegToRad;
  p.hold_s = 3.0;
  const Trajectory tr = fly({p}, 120.0);
  const Extremes held = over(tr, 7.5, 10.0, [](const TruthSample& s) { return deg(s.alpha); });
  EXPECT_GT(held.lo, 9.5);  // measured 10.01 .. 10.16
  EXPECT_LT(held.hi, 10.5);
  const Extremes all = over(tr, 0.0, 120.0, [](const TruthSample& s) { return deg(s.alpha); });
  EXPECT_LT(all.hi, 10.5);  // no overshoot beyond the tolerance, ever
  // The recovery's vertical acceleration stays within the autopilot's 0.25 g.
  const Extremes nz = over(tr, 10.0, 120.0, [](const TruthSample& s) { return -s.f_cg_body.z() / 9.81; });
  EXPECT_GT(nz.lo, 0.70);
  const TruthSample& last = tr.samples.back();
  EXPECT_NEAR(last.altitude_m, 600.0, 0.2);  // after a 150 m zoom
  EXPECT_NEAR(last.tas_mps, 80.0, 0.05);     // after losing 10 m/s
}

TEST(AutopilotManoeuvres, PitchUpToALoadFactor) {
  PitchUp p;
  p.start_s = 5.0;
  p.target_load_factor = 1.5;
  p.hold_s = 3.0;
  const Trajectory tr = fly({p}, 20.0);
  const Extremes n = over(tr, 7.5, 10.0, [](const TruthSample& s) { return -s.f_cg_body.z() / 9.81; });
  EXPECT_GT(n.lo, 1.44);  // measured 1.45 .. 1.50
  EXPECT_LT(n.hi, 1.53);
}

// 5 deg of steady sideslip on the rudder, wings held level on the aileron, for 10 s; the rudder
// doublet of the approach flight on top of it.
TEST(AutopilotManoeuvres, SteadySideslipWithWingsLevel) {
  Sideslip s;
  s.start_s = 5.0;
  s.target_beta_rad = 5.0 * kDegToRad;
  s.hold_s = 10.0;  // entry 4 s: held from 9 to 19 s
  const Trajectory tr = fly({s}, 40.0);
  const Extremes beta = over(tr, 10.0, 19.0, [](const TruthSample& x) { return deg(x.beta); });
  EXPECT_GT(beta.lo, 4.5);  // measured 4.99 .. 5.07
  EXPECT_LT(beta.hi, 5.5);
  const Extremes phi = over(tr, 10.0, 19.0, [](const TruthSample& x) { return deg(x.phi); });
  EXPECT_LT(std::max(-phi.lo, phi.hi), 1.0);
  EXPECT_NEAR(deg(tr.samples.back().beta), 0.0, 0.05);  // coordinated again

  ControlInput doublet;
  doublet.channel = ControlChannel::rudder;
  doublet.shape = InputShape::doublet;
  doublet.start_s = 12.0;
  doublet.width_s = 1.0;
  doublet.amplitude = 3.0 * kDegToRad;
  const Trajectory kicked = fly({s}, 25.0, {doublet});
  const Extremes kick = over(kicked, 12.0, 16.0, [](const TruthSample& x) { return deg(x.beta); });
  EXPECT_GT(kick.hi - kick.lo, 0.3);  // the doublet shows on top of the sideslip...
  const Extremes after = over(kicked, 18.0, 19.0, [](const TruthSample& x) { return deg(x.beta); });
  EXPECT_NEAR(after.lo, 5.0, 0.5);  // ...and the law takes it back
}

// RCAM's limit: the wings are held level against the dihedral effect by the aileron, which
// reaches its 25 deg stop near 12 deg of sideslip (the rudder still has a third of its travel).
TEST(AutopilotManoeuvres, TenDegreesOfSideslipIsWithinRcamsAuthority) {
  Sideslip s;
  s.start_s = 2.0;
  s.target_beta_rad = 10.0 * kDegToRad;
  s.hold_s = 8.0;
  const Trajectory tr = fly({s}, 14.0);
  const Extremes beta = over(tr, 8.0, 14.0, [](const TruthSample& x) { return deg(x.beta); });
  EXPECT_GT(beta.lo, 9.5);
  EXPECT_LT(beta.hi, 10.5);
  const Extremes rudder = over(tr, 8.0, 14.0, [](const TruthSample& x) { return deg(x.surfaces.rudder); });
  EXPECT_LT(rudder.hi, 20.0);  // measured 16.5 of 30
}

// 25 deg of bank held 20 s, then the roll-out: bank within 1 deg from 2 s after the entry, the
// turn coordinated, the altitude held; afterwards the heading reached is held.
TEST(AutopilotManoeuvres, SteadyTurnHoldsItsBankThenRollsOut) {
  Turn t;
  t.start_s = 5.0;
  t.bank_rad = 25.0 * kDegToRad;
  t.hold_s = 20.0;  // entry to 9 s, hold to 29 s, roll-out to 33 s
  const Trajectory tr = fly({t}, 60.0);
  const Extremes phi = over(tr, 11.0, 29.0, [](const TruthSample& s) { return deg(s.phi); });
  EXPECT_GT(phi.lo, 24.0);  // measured 24.70 .. 25.78
  EXPECT_LT(phi.hi, 26.0);
  const Extremes late = over(tr, 15.0, 29.0, [](const TruthSample& s) { return deg(s.phi); });
  EXPECT_GT(late.lo, 24.8);
  EXPECT_LT(late.hi, 25.2);
  const Extremes beta = over(tr, 5.0, 40.0, [](const TruthSample& s) { return deg(s.beta); });
  EXPECT_LT(std::max(-beta.lo, beta.hi), 1.2);
  const Extremes h = over(tr, 0.0, 60.0, [](const TruthSample& s) { return s.altitude_m; });
  EXPECT_GT(h.lo, 597.0);
  EXPECT_LT(h.hi, 603.0);
  // About 75 deg of turn; then a constant heading, wings level.
  const Extremes psi = over(tr, 45.0, 60.0, [](const TruthSample& s) { return deg(s.psi); });
  EXPECT_NEAR(psi.lo, 75.0, 3.0);
  EXPECT_LT(psi.hi - psi.lo, 0.4);  // measured 0.28: the last of the roll-out settling
  EXPECT_NEAR(deg(tr.samples.back().phi), 0.0, 0.2);
}

// A standard-rate turn (3 deg/s): the heading reference turns at the rate and the bank of a
// coordinated turn is fed forward; the heading hold trims what that misses (RCAM's rudder side
// force, 3.5 % of the turn's).
TEST(AutopilotManoeuvres, TurnAtARate) {
  Turn t;
  t.start_s = 2.0;
  t.turn_rate_radps = 3.0 * kDegToRad;
  t.hold_s = 12.0;  // entry to 6 s, hold to 18 s
  const Trajectory tr = fly({t}, 18.0);
  const Extremes rate = over(tr, 13.0, 18.0, [](const TruthSample& s) { return deg(s.psi_dot); });
  EXPECT_GT(rate.lo, 2.9);  // measured 2.94 .. 2.96
  EXPECT_LT(rate.hi, 3.1);
}

TEST(AutopilotManoeuvres, BankToBank) {
  BankToBank b;
  b.start_s = 2.0;
  b.bank_rad = 30.0 * kDegToRad;
  b.period_s = 30.0;
  b.cycles = 1;
  b.transition_s = 5.0;  // reversal 10 s: RCAM's aileron is not saturated
  const Trajectory tr = fly({b}, 45.0);
  const Extremes right = over(tr, 9.0, 12.0, [](const TruthSample& s) { return deg(s.phi); });
  const Extremes left = over(tr, 24.0, 27.0, [](const TruthSample& s) { return deg(s.phi); });
  EXPECT_NEAR(right.lo, 30.0, 1.0);
  EXPECT_NEAR(right.hi, 30.0, 1.0);
  EXPECT_NEAR(left.lo, -30.0, 1.0);
  EXPECT_NEAR(left.hi, -30.0, 1.0);
  EXPECT_NEAR(deg(tr.samples.back().phi), 0.0, 0.5);
  const Extremes aileron = over(tr, 0.0, 45.0, [](const TruthSample& s) { return deg(s.surfaces.aileron); });
  EXPECT_LT(std::max(-aileron.lo, aileron.hi), 25.0);
}

// Climb at 3 deg to 800 m, then a descent at 5 m/s to 650 m: the path angle and vertical speed
// held, each target captured without overshoot, the speed held throughout.
TEST(AutopilotManoeuvres, ClimbAndDescentCaptureTheirAltitudes) {
  Climb up;
  up.start_s = 5.0;
  up.gamma_rad = 3.0 * kDegToRad;
  up.target_altitude_m = 800.0;
  Climb down;
  down.start_s = 90.0;
  down.vertical_speed_mps = -5.0;
  down.target_altitude_m = 650.0;
  const Trajectory tr = fly({up, down}, 170.0);
  const Extremes climb = over(tr, 15.0, 35.0, [](const TruthSample& s) { return -s.v_ned_mps.z(); });
  EXPECT_NEAR(climb.lo, 80.0 * std::sin(3.0 * kDegToRad), 0.1);  // 4.19 m/s
  EXPECT_NEAR(climb.hi, 80.0 * std::sin(3.0 * kDegToRad), 0.1);
  const Extremes top = over(tr, 0.0, 90.0, [](const TruthSample& s) { return s.altitude_m; });
  EXPECT_LT(top.hi, 800.0 + 0.5);
  EXPECT_NEAR(over(tr, 88.0, 90.0, [](const TruthSample& s) { return s.altitude_m; }).lo, 800.0, 1.0);
  const Extremes descent = over(tr, 98.0, 108.0, [](const TruthSample& s) { return -s.v_ned_mps.z(); });
  EXPECT_NEAR(descent.lo, -5.0, 0.15);
  EXPECT_NEAR(descent.hi, -5.0, 0.15);
  const Extremes bottom = over(tr, 90.0, 170.0, [](const TruthSample& s) { return s.altitude_m; });
  EXPECT_GT(bottom.lo, 650.0 - 0.5);
  EXPECT_NEAR(tr.samples.back().altitude_m, 650.0, 0.5);
  const Extremes v = over(tr, 0.0, 170.0, [](const TruthSample& s) { return s.tas_mps; });
  EXPECT_GT(v.lo, 79.7);
  EXPECT_LT(v.hi, 80.3);
}

// The same law with the same default gains on another aircraft and flight condition: the 747
// at 35 000 ft, Mach 0.8 (dynamic pressure 2.9 times RCAM's, elevator effectiveness 0.6 times).
TEST(AutopilotManoeuvres, SameGainsFlyTheB747AtCruise) {
  FlightSpec spec = test::approach_spec();
  spec.aircraft = load_aircraft_file(test::source_path("scenarios/aircraft/b747.yaml"));
  spec.environment.gravity_mps2 = default_gravity(spec.aircraft);
  spec.initial = TrimRequest{};
  spec.initial.altitude_m = 35000.0 * kFtToM;
  spec.initial.mach = 0.8;
  Turn t;
  t.start_s = 5.0;
  t.bank_rad = 25.0 * kDegToRad;
  t.hold_s = 15.0;  // entry to 9 s, hold to 24 s
  Sideslip s;
  s.start_s = 35.0;
  s.target_beta_rad = 1.5 * kDegToRad;  // the 747's aileron holds the wings to about 2 deg at M 0.8
  s.hold_s = 8.0;                       // held from 39 to 47 s
  PitchUp p;
  p.start_s = 55.0;
  p.target_load_factor = 1.3;
  p.hold_s = 4.0;  // held from 57 to 61 s
  const Trajectory tr = fly({t, s, p}, 62.0, {}, spec);
  const double h0 = tr.samples.front().altitude_m, v0 = tr.samples.front().tas_mps;
  // The 747's aileron saturates in the 4 s roll-in: the bank is within 1 deg 7 s later.
  const Extremes phi = over(tr, 16.0, 24.0, [](const TruthSample& x) { return deg(x.phi); });
  EXPECT_NEAR(phi.lo, 25.0, 1.0);
  EXPECT_NEAR(phi.hi, 25.0, 1.0);
  const Extremes beta = over(tr, 41.0, 47.0, [](const TruthSample& x) { return deg(x.beta); });
  EXPECT_NEAR(beta.lo, 1.5, 0.1);
  EXPECT_NEAR(beta.hi, 1.5, 0.1);
  const Extremes n = over(tr, 58.0, 61.0, [](const TruthSample& x) { return -x.f_cg_body.z() / x.gravity_mps2; });
  EXPECT_NEAR(n.lo, 1.3, 0.03);
  EXPECT_NEAR(n.hi, 1.3, 0.03);
  const Extremes h = over(tr, 0.0, 55.0, [&](const TruthSample& x) { return x.altitude_m - h0; });
  EXPECT_LT(std::max(-h.lo, h.hi), 8.0);
  const Extremes v = over(tr, 0.0, 55.0, [&](const TruthSample& x) { return x.tas_mps - v0; });
  EXPECT_LT(std::max(-v.lo, v.hi), 1.0);
}

}  // namespace autopilot_manoeuvre_test
}  // namespace fdi
