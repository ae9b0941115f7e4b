// The dependency table of signal_effects.hpp against the sensor model itself: perturb each probe
// value fed to adiru_speeds (the function an ADIRU computes its speeds with) and see which speeds
// move. And the set operations on scripted fault sets.
#include <gtest/gtest.h>

#include <cmath>

#include "fdi/analysis/signal_effects.hpp"
#include "fdi/models/sensors/adiru_air_data.hpp"

namespace fdi {
namespace signal_effects_test {

int sig(Channel c, int unit = 0) { return signal_index(c, unit); }

// Which of a unit's speeds change when one of its probe values changes by 1 %, at a cruise point
// (M 0.8 at 35 000 ft: Ps 238 hPa, Pt 362 hPa, Tt 246 K).
SignalMask speeds_moved_by(Channel probe, int unit) {
  double in[3] = {23842.0, 36220.0, 246.1};  // ps, pt, tt
  const AdiruSpeeds base = adiru_speeds(in[0], in[1], in[2], 1.0);
  in[probe == Channel::ps ? 0 : probe == Channel::pt ? 1 : 2] *= 1.01;
  const AdiruSpeeds moved = adiru_speeds(in[0], in[1], in[2], 1.0);
  SignalMask m = 0;
  const auto differs = [](double a, double b) { return std::abs(a - b) > 1e-9 * std::abs(a); };
  if (differs(base.vtas_mps, moved.vtas_mps)) m |= signal_bit(sig(Channel::vtas, unit));
  if (differs(base.cas_mps, moved.cas_mps)) m |= signal_bit(sig(Channel::cas, unit));
  if (differs(base.mach, moved.mach)) m |= signal_bit(sig(Channel::mach, unit));
  return m;
}

TEST(SignalEffects, ProbeFaultsReachExactlyTheSpeedsTheAdiruComputesFromThem) {
  for (int unit = 0; unit < kAdiruCount; ++unit) {
    for (Channel probe : {Channel::ps, Channel::pt, Channel::tt}) {
      const SignalMask expect = speeds_moved_by(probe, unit);
      EXPECT_NE(expect, 0u);
      EXPECT_EQ(derived_signals(sig(probe, unit)), expect) << signal_name(sig(probe, unit));
    }
  }
  // Read off the mask: Tt moves V_TAS only (CAS and Mach come from the pressures alone).
  EXPECT_EQ(derived_signals(sig(Channel::tt, 1)), signal_bit(sig(Channel::vtas, 1)));
}

TEST(SignalEffects, EveryOtherSignalIsMeasuredOnItsOwn) {
  for (int s = 0; s < kSignalCount; ++s) {
    const Channel c = signal_channel(s);
    const bool probe = c == Channel::ps || c == Channel::pt || c == Channel::tt;
    if (!probe) {
      EXPECT_EQ(derived_signals(s), 0u) << signal_name(s);
    }
    // source_signals is the inverse relation.
    for (int d = 0; d < kSignalCount; ++d) {
      EXPECT_EQ((derived_signals(s) & signal_bit(d)) != 0, (source_signals(d) & signal_bit(s)) != 0);
    }
  }
  EXPECT_EQ(source_signals(sig(Channel::vtas, 2)),
            signal_bit(sig(Channel::ps, 2)) | signal_bit(sig(Channel::pt, 2)) | signal_bit(sig(Channel::tt, 2)));
  EXPECT_EQ(derived_signals(-1), 0u);
  EXPECT_EQ(derived_signals(kSignalCount), 0u);
}

TEST(SignalEffects, MasksGainTheComputedSignalsAndKeepTheirOrigins) {
  const SignalMask ps1 = signal_bit(sig(Channel::ps, 0));
  const SignalMask speeds1 =
      signal_bit(sig(Channel::vtas, 0)) | signal_bit(sig(Channel::cas, 0)) | signal_bit(sig(Channel::mach, 0));
  EXPECT_EQ(with_effects(ps1), ps1 | speeds1);
  const SignalMask a2 = signal_bit(sig(Channel::alpha, 1));
  EXPECT_EQ(with_effects(a2), a2);
  EXPECT_EQ(fault_origins(ps1 | speeds1 | a2), ps1 | a2);
  // A fault on a speed itself, with no faulty source, is its own origin.
  const SignalMask v3 = signal_bit(sig(Channel::vtas, 2));
  EXPECT_EQ(fault_origins(v3), v3);
  EXPECT_EQ(fault_origins(0), 0u);
}

TEST(SignalEffects, ComputedSignalsAreFaultyFromTheEarliestOfTheirSourcesOnsets) {
  FaultTruth injected;
  injected.add(Channel::ps, {true, false, false}, 30.0);
  injected.add(Channel::tt, {true, false, false}, 20.0);
  injected.add(Channel::vtas, {false, true, false}, 10.0);
  injected.add(Channel::pt, {false, true, false}, 40.0);
  injected.max_detection_time_s = 5.0;
  const FaultTruth t = with_effects(injected);
  EXPECT_EQ(t.onset_s[sig(Channel::vtas, 0)], 20.0);  // Tt's onset, the earlier
  EXPECT_EQ(t.onset_s[sig(Channel::cas, 0)], 30.0);   // Ps only: CAS does not use Tt
  EXPECT_EQ(t.onset_s[sig(Channel::mach, 0)], 30.0);
  EXPECT_EQ(t.onset_s[sig(Channel::vtas, 1)], 10.0);  // its own fault came first
  EXPECT_EQ(t.onset_s[sig(Channel::cas, 1)], 40.0);
  EXPECT_TRUE(std::isnan(t.onset_s[sig(Channel::vtas, 2)]));
  EXPECT_EQ(t.faulty_signals(), with_effects(injected.faulty_signals()));
  EXPECT_EQ(t.first_onset_s(), injected.first_onset_s());
  EXPECT_EQ(t.last_onset_s(), injected.last_onset_s());
  EXPECT_EQ(t.max_detection_time_s, 5.0);
}

}  // namespace signal_effects_test
}  // namespace fdi
