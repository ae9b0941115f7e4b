// No false alarm over a long flight: the 30-minute eastbound cruise on the rotating Earth
// (scenarios/flights/cruise-east.yaml stretched to 1800 s: Earth rate, transport rate, Coriolis,
// IRU errors at their specification, light turbulence) with the default sensor suite. Simulated
// once for the file, streamed: nothing per step is kept. Lanes: fault-free, and the double runaway
// of Van Eykeren & Chu Fig. 3 (scenarios/faults/van-eykeren-chu-case-3.yaml, from 30 s to the end: 29.5 min).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdio>

#include "estimator_flights.hpp"
#include "fdi/estimators/ekf_chi2.hpp"
#include "fdi/estimators/kinematic_aekf.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {
namespace kinematic_aekf_long_flight_test {

constexpr double kDuration = 1800.0;
constexpr double kSettle = 10.0;  // the windows fill and the initial P is forgotten
const int kAlpha0 = KinematicFilter::slots_of_state(kin::kAlpha).first;

// What a run leaves: per slot the largest and mean score after kSettle and the first flag, the P
// health of the filter and the largest alpha error.
struct Summary {
  std::array<double, kKinematicSlots> max_score{}, sum_score{};
  std::array<long, kKinematicSlots> n_score{};
  std::array<double, kKinematicSlots> first_flag{};
  double min_eigenvalue = 1e300, max_asymmetry = 0.0, max_alpha_error = 0.0;
  long steps = 0;
  Summary() {
    max_score.fill(-1e300);
    first_flag.fill(kNaN);
  }
  double mean_score(int slot) const { return sum_score[slot] / n_score[slot]; }
};

template <class Filter>
struct FilterRun {
  FilterRun(Filter f) : est(std::move(f)) {}
  Filter est;
  Summary s;
  bool started = false;
  void step(const TruthSample& truth, const MeasurementFrame& frame) {
    if (!started) {
      est.reset(frame);
      started = true;
      return;
    }
    const EstimatorOutput& out = est.step(frame);
    ++s.steps;
    for (int i = 0; i < kKinematicSlots; ++i) {
      if (out.sensors[i].fault && std::isnan(s.first_flag[i])) s.first_flag[i] = truth.t;
      if (truth.t < kSettle || std::isnan(out.sensors[i].score)) continue;
      s.max_score[i] = std::max(s.max_score[i], out.sensors[i].score);
      s.sum_score[i] += out.sensors[i].score;
      ++s.n_score[i];
    }
    if (truth.t > kSettle) {
      s.max_alpha_error = std::max(s.max_alpha_error, std::abs(out.estimate(Channel::alpha)->value - truth.alpha));
    }
    if (s.steps % 50 == 0) {
      const KinematicMatrix& P = est.filter().ekf().P();
      s.max_asymmetry = std::max(s.max_asymmetry, (P - P.transpose()).cwiseAbs().maxCoeff());
      s.min_eigenvalue = std::min(s.min_eigenvalue, Eigen::SelfAdjointEigenSolver<KinematicMatrix>(P).eigenvalues()[0]);
    }
  }
};

KinematicAekfParams fused() { return {}; }
KinematicAekfParams separate() {
  KinematicAekfParams p;
  p.fusion = FusionMode::separate_measurements;
  return p;
}
KinematicAekfParams without_model_error() {
  KinematicAekfParams p;
  p.filter.model_error.enabled = false;
  return p;
}

class LongCruise : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const FlightSpec spec = test::flight_spec("cruise-east", kDuration);
    const SensorErrorBudget budget = test::default_budget(spec);
    FilterRun<KinematicAekf> a(KinematicAekf(fused(), budget)), b(KinematicAekf(separate(), budget)),
        bare(KinematicAekf(without_model_error(), budget)), ra(KinematicAekf(fused(), budget)),
        rb(KinematicAekf(separate(), budget));
    FilterRun<EkfChi2> chi(EkfChi2(EkfChi2Params{}, budget));
    const auto t0 = std::chrono::steady_clock::now();
    test::fly_with_sensors(spec, {FaultCase{}, test::fault_case("van-eykeren-chu-case-3")}, 20140601,
                           [&](int lane, const TruthSample& s, const MeasurementFrame& f) {
                             if (lane == 0) {
                               a.step(s, f);
                               b.step(s, f);
                               bare.step(s, f);
                               chi.step(s, f);
                             } else {
                               ra.step(s, f);
                               rb.step(s, f);
                             }
                           });
    seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    fault_free_[0] = a.s;
    fault_free_[1] = b.s;
    bare_ = bare.s;
    chi_ = chi.s;
    runaway_[0] = ra.s;
    runaway_[1] = rb.s;
    std::printf("30-min cruise: %.1f s wall for the flight, 2 sensor lanes and 6 filters\n", seconds_);
  }
  static Summary fault_free_[2], runaway_[2], bare_, chi_;
  static double seconds_;
};
Summary LongCruise::fault_free_[2], LongCruise::runaway_[2], LongCruise::bare_, LongCruise::chi_;
double LongCruise::seconds_ = 0.0;

void print(const char* name, const Summary& s) {
  std::printf("%-28s max S:", name);
  for (int i = 0; i < kKinematicSlots; ++i) std::printf(" %6.2f", s.max_score[i]);
  std::printf("\n%-28s mean S:", "");
  for (int i = 0; i < kKinematicSlots; ++i) std::printf(" %5.2f", s.mean_score(i));
  std::printf("\n%-28s flags at:", "");
  for (int i = 0; i < kKinematicSlots; ++i) std::printf(" %6.1f", s.first_flag[i]);
  std::printf("\n%-28s min eig(P) %.3e, asymmetry %.1e, max alpha error %.3f deg\n", "", s.min_eigenvalue,
              s.max_asymmetry, s.max_alpha_error * kRadToDeg);
}

TEST_F(LongCruise, NoFalseAlarmWithTheDefaultTuningInEitherMode) {
  const double T = KinematicAekfParams{}.monitor.threshold;
  for (int mode = 0; mode < 2; ++mode) {
    const Summary& s = fault_free_[mode];
    print(mode == 0 ? "fault-free (a)" : "fault-free (b)", s);
    for (int i = 0; i < kKinematicSlots; ++i) {
      EXPECT_TRUE(std::isnan(s.first_flag[i])) << "slot " << i << " flagged at " << s.first_flag[i];
      EXPECT_LT(s.max_score[i], 0.3 * T) << "slot " << i;  // a margin, not a near miss
      EXPECT_LT(s.mean_score(i), 1.5) << "slot " << i;     // S near 1 (below: R counts the bias)
    }
  }
}

// The robustness term is what keeps S near 1: without it (Q from the IRU noise alone) the same
// flight drives the S of healthy sensors far above their model-error value.
TEST_F(LongCruise, WithoutTheModelErrorTermHealthySensorsDrift) {
  print("no model-error term", bare_);
  double worst = 0.0, worst_with = 0.0;
  for (int i = 0; i < kKinematicSlots; ++i) {
    worst = std::max(worst, bare_.max_score[i]);
    worst_with = std::max(worst_with, fault_free_[0].max_score[i]);
  }
  EXPECT_GT(worst, 3.0 * worst_with);
}

TEST_F(LongCruise, AfterADoubleRunawayTheHealthySensorIsNeverFlagged) {
  const double T = KinematicAekfParams{}.monitor.threshold;
  for (int mode = 0; mode < 2; ++mode) {
    const Summary& s = runaway_[mode];
    print(mode == 0 ? "double runaway (a)" : "double runaway (b)", s);
    EXPECT_GE(s.first_flag[kAlpha0 + 0], 30.0);
    EXPECT_LE(s.first_flag[kAlpha0 + 0], 34.0);
    EXPECT_LE(s.first_flag[kAlpha0 + 1], 34.0);
    EXPECT_TRUE(std::isnan(s.first_flag[kAlpha0 + 2])) << s.first_flag[kAlpha0 + 2];
    EXPECT_LT(s.max_score[kAlpha0 + 2], 0.3 * T);
    EXPECT_LT(s.mean_score(kAlpha0 + 2), 1.5);
    // alone for 29.5 min, vane 3 keeps alpha_hat on the truth
    EXPECT_LT(s.max_alpha_error, 0.5 * kDegToRad);
  }
}

TEST_F(LongCruise, CovarianceStaysSymmetricPositiveDefinite) {
  for (const Summary* s : {&fault_free_[0], &fault_free_[1], &runaway_[0], &runaway_[1], &bare_, &chi_}) {
    EXPECT_GT(s->min_eigenvalue, 0.0);
    EXPECT_LT(s->max_asymmetry, 1e-18);
    EXPECT_EQ(s->steps, static_cast<long>(kDuration * 100));
  }
}

// The standard EKF's windowed NIS test on the same flight, for the record (docs/kinematic-aekf.md):
// its threshold assumes white innovations, which the vanes' constant biases are not.
TEST_F(LongCruise, StandardEkfNisOnTheLongFlight) {
  print("ekf_chi2 (NIS)", chi_);
  for (int i = 0; i < kKinematicSlots; ++i) EXPECT_LT(chi_.mean_score(i), 2.0) << i;
}

}  // namespace kinematic_aekf_long_flight_test
}  // namespace fdi
