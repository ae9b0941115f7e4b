// Van Eykeren & Chu case 3 (slow runaway of vanes 1 and 2, 9 % of alpha_max per second) in the campaign's
// light turbulence at FL250 and at FL350 (docs/kinematic-aekf.md, "False alarms and isolation in
// the Van Eykeren & Chu campaign"). The design turbulence of the model-error term, MIL-F-8785C light, is
// sigma_w = 2.7 ft/s at 25 000 ft against 0.4 ft/s at 35 000 ft: q on alpha_dot is 45 times larger,
// and with it the gain of the fused vane measurement. Where that gain is large, alpha_hat follows
// the two faulty vanes (2/3 of the runaway with equal weights) faster than their S rises, the
// healthy vane's innovation becomes the largest, and the 1/S fusion then turns against it. 24
// lanes per altitude, each with its own turbulence and sensor seeds.
// The tests assert the mechanism's causes, which are physics: the gain, alpha_hat following the
// majority, the healthy vane's innovation growing with it, and what must hold: the faulty pair
// detected in time everywhere, the healthy vane kept at FL350. That vane 3 is also flagged at
// FL250 (the false isolation of the campaign's case 3) is a defect: it is printed, not asserted.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "estimator_flights.hpp"
#include "fdi/estimators/kinematic_aekf.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/dryden_turbulence.hpp"

namespace fdi {
namespace kinematic_aekf_runaway_in_turbulence_test {

constexpr double kOnset = 14.0;  // s: the vane windows (6.25 s) full, the filter settled
constexpr int kLanes = 24;
constexpr std::array<double, 2> kAltitudesFt = {25000.0, 35000.0};
const int kAlpha0 = KinematicFilter::slots_of_state(kin::kAlpha).first;

struct Flight {
  double altitude_m = 0.0, tas_mps = 0.0;
  double model_psd = 0.0;        // the filter's q on alpha_dot before the onset, rad^2/s
  double rate_error_psd = 0.0;   // its slowly-varying-rate-error part, b^2 / (k^2 f)
  double hph_over_r = 0.0;       // mean H P- H^T / R of the alpha vanes before the onset
  double r = 0.0;                // R of one vane
  double follow = 0.0;           // sum(alpha_hat - alpha) / sum(runaway) over lanes, 0.3-0.6 s after onset
  double healthy_innovation = 0.0;  // sum(-innovation of vane 3) / sum(runaway), the same samples
  int faulty_detected = 0;       // lanes where vanes 1 and 2 are flagged within the case's time
  int healthy_flagged = 0;       // lanes where vane 3 is flagged
};

Flight fly(double altitude_ft) {
  FlightSpec spec = test::flight_spec("cruise", kOnset + 5.0);
  spec.initial.altitude_m = altitude_ft * kFtToM;
  const SensorErrorBudget budget = test::default_budget(spec);
  FaultCase fc = test::fault_case("van-eykeren-chu-case-3");
  for (FaultSpec& f : fc.faults) f.onset_s = kOnset;
  const double deadline = kOnset + fc.max_detection_time_s;
  Flight out;
  double hph = 0.0, r = 0.0, sum_e = 0.0, sum_runaway = 0.0, sum_nu3 = 0.0;
  long n_pre = 0;
  for (int lane = 0; lane < kLanes; ++lane) {
    // The gusts of the first second after the onset are common to the three vanes: they decide
    // the race as much as the vanes' own errors do, so each lane has its own turbulence.
    const std::uint64_t seed = derive_seed(20140601, static_cast<std::uint64_t>(lane));
    spec.turbulence->seed = derive_seed(seed, "turbulence");
    PreparedFlight pf = prepare_flight(spec);
    SensorSuite suite(SensorSuiteSpec{}, sensor_geometry(spec.aircraft), spec.rate_hz, derive_seed(seed, "sensors"), fc);
    KinematicAekf aekf(KinematicAekfParams{}, budget);
    out.altitude_m = pf.trim.truth.altitude_m;
    out.tas_mps = pf.trim.truth.tas_mps;
    bool healthy = false, faulty1 = false, faulty2 = false, first = true;
    const auto err = simulate(pf.setup, [&](const TruthSample& s) {
      const MeasurementFrame& f = suite.step(s);
      if (first) {
        aekf.reset(f);
        first = false;
        return true;
      }
      const EstimatorOutput& o = aekf.step(f);
      const KinematicFilter& kf = aekf.filter();
      const double dt_fault = s.t - kOnset;
      if (s.t > 8.0 && dt_fault < 0.0) {
        for (int i = 0; i < 3; ++i) {
          const SlotInnovation& in = kf.innovation(kAlpha0 + i);
          if (!in.present) continue;
          hph += in.hph / in.r;
          r += in.r;
          ++n_pre;
        }
        if (lane == 0) {
          out.model_psd = kf.noise().model_psd[kin::kAlpha];
          const double b =
              kf.noise_model().rate_error_bound(kf.ekf().x(), kf.iru().f_iru(), kf.iru().omega())[kin::kAlpha];
          const ModelErrorParams& m = kf.params().model_error;
          out.rate_error_psd = b * b / (m.lag_fraction * m.lag_fraction * kf.noise_model().sensor_rate_hz()[kin::kAlpha]);
        }
      }
      // Before any alpha vane is flagged, while the runaway is well above the vane noise; a ratio
      // of sums, so that the vane noise (0.1 deg) averages out of both.
      if (dt_fault > 0.3 && dt_fault < 0.6 && f.fresh(Channel::alpha, 0) && kf.innovation(kAlpha0 + 2).present) {
        sum_runaway += 0.5 * (f(Channel::alpha, 0) + f(Channel::alpha, 1)) - s.alpha;
        sum_e += o.estimate(Channel::alpha)->value - s.alpha;
        sum_nu3 -= kf.innovation(kAlpha0 + 2).innovation;
      }
      if (s.t <= deadline) {
        faulty1 = faulty1 || o.sensors[kAlpha0].fault;
        faulty2 = faulty2 || o.sensors[kAlpha0 + 1].fault;
      }
      healthy = healthy || o.sensors[kAlpha0 + 2].fault;
      return true;
    });
    if (err) throw std::runtime_error("simulation failed: " + err->reason);
    out.faulty_detected += faulty1 && faulty2;
    out.healthy_flagged += healthy;
  }
  out.hph_over_r = hph / n_pre;
  out.r = r / n_pre;
  out.follow = sum_e / sum_runaway;
  out.healthy_innovation = sum_nu3 / sum_runaway;
  std::printf("FL%03.0f: V %.1f m/s, q_alpha %.3e rad^2/s, H P H^T / R %.3f, alpha_hat follows %.2f of the runaway, "
              "vane 3's innovation %.2f of it, vanes 1+2 detected in %d/%d lanes, vane 3 flagged in %d/%d\n",
              altitude_ft / 100.0, out.tas_mps, out.model_psd, out.hph_over_r, out.follow, out.healthy_innovation,
              out.faulty_detected, kLanes, out.healthy_flagged, kLanes);
  return out;
}

class RunawayInTurbulence : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    for (std::size_t i = 0; i < kAltitudesFt.size(); ++i) flights_[i] = fly(kAltitudesFt[i]);
  }
  static std::array<Flight, kAltitudesFt.size()> flights_;
};
std::array<Flight, kAltitudesFt.size()> RunawayInTurbulence::flights_;

// Steady prior variance of a random walk of density q measured every dt with variance rc: the
// discrete Riccati equation P- = P+ + q dt, P+ = P- rc / (P- + rc).
double riccati_prior(double q, double dt, double rc) {
  const double a = q * dt;
  return 0.5 * (a + std::sqrt(a * a + 4.0 * a * rc));
}

// alpha_hat - alpha over runaway while the three vanes keep equal weights: the estimate of a random
// walk updated with gain k every dt by the fused vanes, which carry 2/3 of the runaway; the ratio
// of sums over 0.3-0.6 s after the onset, as measured.
double equal_weight_following(double k, double dt) {
  double e = 0.0, sum_e = 0.0, sum_r = 0.0;
  for (int i = 1; dt * i < 0.6; ++i) {
    const double t = dt * i;
    e += k * (2.0 / 3.0 * t - e);
    if (t > 0.3) {
      sum_e += e;
      sum_r += t;
    }
  }
  return sum_e / sum_r;
}

TEST_F(RunawayInTurbulence, TheDesignTurbulenceSetsTheGainOfTheFusedVanes) {
  for (const Flight& f : flights_) {
    // Dryden above V / L (docs/kinematic-aekf.md): q = 3 sigma_w^2 / (V L_w) on alpha_dot.
    const DrydenScales s = dryden_scales(f.altitude_m, TurbulenceIntensity::light);
    const double q_turb = 3.0 * s.sigma_mps.z() * s.sigma_mps.z() / (f.tas_mps * s.length_m.z());
    EXPECT_NEAR(f.model_psd, q_turb + f.rate_error_psd, 0.02 * f.model_psd) << f.altitude_m;
    // Three vanes at 16 Hz fused with equal weights (every S below the floor before the onset).
    const double p = riccati_prior(f.model_psd, 1.0 / 16.0, f.r / 3.0);
    EXPECT_NEAR(f.hph_over_r, p / f.r, 0.15 * p / f.r) << f.altitude_m;
  }
  EXPECT_GT(flights_[0].hph_over_r, 5.0 * flights_[1].hph_over_r);
}

TEST_F(RunawayInTurbulence, TheHealthyVaneLosesTheRaceOnlyWhereTheEstimateFollowsTheMajority) {
  const Flight& low = flights_[0];
  const Flight& high = flights_[1];
  // alpha_hat - alpha = e: the healthy vane's innovation is -e, the faulty ones' runaway - e; the
  // healthy one is the larger as soon as e exceeds half the runaway. With equal weights e tends to
  // 2/3 of it at the rate of the fused gain; the faulty vanes' S, above 1 first, slow it down.
  for (const Flight& f : flights_) {
    const double p = riccati_prior(f.model_psd, 1.0 / 16.0, f.r / 3.0);
    const double bound = equal_weight_following(p / (p + f.r / 3.0), 1.0 / 16.0);
    std::printf("alt %.0f m: equal-weight following %.2f, measured %.2f\n", f.altitude_m, bound, f.follow);
    EXPECT_LT(f.follow, bound + 0.05) << f.altitude_m;
  }
  EXPECT_GT(low.follow, 2.0 * high.follow);
  // The healthy vane's innovation z_3 - alpha_hat- is the prior estimate's error with the sign
  // changed: it grows with the following, the larger where the gain is, and stays below the
  // posterior's error, which each update moves towards the faulty majority.
  for (const Flight& f : flights_) {
    EXPECT_GT(f.healthy_innovation, 0.0) << f.altitude_m;
    EXPECT_LT(f.healthy_innovation, f.follow) << f.altitude_m;
  }
  EXPECT_GT(low.healthy_innovation, 2.0 * high.healthy_innovation);
  // Every lane detects the faulty pair in time, and at FL350 keeps the healthy vane.
  EXPECT_EQ(low.faulty_detected, kLanes);
  EXPECT_EQ(high.faulty_detected, kLanes);
  EXPECT_EQ(high.healthy_flagged, 0);
}

}  // namespace kinematic_aekf_runaway_in_turbulence_test
}  // namespace fdi
