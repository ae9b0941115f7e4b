// A constant bias on one of three redundant sensors, the mechanism of the Van Eykeren & Chu campaign's
// V_TAS false alarms (docs/kinematic-aekf.md, "False alarms and isolation in the Van Eykeren & Chu campaign"): the
// window of eq. (20) averages the white noise of the innovations but not a bias, so S of eq. (23)
// settles at 1 + (b_i - b_hat)^2 / R whatever N, and the 1/S fusion of eq. (24) moves b_hat, the
// bias of the consolidated value, away from the biased unit: its S rises above the equal-weight
// value to the fixed point of the two equations. On the simulated cruise (light turbulence) with
// frames of white noise only (estimator_flights.hpp) and a bias of 3 sqrt(R) on V_TAS unit 3.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "estimator_flights.hpp"
#include "fdi/estimators/kinematic_aekf.hpp"

namespace fdi {
namespace kinematic_aekf_constant_bias_test {

constexpr double kSettle = 15.0;         // s: every window full, the fusion weights settled
constexpr double kBiasInSigmas = 3.0;    // b_3 = 3 sqrt(R)
constexpr std::array<int, 2> kWindows = {25, 100};
const int kVtas0 = KinematicFilter::slots_of_state(kin::kV).first;

// S of each unit in the steady state, from eqs. (23) and (24) alone: the innovation of unit i has
// the mean b_i - b_hat with b_hat = sum(w b) / sum(w), w = 1 / max(S, 1), and the noise variance
// R + H P H^T of a consistent filter, so S_i = 1 + (b_i - b_hat)^2 / R. Solved by iteration (the
// map is monotone and contracting here).
std::array<double, 3> steady_scale_factors(const std::array<double, 3>& bias, double r) {
  std::array<double, 3> s{1.0, 1.0, 1.0};
  for (int it = 0; it < 500; ++it) {
    double sw = 0.0, swb = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double w = 1.0 / std::max(s[i], 1.0);
      sw += w;
      swb += w * bias[i];
    }
    for (int i = 0; i < 3; ++i) s[i] = 1.0 + std::pow(bias[i] - swb / sw, 2) / r;
  }
  return s;
}

struct WindowStats {
  double mean = 0.0, sd = 0.0;  // of S at the ends of non-overlapping windows (independent values)
  int count = 0;
};

struct WindowRun {
  std::array<double, 3> mean_s{};         // every judged sample after kSettle
  WindowStats biased;                      // unit 3
};

class ConstantBias : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // 270 s: 255 s after kSettle, 255 windows of N = 100 (every channel at the 100 Hz base rate
    // here), enough for the sd ratio below to be known to 5 %.
    const FlightSpec spec = test::flight_spec("cruise", 270.0);
    budget_ = test::white_noise_budget(spec.rate_hz);
    r_ = std::pow(budget_[Channel::vtas].noise_sigma, 2);  // the whole R: the budget has no bias
    bias_ = kBiasInSigmas * std::sqrt(r_);
    PreparedFlight f = prepare_flight(spec);
    test::WhiteNoiseFrames gen(budget_, derive_seed(20140601, "constant-bias"));
    std::vector<KinematicAekf> filters;
    for (int n : kWindows) {
      KinematicAekfParams p;
      p.window_samples = n;
      // The fixed point of the fusion alone: with T = 10 the biased unit, at S ~ 9 +- 0.8, would
      // be flagged and excluded, and its S would then settle at 1 + b^2 / R = 10.
      p.monitor.threshold = 1e9;
      filters.emplace_back(p, budget_);
    }
    std::vector<std::array<double, 3>> sum(kWindows.size());
    std::vector<std::vector<double>> ends(kWindows.size());
    std::vector<long> n(kWindows.size()), fresh(kWindows.size());
    bool first = true;
    const auto err = simulate(f.setup, [&](const TruthSample& s) {
      gen.frame(s);
      gen.mutable_frame().value[signal_index(Channel::vtas, 2)] += bias_;
      const MeasurementFrame& fr = gen.mutable_frame();
      for (std::size_t k = 0; k < filters.size(); ++k) {
        if (first) {
          filters[k].reset(fr);
          continue;
        }
        const EstimatorOutput& o = filters[k].step(fr);
        if (s.t < kSettle) continue;
        for (int i = 0; i < 3; ++i) sum[k][i] += o.sensors[kVtas0 + i].score;
        ++n[k];
        if (++fresh[k] % kWindows[k] == 0) ends[k].push_back(o.sensors[kVtas0 + 2].score);
      }
      first = false;
      return true;
    });
    if (err) throw std::runtime_error("simulation failed: " + err->reason);
    for (std::size_t k = 0; k < filters.size(); ++k) {
      WindowRun& run = runs_[k];
      for (int i = 0; i < 3; ++i) run.mean_s[i] = sum[k][i] / n[k];
      WindowStats& w = run.biased;
      w.count = static_cast<int>(ends[k].size());
      for (double v : ends[k]) w.mean += v / w.count;
      for (double v : ends[k]) w.sd += (v - w.mean) * (v - w.mean) / (w.count - 1);
      w.sd = std::sqrt(w.sd);
      std::printf("N = %3d: mean S %.3f %.3f %.3f; unit 3 over %d windows: mean %.3f, sd %.3f\n", kWindows[k],
                  run.mean_s[0], run.mean_s[1], run.mean_s[2], w.count, w.mean, w.sd);
    }
  }
  static SensorErrorBudget budget_;
  static double r_, bias_;
  static std::array<WindowRun, kWindows.size()> runs_;
};
SensorErrorBudget ConstantBias::budget_;
double ConstantBias::r_ = 0.0;
double ConstantBias::bias_ = 0.0;
std::array<WindowRun, kWindows.size()> ConstantBias::runs_;

TEST_F(ConstantBias, ScaleFactorsSettleAtTheFixedPointOfTheOneOverSFusion) {
  const std::array<double, 3> expected = steady_scale_factors({0.0, 0.0, bias_}, r_);
  // With the two others at the floor (w = 1): S = 1 + a (2 S / (1 + 2 S))^2, a = b^2 / R; their
  // S of 1.03 moves it by 0.3 %. Equal weights (no feedback) would give 1 + (2/3)^2 a = 5.
  double closed = 1.0;
  const double a = bias_ * bias_ / r_;
  for (int it = 0; it < 200; ++it) closed = 1.0 + a * std::pow(2.0 * closed / (1.0 + 2.0 * closed), 2);
  EXPECT_NEAR(expected[2], closed, 0.05);
  for (const WindowRun& run : runs_) {
    const WindowStats& w = run.biased;
    EXPECT_NEAR(w.mean, expected[2], 5.0 * w.sd / std::sqrt(w.count));
    EXPECT_GT(run.mean_s[2], 1.0 + std::pow(2.0 / 3.0 * bias_, 2) / r_ + 2.0);
    // The unbiased units carry only the small bias w_3 b_3 / sum(w) of the consolidated value.
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(run.mean_s[i], expected[i], 0.05) << "unit " << i + 1;
  }
}

TEST_F(ConstantBias, TheWindowAveragesTheNoiseButNotTheBias) {
  const WindowStats& short_w = runs_[0].biased;  // N = 25
  const WindowStats& long_w = runs_[1].biased;   // N = 100
  // Same mean S for both windows ...
  EXPECT_NEAR(short_w.mean, long_w.mean,
              5.0 * std::hypot(short_w.sd / std::sqrt(short_w.count), long_w.sd / std::sqrt(long_w.count)));
  // ... while the spread about it, the noise part, shrinks as 1 / sqrt(N): a factor 2 here. The
  // ratio of two sample sds of n1 and n2 independent values has the relative standard error
  // sqrt(1 / (2 (n1 - 1)) + 1 / (2 (n2 - 1))) (normal values; 5 % for 1 020 and 255): bound at 5 sigma.
  const double rel_se = std::sqrt(0.5 / (short_w.count - 1) + 0.5 / (long_w.count - 1));
  EXPECT_NEAR(short_w.sd / long_w.sd, 2.0, 5.0 * 2.0 * rel_se);
}

}  // namespace kinematic_aekf_constant_bias_test
}  // namespace fdi
