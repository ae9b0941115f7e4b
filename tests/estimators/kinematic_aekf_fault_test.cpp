// Van Eykeren & Chu Figs. 3-9 and Table 1 on the cruise (scenarios/flights/cruise.yaml, 120 s, light
// turbulence) with the default sensor suite and the fault cases of scenarios/faults/ injected by
// the FaultInjector (onset 30 s). The flight is simulated once for the whole file; every fault case
// is a lane of its own sensor suite (same seed: each lane differs from the fault-free one by its
// fault only), every lane feeds the kinematic AEKF in both fusion modes and the standard EKF.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "estimator_flights.hpp"
#include "fdi/estimators/ekf_chi2.hpp"
#include "fdi/estimators/kinematic_aekf.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {
namespace kinematic_aekf_fault_test {

constexpr double kOnset = 30.0;  // every Van Eykeren & Chu case file's onset_s
const int kAlpha0 = KinematicFilter::slots_of_state(kin::kAlpha).first;

enum Est { kFused, kSeparate, kEkf, kEstimators };

struct Lane {
  std::string name;
  std::vector<std::unique_ptr<test::EstimatorTrack>> est;
};

class SeedZeroFaults : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const FlightSpec spec = test::flight_spec("cruise");
    budget_ = test::default_budget(spec);
    const std::vector<std::string> names = {"fault-free",      "van-eykeren-chu-case-1", "van-eykeren-chu-case-2", "van-eykeren-chu-case-3",
                                            "van-eykeren-chu-case-4", "van-eykeren-chu-case-5", "van-eykeren-chu-case-6"};
    std::vector<FaultCase> cases;
    lanes_ = new std::map<std::string, Lane>();
    for (const std::string& n : names) {
      cases.push_back(test::fault_case(n));
      Lane& lane = (*lanes_)[n];
      lane.name = n;
      KinematicAekfParams a;
      lane.est.push_back(std::make_unique<test::EstimatorTrack>(std::make_unique<KinematicAekf>(a, budget_)));
      a.fusion = FusionMode::separate_measurements;
      lane.est.push_back(std::make_unique<test::EstimatorTrack>(std::make_unique<KinematicAekf>(a, budget_)));
      lane.est.push_back(std::make_unique<test::EstimatorTrack>(std::make_unique<EkfChi2>(EkfChi2Params{}, budget_)));
    }
    test::fly_with_sensors(spec, cases, 20140601, [&](int k, const TruthSample& s, const MeasurementFrame& f) {
      for (auto& e : (*lanes_)[names[k]].est) e->step(s, f);
    });
  }
  static void TearDownTestSuite() { delete lanes_; }

  static const std::vector<test::TrackSample>& track(const std::string& lane, Est e) {
    return (*lanes_)[lane].est[e]->samples;
  }
  // sqrt(R) of one alpha sample (noise, bias, quantisation; the scale term is ~0.01 deg here).
  static double sigma_alpha() {
    const ChannelErrorSpec& a = budget_[Channel::alpha];
    return std::sqrt(a.noise_sigma * a.noise_sigma + a.bias_sigma * a.bias_sigma + a.quantum * a.quantum / 12);
  }
  // Largest |alpha_hat - alpha_true| after t0.
  static double worst_alpha_error(const std::string& lane, Est e, double t0) {
    double worst = 0.0;
    for (const auto& k : track(lane, e))
      if (k.t >= t0) worst = std::max(worst, std::abs(k.alpha_hat - k.alpha_true));
    return worst;
  }
  static double max_score(const std::string& lane, Est e, int slot, double t0, double t1 = 1e9) {
    double m = -1e300;
    for (const auto& k : track(lane, e))
      if (k.t >= t0 && k.t <= t1) m = std::max(m, k.score[slot]);
    return m;
  }
  // First time the sensor is flagged (NaN if never).
  static double first_flag(const std::string& lane, Est e, int slot) {
    for (const auto& k : track(lane, e))
      if (k.fault[slot]) return k.t;
    return kNaN;
  }

  static SensorErrorBudget budget_;
  static std::map<std::string, Lane>* lanes_;
};
SensorErrorBudget SeedZeroFaults::budget_;
std::map<std::string, Lane>* SeedZeroFaults::lanes_ = nullptr;

// Fig. 3: the standard EKF weighs the three vanes equally, so with an equal runaway on 1 and 2 its
// alpha_hat sits between them and the healthy one; once the runaway has stopped at the range limit
// (27 deg at 2.7 deg/s: 10 s after the onset) it settles at 2/3 of it.
TEST_F(SeedZeroFaults, Fig3StandardEkfLiesBetweenTheSensors) {
  int between = 0, settled = 0;
  for (const auto& k : track("van-eykeren-chu-case-3", kEkf)) {
    if (k.t < kOnset + 1.0) continue;
    const double runaway = k.alpha_meas[0] - k.alpha_true;  // the fault, plus one sample's noise
    EXPECT_GT(k.alpha_hat, k.alpha_meas[2] + 0.3 * runaway) << k.t;
    EXPECT_LT(k.alpha_hat, k.alpha_meas[0] - 0.2 * runaway) << k.t;
    ++between;
    if (k.t < kOnset + 15.0) continue;
    EXPECT_NEAR(k.alpha_hat - k.alpha_true, 2.0 / 3.0 * runaway, 5 * sigma_alpha()) << k.t;
    ++settled;
  }
  EXPECT_GT(between, 8000);
  EXPECT_GT(settled, 7000);
}

// Figs. 4-5: the adaptive fusion follows the healthy vane 3; S of the runaway vanes rises far above
// T while S_3 stays near 1. Both fusion modes.
TEST_F(SeedZeroFaults, Fig4And5AdaptiveFusionFollowsTheHealthySensor) {
  for (Est e : {kFused, kSeparate}) {
    EXPECT_LT(worst_alpha_error("van-eykeren-chu-case-3", e, kOnset - 20.0), 3.0 * sigma_alpha()) << e;
    const double T = KinematicAekfParams{}.monitor.threshold;
    EXPECT_GT(max_score("van-eykeren-chu-case-3", e, kAlpha0 + 0, kOnset, kOnset + 2.0), T) << e;
    EXPECT_GT(max_score("van-eykeren-chu-case-3", e, kAlpha0 + 1, kOnset, kOnset + 2.0), T) << e;
    EXPECT_LT(max_score("van-eykeren-chu-case-3", e, kAlpha0 + 2, 10.0), 2.0) << e;
    EXPECT_TRUE(std::isnan(first_flag("van-eykeren-chu-case-3", e, kAlpha0 + 2))) << e;
  }
}

// Figs. 6-7: an oscillation on vane 3 alone is detected and isolated, the fused alpha stays within
// 3 sigma of the truth.
TEST_F(SeedZeroFaults, Fig6And7OscillationOnSensor3IsIsolated) {
  for (Est e : {kFused, kSeparate}) {
    EXPECT_GE(first_flag("van-eykeren-chu-case-1", e, kAlpha0 + 2), kOnset) << e;
    EXPECT_TRUE(std::isnan(first_flag("van-eykeren-chu-case-1", e, kAlpha0 + 0))) << e;
    EXPECT_TRUE(std::isnan(first_flag("van-eykeren-chu-case-1", e, kAlpha0 + 1))) << e;
    EXPECT_LT(max_score("van-eykeren-chu-case-1", e, kAlpha0 + 0, 10.0), 2.0) << e;
    EXPECT_LT(max_score("van-eykeren-chu-case-1", e, kAlpha0 + 1, 10.0), 2.0) << e;
    EXPECT_LT(worst_alpha_error("van-eykeren-chu-case-1", e, 10.0), 3.0 * sigma_alpha()) << e;
  }
}

// Figs. 8-9: extra noise on vanes 1 and 2 (independent) is detected on both, vane 3 kept.
TEST_F(SeedZeroFaults, Fig8And9ExtraNoiseOnSensors1And2IsIsolated) {
  for (Est e : {kFused, kSeparate}) {
    EXPECT_GE(first_flag("van-eykeren-chu-case-6", e, kAlpha0 + 0), kOnset) << e;
    EXPECT_GE(first_flag("van-eykeren-chu-case-6", e, kAlpha0 + 1), kOnset) << e;
    EXPECT_TRUE(std::isnan(first_flag("van-eykeren-chu-case-6", e, kAlpha0 + 2))) << e;
    EXPECT_LT(max_score("van-eykeren-chu-case-6", e, kAlpha0 + 2, 10.0), 2.0) << e;
    EXPECT_LT(worst_alpha_error("van-eykeren-chu-case-6", e, 10.0), 3.0 * sigma_alpha()) << e;
  }
}

// Table 2's first column on one flight: every case of Table 1 detected within its maximal allowed
// time, on exactly the faulty vanes, by the adaptive filter in both modes; nothing flagged anywhere
// in the fault-free lane.
TEST_F(SeedZeroFaults, EveryTable1CaseIsDetectedInTimeOnTheFaultySensorsOnly) {
  for (int c = 1; c <= 6; ++c) {
    const std::string name = "van-eykeren-chu-case-" + std::to_string(c);
    const FaultCase fc = test::fault_case(name);
    const auto& faulty = fc.faults.front().sensors;
    for (Est e : {kFused, kSeparate}) {
      for (int i = 0; i < kAdiruCount; ++i) {
        const double t = first_flag(name, e, kAlpha0 + i);
        if (faulty[i]) {
          EXPECT_GE(t, kOnset) << name << " sensor " << i + 1;
          EXPECT_LE(t - kOnset, fc.max_detection_time_s) << name << " sensor " << i + 1;
          std::printf("%s mode %d: alpha_%d flagged %.3f s after the onset (DTP %.4f)\n", name.c_str(), e, i + 1,
                      t - kOnset, (t - kOnset) / fc.max_detection_time_s);
        } else {
          EXPECT_TRUE(std::isnan(t)) << name << " sensor " << i + 1 << " flagged at " << t;
        }
      }
      for (int slot = 0; slot < kKinematicSlots; ++slot) {
        if (slot >= kAlpha0 && slot < kAlpha0 + 3) continue;
        EXPECT_TRUE(std::isnan(first_flag(name, e, slot))) << name << " slot " << slot;
      }
    }
  }
  for (Est e : {kFused, kSeparate}) {
    for (int slot = 0; slot < kKinematicSlots; ++slot) {
      EXPECT_TRUE(std::isnan(first_flag("fault-free", e, slot))) << slot;
      EXPECT_LT(max_score("fault-free", e, slot, 10.0), 3.0) << slot;
    }
  }
}

// With equal R and H, mode (b) (three measurements with R_i S*_i) carries the same information as
// mode (a) (the eq. (24) fusion with variance R / sum(1 / S*_i)): the two estimates agree to a small
// fraction of the sensor noise, fault or not (they differ by the vanes' arms and the linearisation).
TEST_F(SeedZeroFaults, FusionModesAAndBGiveTheSameEstimate) {
  for (const char* lane : {"fault-free", "van-eykeren-chu-case-3", "van-eykeren-chu-case-6"}) {
    const auto& a = track(lane, kFused);
    const auto& b = track(lane, kSeparate);
    ASSERT_EQ(a.size(), b.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k].alpha_hat - b[k].alpha_hat));
    EXPECT_LT(worst, 0.1 * sigma_alpha()) << lane;
    std::printf("%s: max |alpha_a - alpha_b| = %.2e deg\n", lane, worst * kRadToDeg);
  }
}

}  // namespace kinematic_aekf_fault_test
}  // namespace fdi
