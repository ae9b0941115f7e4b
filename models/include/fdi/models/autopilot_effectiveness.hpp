#pragma once
// How strongly each effector moves the aircraft at a trim point, and how stiff the aircraft is on
// its own, from the aerodynamic and engine models themselves (central differences of
// rigid_body_derivative): the autopilot cancels the stiffness and divides its desired
// accelerations by the effectiveness, so that its gains are closed-loop bandwidths and carry over
// from one aircraft (or flight condition) to another.
#include <Eigen/Core>
#include <vector>

#include "fdi/models/aircraft.hpp"
#include "fdi/models/environment.hpp"
#include "fdi/models/trim.hpp"

namespace fdi {

struct ControlEffectiveness {
  double dynamic_pressure_Pa = 0.0;    // at which the numbers hold (the aerodynamic ones scale with it)
  double pitch_per_elevator = 0.0;     // d(q_dot)/d(elevator), 1/s^2 (< 0 on a conventional tail)
  Eigen::Matrix2d lateral = Eigen::Matrix2d::Zero();  // d(p_dot, r_dot) / d(aileron, rudder), 1/s^2
  double speed_per_throttle = 0.0;     // d(TAS_dot)/d(throttle) at steady thrust, all engines, m/s^2
  double pitch_per_thrust = 0.0;       // d(q_dot)/d(total thrust), 1/(s^2 N): the thrust line's moment
  double load_factor_per_alpha = 0.0;  // d(n_z)/d(alpha), 1/rad
  double alpha_rate_per_alpha = 0.0;   // d(alpha_dot)/d(alpha) = -Z_alpha (< 0): the lift's own damping, 1/s
  // Static stability: pitch acceleration per alpha (< 0 when stable), roll and yaw accelerations
  // per sideslip (dihedral effect, weathercock stability), 1/s^2.
  double pitch_per_alpha = 0.0;
  // Pitch damping, d(q_dot)/dq (< 0), 1/s: a pull-up's steady pitch rate needs elevator against it.
  double pitch_per_pitch_rate = 0.0;
  Eigen::Vector2d lateral_per_beta = Eigen::Vector2d::Zero();
  // Roll and yaw damping and their cross terms, d(p_dot, r_dot) / d(p, r), 1/s.
  Eigen::Matrix2d lateral_per_rates = Eigen::Matrix2d::Zero();
  double beta_rate_per_beta = 0.0;  // d(beta_dot)/d(beta) = Y_beta (< 0): the side force's own damping, 1/s
};

// At the trimmed state. Throws std::invalid_argument when an axis has (almost) no control: a
// law could not be normalised by it.
ControlEffectiveness control_effectiveness(const Aircraft& aircraft, const Environment& env,
                                           const TrimResult& trim);

// The numbers of another trim (`at`) as they would be at the reference trim's dynamic pressure,
// speed and density: the aerodynamic ones scale with dynamic pressure (the damping terms with
// dynamic pressure over speed), the throttle's with the engines' density lapse. What is left is
// how the aircraft itself changes between the two (the 747's flaps-20 data at M 0.25 against its
// clean cruise data at M 0.8: three times the aileron power per dynamic pressure).
ControlEffectiveness refer_to(const ControlEffectiveness& e, const TruthSample& at,
                              const TruthSample& reference, double density_lapse_exponent);

// The numbers of two schedule points mixed, (1 - w) a + w b (a's dynamic pressure).
ControlEffectiveness mix(const ControlEffectiveness& a, const ControlEffectiveness& b, double w);

// Effectiveness referred to one trim at several Mach numbers, interpolated linearly in Mach and
// held beyond the ends: the law's normalisation scheduled with Mach (gain scheduling), so that
// its bandwidths hold from lift-off to cruise. One point: that point everywhere.
class EffectivenessSchedule {
 public:
  EffectivenessSchedule() = default;
  explicit EffectivenessSchedule(ControlEffectiveness reference, double reference_mach);
  // Adds a point, unless the schedule has one within min_spacing of its Mach.
  void add(double mach, const ControlEffectiveness& referred, double min_spacing);
  ControlEffectiveness at(double mach) const;
  size_t size() const { return mach_.size(); }
  double mach(size_t i) const { return mach_[i]; }

 private:
  std::vector<double> mach_;  // increasing
  std::vector<ControlEffectiveness> eff_;
};

}  // namespace fdi
