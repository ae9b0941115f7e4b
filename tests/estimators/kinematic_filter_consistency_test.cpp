// Statistical consistency of the kinematic filters on the simulated cruise (120 s, light
// turbulence) with frames of white noise only at the budget's sigma (estimator_flights.hpp): S of
// eq. (23) near 1 for every sensor, the windowed NIS of the standard EKF inside its 95 % chi-square
// band, P symmetric positive definite throughout. Simulated once for the file.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>

#include "estimator_flights.hpp"
#include "fdi/estimators/chi_square.hpp"
#include "fdi/estimators/ekf_chi2.hpp"
#include "fdi/estimators/kinematic_aekf.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {
namespace kinematic_filter_consistency_test {

constexpr double kSettle = 10.0;
constexpr int kWindow = 100;  // EkfChi2Params{}.window_samples

struct Stats {
  std::array<double, kKinematicSlots> s_sum{}, nis_sum{};
  std::array<long, kKinematicSlots> n{};
  std::array<int, kKinematicSlots> windows{}, windows_in_band{};
  double min_eigenvalue = 1e300, max_asymmetry = 0.0, alpha_err2 = 0.0;
  long alpha_n = 0;
  std::array<bool, kKinematicSlots> flagged{};
};

class WhiteNoiseCruise : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const FlightSpec spec = test::flight_spec("cruise");
    budget_ = test::white_noise_budget(spec.rate_hz);
    const double lo = chi_square_quantile(0.025, kWindow) / kWindow, hi = chi_square_quantile(0.975, kWindow) / kWindow;
    PreparedFlight f = prepare_flight(spec);
    test::WhiteNoiseFrames gen(budget_, derive_seed(20140601, "white"));
    KinematicAekf aekf({}, budget_);
    EkfChi2 chi({}, budget_);
    bool first = true;
    long step = 0;
    simulate(f.setup, [&](const TruthSample& s) {
      const MeasurementFrame& fr = gen.frame(s);
      if (first) {
        aekf.reset(fr);
        chi.reset(fr);
        first = false;
        return true;
      }
      const EstimatorOutput& a = aekf.step(fr);
      const EstimatorOutput& e = chi.step(fr);
      ++step;
      for (int i = 0; i < kKinematicSlots; ++i) {
        stats_.flagged[i] = stats_.flagged[i] || a.sensors[i].fault;
        if (s.t < kSettle) continue;
        stats_.s_sum[i] += a.sensors[i].score;
        const SensorStatus& st = e.sensors[i];
        stats_.nis_sum[i] += st.innovation * st.innovation / st.innovation_variance;
        ++stats_.n[i];
        if (stats_.n[i] % kWindow == 0) {  // non-overlapping windows: independent tests
          ++stats_.windows[i];
          stats_.windows_in_band[i] += st.score >= lo && st.score <= hi;
        }
      }
      if (s.t >= kSettle) {
        stats_.alpha_err2 += std::pow(a.estimate(Channel::alpha)->value - s.alpha, 2);
        ++stats_.alpha_n;
      }
      const KinematicMatrix& P = aekf.filter().ekf().P();
      stats_.max_asymmetry = std::max(stats_.max_asymmetry, (P - P.transpose()).cwiseAbs().maxCoeff());
      if (step % 10 == 0)
        stats_.min_eigenvalue =
            std::min(stats_.min_eigenvalue, Eigen::SelfAdjointEigenSolver<KinematicMatrix>(P).eigenvalues()[0]);
      return true;
    });
    for (int i = 0; i < kKinematicSlots; ++i)
      std::printf("slot %2d: mean S %.3f, mean NIS %.3f, windowed NIS in band %d/%d\n", i, stats_.s_sum[i] / stats_.n[i],
                  stats_.nis_sum[i] / stats_.n[i], stats_.windows_in_band[i], stats_.windows[i]);
  }
  static SensorErrorBudget budget_;
  static Stats stats_;
};
SensorErrorBudget WhiteNoiseCruise::budget_;
Stats WhiteNoiseCruise::stats_;

TEST_F(WhiteNoiseCruise, ScaleFactorsStayNearOne) {
  for (int i = 0; i < kKinematicSlots; ++i) {
    EXPECT_NEAR(stats_.s_sum[i] / stats_.n[i], 1.0, 0.06) << "slot " << i;
    EXPECT_FALSE(stats_.flagged[i]) << "slot " << i;
  }
}

// The mean NIS a little below 1 (the model-error term of Q is a bound, not the truth: P is
// slightly pessimistic), and the windowed NIS inside its 95 % band about 95 % of the time.
TEST_F(WhiteNoiseCruise, NisInsideItsChiSquareBand) {
  int in = 0, all = 0;
  for (int i = 0; i < kKinematicSlots; ++i) {
    EXPECT_NEAR(stats_.nis_sum[i] / stats_.n[i], 1.0, 0.05) << "slot " << i;
    EXPECT_GE(stats_.windows_in_band[i], 0.85 * stats_.windows[i]) << "slot " << i;
    in += stats_.windows_in_band[i];
    all += stats_.windows[i];
  }
  EXPECT_GE(in, 0.92 * all);
  EXPECT_GT(all, 1000);
}

TEST_F(WhiteNoiseCruise, CovarianceStaysSymmetricPositiveDefinite) {
  EXPECT_GT(stats_.min_eigenvalue, 0.0);
  EXPECT_LT(stats_.max_asymmetry, 1e-20);
}

// Three vanes of sigma 0.1 deg at 100 Hz and the kinematics: alpha_hat is well inside one sigma.
TEST_F(WhiteNoiseCruise, AlphaEstimateIsBetterThanOneSensor) {
  const double rms = std::sqrt(stats_.alpha_err2 / stats_.alpha_n);
  EXPECT_LT(rms, 0.5 * budget_[Channel::alpha].noise_sigma);
  std::printf("alpha rms error %.4f deg (one vane: %.3f deg)\n", rms * kRadToDeg, budget_[Channel::alpha].noise_sigma * kRadToDeg);
}

}  // namespace kinematic_filter_consistency_test
}  // namespace fdi
