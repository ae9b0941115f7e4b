// The autopilot as a command source: engaged at the trim it is an equilibrium, its closed loop is
// stable and damped, it holds altitude, speed and heading through the approach flight's
// disturbances, the open-loop inputs add to its commands, and it refuses what it cannot fly.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fdi/models/autopilot.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/rigid_body.hpp"
#include "fdi/models/simulation.hpp"
#include "flight_fixture.hpp"

namespace fdi {
namespace autopilot_test {

// The approach flight (RCAM, 80 m/s, 600 m) with the autopilot engaged, its doublets kept or not.
PreparedFlight approach_with_autopilot(bool keep_doublets, AutopilotParams ap = {},
                                       std::vector<Manoeuvre> ms = {}) {
  FlightSpec spec = test::approach_spec();
  if (!keep_doublets) spec.inputs.clear();
  spec.autopilot = ap;
  spec.manoeuvres = std::move(ms);
  return prepare_flight(spec);
}

const Autopilot& autopilot_of(const PreparedFlight& f) {
  return dynamic_cast<const Autopilot&>(*f.setup.commands);
}

TEST(Autopilot, EngagedAtTheTrimIsAnEquilibrium) {
  const PreparedFlight f = approach_with_autopilot(true);
  const FlightModel model = make_flight_model(f.setup);
  ASSERT_EQ(static_cast<int>(f.setup.initial_state.size()), model.layout.size());
  ASSERT_EQ(model.layout.command_states, autopilot_state::kCount);
  std::vector<double> ydot(f.setup.initial_state.size());
  TruthSample s;
  ASSERT_EQ(flight_derivative(model, 0.0, 0.0, f.setup.initial_state, ydot, &s), RhsStatus::ok);
  // Every state but the position (which moves at 80 m/s north) is at rest: velocities, attitude,
  // rates, actuators, thrusts, and the autopilot's integrators and heading reference.
  for (size_t i = state::kVel; i < ydot.size(); ++i) {
    const double scale = (i >= state::kThrust && i < state::kThrust + 2u) ? 1.0 / f.trim.thrust_N[0] : 1.0;
    EXPECT_LE(std::abs(ydot[i]) * scale, 1e-8) << "state " << i;
  }
  EXPECT_LE(std::abs(ydot[state::kPos + 2]), 1e-8);  // no climb
  // The commands are the trim's.
  std::vector<double> xdot(autopilot_state::kCount);
  const std::span<const double> x(f.setup.initial_state.data() + model.layout.commands(), autopilot_state::kCount);
  const ControlCommands c = autopilot_of(f).commands(0.0, 0.0, s, x, xdot);
  EXPECT_NEAR(c.surfaces.elevator, f.trim.commands.surfaces.elevator, 1e-14);
  EXPECT_NEAR(c.surfaces.aileron, f.trim.commands.surfaces.aileron, 1e-14);
  EXPECT_NEAR(c.surfaces.rudder, f.trim.commands.surfaces.rudder, 1e-14);
  EXPECT_NEAR(c.throttle[0], f.trim.commands.throttle[0], 1e-14);
  EXPECT_NEAR(c.throttle[1], f.trim.commands.throttle[1], 1e-14);
}

// Eigenvalues of the closed loop at the trim (numerical Jacobian of the full right-hand side,
// north and east positions left out: nothing depends on them).
TEST(Autopilot, ClosedLoopIsStableAndWellDampedAtTheTrim) {
  const PreparedFlight f = approach_with_autopilot(false);
  const FlightModel model = make_flight_model(f.setup);
  const std::vector<double>& y0 = f.setup.initial_state;
  const int n = static_cast<int>(y0.size()), k = n - 2;
  Eigen::MatrixXd jac(k, k);
  std::vector<double> dp(y0.size()), dm(y0.size());
  for (int j = 0; j < k; ++j) {
    const size_t col = static_cast<size_t>(j + 2);
    const double h = 1e-6 * std::max(1.0, std::abs(y0[col]));
    std::vector<double> yp = y0, ym = y0;
    yp[col] += h;
    ym[col] -= h;
    ASSERT_EQ(flight_derivative(model, 0.0, 0.0, yp, dp, nullptr), RhsStatus::ok);
    ASSERT_EQ(flight_derivative(model, 0.0, 0.0, ym, dm, nullptr), RhsStatus::ok);
    for (int i = 0; i < k; ++i)
      jac(i, j) = (dp[static_cast<size_t>(i + 2)] - dm[static_cast<size_t>(i + 2)]) / (2.0 * h);
  }
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(jac).eigenvalues();
  int neutral = 0;
  for (const std::complex<double>& l : ev) {
    // The heading reference is the one neutral mode: any constant heading is an equilibrium.
    if (std::abs(l) < 1e-6) {
      ++neutral;
      continue;
    }
    EXPECT_LT(l.real(), -0.04) << l;
    // Damping ratio: the least damped pair is the heading loop's with the roll (0.51).
    if (std::abs(l.imag()) > 1e-6) {
      EXPECT_GE(-l.real() / std::abs(l), 0.5) << l;
    }
  }
  EXPECT_EQ(neutral, 1);
}

TEST(Autopilot, EffectivenessHasTheConventionalSigns) {
  const PreparedFlight f = approach_with_autopilot(false);
  const ControlEffectiveness& e = autopilot_of(f).effectiveness();
  EXPECT_LT(e.pitch_per_elevator, 0.0);    // trailing edge down, nose down
  EXPECT_LT(e.lateral(0, 0), 0.0);         // RCAM: positive aileron rolls left
  EXPECT_LT(e.lateral(1, 1), 0.0);         // positive rudder yaws left
  EXPECT_GT(e.speed_per_throttle, 0.0);
  EXPECT_GT(e.load_factor_per_alpha, 0.0);
  EXPECT_LT(e.pitch_per_alpha, 0.0);       // statically stable
  EXPECT_LT(e.pitch_per_pitch_rate, 0.0);  // pitch damping
  EXPECT_LT(e.lateral_per_beta.x(), 0.0);  // dihedral effect
  EXPECT_GT(e.lateral_per_beta.y(), 0.0);  // weathercock stability
  EXPECT_NEAR(e.dynamic_pressure_Pa, f.trim.truth.dynamic_pressure_Pa, 1e-9);
}

// The approach flight's doublets (elevator 2 deg, aileron 5 deg, rudder 5 deg, each 2 x 1.5 s)
// on top of the holds, 120 s.
TEST(Autopilot, HoldsAltitudeSpeedAndHeadingThroughTheDoublets) {
  const PreparedFlight f = approach_with_autopilot(true);
  const Trajectory tr = simulate(f.setup);
  ASSERT_FALSE(tr.error) << tr.error->reason;
  ASSERT_EQ(tr.samples.size(), 12001u);
  double dh = 0.0, dv = 0.0, dpsi = 0.0, dphi = 0.0;
  for (const TruthSample& s : tr.samples) {
    dh = std::max(dh, std::abs(s.altitude_m - 600.0));
    dv = std::max(dv, std::abs(s.tas_mps - 80.0));
    dpsi = std::max(dpsi, std::abs(std::remainder(s.psi, 2.0 * kPi)));
    dphi = std::max(dphi, std::abs(s.phi));
  }
  EXPECT_LT(dh, 2.5);                // m (measured 1.75)
  EXPECT_LT(dv, 0.4);                // m/s (0.25)
  EXPECT_LT(dpsi, 1.0 * kDegToRad);  // (0.83 deg)
  EXPECT_LT(dphi, 2.5 * kDegToRad);  // (1.9 deg)
  // 50 s after the last doublet everything has settled back.
  const TruthSample& last = tr.samples.back();
  EXPECT_NEAR(last.altitude_m, 600.0, 0.2);
  EXPECT_NEAR(last.tas_mps, 80.0, 0.05);
  EXPECT_NEAR(last.psi, 0.0, 0.05 * kDegToRad);
  EXPECT_NEAR(last.beta, 0.0, 0.01 * kDegToRad);
}

// Without an autopilot nothing changes: the open-loop schedule on the trim, no extra state.
TEST(Autopilot, WithoutOneTheFlightStaysOpenLoop) {
  const FlightSpec spec = test::approach_spec();
  ASSERT_FALSE(spec.autopilot.has_value());
  const PreparedFlight f = prepare_flight(spec);
  EXPECT_NE(dynamic_cast<const OpenLoopCommands*>(f.setup.commands.get()), nullptr);
  EXPECT_EQ(f.setup.initial_state, f.trim.state);
}

// The open-loop inputs add to the law's commands, exactly.
TEST(Autopilot, OpenLoopInputsAddToItsCommands) {
  FlightSpec spec = test::approach_spec();  // doublets at 10, 40 and 70 s
  spec.autopilot = AutopilotParams{};
  const PreparedFlight with = prepare_flight(spec);
  spec.inputs.clear();
  const PreparedFlight without = prepare_flight(spec);
  const FlightModel model = make_flight_model(with.setup);
  std::vector<double> ydot(with.setup.initial_state.size());
  TruthSample s;
  ASSERT_EQ(flight_derivative(model, 0.0, 0.0, with.setup.initial_state, ydot, &s), RhsStatus::ok);
  const std::span<const double> x(with.setup.initial_state.data() + model.layout.commands(),
                                  autopilot_state::kCount);
  std::vector<double> xdot(autopilot_state::kCount);
  for (double t : {10.5, 41.0, 72.5}) {
    const ControlCommands a = autopilot_of(with).commands(t, t, s, x, xdot);
    const ControlCommands b = autopilot_of(without).commands(t, t, s, x, xdot);
    const double amp = t < 20 ? 2.0 : 5.0;
    const double sign = (t == 72.5) ? -1.0 : 1.0;  // second half of the rudder doublet
    const double d[] = {a.surfaces.elevator - b.surfaces.elevator, a.surfaces.aileron - b.surfaces.aileron,
                        a.surfaces.rudder - b.surfaces.rudder};
    const int axis = t < 20 ? 0 : (t < 50 ? 1 : 2);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(d[i], i == axis ? sign * amp * kDegToRad : 0.0, 1e-15) << t;
  }
}

std::string refusal(AutopilotParams ap, std::vector<Manoeuvre> ms, TrimRequest rq = {}) {
  const Aircraft ac(test::rcam_params());
  if (!rq.tas_mps) {
    rq.altitude_m = 600.0;
    rq.tas_mps = 80.0;
  }
  const TrimResult tr = trim(ac, test::rcam_environment(), rq);
  try {
    const Autopilot a(ac, test::rcam_environment(), tr, ap, ms);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Autopilot, RefusesWhatItCannotFly) {
  TrimRequest climbing;
  climbing.altitude_m = 600.0;
  climbing.tas_mps = 80.0;
  climbing.gamma_rad = 3.0 * kDegToRad;
  EXPECT_EQ(refusal({}, {}, climbing),
            "autopilot: the altitude hold needs a level trim (the trim's path angle is not 0)");
  AutopilotParams no_altitude;
  no_altitude.altitude_hold = false;
  EXPECT_EQ(refusal(no_altitude, {}, climbing), "accepted");  // holds the trim's attitude instead

  PitchUp beyond_stall;
  beyond_stall.start_s = 5.0;
  beyond_stall.target_alpha_rad = 18.0 * kDegToRad;
  EXPECT_EQ(refusal({}, {beyond_stall}),
            "autopilot: the pitch-up at 5 s asks for alpha 18.00 deg, at or beyond the model's stall "
            "18.00 deg");

  Sideslip too_much;
  too_much.start_s = 5.0;
  too_much.target_beta_rad = 15.0 * kDegToRad;
  too_much.hold_s = 5.0;
  const std::string msg = refusal({}, {too_much});
  EXPECT_EQ(msg.rfind("autopilot: the sideslip at 5 s (15 deg) needs aileron -", 0), 0u) << msg;

  Turn turn;
  turn.start_s = 5.0;
  turn.bank_rad = 20.0 * kDegToRad;
  turn.hold_s = 10.0;
  Sideslip during;
  during.start_s = 10.0;
  during.target_beta_rad = 2.0 * kDegToRad;
  EXPECT_EQ(refusal({}, {turn, during}),
            "autopilot: manoeuvre 1 (sideslip) starts before manoeuvre 0 (turn) ends at 23 s");

  Climb climb;
  climb.start_s = 5.0;
  climb.gamma_rad = 3.0 * kDegToRad;
  climb.target_altitude_m = 500.0;
  EXPECT_EQ(refusal({}, {climb}), "autopilot: the climb at 5 s climbs to 500 m from the held 600 m");
  climb.target_altitude_m = 700.0;
  EXPECT_EQ(refusal(no_altitude, {climb}),
            "autopilot: a climb needs the altitude hold (it captures the target altitude)");
}

}  // namespace autopilot_test
}  // namespace fdi
