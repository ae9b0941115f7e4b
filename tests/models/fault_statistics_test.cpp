// The random faults, statistically: extra noise (mean, sd and lag-1 autocorrelation of white
// noise) and spikes (Poisson count and intervals, sizes uniform between the smallest and the
// largest, random sign, duration). Every bound is 5 standard errors of the statistic it tests,
// the standard error derived from the distribution the fault should have.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fault_test_support.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/faults/fault_injector.hpp"

namespace fdi {
namespace fault_statistics_test {

using test::fault_test_ranges;
using test::one_fault;
using test::run_constant;

const int kAlpha1 = signal_index(Channel::alpha, 0);

TEST(FaultExtraNoise, HasItsSigmaZeroMeanAndNoMemory) {
  FaultSpec f;
  f.channel = Channel::alpha;
  f.type = FaultType::extra_noise;
  f.unit = FaultUnit::pct_max;
  f.sigma = 2.0;  // Van Eykeren & Chu case 5: 2 % of alpha_max = 0.6 deg here
  FaultInjector inj(one_fault(f), fault_test_ranges(), 2014);
  const double sigma = 0.02 * 30.0 * kDegToRad;
  const auto s = run_constant(inj, kAlpha1, 0.0, 2500.0, 16.0, 0.1);  // 40 001 samples
  const double n = static_cast<double>(s.size());
  double mean = 0;
  for (const auto& x : s) mean += x.value - 0.1;
  mean /= n;
  double var = 0, lag1 = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double e = s[k].value - 0.1 - mean;
    var += e * e;
    if (k > 0) lag1 += e * (s[k - 1].value - 0.1 - mean);
  }
  var /= n - 1;
  EXPECT_LT(std::abs(mean), 5.0 * sigma / std::sqrt(n));
  // The sd of n normal values has the standard error sigma / sqrt(2 (n - 1)): 0.35 % here, so the
  // band is +-1.8 % and a sigma off by 2 % fails.
  EXPECT_NEAR(std::sqrt(var), sigma, 5.0 * sigma / std::sqrt(2.0 * (n - 1.0)));
  EXPECT_LT(std::abs(lag1 / (var * (n - 1))), 5.0 / std::sqrt(n));
}

struct SpikeRun {
  double t;       // first sample of the spike
  double value;   // its offset
  int samples;    // how many samples it lasts
};

// Runs of equal non-zero offsets (the truth is 0).
std::vector<SpikeRun> spike_runs(const std::vector<test::Sample>& s) {
  std::vector<SpikeRun> runs;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s[k].value == 0.0) continue;
    if (k > 0 && s[k - 1].value == s[k].value) {
      ++runs.back().samples;
    } else {
      runs.push_back({s[k].t, s[k].value, 1});
    }
  }
  return runs;
}

FaultSpec qantas_like_spikes() {
  FaultSpec f;
  f.channel = Channel::alpha;
  f.type = FaultType::spikes;
  f.spike_rate_hz = 1.0 / 1.2;  // Qantas 72: 1.2 s apart
  f.amplitude = 48.0 * kDegToRad;
  f.spike_amplitude_min = 4.8 * kDegToRad;
  return f;
}

// The spikes of a constant 0 sampled at `rate_hz` over [0, duration_s), made 1 000 s at a time
// (in time order, as the injector requires) so that a long run keeps only the spikes in memory.
std::vector<SpikeRun> spikes_over(FaultInjector& inj, double duration_s, double rate_hz) {
  constexpr double kChunk = 1000.0;
  std::vector<SpikeRun> all;
  for (double t0 = 0.0; t0 < duration_s; t0 += kChunk) {
    const auto runs = spike_runs(run_constant(inj, kAlpha1, t0, t0 + kChunk - 1.0 / rate_hz, rate_hz, 0.0));
    all.insert(all.end(), runs.begin(), runs.end());
  }
  return all;
}

TEST(FaultSpikes, ArriveAsAPoissonProcessOfTheGivenRate) {
  FaultInjector inj(one_fault(qantas_like_spikes()), fault_test_ranges(), 72);
  // At 1 kHz two starts rarely share a sample interval (lambda dt = 8e-4).
  const double duration = 12000.0, lambda = 1.0 / 1.2;
  const auto runs = spikes_over(inj, duration, 1000.0);
  const double expected = lambda * duration;  // 10 000
  EXPECT_LT(std::abs(static_cast<double>(runs.size()) - expected), 5.0 * std::sqrt(expected));
  // Exponential intervals: mean 1.2 s, standard deviation equal to the mean.
  std::vector<double> dt;
  for (std::size_t k = 1; k < runs.size(); ++k) dt.push_back(runs[k].t - runs[k - 1].t);
  const double n = static_cast<double>(dt.size());
  double mean = 0;
  for (double x : dt) mean += x;
  mean /= n;
  double var = 0;
  for (double x : dt) var += (x - mean) * (x - mean);
  const double sd = std::sqrt(var / (n - 1));
  EXPECT_NEAR(mean, 1.2, 5.0 * 1.2 / std::sqrt(n));
  // The sd of n values has the standard error sqrt((mu4 / sigma^4 - 1) / (4 n)) sigma (delta
  // method on the sample variance); an exponential has mu4 = 9 sigma^4, hence sigma sqrt(2 / n):
  // 1.4 % for 10 000 intervals, a band of +-7 % that fails a process whose intervals vary 7 %
  // less or more than a Poisson process's (a gamma process of shape 1.2 has an sd 9 % below).
  EXPECT_NEAR(sd, 1.2, 5.0 * 1.2 * std::sqrt(2.0 / n));
  for (const auto& r : runs) EXPECT_EQ(r.samples, 1);  // duration 0: one sample each
}

TEST(FaultSpikes, HaveARandomSignAndAUniformSize) {
  const FaultSpec f = qantas_like_spikes();
  FaultInjector inj(one_fault(f), fault_test_ranges(), 72);
  const auto runs = spike_runs(run_constant(inj, kAlpha1, 0.0, 6000.0, 16.0, 0.0));
  const double n = static_cast<double>(runs.size());
  double positive = 0, mean_size = 0;
  for (const auto& r : runs) {
    positive += r.value > 0;
    const double size = std::abs(r.value);
    EXPECT_GE(size, f.spike_amplitude_min);
    EXPECT_LE(size, f.amplitude);
    mean_size += size;
  }
  mean_size /= n;
  EXPECT_NEAR(positive / n, 0.5, 5.0 * 0.5 / std::sqrt(n));
  const double lo = f.spike_amplitude_min, hi = f.amplitude;
  EXPECT_NEAR(mean_size, 0.5 * (lo + hi), 5.0 * (hi - lo) / std::sqrt(12.0 * n));
}

TEST(FaultSpikes, LastTheirDuration) {
  FaultSpec f = qantas_like_spikes();
  f.spike_rate_hz = 0.01;  // rare, so that two spikes almost never overlap
  f.spike_duration_s = 0.2;
  FaultInjector inj(one_fault(f), fault_test_ranges(), 9);
  const auto runs = spike_runs(run_constant(inj, kAlpha1, 0.0, 3000.0, 100.0, 0.0));
  ASSERT_GT(runs.size(), 10u);
  // [start, start + 0.2 s) holds exactly 20 samples of a 100 Hz sensor.
  for (const auto& r : runs) EXPECT_EQ(r.samples, 20) << "spike at t = " << r.t;
}

}  // namespace fault_statistics_test
}  // namespace fdi
