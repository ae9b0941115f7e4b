#pragma once
// Autopilot and stability augmentation as a command source, in continuous time on the true state.
//
// Every axis is a second-order loop written as the acceleration it wants, divided by the
// aircraft's own control effectiveness at the trim point (autopilot_effectiveness.hpp), after the
// aircraft's own stiffness and damping there are cancelled; all of it scheduled with dynamic
// pressure. The gains are therefore closed-loop bandwidths and damping ratios, the same for any
// aircraft (AutopilotParams):
//   pitch   q_dot = e_ff - 2 zeta w e_dot - w^2 e - integral   -> elevator
//           e is alpha-like: a pitch-up's alpha (or load-factor) error, the altitude hold's
//           vertical-acceleration error h_ddot - h_ddot_c, h_ddot_c = (h_dot_c - h_dot) / tau_v,
//           h_dot_c = (h_ref - h) / tau_h (smoothly limited; a climb changes h_ref and the limit),
//           both as the alpha that would cause them, or the attitude error if the hold is off;
//           e_dot is alpha_dot (or q for the attitude)
//   roll    p_dot = phi_c_ddot - 2 zeta w (p - p_turn - phi_c_dot) - w^2 (phi - phi_c) - integral
//           phi_c from the heading error (heading hold) or a manoeuvre's bank
//   yaw     r_dot = -(beta_ddot wanted) + Y_beta beta_dot, on the sideslip error beta - beta_c,
//           damped on beta_dot (0 coordinated, a target in a sideslip)
//           roll and yaw accelerations -> aileron and rudder through the 2x2 inverse
//   speed   V_dot = (V_ref - V) / tau_V + integral + V_ref_dot + g (h_dot_c - h_dot_trim) / V
//           -> throttle, scheduled with the engines' density lapse
//   climb at a throttle (speed on the pitch): the throttle is set, and the pitch flies the vertical
//           speed that leaves the wanted acceleration V_dot_c = (V_ref - V) / tau_p + integral +
//           V_ref_dot to the thrust: h_dot_c = (V / g) (f_along - V_dot_c), f_along the specific
//           force along the air-relative velocity ((T - D) / m, from the truth); over the capture
//           height below the target the pitch passes to the altitude, the throttle to the speed
// V_ref is the held speed, or a speed schedule's CAS / Mach at the present altitude as a TAS
// (speed_schedule.hpp), whose rate along the climb is fed forward.
// The holds (altitude, coordination, speed) act on the motion relative to the mean air
// (mean_air_motion.hpp): V, alpha, beta and their rates without the gusts, whose lift they do
// not fight either; a manoeuvre's alpha, beta or load factor is the true one. Along a speed
// schedule the effectiveness is measured again at level trims and interpolated in Mach
// (EffectivenessSchedule): the 747's flaps-20 lift-off and clean cruise differ threefold in
// aileron power per dynamic pressure.
// Manoeuvres blend their objective in and out over their transitions (manoeuvre.hpp) and feed
// the blend's rate and acceleration forward, so the commands stay continuous and the targets are
// tracked without lag; the open-loop inputs of the flight are added to the result. Each
// integrator has a back-calculation anti-windup on the actuator (throttle) limits.
//
// The integrators are ODE states holding their surface (throttle) command; initial_state()
// chooses them so that the commands at the trim are the trim commands, and every reference is the
// trim's own, so the trimmed flight is an equilibrium of the closed loop.
#include <span>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "fdi/models/actuator.hpp"
#include "fdi/models/aircraft.hpp"
#include "fdi/models/autopilot_effectiveness.hpp"
#include "fdi/models/autopilot_params.hpp"
#include "fdi/models/command_source.hpp"
#include "fdi/models/configuration.hpp"
#include "fdi/models/control_schedule.hpp"
#include "fdi/models/environment.hpp"
#include "fdi/models/manoeuvre.hpp"
#include "fdi/models/mean_air_motion.hpp"
#include "fdi/models/speed_schedule.hpp"
#include "fdi/models/trim.hpp"

namespace fdi {

// The autopilot's states, after the aircraft's (StateLayout::commands()).
namespace autopilot_state {
inline constexpr int kElevator = 0;  // pitch integrator, as an elevator command (rad)
inline constexpr int kAileron = 1;   // roll integrator, as an aileron command (rad)
inline constexpr int kRudder = 2;    // yaw integrator, as a rudder command (rad)
inline constexpr int kThrottle = 3;  // speed integrator, as a throttle command (throttle units)
inline constexpr int kHeading = 4;   // heading reference: follows the heading during a lateral
                                     // manoeuvre, so the hold takes the heading reached (rad)
inline constexpr int kPitchSpeed = 5;  // speed-on-pitch integrator, as an acceleration (m/s^2);
                                       // tracks the energy estimate while the pitch is elsewhere
inline constexpr int kCount = 6;
}  // namespace autopilot_state

class Autopilot final : public CommandSource {
 public:
  // Throws std::invalid_argument when the params or a manoeuvre are invalid or do not fit this
  // trim (an altitude hold needs a level trim, a heading hold a wings-level one), when the
  // aircraft lacks the control authority to normalise a loop by (at the trim or at a point of the
  // gain schedule), or when no point of a climb's speed schedule can be trimmed level.
  // configuration: the flight's flap-lever plan; the gain schedule is measured in every
  // configuration the flaps pass through.
  Autopilot(const Aircraft& aircraft, const Environment& env, const TrimResult& trim,
            AutopilotParams params, std::vector<Manoeuvre> manoeuvres = {},
            std::vector<ControlInput> open_loop = {}, const ConfigurationPlan& configuration = {});

  ControlCommands commands(double t, double segment_hint, const TruthSample& truth,
                           std::span<const double> x, std::span<double> xdot) const override;
  int state_size() const override { return autopilot_state::kCount; }
  double typical_state(int i) const override;
  std::vector<double> breakpoints(double t0, double t1) const override;

  // The states at the trim: append them to TrimResult::state.
  std::vector<double> initial_state() const;

  // A point of the gain schedule without level flight (its trim failed): the neighbours'
  // effectiveness is interpolated there. A speed schedule with no point at all is refused.
  struct SkippedSchedulePoint {
    int configuration = 0;
    double altitude_m = 0.0;
    double mach = 0.0;
    std::string reason;  // the trim's error
  };
  const std::vector<SkippedSchedulePoint>& skipped_schedule_points() const { return skipped_schedule_points_; }

  const ControlEffectiveness& effectiveness() const { return eff_; }
  // The gain schedule in the trim's configuration, and in another one the flight flies.
  const EffectivenessSchedule& effectiveness_schedule() const { return effectiveness_schedule(trim_configuration_); }
  const EffectivenessSchedule& effectiveness_schedule(int configuration) const {
    return eff_schedules_[static_cast<size_t>(configuration - lowest_configuration_)];
  }
  const AutopilotParams& params() const { return p_; }

 private:
  struct PitchPlan {
    ManoeuvreWindow window;
    bool alpha = true;    // target is an alpha (rad), else a load factor
    double target = 0.0;
  };
  enum class LateralKind { bank, turn_rate, bank_to_bank, sideslip };
  struct LateralPlan {
    ManoeuvreWindow window;
    LateralKind kind = LateralKind::bank;
    double bank = 0.0;       // bank target (turn); the rate's feedforward bank (turn_rate)
    double turn_rate = 0.0;  // turn_rate: the heading reference moves at it
    double beta = 0.0;  // sideslip target
    BankToBank rolls;   // bank_to_bank
    double transition_s = 0.0;
  };
  // One reference of the vertical path: from `start`, blended in until `entry_end`.
  enum class PathKind {
    attitude,  // no altitude hold: the pitch attitude of the trim (before the first climb)
    altitude,  // the altitude hold, to altitude_m within the vertical-speed limits
    speed,     // a climb at `throttle`, pitch on the speed, then the capture of altitude_m
  };
  struct PathSegment {
    double start = 0.0, entry_end = 0.0;
    PathKind kind = PathKind::altitude;
    double altitude_m = 0.0;
    double climb_mps = 0.0, descent_mps = 0.0;  // vertical-speed limits, both > 0
    double throttle = 0.0;  // speed
    int schedule = -1;      // the speed reference: schedules_[schedule], or the trim's TAS (-1)
  };
  // What the vertical path asks at one instant, blended over the segments' transitions.
  struct PathTarget {
    double h_dot = 0.0;            // commanded vertical speed, m/s
    double speed_ref = 0.0;        // TAS of the speed loops, m/s
    double speed_ref_rate = 0.0;   // its rate, fed forward, m/s^2
    double thrust_weight = 0.0;    // the share of the throttle that is set, not on the speed
    double throttle = 0.0;         // the set throttle, times its share
  };

  // What every loop of the law reads at one instant.
  struct LawPoint {
    double V = 0.0;           // TAS, at least kMinSpeedMps
    double g = 0.0;           // gravity
    ControlEffectiveness e;   // at this Mach, referred to the trim's dynamic pressure and speed
    Eigen::Matrix2d lateral_inverse;
    double lift_damping = 0.0, side_force_damping = 0.0;  // counted part of the natural damping
    double qbar_ratio = 0.0;  // dynamic pressure over the effectiveness's (bounded below)
    Vec3 rates, rates_turn;   // body rates relative to the local level frame; a coordinated turn's
    double sphi = 0.0, cos_phi = 0.0, cphi = 0.0, sth = 0.0, cth = 0.0;  // cphi: bounded cos(phi)
    double h_dot = 0.0;       // vertical speed
    MeanAirMotion air;        // the motion relative to the mean air
    PathTarget path;          // what the vertical path asks
  };
  // The pitch loop's alpha-like error, its rate, feedforward and integrand.
  struct PitchError {
    double error = 0.0, rate = 0.0, feedforward = 0.0, integrand = 0.0;
    double alpha_like_rate = 0.0;  // the alpha rate the lift damps
    // The basic mode's: the weight of the vertical-acceleration law, the integral's rate.
    double path_weight = 0.0, integral_rate = 0.0;
  };
  // The lateral loops' references and the sideslip they are compared with.
  struct LateralCommand {
    double bank = 0.0, bank_rate = 0.0, bank_acc = 0.0;
    double beta = 0.0, beta_rate = 0.0, beta_acc = 0.0;
    double beta_measured = 0.0, beta_measured_rate = 0.0;  // mean-air, or true in a sideslip
    double heading_ref_rate = 0.0;
  };

  // The law without the open-loop inputs; `extra` (those inputs) only enters the anti-windup,
  // which must see the total command the actuator clips. The pitch, lateral and speed loops in
  // turn, each writing its integrators' rates into xdot.
  ControlCommands law(double t, double hint, const TruthSample& s, std::span<const double> x,
                      std::span<double> xdot, const ControlCommands& extra) const;
  LawPoint law_point(double t, const TruthSample& s, std::span<const double> x) const;
  PitchError pitch_base_error(double t, const TruthSample& s, const LawPoint& k) const;
  PitchError pitch_error(double t, double hint, const TruthSample& s, const LawPoint& k) const;
  // Returns the elevator command.
  double pitch_loop(double t, double hint, const TruthSample& s, const LawPoint& k, std::span<const double> x,
                    std::span<double> xdot, const ControlCommands& extra) const;
  LateralCommand lateral_command(double t, double hint, const TruthSample& s, const LawPoint& k,
                                 std::span<const double> x) const;
  // Writes the aileron and rudder commands into c.
  void lateral_loop(double t, double hint, const TruthSample& s, const LawPoint& k, std::span<const double> x,
                    std::span<double> xdot, const ControlCommands& extra, ControlCommands& c) const;
  // Returns every engine's throttle command.
  double speed_loop(const TruthSample& s, const LawPoint& k, std::span<const double> x, std::span<double> xdot,
                    const ControlCommands& extra) const;
  // The vertical path's segments (path_, schedules_) from the climbs; the manoeuvres' pitch and
  // lateral plans. Both refuse what the aircraft or the autopilot cannot fly.
  void plan_path(const TrimResult& trim);
  void plan_manoeuvres(const Aircraft& ac, const TrimResult& trim);
  // The gain schedule: eff_ at the trim, and level trims along each speed schedule of the path.
  void schedule_effectiveness(const Aircraft& ac, const Environment& env, const TrimResult& ref,
                              const ConfigurationPlan& plan);
  // The schedule's effectiveness at a configuration's position and a Mach number.
  ControlEffectiveness effectiveness_at(double configuration, double mach) const;
  // The level trims along one speed schedule between two altitudes.
  int schedule_segment(int configuration, const Aircraft& ac, const Environment& env, const TrimResult& ref, const SpeedSchedule& sched,
                        double from_m, double to_m);
  // tas_mean: the airspeed relative to the mean air (mean_air_motion.hpp), which the speed loops
  // hold.
  PathTarget path_target(double t, const TruthSample& s, double tas_mean, double pitch_speed_integral) const;
  PathTarget segment_target(const PathSegment& seg, const TruthSample& s, double tas_mean,
                            double pitch_speed_integral) const;

  // The elevator that carries the flaps' own pitching moment while the configuration is away
  // from the trim's: 0 at the trim's configuration.
  double configuration_elevator(const TruthSample& s, const LawPoint& k, double elevator) const;

  AutopilotParams p_;
  ControlEffectiveness eff_;  // at the trim
  // The law's own copy of the aircraft's aerodynamics, for the flaps' pitching moment; only for
  // a flight that moves the flap lever.
  std::shared_ptr<const AeroModel> aero_;
  // The law's normalisation by Mach: eff_ alone, or with points along a speed schedule.
  std::vector<EffectivenessSchedule> eff_schedules_;  // lowest_configuration_ upwards
  int lowest_configuration_ = 0, trim_configuration_ = 0, configuration_count_ = 1;
  bool each_segment_needs_a_point_ = true;
  std::vector<SkippedSchedulePoint> skipped_schedule_points_;
  Eigen::Matrix2d lateral_inverse_;  // at the trim
  ControlSchedule open_loop_;  // increments only (zero base)
  std::vector<PitchPlan> pitch_plans_;
  std::vector<LateralPlan> lateral_plans_;
  std::vector<PathSegment> path_;
  std::vector<SpeedSchedule> schedules_;
  AtmosphereOffsets air_;  // the schedules' CAS and Mach as TAS, in the flight's atmosphere
  AtmosphereProfile air_profile_;  // ... with its offsets by altitude
  WindProfile wind_;       // the mean wind: the holds act on the motion relative to it
  std::vector<Manoeuvre> manoeuvres_;
  ActuatorParams elevator_, aileron_, rudder_;
  double throttle_min_ = 0.0, throttle_max_ = 1.0;
  double density_lapse_exponent_ = 0.0;  // of the thrust, to schedule the autothrottle
  int engine_count_ = 0;
  double gravity_ = kStandardGravity;
  // The trim: references and the commands the law starts from.
  TruthSample trim_truth_;
  Vec3 trim_rates_;  // body rates relative to the local level frame
  ControlCommands trim_commands_;
  double speed_ref_ = 0.0, vertical_speed_trim_ = 0.0;
  double vertical_acceleration_trim_ = 0.0;  // the estimate's bias at the trim (0 on a flat Earth)
};

}  // namespace fdi
