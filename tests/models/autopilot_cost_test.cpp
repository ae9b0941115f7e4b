// What the continuous-time law costs against a discrete 100 Hz law, on a 120 s manoeuvre flight
// (RCAM: pull-up, sideslip with a rudder doublet, turn). Three ways:
//   continuous   the law inside the right-hand side, integrators as ODE states (the default);
//   restarts     the same, with the integrator restarted every 10 ms (the cost of a 100 Hz
//                loop's restarts alone);
//   discrete     a real sample-and-hold law: evaluated on the truth every 10 ms, its integrators
//                advanced by forward Euler, its commands held constant over each 10 ms step.
// The numbers are printed (CPU time, right-hand-side evaluations); the test checks only that the
// three fly the same flight.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "fdi/models/autopilot.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/ode_solver.hpp"
#include "fdi/models/rigid_body.hpp"
#include "fdi/models/simulation.hpp"
#include "flight_fixture.hpp"

namespace fdi {
namespace autopilot_cost_test {

constexpr double kPeriodS = 0.01;

FlightSpec manoeuvre_flight() {
  FlightSpec spec = test::approach_spec();
  spec.autopilot = AutopilotParams{};
  PitchUp p;
  p.start_s = 10.0;
  p.target_alpha_rad = 10.0 * kDegToRad;
  p.hold_s = 3.0;
  Sideslip s;
  s.start_s = 40.0;
  s.target_beta_rad = 5.0 * kDegToRad;
  s.hold_s = 10.0;
  Turn t;
  t.start_s = 70.0;
  t.bank_rad = 25.0 * kDegToRad;
  t.hold_s = 20.0;
  spec.manoeuvres = {p, s, t};
  ControlInput doublet;
  doublet.channel = ControlChannel::rudder;
  doublet.shape = InputShape::doublet;
  doublet.start_s = 47.0;
  doublet.width_s = 1.0;
  doublet.amplitude = 3.0 * kDegToRad;
  spec.inputs = {doublet};
  return spec;
}

// Commands set from outside between the integration steps.
class HeldCommands final : public CommandSource {
 public:
  explicit HeldCommands(const ControlCommands* c) : c_(c) {}
  ControlCommands commands(double, double, const TruthSample&, std::span<const double>,
                           std::span<double>) const override {
    return *c_;
  }
  std::vector<double> breakpoints(double, double) const override { return {}; }

 private:
  const ControlCommands* c_;
};

class CountingSystem final : public OdeSystem {
 public:
  explicit CountingSystem(FlightModel m) : m_(m) {}
  int size() const override { return m_.layout.size(); }
  RhsResult rhs(double t, std::span<const double> y, std::span<double> ydot) override {
    ++evals;
    switch (flight_derivative(m_, t, t, y, ydot, nullptr)) {
      case RhsStatus::ok: return RhsResult::ok;
      case RhsStatus::non_finite_state: return RhsResult::retry;
      default: return RhsResult::fail;
    }
  }
  long evals = 0;

 private:
  FlightModel m_;
};

struct FlightRun {
  std::vector<TruthSample> samples;
  long rhs_evals = 0;
  long law_evals = 0;  // discrete only: the law's own evaluations (one per period)
  double cpu_s = 0.0;
};

double cpu_now() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

FlightRun continuous(const PreparedFlight& f, double restart_interval_s) {
  SimulationSetup s = f.setup;
  s.integrator.restart_interval_s = restart_interval_s;
  FlightRun r;
  const double c0 = cpu_now();
  const Trajectory tr = simulate(s);
  r.cpu_s = cpu_now() - c0;
  EXPECT_FALSE(tr.error) << tr.error->reason;
  r.samples = tr.samples;
  r.rhs_evals = tr.stats.integrator.rhs_evals;
  return r;
}

FlightRun discrete(const PreparedFlight& f) {
  const auto& ap = dynamic_cast<const Autopilot&>(*f.setup.commands);
  ControlCommands held = f.trim.commands;
  const HeldCommands source(&held);
  const FlightModel model = make_flight_model(*f.aircraft, f.setup.environment, source);
  CountingSystem sys(model);
  auto solver = make_ode_solver(sys, f.setup.integrator,
                                typical_state_magnitudes(*f.aircraft, f.setup.environment, source));
  std::vector<double> y = full_state(f.trim.state, model.layout, {});
  std::vector<double> x = ap.initial_state(), xdot(x.size()), scratch(y.size());
  const long n = static_cast<long>(std::lround(f.setup.duration_s / kPeriodS));
  FlightRun r;
  r.samples.reserve(static_cast<size_t>(n) + 1);
  const double c0 = cpu_now();
  TruthSample s;
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * kPeriodS;
    // Sample: the truth at t (the held commands only enter the derivatives, not the truth).
    EXPECT_EQ(flight_derivative(model, t, t, y, scratch, &s), RhsStatus::ok);
    held = ap.commands(t, t + 0.5 * kPeriodS, s, x, xdot);
    s.throttle = held.throttle;
    r.samples.push_back(s);
    ++r.law_evals;
    if (k == n) break;
    for (size_t i = 0; i < x.size(); ++i) x[i] += kPeriodS * xdot[i];
    // Hold over the period; a new period is a new initial-value problem.
    solver->reinit(t, y);
    double reached = t;
    std::string msg;
    const double t1 = static_cast<double>(k + 1) * kPeriodS;
    EXPECT_TRUE(solver->advance(t1, t1, y, reached, msg)) << msg;
  }
  r.cpu_s = cpu_now() - c0;
  r.rhs_evals = sys.evals;
  return r;
}

double peak(const FlightRun& r, double (*get)(const TruthSample&)) {
  double m = -1e300;
  for (const TruthSample& s : r.samples) m = std::max(m, get(s));
  return m;
}

TEST(AutopilotCost, ContinuousAgainstADiscrete100HzLaw) {
  const PreparedFlight f = prepare_flight(manoeuvre_flight());
  // Best of three for the CPU times (the first run also warms the caches).
  FlightRun c, rs, d;
  for (int i = 0; i < 3; ++i) {
    FlightRun a = continuous(f, 0.0), b = continuous(f, kPeriodS), e = discrete(f);
    if (i == 0 || a.cpu_s < c.cpu_s) c = std::move(a);
    if (i == 0 || b.cpu_s < rs.cpu_s) rs = std::move(b);
    if (i == 0 || e.cpu_s < d.cpu_s) d = std::move(e);
  }
  ASSERT_EQ(c.samples.size(), 12001u);
  ASSERT_EQ(rs.samples.size(), 12001u);
  ASSERT_EQ(d.samples.size(), 12001u);
  std::printf("120 s manoeuvre flight, CVODE Adams rtol 1e-8:\n");
  std::printf("  continuous law        %7.3f s CPU  %7ld RHS evaluations\n", c.cpu_s, c.rhs_evals);
  std::printf("  restarts every 10 ms  %7.3f s CPU  %7ld RHS evaluations\n", rs.cpu_s, rs.rhs_evals);
  std::printf("  discrete 100 Hz       %7.3f s CPU  %7ld RHS evaluations + %ld law samples\n", d.cpu_s,
              d.rhs_evals, d.law_evals);

  auto alpha = [](const TruthSample& s) { return s.alpha * kRadToDeg; };
  auto beta = [](const TruthSample& s) { return s.beta * kRadToDeg; };
  auto bank = [](const TruthSample& s) { return s.phi * kRadToDeg; };
  std::printf("  peak alpha %.3f / %.3f / %.3f deg, peak beta %.3f / %.3f / %.3f deg, peak bank "
              "%.3f / %.3f / %.3f deg\n",
              peak(c, alpha), peak(rs, alpha), peak(d, alpha), peak(c, beta), peak(rs, beta),
              peak(d, beta), peak(c, bank), peak(rs, bank), peak(d, bank));
  // Restarting changes only the integration error; sampling at 100 Hz a law of 2 rad/s
  // bandwidth changes little more.
  EXPECT_NEAR(peak(rs, alpha), peak(c, alpha), 1e-4);
  EXPECT_NEAR(peak(d, alpha), peak(c, alpha), 0.05);
  EXPECT_NEAR(peak(d, beta), peak(c, beta), 0.05);
  EXPECT_NEAR(peak(d, bank), peak(c, bank), 0.05);
  EXPECT_NEAR(d.samples.back().altitude_m, c.samples.back().altitude_m, 0.5);
  EXPECT_NEAR(d.samples.back().psi, c.samples.back().psi, 0.2 * kDegToRad);
  // The continuous law needs far fewer evaluations than restarting every 10 ms.
  EXPECT_LT(3 * c.rhs_evals, rs.rhs_evals);
}

}  // namespace autopilot_cost_test
}  // namespace fdi
