// wind_kinematic_aekf against the scenarios that motivate it (docs/wind-kinematic-aekf.md): the
// take-off climb in moderate turbulence through the wind table, fault-free (kinematic_aekf flags
// every vane there, docs/kinematic-aekf.md "Outside cruise"), and Van Eykeren & Chu case 3, the slow
// common runaway of two vanes, begun during the pull-up of pitch-up, which a wind state alone
// would absorb as a gust. Several sensor seeds per scenario; the bounds are what the estimator
// must do, not what it happened to do. And the two FDI choices it makes beyond the paper, on
// scripted innovations: the windowed covariance of S and the model-failure check.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "estimator_flights.hpp"
#include "fdi/estimators/scale_factor_fdi.hpp"
#include "fdi/estimators/wind_kinematic_aekf.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {
namespace wind_kinematic_aekf_test {

const int kAlpha0 = KinematicSlots::slots_of_state(kin::kAlpha).first;

std::unique_ptr<Estimator> make(const FlightSpec& spec, WindKinematicAekfParams p = {}) {
  return std::make_unique<WindKinematicAekf>(p, test::default_budget(spec), spec.aircraft);
}

// Seeds 1..n of one flight and fault case, one estimator each.
std::vector<std::unique_ptr<test::EstimatorTrack>> fly(const FlightSpec& spec, const FaultCase& fc, int n) {
  std::vector<std::unique_ptr<test::EstimatorTrack>> tracks;
  for (int seed = 1; seed <= n; ++seed) {
    auto track = std::make_unique<test::EstimatorTrack>(make(spec));
    test::fly_with_sensors(spec, {fc}, static_cast<std::uint64_t>(seed),
                           [&](int, const TruthSample& s, const MeasurementFrame& f) { track->step(s, f); });
    tracks.push_back(std::move(track));
  }
  return tracks;
}

TEST(WindKinematicAekf, TakeOffClimbInModerateTurbulenceRaisesNoFlag) {
  const FlightSpec spec = test::flight_spec("takeoff-climb", 120.0);
  for (const auto& tr : fly(spec, FaultCase{}, 3)) {
    double sum2 = 0.0;
    for (const test::TrackSample& k : tr->samples) {
      for (int i = 0; i < kKinematicSlots; ++i) EXPECT_FALSE(k.fault[i]) << "slot " << i << " at " << k.t;
      sum2 += (k.alpha_hat - k.alpha_true) * (k.alpha_hat - k.alpha_true);
    }
    // alpha follows the gusts (about 1 deg RMS at lift-off) to within two vane noise sigmas (0.1 deg
    // each; measured 0.13 deg with the start from P0), where kinematic_aekf, its vanes excluded
    // at 6.25 s, drifts by degrees.
    EXPECT_LT(std::sqrt(sum2 / static_cast<double>(tr->samples.size())), 0.2 * kDegToRad);
  }
}

TEST(WindKinematicAekf, SlowCommonRunawayDuringThePullUpIsIsolatedAndTheHealthyVaneKept) {
  const FlightSpec spec = test::flight_spec("pitch-up", 30.0);
  FaultCase fc = test::fault_case("van-eykeren-chu-case-3");
  const double onset = 12.0;  // the pull-up starts at 10 s
  for (auto& f : fc.faults) f.onset_s = onset;
  for (const auto& tr : fly(spec, fc, 3)) {
    const EstimatorOutput& out = tr->last;
    ASSERT_TRUE(out.sensors[kAlpha0].fault && out.sensors[kAlpha0 + 1].fault);
    EXPECT_LT(out.sensors[kAlpha0].t_first_fault - onset, fc.max_detection_time_s);
    EXPECT_LT(out.sensors[kAlpha0 + 1].t_first_fault - onset, fc.max_detection_time_s);
    EXPECT_FALSE(out.sensors[kAlpha0 + 2].fault);
  }
}

TEST(KinematicSlots, StateOfSlotInvertsSlotsOfState) {
  int slots = 0;
  for (int state = 0; state < kKinematicStates; ++state) {
    const SlotRange r = KinematicSlots::slots_of_state(state);
    for (int i = r.first; i < r.first + r.count; ++i, ++slots) EXPECT_EQ(KinematicSlots::state_of_slot(i), state);
  }
  EXPECT_EQ(slots, kKinematicSlots);
}

// A filter stand-in for ScaleFactorFdi: scripted innovations on the alpha slots only.
struct ScriptedFilter {
  std::array<SlotInnovation, kKinematicSlots> in{};
  // Each slot's sensor, as the filters lay them out: the sensors of each state's channel in turn.
  std::array<KinematicSlot, kKinematicSlots> slots = [] {
    std::array<KinematicSlot, kKinematicSlots> s{};
    for (int state = 0; state < kKinematicStates; ++state) {
      const SlotRange r = KinematicSlots::slots_of_state(state);
      for (int i = 0; i < r.count; ++i) {
        s[r.first + i].channel = kKinematicStateChannel[state];
        s[r.first + i].sensor = i;
      }
    }
    return s;
  }();
  const KinematicSlot& slot(int i) const { return slots[i]; }
  const SlotInnovation& innovation(int i) const { return in[i]; }
  double current_innovation(int i) const { return in[i].innovation; }
  bool update(const KinematicRow&, double, double) { return true; }
  bool update_slot(int, double) { return true; }
  void write_status(int, SensorStatus&) const {}
  void write_estimates(EstimatorOutput& out, const std::array<bool, kKinematicStates>&) const {
    out.estimate_count = kKinematicStates;
  }
  // Sample k of a healthy vane while P shrinks from P0: H P H^T = 50 R e^(-k / 10), and the
  // innovation's square its expectation (H P H^T + R): consistent, the statistic should be ~1.
  void set_converging(int k) {
    for (int i = 0; i < kKinematicSlots; ++i) in[i] = SlotInnovation{};
    for (int i = kAlpha0; i < kAlpha0 + 3; ++i) {
      in[i].present = true;
      in[i].r = 1.0;
      in[i].hph = 50.0 * std::exp(-k / 10.0);
      in[i].innovation = std::sqrt(in[i].hph + in[i].r);
    }
  }
};

// Eq. (23) with the current H P H^T: a window that began with P = P0 still holds the large
// innovations of the start, against today's small H P H^T, and S of three healthy vanes exceeds
// T = 10 at the first full window (kinematic_aekf's take-off flags). The windowed covariance
// keeps S at 1.
TEST(ScaleFactorFdi, TheWindowedCovarianceRemovesTheStartTransientOfEquation23) {
  for (const bool windowed : {false, true}) {
    KinematicAekfParams p;
    p.windowed_covariance = windowed;
    ScaleFactorFdi fdi(p);
    ScriptedFilter f;
    EstimatorOutput out;
    MeasurementFrame frame;
    for (int k = 0; k < p.window_samples; ++k) {
      f.set_converging(k);
      frame.t = k * 0.0625;
      fdi.step(f, frame, out);
    }
    const double s = fdi.scale_factor(kAlpha0);
    if (windowed) {
      EXPECT_NEAR(s, 1.0, 1e-9);
      EXPECT_FALSE(out.sensors[kAlpha0].fault);
    } else {
      // The mean of the window's H P H^T over R, minus the last one's: 1 + 50 (1 - e^-10) / (100 (1 - e^-0.1)) ~ 6.3.
      EXPECT_GT(s, 6.0);
    }
  }
}

// Three vanes above T at once is the model failing, not three faults: none is flagged, the
// channel says so, and the check ends when every one is below T again.
TEST(ScaleFactorFdi, EveryVaneAboveTheThresholdAtOnceIsAModelFailureNotThreeFlags) {
  KinematicAekfParams p;
  p.windowed_covariance = true;
  p.model_failure_check = true;
  p.window_samples = 4;
  ScaleFactorFdi fdi(p);
  ScriptedFilter f;
  EstimatorOutput out;
  MeasurementFrame frame;
  // Innovations of vane 1 and of vanes 2, 3, R = 1, H P H^T = 0.
  auto step = [&](double nu_1, double nu_others) {
    for (int i = kAlpha0; i < kAlpha0 + 3; ++i) {
      f.in[i].present = true;
      f.in[i].r = 1.0;
      f.in[i].hph = 0.0;
      f.in[i].innovation = i == kAlpha0 ? nu_1 : nu_others;
    }
    frame.t += 0.0625;
    fdi.step(f, frame, out);
  };
  for (int k = 0; k < 4; ++k) step(10.0, 10.0);  // S = 100 on all three
  EXPECT_TRUE(out.estimates[kin::kAlpha].model_failure);
  for (int i = kAlpha0; i < kAlpha0 + 3; ++i) EXPECT_FALSE(out.sensors[i].fault);
  for (int k = 0; k < 4; ++k) step(1.0, 1.0);
  EXPECT_FALSE(out.estimates[kin::kAlpha].model_failure);
  for (int i = kAlpha0; i < kAlpha0 + 3; ++i) EXPECT_FALSE(out.sensors[i].fault);
  // One vane alone above T is a fault of that vane.
  for (int k = 0; k < 4; ++k) step(10.0, 1.0);
  EXPECT_FALSE(out.estimates[kin::kAlpha].model_failure);
  EXPECT_TRUE(out.sensors[kAlpha0].fault);
  EXPECT_FALSE(out.sensors[kAlpha0 + 1].fault);
  EXPECT_FALSE(out.sensors[kAlpha0 + 2].fault);
}

}  // namespace wind_kinematic_aekf_test
}  // namespace fdi
