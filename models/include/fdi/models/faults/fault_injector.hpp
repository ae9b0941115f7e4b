#pragma once
// Applies a fault case to the samples of a run. One instance per run (it holds the run's fault
// state: stuck values, random streams); no allocation after construction.
//
// The injector is the dispatcher: one lane per (fault, affected sensor) holds that sensor's state
// and calls the pure signatures of fault_signatures.hpp. Several faults on one signal act in the
// order of the fault case.
#include <array>
#include <cstdint>
#include <vector>

#include "fdi/models/faults/fault_spec.hpp"
#include "fdi/models/faults/spike_train.hpp"
#include "fdi/models/random.hpp"
#include "fdi/models/sensors/measurement_frame.hpp"

namespace fdi {

class FaultInjector {
 public:
  FaultInjector() = default;  // no fault
  // Resolves % of range units with `ranges`; `seed` keys every random stream of the faults
  // (common faults share one stream over their sensors, independent ones have one per sensor).
  // Throws std::invalid_argument for an invalid fault case or a % unit on a channel without range.
  FaultInjector(const FaultCase& fault_case, const ChannelRanges& ranges, std::uint64_t seed);

  // True when some fault acts on this signal (the sensor pipeline skips the stage otherwise).
  bool affects(int signal) const;
  // The faulty value of a new sample of `signal` taken at t (in time order for each signal).
  // `valid` is cleared for a lost sample; the returned value is then NaN.
  double apply(int signal, double t, double value, bool* valid);
  // The faults acting on `signal`, in the fault case's order, magnitudes in SI: what apply() uses
  // (campaign dispersions of fault parameters are read back from it in their tests).
  int fault_count(int signal) const { return first_lane_[signal + 1] - first_lane_[signal]; }
  const FaultSpec& fault(int signal, int k) const { return lanes_[first_lane_[signal] + k].fault; }

 private:
  // One fault on one sensor.
  struct Lane {
    FaultSpec fault;       // magnitudes in SI
    ChannelRange range;
    double end_s = 0.0;    // +inf without recovery
    Rng rng;               // a common fault's lanes start from the same state: same draws
    SpikeTrain spikes;
    double value_at_onset = 0.0;
    bool onset_seen = false;
  };
  static double apply_lane(Lane& lane, double t, double value, bool* valid);

  std::vector<Lane> lanes_;                       // sorted by signal, then by fault order
  std::array<std::uint16_t, kSignalCount + 1> first_lane_{};  // lanes of signal s: [first_lane_[s], first_lane_[s+1])
};

}  // namespace fdi
