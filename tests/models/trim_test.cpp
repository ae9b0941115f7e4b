// Trim: residuals, steady turns, flight that stays trimmed, and clear errors for requests that
// have no steady flight.
#include <gtest/gtest.h>

#include "fdi/models/constants.hpp"
#include "fdi/models/rigid_body.hpp"
#include "fdi/models/simulation.hpp"
#include "fdi/models/trim.hpp"
#include "flight_fixture.hpp"

namespace fdi {
namespace trim_test {

TrimRequest level(double tas, double gamma_deg = 0.0) {
  TrimRequest rq;
  rq.altitude_m = 600.0;
  rq.tas_mps = tas;
  rq.gamma_rad = gamma_deg * kDegToRad;
  return rq;
}

std::string trim_error(const TrimRequest& rq) {
  const Aircraft ac(test::rcam_params());
  try {
    trim(ac, test::rcam_environment(), rq);
  } catch (const TrimError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Trim, ClimbsAndDescentsHaveTinyResiduals) {
  const Aircraft ac(test::rcam_params());
  for (double gamma : {-3.0, 0.0, 3.0, 6.0}) {
    const TrimResult r = trim(ac, test::rcam_environment(), level(80.0, gamma));
    EXPECT_LE(r.residual, 1e-8) << gamma;
    EXPECT_NEAR(-r.truth.v_ned_mps.z() / r.tas_mps, std::sin(gamma * kDegToRad), 1e-10);
    EXPECT_NEAR(r.theta - r.alpha, gamma * kDegToRad, 1e-10);
  }
}

TEST(Trim, CoordinatedTurnIsSteadyAndBallCentred) {
  const Aircraft ac(test::rcam_params());
  TrimRequest rq = level(80.0);
  rq.turn_rate_radps = 3.0 * kDegToRad;  // a standard-rate turn
  const TrimResult r = trim(ac, test::rcam_environment(), rq);
  EXPECT_LE(r.residual, 1e-8);
  EXPECT_NEAR(r.truth.f_cg_body.y(), 0.0, 1e-9);
  EXPECT_NEAR(r.truth.psi_dot, 3.0 * kDegToRad, 1e-10);
  // Bank of a level coordinated turn: tan(phi) ~ V psi_dot / g (exact for beta = 0, alpha = 0).
  EXPECT_NEAR(std::tan(r.phi), 80.0 * 3.0 * kDegToRad / 9.81, 0.01);
}

// Trimmed flight, left alone, stays trimmed: a check of trim and integrator together.
TEST(Trim, TrimmedFlightStaysTrimmed) {
  const Aircraft ac(test::rcam_params());
  for (double turn_dps : {0.0, 3.0}) {
    TrimRequest rq = level(80.0);
    rq.turn_rate_radps = turn_dps * kDegToRad;
    const TrimResult r = trim(ac, test::rcam_environment(), rq);
    SimulationSetup s;
    s.aircraft = &ac;
    s.environment = test::rcam_environment();
    s.initial_state = r.state;
    s.commands = std::make_shared<OpenLoopCommands>(ControlSchedule(r.commands, {}, ac.engine_count()));
    s.duration_s = 30.0;
    const Trajectory tr = simulate(s);
    ASSERT_FALSE(tr.error);
    const TruthSample& last = tr.samples.back();
    EXPECT_NEAR(last.altitude_m, 600.0, 1e-3) << turn_dps;
    EXPECT_NEAR(last.tas_mps, 80.0, 1e-5);
    EXPECT_NEAR(last.alpha, r.alpha, 1e-7);
    EXPECT_NEAR(last.phi, r.phi, 1e-7);
    EXPECT_NEAR(last.psi_dot, turn_dps * kDegToRad, 1e-8);
  }
}

TEST(Trim, TooSlowIsAClearError) {
  EXPECT_EQ(trim_error(level(50.0)),
            "no steady flight found at 600 m, 50.00 m/s (required CL = 3.133): too slow for this "
            "mass, or outside the model's range");
}

TEST(Trim, BeyondTheThrustLimitIsAClearError) {
  EXPECT_EQ(trim_error(level(80.0, 12.0)),
            "beyond the thrust limit: steady flight needs throttle 0.1790 per engine (210.7 kN), "
            "the maximum is 0.1745 (205.5 kN)");
}

TEST(Trim, BelowIdleIsAClearError) {
  const std::string e = trim_error(level(80.0, -12.0));
  EXPECT_EQ(e.rfind("below idle: steady flight needs throttle -", 0), 0u) << e;
}

TEST(Trim, BadRequestsAreRefused) {
  TrimRequest both = level(80.0);
  both.mach = 0.2;
  EXPECT_EQ(trim_error(both), "trim needs exactly one of TAS and Mach");
  TrimRequest high = level(80.0);
  high.altitude_m = 25000.0;
  EXPECT_EQ(trim_error(high), "altitude 25000 m is outside the atmosphere model (-1000 to 20000 m)");
  TrimRequest fast = level(80.0);
  fast.tas_mps.reset();
  fast.mach = 1.2;
  EXPECT_EQ(trim_error(fast), "Mach 1.200 is supersonic; the air-data model is subsonic");
}

}  // namespace trim_test
}  // namespace fdi
