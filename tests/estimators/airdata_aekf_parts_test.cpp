// The parts of the air-data AEKF that can be checked alone:
//  - the sequential scalar updates equal the batch Kalman update (one 6x6 solve), and a masked
//    ("consider") update leaves the masked state alone with the covariance of its own gain;
//  - eq. (2)'s b_CL Markov process keeps its stationary variance through the prediction, and the
//    random walks grow by q dt;
//  - the process-noise intensities are the Dryden gust accelerations and the stated rate rule;
//  - R of n_z is the accelerometer's budget plus the lever arm's differentiated-gyro noise;
//  - the params' validation names each bad field.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <Eigen/Cholesky>

#include "fdi/estimators/airdata_aekf_kalman.hpp"
#include "fdi/estimators/airdata_aekf_noise.hpp"
#include "fdi/estimators/airdata_aekf_params.hpp"
#include "fdi/estimators/measurement_noise.hpp"
#include "fdi/estimators/rate_differentiator.hpp"
#include "fdi/models/dryden_turbulence.hpp"
#include "fdi/models/random.hpp"
#include "fdi/models/sensors/error_budget.hpp"

namespace fdi {
namespace airdata_aekf_parts_test {

using namespace airdata;

AirdataMatrix random_covariance(Rng& rng) {
  AirdataMatrix a;
  for (int i = 0; i < kStates; ++i)
    for (int j = 0; j < kStates; ++j) a(i, j) = rng.normal();
  return a * a.transpose() + AirdataMatrix::Identity();
}

TEST(AirdataKalman, SequentialScalarUpdatesEqualTheBatchUpdate) {
  Rng rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const AirdataMatrix P0 = random_covariance(rng);
    AirdataState x0;
    for (int i = 0; i < kStates; ++i) x0[i] = rng.normal();
    constexpr int m = 4;
    Eigen::Matrix<double, m, kStates> H;
    Eigen::Matrix<double, m, 1> nu, r;
    for (int k = 0; k < m; ++k) {
      for (int i = 0; i < kStates; ++i) H(k, i) = rng.normal();
      nu[k] = rng.normal();
      r[k] = 0.1 + std::abs(rng.normal());
    }
    AirdataKalman kf;
    kf.reset(x0, P0);
    for (int k = 0; k < m; ++k) {
      // Each innovation against the current estimate, linearised at the prior (as the filter does).
      const double nu_k = nu[k] - H.row(k).dot(kf.x() - x0);
      ASSERT_TRUE(kf.update(H.row(k), nu_k, r[k], AirdataState::Ones()));
    }
    const Eigen::Matrix<double, m, m> S = H * P0 * H.transpose() + Eigen::Matrix<double, m, m>(r.asDiagonal());
    const Eigen::Matrix<double, kStates, m> K = P0 * H.transpose() * S.inverse();
    const AirdataState x = x0 + K * nu;
    const AirdataMatrix P = P0 - K * H * P0;
    EXPECT_LT((kf.x() - x).norm(), 1e-10 * (1.0 + x.norm()));
    EXPECT_LT((kf.P() - P).norm(), 1e-10 * P.norm());
    EXPECT_EQ(kf.P(), kf.P().transpose());
  }
}

TEST(AirdataKalman, AMaskedStateIsConsideredNotEstimated) {
  Rng rng(12);
  const AirdataMatrix P0 = random_covariance(rng);
  AirdataState x0 = AirdataState::Zero();
  AirdataRow H;
  for (int i = 0; i < kStates; ++i) H[i] = rng.normal();
  AirdataState mask = AirdataState::Ones();
  mask[kBcl] = 0.0;
  AirdataKalman kf;
  kf.reset(x0, P0);
  ASSERT_TRUE(kf.update(H, 2.0, 0.5, mask));
  EXPECT_EQ(kf.x()[kBcl], 0.0);
  // Joseph form with the masked gain: (I - K H) P (I - K H)^T + K r K^T.
  const double s = H * P0 * H.transpose() + 0.5;
  const AirdataState K = mask.cwiseProduct(P0 * H.transpose()) / s;
  const AirdataMatrix A = AirdataMatrix::Identity() - K * H;
  const AirdataMatrix P = A * P0 * A.transpose() + 0.5 * K * K.transpose();
  EXPECT_LT((kf.P() - P).norm(), 1e-12 * P.norm());
  EXPECT_EQ(kf.P()(kBcl, kBcl), P0(kBcl, kBcl));  // its own variance is untouched
  EXPECT_EQ(Eigen::LLT<AirdataMatrix>(kf.P()).info(), Eigen::Success);
  // Refused: a non-finite innovation, a non-positive variance.
  const AirdataState before = kf.x();
  EXPECT_FALSE(kf.update(H, std::nan(""), 0.5, mask));
  EXPECT_FALSE(kf.update(H, 1.0, 0.0, mask));
  EXPECT_EQ(kf.x(), before);
}

SensorErrorBudget default_budget() {
  SensorGeometry g;
  g.iru_arm_body_m = Vec3(22.0, 0.0, 1.5);
  return error_budget(SensorSuiteSpec{}, g, 100.0);
}

TEST(AirdataNoise, MarkovAndRandomWalkDiscretisation) {
  const AirdataAekfParams p;
  const AirdataNoiseModel noise(p, default_budget());
  AirdataState psd = AirdataState::Constant(0.3);
  AirdataKalman kf;
  AirdataMatrix P0 = AirdataMatrix::Zero();
  P0.diagonal() = AirdataState::Constant(1.0);
  P0(kBcl, kBcl) = p.b_cl_sigma * p.b_cl_sigma;
  AirdataState x0 = AirdataState::Zero();
  x0[kBcl] = 0.05;
  kf.reset(x0, P0);
  const double dt = 0.01;
  for (int k = 0; k < 1000; ++k) kf.predict(noise.step(dt, psd, false));
  // b_CL's variance stays at the Markov sigma^2; its mean decays as exp(-t / tau).
  EXPECT_NEAR(kf.P()(kBcl, kBcl), p.b_cl_sigma * p.b_cl_sigma, 1e-12);
  EXPECT_NEAR(kf.x()[kBcl], 0.05 * std::exp(-10.0 / p.b_cl_tau_s), 1e-12);
  // The random walks grow by q dt per step.
  EXPECT_NEAR(kf.P()(kWindN, kWindN), 1.0 + 0.3 * 10.0, 1e-9);
  EXPECT_NEAR(kf.P()(kZc, kZc), 1.0 + 0.3 * 10.0, 1e-9);
  // Held b_CL: the mean stays, the variance still relaxes to sigma^2.
  for (int k = 0; k < 1000; ++k) kf.predict(noise.step(dt, psd, true));
  EXPECT_NEAR(kf.x()[kBcl], 0.05 * std::exp(-10.0 / p.b_cl_tau_s), 1e-12);
  EXPECT_NEAR(kf.P()(kBcl, kBcl), p.b_cl_sigma * p.b_cl_sigma, 1e-12);
}

TEST(AirdataNoise, IntensitiesFollowTheDrydenSpectraAndTheRateRule) {
  const AirdataAekfParams p;
  const SensorErrorBudget b = default_budget();
  const AirdataNoiseModel noise(p, b);
  const double h = 5000.0, v = 150.0;
  const DrydenScales d = dryden_scales(h, p.turbulence);
  ASSERT_EQ(noise.turbulence_scales(h).sigma_mps, d.sigma_mps);
  const Vec3 vg(140.0, 30.0, -10.0);
  const AirdataState q = noise.random_walk_psd(d, v, vg);
  const double k2 = p.lag_fraction * p.lag_fraction;
  const double drift = p.wind_vertical_gradient_per_s * 10.0 + p.wind_horizontal_gradient_per_s * std::hypot(140.0, 30.0);
  const double f_wind = std::min(b[Channel::alpha].rate_hz, b[Channel::pt].rate_hz);
  const double q_drift = drift * drift / (k2 * f_wind);
  const double q_u = 2 * d.sigma_mps.x() * d.sigma_mps.x() * v / d.length_m.x();
  const double q_v = 3 * d.sigma_mps.y() * d.sigma_mps.y() * v / d.length_m.y();
  EXPECT_NEAR(q[kWindN], std::max(q_u, q_v) + q_drift, 1e-12);
  EXPECT_EQ(q[kWindE], q[kWindN]);
  EXPECT_NEAR(q[kWindD], 3 * d.sigma_mps.z() * d.sigma_mps.z() * v / d.length_m.z() + q_drift, 1e-12);
  const double bt = p.delta_isa_change_K / p.atmosphere_change_s, bz = p.z_c_change_m / p.atmosphere_change_s;
  EXPECT_NEAR(q[kDeltaIsa], bt * bt / (k2 * b[Channel::tt].rate_hz), 1e-15);
  const ChannelErrorSpec& gps = b[Channel::gps_h];
  EXPECT_NEAR(q[kZc], bz * bz / (k2 * b[Channel::ps].rate_hz) + 2 * gps.bias_sigma * gps.bias_sigma / gps.bias_tau_s,
              1e-12);
  // Moderate turbulence at 5000 m and 150 m/s: the wind may move by metres per second within a
  // second.
  EXPECT_GT(std::sqrt(q[kWindN]), 0.5);
}

TEST(AirdataNoise, LoadFactorVarianceIsTheAccelerometerPlusTheLeverArm) {
  const AirdataAekfParams p;
  const SensorErrorBudget b = default_budget();
  const AirdataNoiseModel noise(p, b);
  const Vec3 f(1.5, 0.2, -9.6);
  const ChannelErrorSpec& a = b[Channel::fz];
  const double s = b[Channel::q].noise_sigma * RateDifferentiator(p.rate_derivative_samples).noise_gain(b[Channel::q].rate_hz);
  const double expected = (measurement_variance(a, f.z()) + a.misalignment_rad * a.misalignment_rad * (1.5 * 1.5 + 0.04) +
                           s * s * 22.0 * 22.0) / (p.gravity_mps2 * p.gravity_mps2);
  EXPECT_NEAR(noise.load_factor_variance(f), expected, 1e-15);
  // The lever arm dominates at the B747's 22 m: three times the accelerometer's own noise.
  EXPECT_GT(s * 22.0, 2.5 * a.noise_sigma);
  AirdataAekfParams no_arm = p;
  no_arm.lever_arm_correction = false;
  EXPECT_LT(AirdataNoiseModel(no_arm, b).load_factor_variance(f), expected / 5);
}

TEST(AirdataAekfParams, DefaultsAreValidAndEachBadFieldIsNamed) {
  std::string why;
  EXPECT_TRUE(AirdataAekfParams{}.is_valid(&why)) << why;
  auto refused = [](auto change) {
    AirdataAekfParams p;
    change(p);
    std::string w;
    EXPECT_FALSE(p.is_valid(&w));
    return w;
  };
  EXPECT_EQ(refused([](auto& p) { p.b_cl_tau_s = 0.0; }), "b_cl_tau_s must be positive, got 0");
  EXPECT_EQ(refused([](auto& p) { p.lag_fraction = 1.0; }), "lag_fraction must be in (0, 1), got 1");
  EXPECT_EQ(refused([](auto& p) { p.rate_derivative_samples = 1; }), "rate_derivative_samples must be in [2, 32], got 1");
  EXPECT_EQ(refused([](auto& p) { p.gravity_mps2 = 1.0; }), "gravity_mps2 must be in (9, 10.5), got 1");
  EXPECT_EQ(refused([](auto& p) { p.initial_sigma_z_c_m = -1.0; }), "initial sigmas must be positive, got 3, 2 and -1");
  EXPECT_EQ(refused([](auto& p) { p.atmosphere_change_s = 0.0; }), "atmosphere_change_s must be positive, got 0");
  EXPECT_EQ(refused([](auto& p) { p.b_cl_sigma = std::nan(""); }), "b_cl_sigma must be positive, got nan");
  EXPECT_EQ(refused([](auto& p) { p.min_airspeed_mps = 0.0; }), "min_airspeed_mps must be positive, got 0");
}

}  // namespace airdata_aekf_parts_test
}  // namespace fdi
