// The triplex voter: median selection against an independent sort, its variance factors against
// Monte Carlo, a single fault isolated exactly one confirmation time after it crosses the
// threshold (in the channel's own units), invalid and NaN sensors skipped, re-admission, and the
// scenario of Van Eykeren & Chu Fig. 3: an equal runaway on sensors 1 and 2 outvotes sensor 3, which the
// voter then flags although it is the healthy one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fdi/estimators/triplex_voter.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/random.hpp"

namespace fdi {
namespace triplex_voter_test {

constexpr double kRate = 100.0;
constexpr double kDt = 1.0 / kRate;

// Fault-free values of the three channels (each sensor the same unless a test says otherwise).
struct Truth {
  double vtas = 230.0, alpha = 0.05, beta = 0.002;
};

MeasurementFrame frame_at(int k, const Truth& truth = {}) {
  MeasurementFrame f;
  f.t = k * kDt;
  for (int i = 0; i < kAdiruCount; ++i) {
    f.value[signal_index(Channel::vtas, i)] = truth.vtas;
    f.value[signal_index(Channel::alpha, i)] = truth.alpha;
    f.value[signal_index(Channel::beta, i)] = truth.beta;
    for (Channel c : kVotedChannels) f.flags[signal_index(c, i)] = kValid | kFresh;
  }
  return f;
}

SensorErrorBudget budget_at(double rate_hz = kRate) {
  SensorErrorBudget b;
  b.base_rate_hz = rate_hz;
  return b;
}

const SensorStatus& status(const EstimatorOutput& out, Channel c, int sensor) {
  const SensorStatus* s = out.status(signal_index(c, sensor));
  EXPECT_NE(s, nullptr);
  return *s;
}

// Frame index of the first flag of (c, sensor), -1 if never, over `frames` frames built by `make`.
template <class Make>
std::vector<int> first_flags(TriplexVoter& v, Channel c, int frames, Make make) {
  std::vector<int> first(kAdiruCount, -1);
  v.reset(make(0));
  for (int k = 0; k < frames; ++k) {
    const EstimatorOutput& out = v.step(make(k));
    for (int i = 0; i < kAdiruCount; ++i)
      if (first[i] < 0 && status(out, c, i).fault) first[i] = k;
  }
  return first;
}

TEST(TriplexVoter, MedianOfAdmittedMatchesASortOfTheAdmittedValues) {
  Rng rng(11);
  for (int trial = 0; trial < 2000; ++trial) {
    std::array<double, 3> x{rng.normal(), rng.normal(), rng.normal()};
    if (trial % 7 == 0) x[1] = x[0];  // ties
    for (int mask = 0; mask < 8; ++mask) {
      const SensorMask m{(mask & 1) != 0, (mask & 2) != 0, (mask & 4) != 0};
      std::vector<double> v;
      for (int i = 0; i < 3; ++i)
        if (m[i]) v.push_back(x[i]);
      std::sort(v.begin(), v.end());
      const double got = median_of_admitted(x, m);
      if (v.empty()) {
        EXPECT_TRUE(std::isnan(got));
      } else {
        const double expected = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[0] + v[1]);
        ASSERT_EQ(got, expected) << "mask " << mask;
      }
    }
  }
}

// Sample variances of the median of three N(0,1) and of x_i - median, against the factors. With
// 200 000 draws the relative standard error of a variance is about sqrt(2 / N) = 0.3 %.
TEST(TriplexVoter, VarianceFactorsMatchMonteCarlo) {
  Rng rng(derive_seed(5, "voter.variance"));
  constexpr int kN = 200000;
  double s_med = 0, s_in3 = 0, s_in2 = 0, s_out3 = 0, s_out2 = 0;
  for (int k = 0; k < kN; ++k) {
    const std::array<double, 3> x{rng.normal(), rng.normal(), rng.normal()};
    const double outsider = rng.normal();
    const double m3 = median_of_admitted(x, {true, true, true});
    const double m2 = median_of_admitted(x, {true, true, false});
    s_med += m3 * m3;
    s_in3 += (x[0] - m3) * (x[0] - m3);
    s_in2 += (x[0] - m2) * (x[0] - m2);
    s_out3 += (outsider - m3) * (outsider - m3);
    s_out2 += (outsider - m2) * (outsider - m2);
  }
  const double tol = 5.0 * std::sqrt(2.0 / kN) * 2.0;  // 5 sigma, with margin for the kurtosis
  EXPECT_NEAR(s_med / kN / median_variance_factor(3), 1.0, tol);
  EXPECT_NEAR(s_in3 / kN / deviation_variance_factor(3, true), 1.0, tol);
  EXPECT_NEAR(s_in2 / kN / deviation_variance_factor(2, true), 1.0, tol);
  EXPECT_NEAR(s_out3 / kN / deviation_variance_factor(3, false), 1.0, tol);
  EXPECT_NEAR(s_out2 / kN / deviation_variance_factor(2, false), 1.0, tol);
  EXPECT_DOUBLE_EQ(median_variance_factor(2), 0.5);
  EXPECT_DOUBLE_EQ(median_variance_factor(1), 1.0);
  EXPECT_TRUE(std::isnan(median_variance_factor(0)));
  EXPECT_TRUE(std::isnan(deviation_variance_factor(1, true)));
}

// The voter's reported variance of its alpha against the scatter of its alpha around the truth,
// for three sensors with white noise and a bias drawn per run (as the sensor suite does).
TEST(TriplexVoter, ReportedVarianceMatchesTheScatterOfTheVotedValue) {
  SensorErrorBudget b = budget_at();
  b.channel[static_cast<int>(Channel::alpha)].noise_sigma = 0.1 * kDegToRad;
  b.channel[static_cast<int>(Channel::alpha)].bias_sigma = 0.05 * kDegToRad;
  const double sigma2 = std::pow(0.1 * kDegToRad, 2) + std::pow(0.05 * kDegToRad, 2);
  TriplexVoterParams p;
  p.angle_threshold_rad = 1.0;  // never flags: the noise is all that is measured here
  TriplexVoter v(p, b);
  Rng rng(derive_seed(7, "voter.scatter"));
  const Truth truth;
  constexpr int kRuns = 4000, kFrames = 10;
  double sum2 = 0.0;
  int n = 0;
  for (int run = 0; run < kRuns; ++run) {
    const std::array<double, 3> bias{0.05 * kDegToRad * rng.normal(), 0.05 * kDegToRad * rng.normal(),
                                     0.05 * kDegToRad * rng.normal()};
    v.reset(frame_at(0, truth));
    for (int k = 0; k < kFrames; ++k) {
      MeasurementFrame f = frame_at(k, truth);
      for (int i = 0; i < 3; ++i)
        f.value[signal_index(Channel::alpha, i)] += bias[i] + 0.1 * kDegToRad * rng.normal();
      const EstimatorOutput& out = v.step(f);
      const ChannelEstimate* e = out.estimate(Channel::alpha);
      ASSERT_NE(e, nullptr);
      ASSERT_NEAR(e->variance, median_variance_factor(3) * sigma2, 1e-18);
      sum2 += std::pow(e->value - truth.alpha, 2);
      ++n;
    }
  }
  // Frames of one run share its biases: the effective sample size is between kRuns and n.
  EXPECT_NEAR(sum2 / n / (median_variance_factor(3) * sigma2), 1.0, 5.0 * std::sqrt(2.0 / kRuns));
  // V_TAS has no budget: its variance is not claimed.
  EXPECT_TRUE(std::isnan(v.step(frame_at(kFrames, truth)).estimate(Channel::vtas)->variance));
}

TEST(TriplexVoter, OutputNamesEverySensorOfTheThreeChannelsWithANormalisedThreshold) {
  TriplexVoter v(TriplexVoterParams{}, budget_at());
  v.reset(frame_at(0));
  const EstimatorOutput& out = v.step(frame_at(1));
  EXPECT_EQ(out.sensor_count, 9);
  EXPECT_EQ(out.estimate_count, 3);
  EXPECT_EQ(v.type(), "triplex_voter");
  for (Channel c : kVotedChannels) {
    ASSERT_NE(out.estimate(c), nullptr);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(status(out, c, i).threshold, 1.0);
      EXPECT_EQ(status(out, c, i).score, 0.0);
      EXPECT_TRUE(status(out, c, i).used);
      EXPECT_FALSE(status(out, c, i).fault);
    }
  }
  EXPECT_EQ(out.estimate(Channel::vtas)->value, 230.0);
  EXPECT_EQ(out.t, kDt);
}

// A bias of 3 deg on alpha sensor 2 from frame 100 (t = 1 s): with M = 51 frames (0.5 s at 100 Hz)
// the flag rises at frame 150 (t = 1.5 s), not one frame earlier or later.
TEST(TriplexVoter, IsolatesASingleFaultExactlyOneConfirmationTimeAfterItAppears) {
  TriplexVoterParams p;  // 1.5 deg, 51 frames
  TriplexVoter v(p, budget_at());
  EXPECT_EQ(v.confirm_samples(), 51);
  Rng rng(3);
  auto make = [&](int k) {
    MeasurementFrame f = frame_at(k);
    for (int i = 0; i < 3; ++i) f.value[signal_index(Channel::alpha, i)] += 0.1 * kDegToRad * rng.normal();
    if (k >= 100) f.value[signal_index(Channel::alpha, 1)] += 3.0 * kDegToRad;
    return f;
  };
  v.reset(make(0));
  for (int k = 0; k < 300; ++k) {
    const MeasurementFrame f = make(k);
    const EstimatorOutput& out = v.step(f);
    ASSERT_EQ(status(out, Channel::alpha, 1).fault, k >= 150) << "frame " << k;
    ASSERT_FALSE(status(out, Channel::alpha, 0).fault);
    ASSERT_FALSE(status(out, Channel::alpha, 2).fault);
    const double a1 = f(Channel::alpha, 0), a2 = f(Channel::alpha, 1), a3 = f(Channel::alpha, 2);
    // Median of three before, mean of the two healthy ones from the frame of the flag on.
    const double median3 = std::max(std::min(a1, a2), std::min(std::max(a1, a2), a3));
    const double mean13 = 0.5 * (a1 + a3);
    ASSERT_EQ(out.estimate(Channel::alpha)->value, k >= 150 ? mean13 : median3) << "frame " << k;
    ASSERT_EQ(status(out, Channel::alpha, 1).used, k < 150);
    // Each sensor is compared with the vote of the sensors admitted before the frame: the median
    // of three up to the frame of the flag, the mean of the healthy two after it.
    ASSERT_NEAR(status(out, Channel::alpha, 1).innovation, a2 - (k > 150 ? mean13 : median3), 1e-15);
    if (k >= 150) {
      ASSERT_DOUBLE_EQ(status(out, Channel::alpha, 1).t_first_fault, 1.5);
    }
  }
}

TEST(TriplexVoter, ConfirmationOfOneFrameFlagsOnTheFirstFrameAbove) {
  TriplexVoterParams p;
  p.confirm_samples = 1;
  TriplexVoter v(p, budget_at());
  EXPECT_EQ(v.confirm_samples(), 1);
  const auto first = first_flags(v, Channel::beta, 50, [](int k) {
    MeasurementFrame f = frame_at(k);
    if (k >= 20) f.value[signal_index(Channel::beta, 2)] += 2.0 * kDegToRad;
    return f;
  });
  EXPECT_EQ(first, (std::vector<int>{-1, -1, 20}));
}

TEST(TriplexVoter, ConfirmationIsInFramesWhateverTheFrameRate) {
  // The monitors count scored samples (docs/estimators.md): at 50 Hz, 51 frames last 1 s.
  TriplexVoter v(TriplexVoterParams{}, budget_at(50.0));
  EXPECT_EQ(v.confirm_samples(), 51);
}

// Thresholds in each channel's own unit: just below never flags, just above flags (noise-free).
TEST(TriplexVoter, ThresholdsAreInTheChannelsUnits) {
  TriplexVoterParams p;
  p.angle_threshold_rad = 1.5 * kDegToRad;
  p.speed_threshold_mps = 5.0;
  p.confirm_samples = 11;
  struct Case {
    Channel c;
    double below, above;
  };
  for (const Case& cs : {Case{Channel::vtas, 4.99, 5.01},
                         Case{Channel::alpha, 1.49 * kDegToRad, 1.51 * kDegToRad},
                         Case{Channel::beta, 1.49 * kDegToRad, 1.51 * kDegToRad}}) {
    for (const double d : {cs.below, cs.above}) {
      TriplexVoter v(p, budget_at());
      const auto first = first_flags(v, cs.c, 100, [&](int k) {
        MeasurementFrame f = frame_at(k);
        f.value[signal_index(cs.c, 0)] += d;
        return f;
      });
      EXPECT_EQ(first[0], d == cs.above ? 10 : -1) << channel_name(cs.c) << " offset " << d;
      EXPECT_EQ(first[1], -1);
      EXPECT_EQ(first[2], -1);
    }
  }
}

// Van Eykeren & Chu Fig. 3: the same runaway of 1 deg/s on alpha sensors 1 and 2 from t = 1 s. The median
// is one of the two faulty sensors, so sensor 3 - the healthy one - leaves the vote: it is 1.5 deg
// away after 1.5 s (t = 2.5 s) and flagged 0.5 s later (frame 300), while the consolidated alpha
// follows the runaway.
TEST(TriplexVoter, FlagsTheHealthySensorWhenTwoSensorsFailTogether) {
  TriplexVoter v(TriplexVoterParams{}, budget_at());
  const Truth truth;
  auto make = [&](int k) {
    MeasurementFrame f = frame_at(k, truth);
    const double t = k * kDt;
    if (t > 1.0)
      for (int i : {0, 1}) f.value[signal_index(Channel::alpha, i)] += 1.0 * kDegToRad * (t - 1.0);
    return f;
  };
  v.reset(make(0));
  int first3 = -1;
  for (int k = 0; k < 1000; ++k) {
    const MeasurementFrame f = make(k);
    const EstimatorOutput& out = v.step(f);
    ASSERT_FALSE(status(out, Channel::alpha, 0).fault) << "frame " << k;
    ASSERT_FALSE(status(out, Channel::alpha, 1).fault) << "frame " << k;
    if (first3 < 0 && status(out, Channel::alpha, 2).fault) first3 = k;
    ASSERT_EQ(out.estimate(Channel::alpha)->value, f(Channel::alpha, 0)) << "frame " << k;
  }
  // 1.5 deg is crossed strictly after frame 250 (rounding puts it one frame later at most).
  EXPECT_GE(first3, 300);
  EXPECT_LE(first3, 301);
}

TEST(TriplexVoter, SkipsNaNAndInvalidSensors) {
  TriplexVoter v(TriplexVoterParams{}, budget_at());
  v.reset(frame_at(0));
  for (int k = 0; k < 200; ++k) {
    MeasurementFrame f = frame_at(k);
    f.value[signal_index(Channel::alpha, 0)] = kNaN;                  // NaN, though marked valid
    f.value[signal_index(Channel::alpha, 1)] = 1.0e6;                 // wild but marked invalid
    f.flags[signal_index(Channel::alpha, 1)] = 0;
    f.value[signal_index(Channel::alpha, 2)] = 0.07;
    f.value[signal_index(Channel::vtas, 2)] = 1.0e6;                  // invalid V_TAS 3
    f.flags[signal_index(Channel::vtas, 2)] = kFresh;
    f.value[signal_index(Channel::vtas, 0)] = 228.0;
    const EstimatorOutput& out = v.step(f);
    // alpha: sensor 3 alone, compared with nothing; no flag on the skipped ones.
    ASSERT_EQ(out.estimate(Channel::alpha)->value, 0.07);
    for (int i = 0; i < 3; ++i) {
      ASSERT_TRUE(std::isnan(status(out, Channel::alpha, i).score));
      ASSERT_FALSE(status(out, Channel::alpha, i).fault);
    }
    ASSERT_FALSE(status(out, Channel::alpha, 0).used);
    ASSERT_TRUE(status(out, Channel::alpha, 2).used);
    // V_TAS: the mean of the two valid ones, each 1 m/s from it.
    ASSERT_EQ(out.estimate(Channel::vtas)->value, 229.0);
    ASSERT_EQ(status(out, Channel::vtas, 0).score, 1.0 / 5.0);
    ASSERT_TRUE(std::isnan(status(out, Channel::vtas, 2).score));
    ASSERT_FALSE(status(out, Channel::vtas, 2).fault);
    ASSERT_EQ(out.skipped_measurements, 3L * (k + 1));
  }
}

// After sensor 1 is excluded, sensors 2 and 3 are each compared with their mean: a disagreement
// of more than twice the threshold flags both together (a duplex cannot tell which is wrong) and
// the channel has no value left.
TEST(TriplexVoter, ADisagreeingDuplexLosesTheChannel) {
  TriplexVoterParams p;
  p.confirm_samples = 1;
  TriplexVoter v(p, budget_at());
  v.reset(frame_at(0));
  MeasurementFrame f = frame_at(1);
  f.value[signal_index(Channel::vtas, 0)] += 20.0;
  EXPECT_TRUE(status(v.step(f), Channel::vtas, 0).fault);
  f = frame_at(2);
  f.value[signal_index(Channel::vtas, 0)] += 20.0;
  f.value[signal_index(Channel::vtas, 1)] += 9.0;  // 4.5 m/s from the mean: below 5
  const EstimatorOutput& out = v.step(f);
  EXPECT_FALSE(status(out, Channel::vtas, 1).fault);
  EXPECT_EQ(out.estimate(Channel::vtas)->value, 230.0 + 4.5);
  f = frame_at(3);
  f.value[signal_index(Channel::vtas, 0)] += 20.0;
  f.value[signal_index(Channel::vtas, 1)] += 11.0;
  const EstimatorOutput& lost = v.step(f);
  EXPECT_TRUE(status(lost, Channel::vtas, 1).fault);
  EXPECT_TRUE(status(lost, Channel::vtas, 2).fault);
  EXPECT_TRUE(std::isnan(lost.estimate(Channel::vtas)->value));
}

TEST(TriplexVoter, ReadmitsASensorThatAgreesAgainAndKeepsItsFirstFaultTime) {
  TriplexVoterParams p;
  p.confirm_samples = 11;
  p.readmit = true;
  p.recovery_threshold = 0.5;
  p.recovery_hold_samples = 101;
  TriplexVoter v(p, budget_at());
  v.reset(frame_at(0));
  // alpha 1 off by 3 deg over frames 100..299, then back.
  for (int k = 0; k < 600; ++k) {
    MeasurementFrame f = frame_at(k);
    if (k >= 100 && k < 300) f.value[signal_index(Channel::alpha, 0)] += 3.0 * kDegToRad;
    const SensorStatus& s = status(v.step(f), Channel::alpha, 0);
    const bool expected = k >= 110 && k < 400;  // flagged 10 frames after, readmitted 100 after the return
    ASSERT_EQ(s.fault, expected) << "frame " << k;
    ASSERT_EQ(s.used, !expected) << "frame " << k;
    if (k >= 110) {
      ASSERT_DOUBLE_EQ(s.t_first_fault, 1.1);
    }
  }
}

TEST(TriplexVoter, ResetClearsTheFlagsOfTheLastRun) {
  TriplexVoterParams p;
  p.confirm_samples = 1;
  TriplexVoter v(p, budget_at());
  v.reset(frame_at(0));
  MeasurementFrame f = frame_at(1);
  f.value[signal_index(Channel::beta, 0)] += 0.1;
  f.flags[signal_index(Channel::vtas, 0)] = 0;
  ASSERT_TRUE(status(v.step(f), Channel::beta, 0).fault);
  v.reset(frame_at(0));
  const EstimatorOutput& out = v.step(frame_at(1));
  EXPECT_FALSE(status(out, Channel::beta, 0).fault);
  EXPECT_TRUE(std::isnan(status(out, Channel::beta, 0).t_first_fault));
  EXPECT_EQ(out.skipped_measurements, 0);
}

TEST(TriplexVoter, InvalidParamsAreRefusedWithTheirReason) {
  std::string why;
  EXPECT_TRUE(TriplexVoterParams{}.is_valid(&why));
  TriplexVoterParams p;
  p.angle_threshold_rad = -1.0;
  EXPECT_FALSE(p.is_valid(&why));
  EXPECT_EQ(why, "angle_threshold_rad must be a positive number, got -1");
  p = {};
  p.speed_threshold_mps = 0.0;
  EXPECT_FALSE(p.is_valid(&why));
  EXPECT_EQ(why, "speed_threshold_mps must be a positive number, got 0");
  p = {};
  p.confirm_samples = 0;
  EXPECT_FALSE(p.is_valid(&why));
  EXPECT_EQ(why, "confirm_samples must be in [1, 3600000], got 0");
  p = {};
  p.readmit = true;
  p.recovery_threshold = 1.5;
  EXPECT_FALSE(p.is_valid(&why));
  EXPECT_EQ(why, "recovery_threshold must be in (0, 1], got 1.5");
  p.recovery_threshold = 0.5;
  p.recovery_hold_samples = 0;
  EXPECT_FALSE(p.is_valid(&why));
  EXPECT_EQ(why, "recovery_hold_samples must be in [1, 3600000], got 0");
  try {
    TriplexVoter v(p, budget_at());
    FAIL() << "constructed with invalid params";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "triplex_voter: recovery_hold_samples must be in [1, 3600000], got 0");
  }
}

}  // namespace triplex_voter_test
}  // namespace fdi
