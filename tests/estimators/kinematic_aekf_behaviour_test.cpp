// The kinematic AEKF and the standard EKF on synthetic frames of a steady level flight (the
// kinematic relations hold exactly: alpha_dot = 0 with f = -g_body), white noise at the budget's
// sigma: parameter validation, refused samples, held samples, the virtual sensor when a whole
// channel is excluded, re-admission, allocation-free steps, reproducibility, the chi-square threshold.
#include <gtest/gtest.h>

#include <cstring>

#include <cmath>
#include <string>

#include "allocation_counting/counting_allocator.hpp"
#include "estimator_flights.hpp"
#include "fdi/estimators/chi_square.hpp"
#include "fdi/estimators/ekf_chi2.hpp"
#include "fdi/estimators/kinematic_aekf.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {
namespace kinematic_aekf_behaviour_test {

constexpr double kRate = 100.0, kV = 236.0, kAlpha = 0.05, kG = 9.80665;
const int kAlpha0 = KinematicFilter::slots_of_state(kin::kAlpha).first;
// 1 s of samples: the white-noise budget samples every channel at kRate.
constexpr int kRecoveryHoldSamples = 101;

SensorErrorBudget budget() { return test::white_noise_budget(kRate); }

// Steady level flight at alpha = theta = kAlpha, with white noise; `alpha_offset(t, sensor)` is added
// to the vanes (a fault).
class LevelFlight {
 public:
  explicit LevelFlight(std::uint64_t seed) : rng_(seed), b_(budget()) {}
  template <class Offset>
  MeasurementFrame frame(int k, Offset alpha_offset) {
    MeasurementFrame f;
    f.t = k / kRate;
    put(f, Channel::fx, 0, kG * std::sin(kAlpha));
    put(f, Channel::fy, 0, 0.0);
    put(f, Channel::fz, 0, -kG * std::cos(kAlpha));
    for (Channel c : {Channel::p, Channel::q, Channel::r, Channel::phi, Channel::psi}) put(f, c, 0, 0.0);
    put(f, Channel::theta, 0, kAlpha);
    for (int i = 0; i < kAdiruCount; ++i) {
      put(f, Channel::vtas, i, kV);
      put(f, Channel::alpha, i, kAlpha + alpha_offset(f.t, i));
      put(f, Channel::beta, i, 0.0);
      put(f, Channel::ps, i, 23842.0);
      put(f, Channel::pt, i, 36343.0);
      put(f, Channel::tt, i, 246.8);
    }
    put(f, Channel::gps_h, 0, 10668.0);
    return f;
  }
  MeasurementFrame frame(int k) {
    return frame(k, [](double, int) { return 0.0; });
  }

 private:
  void put(MeasurementFrame& f, Channel c, int sensor, double v) {
    const int s = signal_index(c, sensor);
    f.value[s] = v + b_[c].noise_sigma * rng_.normal();
    f.flags[s] = kValid | kFresh;
  }
  Rng rng_;
  SensorErrorBudget b_;
};

template <class P>
void expect_invalid(P p, const std::string& field) {
  std::string why;
  EXPECT_FALSE(p.is_valid(&why)) << field;
  EXPECT_NE(why.find(field), std::string::npos) << why;
}

TEST(KinematicAekfBehaviour, InvalidParametersAreRefusedWithTheirName) {
  std::string why;
  EXPECT_TRUE(KinematicAekfParams{}.is_valid(&why)) << why;
  EXPECT_TRUE(EkfChi2Params{}.is_valid(&why)) << why;
  {
    KinematicAekfParams p;
    p.window_samples = 0;
    expect_invalid(p, "window_samples");
  }
  {
    KinematicAekfParams p;
    p.s_floor = -1.0;
    expect_invalid(p, "s_floor");
  }
  {
    KinematicAekfParams p;
    p.monitor.threshold = 0.0;
    expect_invalid(p, "threshold");
  }
  {
    KinematicAekfParams p;
    p.filter.model_error.lag_fraction = 1.0;
    expect_invalid(p, "lag_fraction");
  }
  {
    KinematicAekfParams p;
    p.filter.rate_derivative_samples = 1;
    expect_invalid(p, "rate_derivative_samples");
  }
  {
    KinematicAekfParams p;
    p.filter.initial_sigma_alpha_deg = 0.0;
    expect_invalid(p, "initial_sigma_alpha_deg");
  }
  {
    KinematicAekfParams p;
    p.filter.gravity_mps2 = std::nan("");
    expect_invalid(p, "gravity_mps2");
  }
  {
    EkfChi2Params p;
    p.false_alarm_probability = 0.0;
    expect_invalid(p, "false_alarm_probability");
  }
  {
    EkfChi2Params p;
    p.confirm_samples = 0;
    expect_invalid(p, "confirm_samples");
  }
  KinematicAekfParams bad;
  bad.window_samples = -3;
  EXPECT_THROW(KinematicAekf(bad, budget()), std::invalid_argument);
  EkfChi2Params bad_chi;
  bad_chi.window_samples = 0;
  EXPECT_THROW(EkfChi2(bad_chi, budget()), std::invalid_argument);
  EXPECT_THROW(KinematicAekf(KinematicAekfParams{}, SensorErrorBudget{}), std::invalid_argument);  // no noise at all
}

TEST(KinematicAekfBehaviour, InvalidAndNonFiniteSamplesAreSkippedAndCounted) {
  LevelFlight flight(1);
  KinematicAekf aekf({}, budget());
  aekf.reset(flight.frame(0));
  long expected = 0;
  for (int k = 1; k <= 300; ++k) {
    MeasurementFrame f = flight.frame(k);
    if (k > 100 && k <= 200) {
      f.value[signal_index(Channel::alpha, 0)] = std::nan("");  // flagged valid, but NaN
      f.flags[signal_index(Channel::alpha, 1)] = kFresh;         // invalid
      f.value[signal_index(Channel::q)] = std::numeric_limits<double>::infinity();
      expected += 3;
    }
    const EstimatorOutput& out = aekf.step(f);
    EXPECT_EQ(out.skipped_measurements, expected);
    for (int s = 0; s < out.estimate_count; ++s) EXPECT_TRUE(std::isfinite(out.estimates[s].value));
    const bool bad = k > 100 && k <= 200;
    EXPECT_EQ(out.sensors[kAlpha0 + 0].used, !bad) << k;
    EXPECT_EQ(out.sensors[kAlpha0 + 1].used, !bad) << k;
    EXPECT_TRUE(out.sensors[kAlpha0 + 2].used);
    if (bad) {
      EXPECT_TRUE(std::isnan(out.sensors[kAlpha0 + 0].innovation));
    }
    EXPECT_NEAR(out.estimate(Channel::alpha)->value, kAlpha, 0.2 * kDegToRad) << k;
  }
  for (int i = 0; i < kKinematicSlots; ++i) EXPECT_FALSE(aekf.step(flight.frame(301)).sensors[i].fault);
}

// A sample held from an earlier tick (no kFresh) is not fused again and leaves its window alone.
TEST(KinematicAekfBehaviour, HeldSamplesAreNotFusedAgain) {
  LevelFlight flight(2);
  KinematicAekf aekf({}, budget());
  aekf.reset(flight.frame(0));
  int fused = 0;
  for (int k = 1; k <= 600; ++k) {
    MeasurementFrame f = flight.frame(k);
    const bool fresh = k % 6 == 0;  // a 16.7 Hz vane at 100 Hz
    if (!fresh) f.flags[signal_index(Channel::alpha, 0)] = kValid;
    const EstimatorOutput& out = aekf.step(f);
    EXPECT_EQ(out.sensors[kAlpha0].used, fresh) << k;
    if (fresh) {
      ++fused;
    } else if (fused > 0) {
      // Not judged at this step: the published score is NaN (the monitor saw nothing new), so
      // that a threshold sweep sees exactly the scores the monitor saw.
      EXPECT_TRUE(std::isnan(out.sensors[kAlpha0].score)) << k;
    }
  }
  EXPECT_EQ(fused, 100);
}

// All three vanes biased together (a common fault the kinematics see): every one is flagged and
// excluded, the filter goes on from the kinematics alone as a virtual sensor whose variance grows,
// and once the bias is gone and S has stayed below the recovery threshold the vanes come back.
TEST(KinematicAekfBehaviour, VirtualSensorWhenTheWholeChannelIsExcludedThenReadmission) {
  KinematicAekfParams p;
  p.monitor.readmit = true;
  p.monitor.recovery_threshold = 2.0;
  p.monitor.recovery_hold_samples = kRecoveryHoldSamples;
  p.filter.model_error.turbulence = TurbulenceIntensity::none;
  LevelFlight flight(3);
  KinematicAekf aekf(p, budget());
  aekf.reset(flight.frame(0));
  auto bias = [](double t, int) { return t >= 5.0 && t < 15.0 ? 2.0 * kDegToRad : 0.0; };
  double var_prev = 0.0, t_virtual = kNaN, t_back = kNaN;
  for (int k = 1; k <= 2500; ++k) {
    const EstimatorOutput& out = aekf.step(flight.frame(k, bias));
    const ChannelEstimate& a = *out.estimate(Channel::alpha);
    if (a.virtual_sensor) {
      if (std::isnan(t_virtual)) t_virtual = out.t;
      EXPECT_GE(a.variance, var_prev) << out.t;  // kinematics alone: P only grows
      EXPECT_LT(std::abs(a.value - kAlpha), 0.3 * kDegToRad) << out.t;
      for (int i = 0; i < 3; ++i) EXPECT_FALSE(out.sensors[kAlpha0 + i].used);
    } else if (!std::isnan(t_virtual) && std::isnan(t_back)) {
      t_back = out.t;
    }
    var_prev = a.variance;
  }
  EXPECT_GT(t_virtual, 5.0);
  EXPECT_LT(t_virtual, 5.5);
  EXPECT_GT(t_back, 15.0 + (kRecoveryHoldSamples - 1) / kRate);
  EXPECT_LT(t_back, 20.0);
  const EstimatorOutput& last = aekf.step(flight.frame(2501));
  EXPECT_NEAR(last.estimate(Channel::alpha)->value, kAlpha, 0.1 * kDegToRad);
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(last.sensors[kAlpha0 + i].fault);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(last.sensors[kAlpha0 + i].t_first_fault, t_virtual, 0.05);
}

TEST(KinematicAekfBehaviour, StepsDoNotAllocate) {
  LevelFlight flight(4);
  std::vector<MeasurementFrame> frames;
  for (int k = 0; k <= 500; ++k) frames.push_back(flight.frame(k, [](double t, int i) { return i == 0 && t > 2 ? 0.1 * t : 0.0; }));
  KinematicAekfParams b;
  b.fusion = FusionMode::separate_measurements;
  KinematicAekf fa({}, budget()), fb(b, budget());
  EkfChi2 chi({}, budget());
  for (Estimator* e : std::initializer_list<Estimator*>{&fa, &fb, &chi}) {
    e->reset(frames[0]);
    const std::uint64_t before = test::allocation_count();
    for (std::size_t k = 1; k < frames.size(); ++k) e->step(frames[k]);
    EXPECT_EQ(test::allocation_count() - before, 0u) << e->type();
  }
}

TEST(KinematicAekfBehaviour, SameFramesGiveTheSameOutputsAndResetStartsOver) {
  LevelFlight flight(5);
  std::vector<MeasurementFrame> frames;
  for (int k = 0; k <= 400; ++k) frames.push_back(flight.frame(k));
  KinematicAekf a({}, budget()), b({}, budget());
  auto run = [&](KinematicAekf& e) {
    std::vector<double> v;
    e.reset(frames[0]);
    for (std::size_t k = 1; k < frames.size(); ++k) {
      const EstimatorOutput& o = e.step(frames[k]);
      v.push_back(o.estimate(Channel::alpha)->value);
      v.push_back(o.sensors[kAlpha0].score);
    }
    return v;
  };
  // Bitwise equality, NaN (steps without a judged score) included.
  const auto same = [](const std::vector<double>& x, const std::vector<double>& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0;
  };
  const std::vector<double> first = run(a);
  EXPECT_TRUE(same(first, run(b)));
  EXPECT_TRUE(same(first, run(a)));  // after reset
}

TEST(EkfChi2Behaviour, ThresholdIsTheChiSquareQuantileOfTheWindow) {
  EkfChi2Params p;
  p.window_samples = 50;
  p.false_alarm_probability = 1e-4;
  const MonitorParams m = p.monitor_params();
  EXPECT_NEAR(m.threshold, chi_square_quantile(1.0 - 1e-4, 50) / 50, 1e-15);
  EXPECT_NEAR(m.threshold * 50, 95.0, 2.0);  // chi2(50) at 1 - 1e-4 is ~ 95
  EkfChi2 chi(p, budget());
  LevelFlight flight(6);
  chi.reset(flight.frame(0));
  for (int k = 1; k < 10; ++k) EXPECT_EQ(chi.step(flight.frame(k)).sensors[kAlpha0].threshold, m.threshold);
}

// The standard EKF detects a single biased vane, and with exclude_flagged rejects it. (A test of
// p = 1e-3 per window, evaluated at every sample on overlapping windows, false-alarms far more often
// than once per 1000 samples: 1e-6 here keeps the healthy vanes clear of it.)
TEST(EkfChi2Behaviour, DetectsASingleBiasedSensorAndOptionallyRejectsIt) {
  for (bool exclude : {false, true}) {
    EkfChi2Params p;
    p.false_alarm_probability = 1e-6;
    p.exclude_flagged = exclude;
    EkfChi2 chi(p, budget());
    LevelFlight flight(7);
    chi.reset(flight.frame(0));
    auto bias = [](double t, int i) { return i == 1 && t > 3.0 ? 1.0 * kDegToRad : 0.0; };
    EstimatorOutput out;
    for (int k = 1; k <= 1000; ++k) out = chi.step(flight.frame(k, bias));
    EXPECT_TRUE(out.sensors[kAlpha0 + 1].fault);
    EXPECT_GT(out.sensors[kAlpha0 + 1].t_first_fault, 3.0);
    EXPECT_LT(out.sensors[kAlpha0 + 1].t_first_fault, 4.0);
    EXPECT_EQ(out.sensors[kAlpha0 + 1].used, !exclude);
    // kept, the bias pulls the estimate by a third; rejected, not at all
    const double err = out.estimate(Channel::alpha)->value - kAlpha;
    if (exclude) {
      EXPECT_LT(std::abs(err), 0.05 * kDegToRad);
    } else {
      EXPECT_GT(err, 0.2 * kDegToRad);
    }
  }
}

}  // namespace kinematic_aekf_behaviour_test
}  // namespace fdi
