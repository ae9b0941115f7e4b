// The motion relative to the mean air, which the autopilot's holds fly: in air without turbulence
// it is the truth's air data exactly; in turbulence it is the ground velocity less the mean wind
// (an independent route from the truth's ground velocity), and its rates are the derivatives of
// its angles and speed along the simulated flight.
#include <gtest/gtest.h>

#include <cmath>

#include "fdi/models/attitude.hpp"
#include "fdi/models/mean_air_motion.hpp"
#include "fdi/models/simulation.hpp"
#include "flight_fixture.hpp"

namespace fdi {
namespace mean_air_motion_test {

Trajectory takeoff_climb(bool turbulence, double duration_s, double rate_hz = 100.0) {
  FlightSpec spec = load_flight_file(test::source_path("scenarios/flights/takeoff-climb.yaml"));
  if (!turbulence) spec.turbulence.reset();
  spec.duration_s = duration_s;
  spec.rate_hz = rate_hz;
  const PreparedFlight f = prepare_flight(spec);
  return simulate(f.setup);
}

TEST(MeanAirMotion, InAirWithoutTurbulenceIsTheTruthsAirData) {
  const FlightSpec spec = load_flight_file(test::source_path("scenarios/flights/takeoff-climb.yaml"));
  const Trajectory tr = takeoff_climb(false, 20.0);
  ASSERT_FALSE(tr.error);
  for (const TruthSample& s : tr.samples) {
    const MeanAirMotion m = mean_air_motion(s, spec.environment.wind.at(s.altitude_m));
    EXPECT_EQ(m.tas_mps, s.tas_mps);
    EXPECT_EQ(m.alpha, s.alpha);
    EXPECT_EQ(m.beta, s.beta);
    EXPECT_EQ(m.tas_dot, s.tas_dot);
    EXPECT_EQ(m.alpha_dot, s.alpha_dot);
    EXPECT_EQ(m.beta_dot, s.beta_dot);
  }
}

TEST(MeanAirMotion, InTurbulenceIsTheGroundVelocityLessTheMeanWind) {
  const FlightSpec spec = load_flight_file(test::source_path("scenarios/flights/takeoff-climb.yaml"));
  // 0.1 ms samples: the central differences resolve the gusts' forces (to 100 rad/s).
  const Trajectory tr = takeoff_climb(true, 3.0, 10000.0);
  ASSERT_FALSE(tr.error);
  std::vector<MeanAirMotion> m;
  double gust_alpha = 0.0, rate_err = 0.0, rate_max = 0.0, tas_err = 0.0, tas_rate_max = 0.0;
  for (const TruthSample& s : tr.samples) {
    m.push_back(mean_air_motion(s, spec.environment.wind.at(s.altitude_m)));
    const Mat3 c_bn = dcm_body_to_ned(quaternion_from_euler({s.phi, s.theta, s.psi})).transpose();
    const Vec3 v = s.v_body_mps - c_bn * spec.environment.wind.at(s.altitude_m).wind_ned_mps;
    EXPECT_NEAR(m.back().tas_mps, v.norm(), 1e-9);
    EXPECT_NEAR(m.back().alpha, std::atan2(v.z(), v.x()), 1e-11);
    EXPECT_NEAR(m.back().beta, std::asin(v.y() / v.norm()), 1e-11);
    gust_alpha = std::max(gust_alpha, std::abs(s.alpha - m.back().alpha));
  }
  EXPECT_GT(gust_alpha, 0.01);  // the gusts are there (moderate at low altitude: 3.3 deg)
  // Central differences over the samples.
  for (size_t i = 1; i + 1 < m.size(); ++i) {
    const double dt = tr.samples[i + 1].t - tr.samples[i - 1].t;
    rate_err = std::max(rate_err, std::abs((m[i + 1].alpha - m[i - 1].alpha) / dt - m[i].alpha_dot));
    rate_err = std::max(rate_err, std::abs((m[i + 1].beta - m[i - 1].beta) / dt - m[i].beta_dot));
    rate_max = std::max(rate_max, std::abs(m[i].alpha_dot));
    tas_err = std::max(tas_err, std::abs((m[i + 1].tas_mps - m[i - 1].tas_mps) / dt - m[i].tas_dot));
    tas_rate_max = std::max(tas_rate_max, std::abs(m[i].tas_dot));
  }
  // Measured: 3e-5 and 5e-5 of the largest rate.
  EXPECT_LT(rate_err, 2e-4 * rate_max) << rate_max;
  EXPECT_LT(tas_err, 2e-4 * tas_rate_max) << tas_rate_max;
}

}  // namespace mean_air_motion_test
}  // namespace fdi
