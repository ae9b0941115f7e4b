// The fault-free manoeuvres of Van Eykeren & Chu's false-alarm campaign, with the default sensor suite: the
// pitch-up to 12 deg (scenarios/flights/pitch-up.yaml) and the 6 deg sideslip with a rudder doublet
// (sideslip.yaml). And the lever-arm correction in the pitch-up: the IRU sits 22 m ahead of the CG,
// where w_dot x r and w x (w x r) reach ~1 m/s^2; without the correction the kinematics see a
// false vertical acceleration and the alpha vanes look faulty.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "estimator_flights.hpp"
#include "fdi/estimators/ekf_chi2.hpp"
#include "fdi/estimators/kinematic_aekf.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {
namespace kinematic_aekf_manoeuvre_test {

const int kAlpha0 = KinematicFilter::slots_of_state(kin::kAlpha).first;

struct Outcome {
  std::array<double, kKinematicSlots> max_score{};
  int flags = 0;                 // sensors flagged during the flight
  double max_alpha_error = 0.0;  // |alpha_hat - alpha| after 5 s
  double mean_alpha_error = 0.0; // signed mean over the manoeuvre (10 s to 30 s)
};

Outcome summarise(const test::EstimatorTrack& tr) {
  Outcome o;
  o.max_score.fill(-1e300);
  std::array<bool, kKinematicSlots> flagged{};
  double sum = 0.0;
  int n = 0;
  for (const auto& k : tr.samples) {
    for (int i = 0; i < kKinematicSlots; ++i) {
      flagged[i] = flagged[i] || k.fault[i];
      if (k.t > 10.0 && std::isfinite(k.score[i])) o.max_score[i] = std::max(o.max_score[i], k.score[i]);
    }
    if (k.t > 5.0) o.max_alpha_error = std::max(o.max_alpha_error, std::abs(k.alpha_hat - k.alpha_true));
    if (k.t > 10.0 && k.t < 30.0) {
      sum += k.alpha_hat - k.alpha_true;
      ++n;
    }
  }
  for (bool f : flagged) o.flags += f;
  o.mean_alpha_error = sum / n;
  return o;
}

void print(const char* name, const Outcome& o) {
  std::printf("%-34s flags %d, max |alpha err| %.3f deg, mean %.3f deg, max S:", name, o.flags,
              o.max_alpha_error * kRadToDeg, o.mean_alpha_error * kRadToDeg);
  for (double s : o.max_score) std::printf(" %.2f", s);
  std::printf("\n");
}

// Runs the estimators built by `make` on the default suite over one flight.
std::vector<Outcome> fly(const std::string& flight, const std::vector<std::function<std::unique_ptr<Estimator>(
                                                        const SensorErrorBudget&)>>& make) {
  const FlightSpec spec = test::flight_spec(flight);
  const SensorErrorBudget budget = test::default_budget(spec);
  std::vector<std::unique_ptr<test::EstimatorTrack>> tracks;
  for (const auto& m : make) tracks.push_back(std::make_unique<test::EstimatorTrack>(m(budget)));
  test::fly_with_sensors(spec, {FaultCase{}}, 19880101, [&](int, const TruthSample& s, const MeasurementFrame& f) {
    for (auto& t : tracks) t->step(s, f);
  });
  std::vector<Outcome> out;
  for (const auto& t : tracks) out.push_back(summarise(*t));
  return out;
}

auto aekf(KinematicAekfParams p) {
  return [p](const SensorErrorBudget& b) -> std::unique_ptr<Estimator> { return std::make_unique<KinematicAekf>(p, b); };
}
auto ekf(EkfChi2Params p) {
  return [p](const SensorErrorBudget& b) -> std::unique_ptr<Estimator> { return std::make_unique<EkfChi2>(p, b); };
}
KinematicAekfParams separate() {
  KinematicAekfParams p;
  p.fusion = FusionMode::separate_measurements;
  return p;
}
// The pitch-up and the sideslip fly in still air: the design turbulence may say so, which leaves
// the kinematics alone to carry the estimate between samples (and shows the lever arm's effect).
KinematicAekfParams still_air(bool lever_arm) {
  KinematicAekfParams p;
  p.filter.model_error.turbulence = TurbulenceIntensity::none;
  p.filter.lever_arm_correction = lever_arm;
  return p;
}

TEST(KinematicAekfManoeuvres, PitchUpNoFalseAlarmAndTheLeverArmCorrectionIsNeeded) {
  const std::vector<Outcome> o = fly("pitch-up", {aekf({}), aekf(separate()), ekf({}), aekf(still_air(true)),
                                                  aekf(still_air(false))});
  const char* names[] = {"pitch-up aekf (a)", "pitch-up aekf (b)", "pitch-up ekf_chi2", "pitch-up still air, lever arm on",
                         "pitch-up still air, lever arm off"};
  for (int k = 0; k < 5; ++k) print(names[k], o[k]);
  const double T = KinematicAekfParams{}.monitor.threshold;
  for (int k : {0, 1, 3}) {
    EXPECT_EQ(o[k].flags, 0) << names[k];
    for (int i = 0; i < kKinematicSlots; ++i) EXPECT_LT(o[k].max_score[i], 0.5 * T) << names[k] << " slot " << i;
    EXPECT_LT(o[k].max_alpha_error, 0.3 * kDegToRad) << names[k];
  }
  // Without the correction: the alpha vanes are flagged although healthy.
  EXPECT_GT(o[4].flags, 0);
  EXPECT_GT(*std::max_element(o[4].max_score.begin() + kAlpha0, o[4].max_score.begin() + kAlpha0 + 3), T);
}

TEST(KinematicAekfManoeuvres, SideslipNoFalseAlarm) {
  const std::vector<Outcome> o = fly("sideslip", {aekf({}), aekf(separate()), ekf({}), aekf(still_air(true))});
  const char* names[] = {"sideslip aekf (a)", "sideslip aekf (b)", "sideslip ekf_chi2", "sideslip still air"};
  for (int k = 0; k < 4; ++k) print(names[k], o[k]);
  const double T = KinematicAekfParams{}.monitor.threshold;
  for (int k : {0, 1, 3}) {
    EXPECT_EQ(o[k].flags, 0) << names[k];
    for (int i = 0; i < kKinematicSlots; ++i) EXPECT_LT(o[k].max_score[i], 0.5 * T) << names[k] << " slot " << i;
  }
}

}  // namespace kinematic_aekf_manoeuvre_test
}  // namespace fdi
