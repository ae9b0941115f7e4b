#pragma once
// Which measured values a fault makes wrong. Each ADIRU computes its V_TAS, CAS and Mach from its
// own probes (models/include/fdi/models/sensors/adiru_air_data.hpp, sensor_suite.cpp), so a fault
// on a Ps, Pt or Tt probe also makes the unit's speeds that are computed from that probe faulty,
// from the probe fault's onset: an estimator that monitors the speeds (kinematic_aekf and
// triplex_voter watch vtas_i) and flags vtas_1 under a ps_1 fault has found the right unit.
// The scorer judges a run against the faults *with their effects*; docs/analysis.md, "Effects of
// a probe fault", states the rules. This is the one place the dependencies are written down;
// tests/analysis/signal_effects_test.cpp checks them against adiru_speeds itself.
#include <array>

#include "fdi/analysis/fault_truth.hpp"

namespace fdi {

// The signals computed from `signal` (its ADIRU's speeds, for a Ps, Pt or Tt probe); 0 for every
// other signal, which is measured on its own (the vanes, the IRU, GPS, the engine values).
SignalMask derived_signals(int signal);

// The signals `signal` is computed from (0 for a measured signal).
SignalMask source_signals(int signal);

// `faulty` and every signal computed from one of its members.
SignalMask with_effects(SignalMask faulty);

// The members of a faulty set (with effects) that no other member explains: the faults at the
// origin (ps_1 for {ps_1, vtas_1, cas_1, mach_1}; vtas_1 alone when it is the only one).
SignalMask fault_origins(SignalMask faulty);

// The truth with its effects: a computed signal is faulty from the earliest onset of its own fault
// and of its sources' faults. t_max is unchanged; so are the first and last onsets.
FaultTruth with_effects(const FaultTruth& injected);

}  // namespace fdi
