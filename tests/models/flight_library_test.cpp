// Every flight of scenarios/flights/ is simulated: it runs to its end, its headline numbers are
// what its file claims, and the kinematic relations of Van Eykeren & Chu hold on its truth once the terms
// the truth carries for wind variation and Earth rotation are added (zero in still air).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>

#include "fdi/models/air_data.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/mean_air_motion.hpp"
#include "fdi/models/simulation.hpp"
#include "flight_fixture.hpp"
#include "kinematic_residual.hpp"

namespace fdi {
namespace flight_library_test {

struct Headline {
  double alpha_min = 1e9, alpha_max = -1e9, beta_max = 0.0, phi_max = 0.0;
  double h_first = 0.0, h_last = 0.0, tas_min = 1e9, tas_max = 0.0, identity = 0.0;
  double duration = 0.0;
};

// `also` sees every sample too (a flight's own headline numbers).
Headline fly(const std::string& name, const std::function<void(const TruthSample&)>& also = {}) {
  const FlightSpec spec = load_flight_file(test::source_path("scenarios/flights/" + name + ".yaml"));
  PreparedFlight f = prepare_flight(spec);
  Headline h;
  bool first = true;
  const auto err = simulate(f.setup, [&](const TruthSample& s) {
    if (also) also(s);
    if (first) h.h_first = s.altitude_m;
    first = false;
    h.h_last = s.altitude_m;
    h.duration = s.t;
    h.alpha_min = std::min(h.alpha_min, s.alpha * kRadToDeg);
    h.alpha_max = std::max(h.alpha_max, s.alpha * kRadToDeg);
    h.beta_max = std::max(h.beta_max, std::abs(s.beta) * kRadToDeg);
    h.phi_max = std::max(h.phi_max, std::abs(s.phi) * kRadToDeg);
    h.tas_min = std::min(h.tas_min, s.tas_mps);
    h.tas_max = std::max(h.tas_max, s.tas_mps);
    h.identity = std::max(h.identity, test::kinematic_residual(s, true));
    return true;
  });
  EXPECT_FALSE(err) << name << ": " << (err ? err->reason : "");
  EXPECT_NEAR(h.duration, spec.duration_s, 1e-9) << name;
  EXPECT_LE(h.identity, 1e-9) << name;
  return h;
}

TEST(FlightLibrary, CruiseHoldsItsConditionInLightTurbulence) {
  const Headline h = fly("cruise");
  EXPECT_NEAR(h.h_last, 35000 * kFtToM, 5.0);
  EXPECT_GT(h.tas_min, 235.0);
  EXPECT_LT(h.tas_max, 239.0);
  EXPECT_LT(h.phi_max, 2.0);
}

// On the rotating Earth the autopilot holds the cruise, and fly() checks the relations with the
// Earth-rate terms the truth carries.
TEST(FlightLibrary, EastboundCruiseOnTheRotatingEarthHoldsItsCondition) {
  const Headline h = fly("cruise-east");
  EXPECT_NEAR(h.h_last, 35000 * kFtToM, 5.0);
  EXPECT_LT(h.phi_max, 2.0);
  EXPECT_GT(h.tas_min, 235.0);
  EXPECT_LT(h.tas_max, 239.0);
}

TEST(FlightLibrary, PitchUpReachesHighAlphaAndRecovers) {
  const Headline h = fly("pitch-up");
  EXPECT_GT(h.alpha_max, 11.5);  // target 12 deg: beyond 10 deg
  EXPECT_LT(h.alpha_max, 12.6);
  EXPECT_NEAR(h.h_last, h.h_first, 20.0);  // back on the held altitude
}

TEST(FlightLibrary, SideslipHoldsAtLeastFiveDegrees) {
  const Headline h = fly("sideslip");
  EXPECT_GT(h.beta_max, 5.8);  // target 6 deg, the rudder doublet on top
  EXPECT_LT(h.beta_max, 7.0);
  EXPECT_LT(h.phi_max, 4.0);   // wings held (nearly) level
}

TEST(FlightLibrary, ClimbTurnGainsItsAltitudeWhileBanked) {
  const Headline h = fly("climb-turn");
  EXPECT_NEAR(h.h_last - h.h_first, 2000 * kFtToM, 15.0);
  EXPECT_GT(h.phi_max, 24.0);
  EXPECT_LT(h.phi_max, 27.0);
}

// Lift-off to cruise in moderate turbulence and a 15 m/s wind (25 min): the speed schedule is
// flown relative to the mean air (the gusts add their own), the cruise altitude is captured
// without overshoot and held at Mach 0.80 by the autothrottle, and the surfaces are neither on
// their stops nor on their rate limits for long (the autopilot does not chase the gusts).
TEST(FlightLibrary, TakeoffClimbFliesTheAirlinersProfileToCruise) {
  const FlightSpec spec = load_flight_file(test::source_path("scenarios/flights/takeoff-climb.yaml"));
  const double cruise_m = 32000 * kFtToM;
  const AircraftParams& ac = spec.aircraft;
  double cas_dev = 0.0, cas_sq = 0.0, cas_sum = 0.0, h_max = 0.0, t_level = -1.0, mach_sum = 0.0, mach_dev = 0.0;
  int cas_n = 0, mach_n = 0, on_stop = 0, on_rate_limit = 0, n = 0;
  TruthSample prev;
  double retraction_cas = -1.0, configuration_first = -1.0, configuration_last = -1.0;
  const auto headline = [&](const TruthSample& s) {
    const double ft = s.altitude_m / kFtToM;
    if (n == 0) configuration_first = s.configuration;
    if (retraction_cas < 0 && n > 0 && s.configuration < prev.configuration) retraction_cas = prev.cas_mps / kKtToMps;
    configuration_last = s.configuration;
    if (ft > 4000 && ft < 9500) {  // the 250 kt segment, away from its accelerations
      const MeanAirMotion m = mean_air_motion(s, spec.environment.wind.at(s.altitude_m));
      const double cas_mean_air = cas_from_mach(m.tas_mps * s.mach / s.tas_mps, s.p_static_Pa);
      cas_dev = std::max(cas_dev, std::abs(cas_mean_air / kKtToMps - 250.0));
      cas_sq += (cas_mean_air / kKtToMps - 250.0) * (cas_mean_air / kKtToMps - 250.0);
      cas_sum += s.cas_mps / kKtToMps;
      ++cas_n;
    }
    h_max = std::max(h_max, s.altitude_m);
    if (t_level < 0 && s.altitude_m > cruise_m - 30.0) t_level = s.t;
    if (s.t > spec.duration_s - 200.0) {
      mach_sum += s.mach;
      mach_dev = std::max(mach_dev, std::abs(s.mach - 0.80));
      ++mach_n;
    }
    auto at_stop = [](double x, const ActuatorParams& a) { return x > a.max_rad - 1e-6 || x < a.min_rad + 1e-6; };
    const EngineParams& engine = ac.engines[0];
    if (at_stop(s.surfaces.elevator, ac.elevator) || at_stop(s.surfaces.aileron, ac.aileron) ||
        at_stop(s.surfaces.rudder, ac.rudder) || s.throttle[0] < engine.throttle_min + 1e-6 ||
        s.throttle[0] > engine.throttle_max - 1e-6)
      ++on_stop;
    if (n > 0) {
      const double dt = s.t - prev.t;
      const double rate[] = {std::abs(s.surfaces.elevator - prev.surfaces.elevator) / dt / ac.elevator.rate_max_radps,
                             std::abs(s.surfaces.aileron - prev.surfaces.aileron) / dt / ac.aileron.rate_max_radps,
                             std::abs(s.surfaces.rudder - prev.surfaces.rudder) / dt / ac.rudder.rate_max_radps};
      if (*std::max_element(std::begin(rate), std::end(rate)) > 0.98) ++on_rate_limit;
    }
    prev = s;
    ++n;
  };
  const Headline h = fly("takeoff-climb", headline);
  // Flaps 20 at the lift-off, retracted by the crew as the CAS passes 230 kt (the lever moves at
  // that sample, the flaps leave their setting at the next), clean to the cruise.
  EXPECT_EQ(configuration_first, 1.0);
  EXPECT_GT(retraction_cas, 230.0);
  EXPECT_LT(retraction_cas, 233.0);
  EXPECT_EQ(configuration_last, 0.0);
  EXPECT_NEAR(h.h_first, 35 * kFtToM, 1e-6);
  // Altitude gained (measured: 7 m above the target at the end) and the capture (overshoot
  // 15 m, level at 1 075 s: 18 min).
  EXPECT_NEAR(h.h_last - h.h_first, cruise_m - 35 * kFtToM, 20.0);
  EXPECT_LT(h_max, cruise_m + 30.0);
  EXPECT_GT(t_level, 1000.0);
  EXPECT_LT(t_level, 1150.0);
  // 250 kt CAS relative to the mean air. The flaps come up at 230 kt, 2 700-3 000 ft (the drag
  // halves, the trim alpha rises 4 deg in the 20 s of travel); the speed-on-pitch loop's integral
  // then takes about two minutes to return the speed (calm: 1.4 kt below at 4 500 ft). With the
  // flaps blended in Mach (before the configuration was an input): 1.9 kt RMS, 5.3 kt at most,
  // average 249.0 kt.
  EXPECT_LT(std::sqrt(cas_sq / cas_n), 2.5);
  EXPECT_LT(cas_dev, 6.5);
  EXPECT_NEAR(cas_sum / cas_n, 250.0, 3.0) << "measured 247.7 kt";
  // Cruise: Mach 0.7998 on average over the last 200 s, within 0.021 of 0.80 with the gusts.
  EXPECT_NEAR(mach_sum / mach_n, 0.80, 0.005);
  EXPECT_LT(mach_dev, 0.03);
  // Alpha from -1.4 to 9.2 deg, gusts included (the flaps-20 stall is at 18.9 deg); no surface
  // and no throttle on its stop (the autothrottle between 0.38 and 0.52 in cruise), 3 samples of
  // 150 001 on a rate limit.
  EXPECT_GT(h.alpha_min, -2.5);
  EXPECT_LT(h.alpha_max, 11.0);
  EXPECT_EQ(on_stop, 0);
  EXPECT_LT(on_rate_limit, n / 1000);
  EXPECT_GT(h.beta_max, 1.0);  // moderate turbulence at low altitude is felt
}

// The flap retraction of the take-off climb in calm air, at the aft CG where it is hardest
// (32 % MAC, 262 t): the clean configuration trims with several degrees less elevator than flaps
// 20 at 230 kt, and the flaps travel for 20 s. The elevator carries the flaps' moment as they move
// (Autopilot::configuration_elevator) instead of leaving it to the pitch integrator. Measured over
// the travel and the 40 s after it: CAS at most 252.6 kt with it, 259.2 kt without (the nose drops
// while the integrator catches up, and the speed runs past the schedule's 250 kt; in moderate
// turbulence that became a dive, a 190 m/s overspeed and a zoom past the stall); the climb goes on
// in both (pitch attitude at least 3.9 deg, vertical speed at least 5.9 m/s).
TEST(FlightLibrary, TakeoffFlapRetractionKeepsTheSpeedSchedule) {
  FlightSpec spec = load_flight_file(test::source_path("scenarios/flights/takeoff-climb.yaml"));
  spec.turbulence.reset();
  spec.duration_s = 200.0;
  spec.aircraft.mass_kg = 262000.0;
  spec.aircraft.cg_struct_m.x() = 0.32 * 8.32409;  // 32 % of b747.yaml's chord aft of its origin
  PreparedFlight f = prepare_flight(spec);
  double t_lever = -1.0, theta_min = 1e9, cas_max = 0.0, h_dot_min = 1e9;
  TruthSample prev;
  bool first = true;
  const auto err = simulate(f.setup, [&](const TruthSample& s) {
    if (!first && t_lever < 0 && s.configuration < prev.configuration) t_lever = s.t;
    if (t_lever > 0 && s.t < t_lever + 60.0) {
      theta_min = std::min(theta_min, s.theta * kRadToDeg);
      cas_max = std::max(cas_max, s.cas_mps / kKtToMps);
      h_dot_min = std::min(h_dot_min, -s.v_ned_mps.z());
    }
    prev = s;
    first = false;
    return true;
  });
  ASSERT_FALSE(err) << err->reason;
  ASSERT_GT(t_lever, 0.0);
  EXPECT_LT(cas_max, 256.0);
  EXPECT_GT(theta_min, 2.0);
  EXPECT_GT(h_dot_min, 2.0);
}

// The descent through the westerly jet's gradient: 1 500 ft/min at 300 kt CAS, the 25-degree turn
// flown in the gradient (measured: 20 000 -> 14 372 ft in 240 s, bank 26.0 deg at most, CAS 293-306
// kt after the first 30 s; 14 426 ft before the configuration work).
TEST(FlightLibrary, DescentFliesThroughTheWindGradientWithATurn) {
  double cas_min = 1e9, cas_max = 0.0, wind_first = 0.0, wind_last = 0.0;
  bool first = true;
  const Headline h = fly("descent", [&](const TruthSample& s) {
    if (first) wind_first = s.wind_ned_mps.y();
    first = false;
    wind_last = s.wind_ned_mps.y();
    if (s.t > 30.0) cas_min = std::min(cas_min, s.cas_mps / kKtToMps), cas_max = std::max(cas_max, s.cas_mps / kKtToMps);
  });
  EXPECT_LT(h.h_last - h.h_first, -1500.0);  // 7.62 m/s for 230 s: 1 750 m
  EXPECT_GT(h.h_last - h.h_first, -1900.0);
  EXPECT_GT(h.phi_max, 24.0);
  EXPECT_LT(h.phi_max, 28.0);
  EXPECT_GT(wind_first - wind_last, 5.0);  // the gradient crossed, gusts and all
  EXPECT_GT(cas_min, 288.0);
  EXPECT_LT(cas_max, 312.0);
}

// The approach: flaps 20, then flaps 30 and the gear down as the speed falls through 175 kt, the
// go-around at 205 s back to flaps 20 and up to 3 000 ft (measured: lowest 304 ft, 3 178 ft at the
// end).
TEST(FlightLibrary, ApproachSelectsTheLandingFlapsAndGoesAround) {
  double h_min = 1e9, max_configuration = 0.0, configuration_last = -1.0, cas_at_landing_flaps = -1.0;
  TruthSample prev;
  bool first = true;
  const Headline h = fly("approach-go-around", [&](const TruthSample& s) {
    h_min = std::min(h_min, s.altitude_m);
    max_configuration = std::max(max_configuration, s.configuration);
    if (!first && cas_at_landing_flaps < 0 && s.configuration > prev.configuration) cas_at_landing_flaps = prev.cas_mps / kKtToMps;
    configuration_last = s.configuration;
    prev = s;
    first = false;
  });
  EXPECT_EQ(max_configuration, 2.0);
  EXPECT_EQ(configuration_last, 1.0);
  EXPECT_LT(cas_at_landing_flaps, 175.0);
  EXPECT_GT(cas_at_landing_flaps, 170.0);
  EXPECT_LT(h_min / kFtToM, 400.0);
  EXPECT_GT(h_min / kFtToM, 150.0);
  EXPECT_GT(h.h_last / kFtToM, 2500.0);
  EXPECT_LT(h.alpha_max, 14.0);  // flaps 30 stall at 19.6 deg
}

TEST(FlightLibrary, ApproachAndRcamManoeuvresRunWithTheIdentity) {
  const Headline a = fly("approach");
  EXPECT_GT(a.beta_max, 0.3);
  const Headline m = fly("rcam-manoeuvres");
  EXPECT_GT(m.alpha_max, 9.5);
  EXPECT_GT(m.beta_max, 4.9);
}

}  // namespace flight_library_test
}  // namespace fdi
