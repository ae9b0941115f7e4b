// The airliner's climb (scenarios/flights/takeoff-climb.yaml) in still air but its wind: engaged
// at the lift-off trim it is an equilibrium; the pitch then flies the speed schedule at climb
// thrust, the capture levels off at the target without overshoot and the autothrottle takes the
// Mach; and the autopilot refuses a climb it cannot fly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "fdi/models/air_data.hpp"
#include "fdi/models/atmosphere.hpp"
#include "fdi/models/autopilot.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/rigid_body.hpp"
#include "fdi/models/simulation.hpp"
#include "flight_fixture.hpp"

namespace fdi {
namespace autopilot_climb_test {

constexpr double kt = kKtToMps, ft = kFtToM;

FlightSpec calm_takeoff_climb() {
  FlightSpec spec = load_flight_file(test::source_path("scenarios/flights/takeoff-climb.yaml"));
  spec.turbulence.reset();
  return spec;
}

const Autopilot& autopilot_of(const PreparedFlight& f) { return dynamic_cast<const Autopilot&>(*f.setup.commands); }

TEST(ScheduledClimb, EngagedAtTheLiftOffTrimIsAnEquilibrium) {
  const PreparedFlight f = prepare_flight(calm_takeoff_climb());
  const FlightModel model = make_flight_model(f.setup);
  std::vector<double> ydot(f.setup.initial_state.size());
  TruthSample s;
  ASSERT_EQ(flight_derivative(model, 0.0, 0.0, f.setup.initial_state, ydot, &s), RhsStatus::ok);
  // The air-relative motion at rest (the ground speed changes in the wind's shear), and every
  // actuator, engine and autopilot state.
  EXPECT_LE(std::abs(s.tas_dot), 1e-8);
  EXPECT_LE(std::abs(s.alpha_dot), 1e-10);
  EXPECT_LE(std::abs(s.beta_dot), 1e-10);
  EXPECT_LE(s.omega_dot_body.norm(), 1e-10);
  for (int i = state::kSurf; i < state::kSurf + 3; ++i) EXPECT_LE(std::abs(ydot[static_cast<size_t>(i)]), 1e-10);
  for (int i = 0; i < 4; ++i)
    EXPECT_LE(std::abs(ydot[static_cast<size_t>(state::kThrust + i)]) / f.trim.thrust_N[0], 1e-10) << i;
  for (int i = 0; i < autopilot_state::kCount; ++i)
    EXPECT_LE(std::abs(ydot[static_cast<size_t>(model.layout.commands() + i)]), 1e-10) << "autopilot state " << i;
  std::vector<double> xdot(autopilot_state::kCount);
  const std::span<const double> x(f.setup.initial_state.data() + model.layout.commands(), autopilot_state::kCount);
  const ControlCommands c = autopilot_of(f).commands(0.0, 0.0, s, x, xdot);
  EXPECT_NEAR(c.surfaces.elevator, f.trim.commands.surfaces.elevator, 1e-13);
  EXPECT_NEAR(c.throttle[0], f.trim.commands.throttle[0], 1e-13);
  // The trim is the file's lift-off: 160 kt CAS, 9 deg of climb, take-off thrust 0.75.
  EXPECT_NEAR(s.cas_mps / kt, 160.0, 0.2);
  EXPECT_NEAR(f.trim.commands.throttle[0], 0.75, 0.01);
}

struct Window {
  double lo = 1e300, hi = -1e300;
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

TEST(ScheduledClimb, FliesTheScheduleThenLevelsOffWithTheAutothrottleOnTheMach) {
  FlightSpec spec = calm_takeoff_climb();
  spec.rate_hz = 2.0;
  const PreparedFlight f = prepare_flight(spec);
  const Trajectory tr = simulate(f.setup);
  ASSERT_FALSE(tr.error) << tr.error->reason;
  Window v2, cas250, cas300, mach_top, h_top, throttle_climb, throttle_cruise, climb_rate_250, climb_rate_accel;
  const double target = 32000 * ft;
  for (const TruthSample& s : tr.samples) {
    const double h = s.altitude_m / ft, cas = s.cas_mps / kt, hdot = -s.v_ned_mps.z();
    if (s.t > 5 && h < 1500) v2.add(cas);
    if (h > 3600 && h < 10000) cas250.add(cas);
    if (h > 12100 && h < 28000) cas300.add(cas);
    if (h > 29800 && s.altitude_m < target - 160) mach_top.add(s.mach);  // to the capture
    if (s.t > 1200) {
      h_top.add(s.altitude_m - target);
      mach_top.add(s.mach);
      throttle_cruise.add(s.throttle[0]);
    }
    if (s.t > 55 && s.altitude_m < target - 160) throttle_climb.add(s.throttle[0]);
    if (h > 6000 && h < 9000) climb_rate_250.add(hdot);
    if (h > 10800 && h < 11200) climb_rate_accel.add(hdot);  // mid-acceleration to 300 kt
  }
  double h_max = -1e300;
  for (const TruthSample& s : tr.samples) h_max = std::max(h_max, s.altitude_m - target);
  // Measured: 159.63-159.99, 248.64-252.91, 299.33-300.25 kt (the wind's shear changes at the
  // rows of its table, which the integral takes up; the 250 kt window begins 400 ft above the
  // flaps' retraction at 230 kt, whose lift and drag change the speed-on-pitch loop takes up over
  // about two minutes), Mach 0.7999-0.8002.
  EXPECT_GT(v2.lo, 159.0);
  EXPECT_LT(v2.hi, 160.5);
  EXPECT_GT(cas250.lo, 248.0);
  EXPECT_LT(cas250.hi, 253.5);
  EXPECT_GT(cas300.lo, 299.0);
  EXPECT_LT(cas300.hi, 301.0);
  EXPECT_GT(mach_top.lo, 0.798);
  EXPECT_LT(mach_top.hi, 0.801);
  // The climb thrust is set until the capture; level, the autothrottle has it (well below).
  EXPECT_NEAR(throttle_climb.lo, 0.66, 1e-9);
  EXPECT_NEAR(throttle_climb.hi, 0.66, 1e-9);
  EXPECT_LT(throttle_cruise.hi, 0.55);
  EXPECT_LT(throttle_cruise.hi - throttle_cruise.lo, 0.01);
  // Captured without overshoot (measured 3 cm below the target at most), and held (14 cm below).
  EXPECT_LT(h_max, 1.0);
  EXPECT_NEAR(h_top.lo, 0.0, 1.0);
  EXPECT_NEAR(h_top.hi, 0.0, 1.0);
  // The acceleration takes its share of the energy from the climb (measured: 5.3 m/s at most,
  // against 9.8 m/s at least at 250 kt).
  EXPECT_LT(climb_rate_accel.hi, 0.75 * climb_rate_250.lo);
}

// A schedule on a climb at a path angle moves the autothrottle's reference: RCAM at 600 m and
// 80 m/s TAS (151.1 kt CAS) climbs at 3 deg to 800 m and accelerates to 160 kt CAS on the way.
TEST(ScheduledClimb, OnAPathAngleTheAutothrottleFliesTheSchedule) {
  FlightSpec spec = test::approach_spec();
  spec.inputs.clear();
  spec.autopilot = AutopilotParams{};
  Climb c;
  c.start_s = 5.0;
  c.gamma_rad = 3.0 * kDegToRad;
  c.target_altitude_m = 800.0;
  c.speeds = SpeedSchedule{};
  c.speeds->cas = {{160 * kt}};
  spec.manoeuvres = {c};
  spec.duration_s = 150.0;
  spec.rate_hz = 10.0;
  const PreparedFlight f = prepare_flight(spec);
  const Trajectory tr = simulate(f.setup);
  ASSERT_FALSE(tr.error) << tr.error->reason;
  EXPECT_NEAR(tr.samples.front().cas_mps / kt, 151.1, 0.1);
  EXPECT_NEAR(tr.samples.back().cas_mps / kt, 160.0, 0.05);
  EXPECT_NEAR(tr.samples.back().altitude_m, 800.0, 0.5);
}

TEST(ScheduledClimb, TheGainScheduleFollowsTheAircraftFromFlapsToCruise) {
  const PreparedFlight f = prepare_flight(calm_takeoff_climb());
  // Lift-off with flaps 20 (the trim's configuration), retracted at 230 kt: a schedule in each.
  const EffectivenessSchedule& flaps = autopilot_of(f).effectiveness_schedule();
  const EffectivenessSchedule& clean = autopilot_of(f).effectiveness_schedule(0);
  EXPECT_EQ(&flaps, &autopilot_of(f).effectiveness_schedule(1));
  EXPECT_NEAR(flaps.mach(0), f.trim.truth.mach, 1e-12);
  // Flaps 20 trims from the lift-off to beyond the retraction speed (M 0.37 at 230 kt, 3 000 ft);
  // clean from below it to the cruise.
  EXPECT_GT(flaps.mach(flaps.size() - 1), 0.40);
  ASSERT_GE(clean.size(), 10u);
  EXPECT_LT(clean.mach(0), 0.37);
  EXPECT_NEAR(clean.mach(clean.size() - 1), 0.80, 0.01);
  // CR-2144's aileron roll power Cl_da: 0.0461 with flaps 20 (FC 2), 0.01368 clean at M 0.8
  // (FC 9), 0.30 of it; the law's roll per aileron, per dynamic pressure, follows (through the
  // inertias, the same at both).
  const double ratio = clean.at(0.80).lateral(0, 0) / flaps.at(flaps.mach(0)).lateral(0, 0);
  EXPECT_NEAR(ratio, 0.01368 / 0.0461, 0.03);
}

TEST(ScheduledClimb, RefusesWhatItCannotFly) {
  const FlightSpec spec = calm_takeoff_climb();
  const Aircraft ac(spec.aircraft);
  const TrimResult tr = trim(ac, spec.environment, spec.initial);
  auto refusal = [&](Climb c) {
    try {
      const Autopilot a(ac, spec.environment, tr, *spec.autopilot, {c});
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  Climb c = std::get<Climb>(spec.manoeuvres[0]);
  EXPECT_EQ(refusal(c), "accepted");
  c.throttle = 1.2;
  EXPECT_EQ(refusal(c), "autopilot: the climb at 0 s asks for throttle 1.2, outside the engines' range [0.03, 1]");
  c.throttle = 0.7;
  c.target_altitude_m = 5.0;
  EXPECT_EQ(refusal(c), "autopilot: the climb at 0 s climbs to 5 m from the held 10.668 m");
  c = std::get<Climb>(spec.manoeuvres[0]);
  c.throttle.reset();
  c.gamma_rad = 0.05;  // flown by the altitude hold, which this flight has not
  EXPECT_EQ(refusal(c), "autopilot: a climb needs the altitude hold (it captures the target altitude)");
}

// Along a speed schedule the gain schedule trims level flight every few hundredths of Mach. Where
// the aircraft cannot fly level at the schedule's speed (here 100 kt above 5 000 ft, far below the
// 747's 160 kt lift-off) the point is skipped (the schedule interpolates or holds the points that
// trimmed) and listed for the caller; a schedule without a single level point is refused, with its
// altitudes and Mach numbers, instead of flying the whole climb on the trim's numbers.
TEST(ScheduledClimb, PointsWithoutLevelFlightAreListedAndAScheduleWithoutAnyIsRefused) {
  const FlightSpec spec = calm_takeoff_climb();
  const Aircraft ac(spec.aircraft);
  const TrimResult tr = trim(ac, spec.environment, spec.initial);
  Climb c = std::get<Climb>(spec.manoeuvres[0]);
  {
    // The shipped flight retracts the flaps at 230 kt: the schedule skips clean points only below
    // that speed (the clean 747 cannot fly the lift-off's 160 kt) and flaps-20 points only above
    // it (flaps 20 lack the thrust for the cruise), never where the flight flies the configuration.
    const Autopilot shipped(ac, spec.environment, tr, *spec.autopilot, {c}, {}, spec.configuration);
    ASSERT_FALSE(shipped.skipped_schedule_points().empty());
    for (const auto& p : shipped.skipped_schedule_points()) {
      AirState air;
      ASSERT_TRUE(atmosphere(p.altitude_m, spec.environment.atmosphere_at(p.altitude_m), air));
      const double cas_kt = cas_from_mach(p.mach, air.p_Pa) / kt;
      if (p.configuration == 0) EXPECT_LT(cas_kt, 230.0) << p.reason;
      else EXPECT_GT(cas_kt, 230.0) << p.reason;
    }
  }
  c.speeds->cas = {{160.0 * kt, 5000.0 * ft}, {100.0 * kt}};
  c.speeds->mach.reset();
  const Autopilot slow_top(ac, spec.environment, tr, *spec.autopilot, {c});
  const auto& skipped = slow_top.skipped_schedule_points();
  ASSERT_FALSE(skipped.empty());
  for (const auto& p : skipped) {
    EXPECT_GT(p.altitude_m, 5000.0 * ft) << p.reason;  // the CAS blends down above its ceiling
    EXPECT_FALSE(p.reason.empty());
  }
  c.speeds->cas = {{100.0 * kt}};
  try {
    const Autopilot a(ac, spec.environment, tr, *spec.autopilot, {c});
    FAIL() << "a schedule without level flight was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("autopilot: no level trim along the speed schedule from 11 to 9754 m (Mach ", 0), 0u)
        << what;
  }
}

}  // namespace autopilot_climb_test
}  // namespace fdi
