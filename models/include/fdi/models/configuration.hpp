#pragma once
// The high-lift configuration (flaps, slats, gear): a discrete, known input of the aircraft, which
// the crew selects with the flap lever by speed as the flight goes on, not a function of Mach.
//
// An aerodynamic model tabulates a few configurations (the B747: clean; flaps 20, gear up;
// flaps 30, gear down), numbered by increasing flap. The lever selects one of them (a setting);
// the flaps then travel to it at the model's rate, one setting every travel time, and the
// position between two settings blends the two neighbouring configurations' coefficients (the
// weight below, shared by the model and by anyone who tabulates it, so the blend is the same
// everywhere). The position moves along a smoothstep in time over each travel, C1, so the
// integrator needs no restart while the flaps run.
#include <optional>
#include <string>
#include <vector>

namespace fdi {

// The two configurations a position lies between and the weight of the upper one: the
// fractional part of the position through a smoothstep (C1, with zero slope at each setting, so
// the tabulated configurations hold exactly there).
struct ConfigurationBlend {
  int lower = 0;
  double weight = 0.0;  // 0: `lower` alone; 1: `lower + 1` alone
};
// count: the number of configurations of the model (positions are clamped to [0, count - 1]).
ConfigurationBlend configuration_blend(double position, int count);

// The configuration a crew selects at a calibrated airspeed: the first (least flap) whose minimum
// speed the airspeed reaches, else the last.
int configuration_for_speed(const std::vector<double>& min_cas_mps, double cas_mps);

// One move of the lever: at a time, or when the calibrated airspeed rises above or falls below a
// value (the crew retracts flaps as the aircraft accelerates through their speeds, extends them
// as it slows). Exactly one trigger.
struct ConfigurationChange {
  std::optional<double> at_s;
  std::optional<double> cas_above_mps;
  std::optional<double> cas_below_mps;
  int setting = 0;  // the lever's new setting

  bool is_valid(std::string* why) const;
};

// The flight's use of the lever: the setting at the start (the trim is flown in it) and the moves
// in order (each waits for the one before it).
struct ConfigurationPlan {
  int initial = 0;
  std::vector<ConfigurationChange> changes;

  // count: the aircraft's configurations.
  bool is_valid(int count, std::string* why) const;
  // The settings the flaps pass through: from the smallest to the largest setting of the plan.
  int lowest() const;
  int highest() const;
};

// The plan flown: fires each change at the first output sample where its trigger holds and moves
// the flaps from there. Holds the times the lever moved, so it is one flight's state; position()
// is a pure function of the time once the moves before it are known.
class ConfigurationSchedule {
 public:
  ConfigurationSchedule() = default;
  // travel_s: the time the flaps take from one setting to the next.
  ConfigurationSchedule(ConfigurationPlan plan, double travel_s);

  double position(double t) const;
  // Called after each output sample (time, calibrated airspeed): fires the next change if its
  // trigger holds. Returns true when the lever moved.
  bool update(double t, double cas_mps);
  // The lever's setting now (the last fired change's, or the initial one).
  int lever() const { return lever_; }

 private:
  struct Move {
    double start_s = 0.0, from = 0.0, to = 0.0, duration_s = 0.0;
  };
  ConfigurationPlan plan_;
  double travel_s_ = 1.0;
  size_t next_ = 0;
  int lever_ = 0;
  std::vector<Move> moves_;
};

}  // namespace fdi
