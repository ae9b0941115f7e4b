// The SUNDIALS options against a fixed-step RK4 reference at 1 ms over the 120 s doublet flight,
// and failed integrations returned as typed errors.
#include <gtest/gtest.h>

#include <cmath>

#include "fdi/models/constants.hpp"
#include "fdi/models/simulation.hpp"
#include "flight_fixture.hpp"

namespace fdi {
namespace integrator_test {

Trajectory fly(IntegratorMethod m, double rtol = 1e-8, bool restarts = true) {
  PreparedFlight f = prepare_flight(test::approach_spec());
  f.setup.integrator.method = m;
  f.setup.integrator.rtol = rtol;
  f.setup.integrator.rk4_step_s = 1e-3;
  f.setup.integrator.restart_at_breakpoints = restarts;
  Trajectory t = simulate(f.setup);
  return t;
}

struct Deviation {
  double alpha = 0, tas = 0;
};
Deviation deviation(const Trajectory& a, const Trajectory& b) {
  Deviation d;
  EXPECT_EQ(a.samples.size(), b.samples.size());
  for (size_t k = 0; k < std::min(a.samples.size(), b.samples.size()); ++k) {
    EXPECT_DOUBLE_EQ(a.samples[k].t, b.samples[k].t);
    d.alpha = std::max(d.alpha, std::abs(a.samples[k].alpha - b.samples[k].alpha));
    d.tas = std::max(d.tas, std::abs(a.samples[k].tas_mps - b.samples[k].tas_mps));
  }
  return d;
}

class IntegratorVsRk4 : public ::testing::TestWithParam<IntegratorMethod> {};

TEST_P(IntegratorVsRk4, AgreesOverThe120sDoubletFlight) {
  static const Trajectory reference = fly(IntegratorMethod::rk4);
  ASSERT_FALSE(reference.error);
  const Trajectory t = fly(GetParam());
  ASSERT_FALSE(t.error) << t.error->reason;
  const Deviation d = deviation(t, reference);
  EXPECT_LE(d.alpha, 1e-5);
  EXPECT_LE(d.tas, 1e-3);
  // Not a trivial flight: alpha moves by degrees.
  double lo = 1e9, hi = -1e9;
  for (const auto& s : reference.samples) {
    lo = std::min(lo, s.alpha);
    hi = std::max(hi, s.alpha);
  }
  EXPECT_GT(hi - lo, 1.0 * kDegToRad);
}

INSTANTIATE_TEST_SUITE_P(Sundials, IntegratorVsRk4,
                         ::testing::Values(IntegratorMethod::cvode_adams, IntegratorMethod::cvode_bdf,
                                           IntegratorMethod::arkode_erk),
                         [](const auto& info) { return std::string(to_string(info.param)); });

// The RK4 reference is itself converged: halving its step changes nothing that matters.
TEST(IntegratorReference, Rk4At1msIsConverged) {
  PreparedFlight f = prepare_flight(test::approach_spec());
  f.setup.integrator.method = IntegratorMethod::rk4;
  f.setup.integrator.rk4_step_s = 1e-3;
  const Trajectory a = simulate(f.setup);
  f.setup.integrator.rk4_step_s = 5e-4;
  const Trajectory b = simulate(f.setup);
  const Deviation d = deviation(a, b);
  EXPECT_LE(d.alpha, 1e-8);
  EXPECT_LE(d.tas, 1e-7);
}

// Restarting at the breakpoints is what keeps the variable-step methods exact at input jumps: the
// samples right after the elevator step agree with the reference, and the number of restarts is
// the number of breakpoints (three doublets, three each).
TEST(IntegratorRestarts, HappenAtEveryInputBreakpoint) {
  const Trajectory t = fly(IntegratorMethod::cvode_adams);
  ASSERT_FALSE(t.error);
  EXPECT_EQ(t.stats.integrator.restarts, 9);
  EXPECT_EQ(t.stats.samples, 12001);
}

// Without restarts the solver still stops at each breakpoint (it is the stop time), so it never
// steps over an input; it only carries its history across the jump. Accuracy holds, at a cost in
// steps that the benchmark reports.
TEST(IntegratorRestarts, WithoutRestartsTheInputsAreStillSeen) {
  static const Trajectory reference = fly(IntegratorMethod::rk4);
  const Trajectory t = fly(IntegratorMethod::cvode_adams, 1e-8, false);
  ASSERT_FALSE(t.error);
  EXPECT_EQ(t.stats.integrator.restarts, 0);
  const Deviation d = deviation(t, reference);
  EXPECT_LE(d.alpha, 1e-5);
  EXPECT_LE(d.tas, 1e-3);
}

// The solvers' counters survive restarts: they equal the evaluations actually made.
class Counting final : public OdeSystem {
 public:
  int size() const override { return 2; }
  RhsResult rhs(double, std::span<const double> y, std::span<double> yd) override {
    ++calls;
    yd[0] = y[1];
    yd[1] = -4.0 * y[0];
    return RhsResult::ok;
  }
  long calls = 0;
};

TEST(IntegratorCounters, CountEveryEvaluationAcrossRestarts) {
  for (IntegratorMethod m : {IntegratorMethod::cvode_adams, IntegratorMethod::cvode_bdf,
                             IntegratorMethod::arkode_erk, IntegratorMethod::rk4}) {
    Counting sys;
    IntegratorOptions o;
    o.method = m;
    o.rk4_step_s = 0.01;
    const std::vector<double> typical{1.0, 1.0};
    auto solver = make_ode_solver(sys, o, typical);
    std::vector<double> y{1.0, 0.0};
    std::string msg;
    double reached = 0.0;
    for (int seg = 0; seg < 4; ++seg) {
      solver->reinit(seg * 1.0, y);
      ASSERT_TRUE(solver->advance(seg + 1.0, seg + 1.0, y, reached, msg)) << msg;
    }
    EXPECT_NEAR(y[0], std::cos(2.0 * 4.0), 1e-5) << to_string(m);
    EXPECT_EQ(solver->stats().rhs_evals, sys.calls) << to_string(m);
    EXPECT_EQ(solver->stats().restarts, 3) << to_string(m);
    EXPECT_GT(solver->stats().steps, 4) << to_string(m);
  }
}

TEST(IntegratorErrors, LeavingTheAtmosphereIsATypedErrorWithItsTime) {
  FlightSpec spec = test::approach_spec();
  spec.initial.altitude_m = -900.0;
  spec.initial.gamma_rad = -8.0 * kDegToRad;  // steady descent at 80 m/s: -11.1 m/s
  spec.inputs.clear();
  PreparedFlight f = prepare_flight(spec);
  const Trajectory t = simulate(f.setup);
  ASSERT_TRUE(t.error);
  EXPECT_EQ(t.error->reason, "altitude outside the atmosphere model (-1000 to 20000 m)");
  // About 100 m at 11 m/s; the density grows on the way down, so the descent is not quite steady.
  EXPECT_NEAR(t.error->t, 100.0 / (80.0 * std::sin(8.0 * kDegToRad)), 0.2);
  ASSERT_FALSE(t.samples.empty());
  // Every sample up to the failure was delivered, the last one still inside the model, and the
  // error comes at the next sample time, the first outside.
  const TruthSample& last = t.samples.back();
  EXPECT_NEAR(t.error->t, last.t + 0.01, 1e-9);
  EXPECT_GE(last.altitude_m, -1000.0);
  EXPECT_LT(last.altitude_m - last.v_ned_mps.z() * 0.01, -1000.0 + 0.02);  // one step on: outside
}

TEST(IntegratorErrors, NonFiniteInitialStateIsATypedError) {
  for (IntegratorMethod m : {IntegratorMethod::cvode_adams, IntegratorMethod::arkode_erk,
                             IntegratorMethod::cvode_bdf, IntegratorMethod::rk4}) {
    PreparedFlight f = prepare_flight(test::approach_spec());
    f.setup.integrator.method = m;
    f.setup.initial_state[4] = std::nan("");
    const Trajectory t = simulate(f.setup);
    ASSERT_TRUE(t.error) << to_string(m);
    EXPECT_EQ(t.error->reason, "non-finite state");
    EXPECT_EQ(t.error->t, 0.0);
    EXPECT_TRUE(t.samples.empty());
  }
}

TEST(IntegratorErrors, InvalidOptionsAreRefusedBeforeRunning) {
  PreparedFlight f = prepare_flight(test::approach_spec());
  f.setup.integrator.rtol = 0.5;
  const Trajectory t = simulate(f.setup);
  ASSERT_TRUE(t.error);
  EXPECT_EQ(t.error->reason, "integrator: rtol must lie in (0, 1e-2)");
}

}  // namespace integrator_test
}  // namespace fdi
