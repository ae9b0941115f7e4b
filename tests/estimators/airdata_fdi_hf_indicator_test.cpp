// One signal indicator of Alcalay et al. section 3.3 (airdata_fdi_hf_indicator.hpp) on scripted
// samples: a ramp shows as r tau after the high-pass, confirmed after confirm_s and held hold_s;
// a single-sample spike does not get through the median; reset forgets everything.
#include <gtest/gtest.h>

#include <cmath>

#include "fdi/estimators/airdata_fdi_hf_indicator.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {
namespace airdata_fdi_hf_indicator_test {

constexpr double kCutoffHz = 0.05;
constexpr double kDt = 0.125;  // 8 Hz samples, one step per sample

TEST(AirdataFdiHfIndicator, RampConfirmsAfterTheConfirmationAndIsHeld) {
  const double tau = 1.0 / (2.0 * kPi * kCutoffHz);
  const double r = 2.0;               // units/s: r tau = 6.4 in the steady state
  const double threshold = 0.5 * r * tau;  // crossed at t = tau ln 2 after the onset
  AirdataFdiHfIndicator ind(kCutoffHz, 0.3, 10.0);
  double t_up = std::nan(""), hf = 0.0;
  for (int k = 0; k <= 160; ++k) {  // 20 s of ramp
    const double t = k * kDt;
    hf = ind.sample(t, r * t, threshold);
    if (ind.update(t) && std::isnan(t_up)) t_up = t;
  }
  EXPECT_NEAR(hf, r * tau * (1.0 - std::exp(-20.0 / tau)), 0.02 * r * tau);  // the median delays one sample
  // Raw from tau ln 2 (+ one sample of the median), confirmed 0.3 s later (three samples).
  ASSERT_TRUE(std::isfinite(t_up));
  EXPECT_NEAR(t_up, tau * std::log(2.0) + kDt + 0.3, 2.0 * kDt);
  // The ramp stops: the signal decays below the threshold within tau ln 2, the indicator is held
  // 10 s after its last raw confirmation.
  double t_raw_end = std::nan(""), t_down = std::nan("");
  for (int k = 161; k <= 400; ++k) {
    const double t = k * kDt;
    ind.sample(t, r * 20.0, threshold);
    if (!ind.raw() && std::isnan(t_raw_end)) t_raw_end = t;
    if (!ind.update(t) && std::isnan(t_down)) t_down = t;
  }
  ASSERT_TRUE(std::isfinite(t_raw_end));
  EXPECT_LT(t_raw_end - 20.0, tau * std::log(2.0) + 2.0 * kDt);
  EXPECT_NEAR(t_down - (t_raw_end - kDt), 10.0, kDt + 1e-9);
}

TEST(AirdataFdiHfIndicator, SingleSampleSpikeIsRemovedByTheMedian) {
  AirdataFdiHfIndicator ind(kCutoffHz, 0.0, 10.0);  // no confirmation: any raw sample counts
  for (int k = 0; k <= 80; ++k) {
    const double t = k * kDt;
    const double x = k == 40 ? 1000.0 : 0.0;
    EXPECT_LT(std::abs(ind.sample(t, x, 1.0)), 1e-12) << t;
    EXPECT_FALSE(ind.update(t)) << t;
  }
}

TEST(AirdataFdiHfIndicator, ResetForgetsTheSignalAndTheIndicator) {
  AirdataFdiHfIndicator ind(kCutoffHz, 0.0, 10.0);
  for (int k = 0; k <= 80; ++k) ind.sample(k * kDt, 5.0 * k * kDt, 1.0), ind.update(k * kDt);
  ASSERT_TRUE(ind.active());
  ind.reset();
  EXPECT_FALSE(ind.active());
  EXPECT_FALSE(ind.raw());
  // Starts again in equilibrium on the new level: no step seen.
  EXPECT_EQ(ind.sample(11.0, 1e6, 1.0), 0.0);
  EXPECT_FALSE(ind.update(11.0));
}

}  // namespace airdata_fdi_hf_indicator_test
}  // namespace fdi
