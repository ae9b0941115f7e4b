// Common versus independent realisations of a fault on several sensors (Van Eykeren & Chu Fig. 3, "equal
// fault value"), faults sharing a named stream (Qantas 72: one unit spiking on all its outputs at
// the same instants), and reproducibility: same seed -> same faults, another seed -> others.
#include <gtest/gtest.h>

#include <cmath>

#include "fault_test_support.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/faults/fault_injector.hpp"

namespace fdi {
namespace fault_realisation_test {

using test::fault_test_ranges;
using test::one_fault;
using test::run_constant;

FaultSpec noise_on_1_and_2(bool common) {
  FaultSpec f;
  f.channel = Channel::alpha;
  f.sensors = {true, true, false};
  f.common = common;
  f.type = FaultType::extra_noise;
  f.sigma = 1.0 * kDegToRad;
  f.onset_s = 0.0;
  return f;
}

FaultSpec spikes_on(Channel c, double amplitude, const std::string& stream) {
  FaultSpec f;
  f.channel = c;
  f.sensors = {true, false, false};
  f.type = FaultType::spikes;
  f.spike_rate_hz = 1.0 / 1.2;
  f.amplitude = amplitude;
  f.spike_amplitude_min = 0.1 * amplitude;
  f.stream = stream;
  return f;
}

double correlation(const std::vector<test::Sample>& a, const std::vector<test::Sample>& b) {
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    sab += a[k].value * b[k].value;
    saa += a[k].value * a[k].value;
    sbb += b[k].value * b[k].value;
  }
  return sab / std::sqrt(saa * sbb);
}

TEST(FaultRealisation, CommonIsEqualOnEverySensor) {
  FaultInjector inj(one_fault(noise_on_1_and_2(true)), fault_test_ranges(), 7);
  // Sensor 1's samples all first, then sensor 2's: the realisation does not depend on the order
  // in which the pipeline visits the sensors.
  const auto s1 = run_constant(inj, signal_index(Channel::alpha, 0), 0.0, 100.0, 16.0, 0.0);
  const auto s2 = run_constant(inj, signal_index(Channel::alpha, 1), 0.0, 100.0, 16.0, 0.0);
  ASSERT_EQ(s1.size(), s2.size());
  for (std::size_t k = 0; k < s1.size(); ++k) ASSERT_EQ(s1[k].value, s2[k].value) << "sample " << k;
  EXPECT_GT(std::abs(s1[5].value), 0.0);
}

TEST(FaultRealisation, IndependentStreamsAreUncorrelated) {
  FaultInjector inj(one_fault(noise_on_1_and_2(false)), fault_test_ranges(), 7);
  const auto s1 = run_constant(inj, signal_index(Channel::alpha, 0), 0.0, 1000.0, 16.0, 0.0);
  const auto s2 = run_constant(inj, signal_index(Channel::alpha, 1), 0.0, 1000.0, 16.0, 0.0);
  int equal = 0;
  for (std::size_t k = 0; k < s1.size(); ++k) equal += s1[k].value == s2[k].value;
  EXPECT_EQ(equal, 0);
  // Correlation of two independent white sequences: 0 within 5/sqrt(N).
  EXPECT_LT(std::abs(correlation(s1, s2)), 5.0 / std::sqrt(static_cast<double>(s1.size())));
}

TEST(FaultRealisation, CommonSpikesComeAtTheSameInstantsWhateverTheSampleRate) {
  FaultSpec f = spikes_on(Channel::alpha, 0.5, "");
  f.sensors = {true, true, false};
  FaultInjector inj(one_fault(f), fault_test_ranges(), 3);
  // Sensor 1 at 16 Hz, sensor 2 at 64 Hz: every spike of sensor 1 is seen by sensor 2 at the
  // same sample time (64 Hz samples include the 16 Hz ones) with the same value.
  const auto s1 = run_constant(inj, signal_index(Channel::alpha, 0), 0.0, 200.0, 16.0, 0.0);
  const auto s2 = run_constant(inj, signal_index(Channel::alpha, 1), 0.0, 200.0, 64.0, 0.0);
  int spikes = 0;
  for (std::size_t k = 0; k < s1.size(); ++k) {
    if (s1[k].value == 0.0) continue;
    ++spikes;
    // The 64 Hz sensor sees it first up to 3 samples earlier (start between two 16 Hz samples).
    bool found = false;
    for (std::size_t j = 4 * k >= 3 ? 4 * k - 3 : 0; j <= 4 * k; ++j) found |= s2[j].value == s1[k].value;
    EXPECT_TRUE(found) << "spike at t = " << s1[k].t;
  }
  EXPECT_GT(spikes, 100);  // 200 s / 1.2 s, less the starts that fall between two samples
}

TEST(FaultRealisation, ASharedStreamSpikesSeveralChannelsTogether) {
  FaultCase c = one_fault(spikes_on(Channel::alpha, 48.0 * kDegToRad, "adiru-1"));
  c.faults.push_back(spikes_on(Channel::mach, 0.128, "adiru-1"));
  FaultInjector inj(c, fault_test_ranges(), 11);
  const auto a = run_constant(inj, signal_index(Channel::alpha, 0), 0.0, 300.0, 8.0, 0.0);
  const auto m = run_constant(inj, signal_index(Channel::mach, 0), 0.0, 300.0, 8.0, 0.0);
  int spikes = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].value == 0.0, m[k].value == 0.0) << "t = " << a[k].t;
    if (a[k].value == 0.0) continue;
    ++spikes;
    EXPECT_NEAR(a[k].value / (48.0 * kDegToRad), m[k].value / 0.128, 1e-12);  // same sign, same size
  }
  EXPECT_GT(spikes, 150);
}

TEST(FaultRealisation, SameSeedSameFaultsOtherSeedOthers) {
  FaultCase c = one_fault(noise_on_1_and_2(false));
  c.faults.push_back(spikes_on(Channel::mach, 0.1, ""));
  const int alpha2 = signal_index(Channel::alpha, 1), mach1 = signal_index(Channel::mach, 0);
  FaultInjector a(c, fault_test_ranges(), 42), b(c, fault_test_ranges(), 42), other(c, fault_test_ranges(), 43);
  const auto na = run_constant(a, alpha2, 0.0, 50.0, 16.0, 0.0);
  const auto nb = run_constant(b, alpha2, 0.0, 50.0, 16.0, 0.0);
  const auto no = run_constant(other, alpha2, 0.0, 50.0, 16.0, 0.0);
  const auto sa = run_constant(a, mach1, 0.0, 50.0, 8.0, 0.0);
  const auto sb = run_constant(b, mach1, 0.0, 50.0, 8.0, 0.0);
  const auto so = run_constant(other, mach1, 0.0, 50.0, 8.0, 0.0);
  int noise_diff = 0, spike_diff = 0;
  for (std::size_t k = 0; k < na.size(); ++k) {
    ASSERT_EQ(na[k].value, nb[k].value);
    noise_diff += na[k].value != no[k].value;
  }
  for (std::size_t k = 0; k < sa.size(); ++k) {
    ASSERT_EQ(sa[k].value, sb[k].value);
    spike_diff += sa[k].value != so[k].value;
  }
  EXPECT_EQ(noise_diff, static_cast<int>(na.size()));
  EXPECT_GT(spike_diff, 10);
}

TEST(FaultRealisation, AFaultsStreamDoesNotDependOnTheOtherFaults) {
  // Adding a fault to a case leaves the draws of the others unchanged (keyed by their own index
  // and name, not by a shared generator).
  FaultCase one = one_fault(noise_on_1_and_2(false));
  FaultCase two = one;
  two.faults.push_back(spikes_on(Channel::mach, 0.1, ""));
  FaultInjector a(one, fault_test_ranges(), 5), b(two, fault_test_ranges(), 5);
  const int alpha1 = signal_index(Channel::alpha, 0);
  const auto sa = run_constant(a, alpha1, 0.0, 20.0, 16.0, 0.0);
  const auto sb = run_constant(b, alpha1, 0.0, 20.0, 16.0, 0.0);
  for (std::size_t k = 0; k < sa.size(); ++k) ASSERT_EQ(sa[k].value, sb[k].value);
}

}  // namespace fault_realisation_test
}  // namespace fdi
