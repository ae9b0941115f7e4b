#include "fdi/models/autopilot.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "fdi/models/lateral_allocation.hpp"
#include "fdi/models/mean_air_motion.hpp"

namespace fdi {
namespace {

namespace as = autopilot_state;

// Guards of the normalisation far from the trim: the effectiveness scales with dynamic pressure,
// but a law divided by a vanishing one would command unbounded surfaces.
constexpr double kMinDynamicPressureRatio = 0.25;
constexpr double kMinSpeedMps = 1.0;
// The coordinated-turn feedforward uses tan(phi); beyond 78 deg of bank it is held there.
constexpr double kMinCosBank = 0.2;
// A level trim climbs by less than this (the trim solves to ~1e-12).
constexpr double kLevelPathAngleRad = 1e-6;
constexpr double kWingsLevelTurnRateRadps = 1e-6;
constexpr double kMinDampingFraction = 0.2;
// The gain schedule along a speed schedule: a point per this growth of the Mach, found on this
// grid of altitudes.
constexpr double kScheduleMachStep = 0.04;
constexpr double kScheduleAltitudeStepM = 100.0;

double wrap_angle(double a) { return std::remainder(a, 2.0 * kPi); }

// limit * u / (1 + u^4)^(1/4), u = x / limit: slope 1 at 0, the limit far from it, smooth (no kink
// in the state for the integrator to stumble on), and a sharper knee than tanh, so that a climb
// at a vertical speed flies that speed until close to its target.
double smooth_limit(double x, double limit) {
  const double u = x / limit, u2 = u * u;
  return limit * u / std::sqrt(std::sqrt(1.0 + u2 * u2));
}

// Back-calculation: pulls the integrator back by what the limits clip, so that it does not
// wind up while a surface or the throttle sits on its stop.
double clipped(double command, double lo, double hi) { return std::clamp(command, lo, hi) - command; }

// d^2h/dt^2 from the specific force (flat Earth: exact; a rotating Earth adds Coriolis and
// centripetal terms, constant along a steady flight, which the trim bias removes).
double vertical_acceleration(const TruthSample& s, double sphi, double cphi, double sth, double cth, double g) {
  const Vec3& f = s.f_cg_body;
  const double f_down = -sth * f.x() + sphi * cth * f.y() + cphi * cth * f.z();
  return -f_down - g;
}

// The airspeed rate the specific force along the air-relative velocity gives at the present
// vertical speed, as if the air were still: d(V)/dt = f . v_air / V - g h_dot / V. Its departure
// from the true rate (shear, gusts) is left to an integrator: the gusts' part is noise.
double still_air_acceleration(const TruthSample& s, double V, double g) {
  return s.f_cg_body.dot(s.v_air_body_mps) / V + g * s.v_ned_mps.z() / V;
}

// The lift damps alpha on its own (alpha_dot = q - Z_alpha alpha), the side force beta: the law
// counts it, but never for more than 4/5 of the damping it asks.
double counted_damping(double natural, const LoopGains& g) {
  return std::min(natural, (1.0 - kMinDampingFraction) * 2.0 * g.damping * g.bandwidth_radps);
}

[[noreturn]] void refuse(const std::string& what) { throw std::invalid_argument("autopilot: " + what); }

}  // namespace

Autopilot::Autopilot(const Aircraft& ac, const Environment& env, const TrimResult& trim,
                     AutopilotParams params, std::vector<Manoeuvre> manoeuvres,
                     std::vector<ControlInput> open_loop)
    : p_(params),
      eff_(control_effectiveness(ac, env, trim)),
      lateral_inverse_(eff_.lateral.inverse()),
      open_loop_(ControlCommands{}, std::move(open_loop), ac.engine_count()),
      manoeuvres_(std::move(manoeuvres)),
      elevator_(ac.params().elevator),
      aileron_(ac.params().aileron),
      rudder_(ac.params().rudder),
      throttle_min_(ac.engine(0).throttle_min),
      throttle_max_(ac.engine(0).throttle_max),
      density_lapse_exponent_(ac.engine(0).density_lapse_exponent),
      engine_count_(ac.engine_count()),
      gravity_(env.gravity_mps2),
      trim_truth_(trim.truth),
      trim_rates_(trim.truth.omega_body - trim.truth.navigation_rate_body),
      trim_commands_(trim.commands),
      speed_ref_(trim.tas_mps),
      vertical_speed_trim_(-trim.truth.v_ned_mps.z()) {
  {
    const TruthSample& t0 = trim.truth;
    const double g = t0.gravity_mps2 > 0.0 ? t0.gravity_mps2 : gravity_;
    vertical_acceleration_trim_ = vertical_acceleration(t0, std::sin(t0.phi), std::cos(t0.phi),
                                                        std::sin(t0.theta), std::cos(t0.theta), g);
  }
  std::string why;
  if (!p_.is_valid(&why)) refuse(why);
  if (p_.altitude_hold && !(std::abs(vertical_speed_trim_) <= kLevelPathAngleRad * speed_ref_))
    refuse("the altitude hold needs a level trim (the trim's path angle is not 0)");
  if (p_.heading_hold && !(std::abs(trim.truth.psi_dot) <= kWingsLevelTurnRateRadps))
    refuse("the heading hold needs a wings-level trim (the trim is a turn)");
  for (int e = 1; e < engine_count_; ++e)
    if (ac.engine(e).throttle_min != throttle_min_ || ac.engine(e).throttle_max != throttle_max_)
      refuse("the autothrottle drives every engine alike: they need the same throttle range");

  for (size_t i = 0; i < manoeuvres_.size(); ++i)
    if (!manoeuvre_is_valid(manoeuvres_[i], p_, &why))
      refuse(fmt::format("manoeuvre {} ({}): {}", i, manoeuvre_name(manoeuvres_[i]), why));
  if (const auto o = find_manoeuvre_overlap(manoeuvres_, p_))
    refuse(fmt::format("manoeuvre {} ({}) starts before manoeuvre {} ({}) ends at {:g} s", o->second,
                       manoeuvre_name(manoeuvres_[o->second]), o->first,
                       manoeuvre_name(manoeuvres_[o->first]), o->first_end));

  air_ = env.atmosphere;
  air_profile_ = env.atmosphere_profile;
  wind_ = env.wind;
  plan_path(trim);
  schedule_effectiveness(ac, env, trim);

  plan_manoeuvres(ac, trim);
}

void Autopilot::plan_path(const TrimResult& trim) {
  // The vertical path's references in time order: the trim altitude (or attitude), then each
  // climb's target.
  const double hold_mps = speed_ref_ * std::sin(p_.max_path_angle_rad);
  path_.push_back({-1.0, -1.0, p_.altitude_hold ? PathKind::altitude : PathKind::attitude,
                   trim.truth.altitude_m, hold_mps, hold_mps});
  std::vector<const Climb*> climbs;
  for (const Manoeuvre& m : manoeuvres_)
    if (const auto* c = std::get_if<Climb>(&m)) climbs.push_back(c);
  std::sort(climbs.begin(), climbs.end(),
            [](const Climb* a, const Climb* b) { return a->start_s < b->start_s; });
  for (const Climb* c : climbs) {
    // A climb at a throttle brings its own capture; the others end in the altitude hold's.
    if (!c->throttle && !p_.altitude_hold)
      refuse("a climb needs the altitude hold (it captures the target altitude)");
    if (c->throttle && !(*c->throttle >= throttle_min_ && *c->throttle <= throttle_max_))
      refuse(fmt::format("the climb at {:g} s asks for throttle {:g}, outside the engines' range [{:g}, {:g}]",
                         c->start_s, *c->throttle, throttle_min_, throttle_max_));
    const double rate = c->throttle ? 1.0
                        : c->vertical_speed_mps ? *c->vertical_speed_mps
                                                : speed_ref_ * std::sin(*c->gamma_rad);
    const double from = path_.back().altitude_m;
    // A climb at a throttle may continue the one before it to the same target (a thrust change).
    if (c->throttle ? c->target_altitude_m < from : (rate > 0) != (c->target_altitude_m > from))
      refuse(fmt::format("the climb at {:g} s {} to {:g} m from the held {:g} m", c->start_s,
                         rate > 0 ? "climbs" : "descends", c->target_altitude_m, from));
    const ManoeuvreWindow w = manoeuvre_window(Manoeuvre(*c), p_);
    PathSegment seg{w.start, w.entry_end, c->throttle ? PathKind::speed : PathKind::altitude,
                    c->target_altitude_m, rate > 0 ? rate : hold_mps, rate > 0 ? hold_mps : -rate};
    seg.throttle = c->throttle.value_or(0.0);
    seg.schedule = path_.back().schedule;  // a schedule holds until another replaces it
    if (c->speeds) {
      std::string why_not;
      if (!c->speeds->is_valid(&why_not)) refuse(fmt::format("the climb at {:g} s: {}", c->start_s, why_not));
      ScheduledSpeed v;
      if (!scheduled_tas(*c->speeds, air_, air_profile_, c->target_altitude_m, v))
        refuse(fmt::format("the climb at {:g} s: its speed schedule is outside the atmosphere model at {:g} m",
                           c->start_s, c->target_altitude_m));
      schedules_.push_back(*c->speeds);
      seg.schedule = static_cast<int>(schedules_.size()) - 1;
    }
    path_.push_back(seg);
  }

}

void Autopilot::plan_manoeuvres(const Aircraft& ac, const TrimResult& trim) {
  for (const Manoeuvre& m : manoeuvres_) {
    const ManoeuvreWindow w = manoeuvre_window(m, p_);
    if (const auto* x = std::get_if<PitchUp>(&m)) {
      if (x->target_alpha_rad && !(*x->target_alpha_rad < ac.aero().alpha_max()))
        refuse(fmt::format("the pitch-up at {:g} s asks for alpha {:.2f} deg, at or beyond the "
                           "model's stall {:.2f} deg",
                           x->start_s, *x->target_alpha_rad * kRadToDeg, ac.aero().alpha_max() * kRadToDeg));
      pitch_plans_.push_back({w, x->target_alpha_rad.has_value(),
                              x->target_alpha_rad ? *x->target_alpha_rad : *x->target_load_factor});
    } else if (const auto* s = std::get_if<Sideslip>(&m)) {
      // Wings level in a steady sideslip, aileron and rudder balance its roll and yaw moments
      // (linear estimate from the trim point): beyond their stops the law would lose the wings.
      const Eigen::Vector2d need =
          -lateral_inverse_ * eff_.lateral_per_beta * (s->target_beta_rad - trim.truth.beta);
      const double aileron = trim.commands.surfaces.aileron + need.x();
      const double rudder = trim.commands.surfaces.rudder + need.y();
      auto check = [&](const char* what, double v, const ActuatorParams& a) {
        if (v < a.min_rad || v > a.max_rad)
          refuse(fmt::format("the sideslip at {:g} s ({:g} deg) needs {} {:.1f} deg to hold the wings "
                             "level, beyond its limits [{:g}, {:g}] deg",
                             s->start_s, s->target_beta_rad * kRadToDeg, what, v * kRadToDeg,
                             a.min_rad * kRadToDeg, a.max_rad * kRadToDeg));
      };
      check("aileron", aileron, aileron_);
      check("rudder", rudder, rudder_);
      LateralPlan lp;
      lp.window = w;
      lp.kind = LateralKind::sideslip;
      lp.beta = s->target_beta_rad;
      lateral_plans_.push_back(lp);
    } else if (const auto* t = std::get_if<Turn>(&m)) {
      LateralPlan lp;
      lp.window = w;
      if (t->bank_rad) {
        lp.kind = LateralKind::bank;
        lp.bank = *t->bank_rad;
      } else {
        // A turn rate: the heading reference turns at it, and the bank of a coordinated level
        // turn at the held speed is fed forward; the heading hold trims what that misses.
        lp.kind = LateralKind::turn_rate;
        lp.turn_rate = *t->turn_rate_radps;
        lp.bank = std::atan(speed_ref_ * lp.turn_rate / gravity_);
      }
      lateral_plans_.push_back(lp);
    } else if (const auto* b = std::get_if<BankToBank>(&m)) {
      LateralPlan lp;
      lp.window = w;
      lp.kind = LateralKind::bank_to_bank;
      lp.rolls = *b;
      lp.transition_s = manoeuvre_transition(m, p_);
      lateral_plans_.push_back(lp);
    }
  }
}

void Autopilot::schedule_effectiveness(const Aircraft& ac, const Environment& env, const TrimResult& ref) {
  eff_schedule_ = EffectivenessSchedule(eff_, ref.truth.mach);
  // Along each speed schedule, level trims at its speed wherever its Mach has grown by
  // kScheduleMachStep since the last point, and at its target.
  double from = ref.truth.altitude_m;
  for (const PathSegment& seg : path_) {
    if (seg.schedule >= 0 && seg.kind != PathKind::attitude)
      schedule_segment(ac, env, ref, schedules_[static_cast<size_t>(seg.schedule)], from, seg.altitude_m);
    from = seg.altitude_m;
  }
}

void Autopilot::schedule_segment(const Aircraft& ac, const Environment& env, const TrimResult& ref,
                                 const SpeedSchedule& sched, double from_m, double to_m) {
  const double lo = std::min(from_m, to_m), hi = std::max(from_m, to_m);
  const int n = std::max(1, static_cast<int>(std::ceil((hi - lo) / kScheduleAltitudeStepM)));
  double last_mach = -1.0;
  int trimmed = 0;
  double mach_lo = std::numeric_limits<double>::infinity(), mach_hi = -mach_lo;
  std::string last_error = "no point of it lies in the atmosphere model";
  for (int i = 0; i <= n; ++i) {
    const double h = lo + (hi - lo) * i / n;
    ScheduledSpeed v;
    AirState air;
    if (!scheduled_tas(sched, air_, air_profile_, h, v) || !atmosphere(h, air_profile_.at(h, air_), air))
      continue;
    const double mach = v.tas_mps / air.a_mps;
    mach_lo = std::min(mach_lo, mach);
    mach_hi = std::max(mach_hi, mach);
    if (i < n && mach - last_mach < kScheduleMachStep) continue;
    TrimRequest rq;
    rq.altitude_m = h;
    rq.tas_mps = v.tas_mps;
    rq.heading_rad = ref.truth.psi;
    try {
      const TrimResult t = trim(ac, env, rq);
      eff_schedule_.add(t.truth.mach,
                        refer_to(control_effectiveness(ac, env, t), t.truth, ref.truth, density_lapse_exponent_),
                        0.5 * kScheduleMachStep);
      last_mach = mach;
      ++trimmed;
    } catch (const TrimError& e) {
      // No level flight there: the neighbours' numbers are interpolated (the schedule holds its
      // end points beyond them), and the point is reported.
      skipped_schedule_points_.push_back({h, mach, e.what()});
      last_error = e.what();
    }
  }
  // Without a single point the loops would keep the trim's effectiveness all along the climb,
  // the very mismatch the schedule is there to remove.
  if (trimmed == 0)
    refuse(fmt::format("no level trim along the speed schedule from {:.0f} to {:.0f} m (Mach {:.3f} to {:.3f}) "
                       "for its gain schedule; the last trim said: {}",
                       lo, hi, mach_lo, mach_hi, last_error));
}

Autopilot::PathTarget Autopilot::segment_target(const PathSegment& seg, const TruthSample& s, double tas_mean,
                                                double pitch_speed_integral) const {
  PathTarget r;
  const double h = s.altitude_m, h_dot = -s.v_ned_mps.z();
  const double V = std::max(s.tas_mps, kMinSpeedMps);
  r.speed_ref = speed_ref_;
  ScheduledSpeed sched;
  if (seg.schedule >= 0 && scheduled_tas(schedules_[static_cast<size_t>(seg.schedule)], air_, air_profile_, h, sched)) {
    r.speed_ref = sched.tas_mps;
    r.speed_ref_rate = sched.tas_per_m * h_dot;
  }
  const double dh = seg.altitude_m - h;
  switch (seg.kind) {
    case PathKind::attitude: r.h_dot = vertical_speed_trim_; break;
    case PathKind::altitude:
      r.h_dot = smooth_limit(dh / p_.altitude_time_constant_s, dh >= 0 ? seg.climb_mps : seg.descent_mps);
      break;
    case PathKind::speed: {
      const double g = s.gravity_mps2 > 0.0 ? s.gravity_mps2 : gravity_;
      // The vertical speed that leaves the wanted acceleration to the present thrust minus drag.
      const double v_dot_cmd =
          (r.speed_ref - tas_mean) / p_.pitch_speed_time_constant_s + pitch_speed_integral + r.speed_ref_rate;
      const double on_speed = h_dot + V / g * (still_air_acceleration(s, V, g) - v_dot_cmd);
      // The capture: the altitude hold's law at the present speed's vertical-speed limit.
      const double limit = V * std::sin(p_.max_path_angle_rad);
      const double on_altitude = smooth_limit(dh / p_.altitude_time_constant_s, limit);
      const double w = blend(h, seg.altitude_m - p_.capture_height_m, seg.altitude_m - 0.2 * p_.capture_height_m);
      r.h_dot = (1.0 - w) * on_speed + w * on_altitude;
      r.thrust_weight = 1.0 - w;
      r.throttle = (1.0 - w) * seg.throttle;
      break;
    }
  }
  return r;
}

Autopilot::PathTarget Autopilot::path_target(double t, const TruthSample& s, double tas_mean,
                                             double pitch_speed_integral) const {
  size_t k = 0;
  while (k + 1 < path_.size() && t > path_[k + 1].start) ++k;
  const PathTarget now = segment_target(path_[k], s, tas_mean, pitch_speed_integral);
  if (k == 0 || !(t < path_[k].entry_end)) return now;
  const PathTarget before = segment_target(path_[k - 1], s, tas_mean, pitch_speed_integral);
  const double w = blend(t, path_[k].start, path_[k].entry_end);
  const double w_rate = blend_rate(t, path_[k].start, path_[k].entry_end);
  PathTarget r;
  r.h_dot = (1.0 - w) * before.h_dot + w * now.h_dot;
  r.speed_ref = (1.0 - w) * before.speed_ref + w * now.speed_ref;
  r.speed_ref_rate = (1.0 - w) * before.speed_ref_rate + w * now.speed_ref_rate +
                     w_rate * (now.speed_ref - before.speed_ref);
  r.thrust_weight = (1.0 - w) * before.thrust_weight + w * now.thrust_weight;
  r.throttle = (1.0 - w) * before.throttle + w * now.throttle;
  return r;
}

Autopilot::LawPoint Autopilot::law_point(double t, const TruthSample& s, std::span<const double> x) const {
  LawPoint k;
  k.V = std::max(s.tas_mps, kMinSpeedMps);
  // The effectiveness at this Mach, referred to the trim's dynamic pressure and speed (the
  // scheduling below takes it from there).
  k.e = eff_schedule_.at(s.mach);
  k.lateral_inverse = k.e.lateral.inverse();
  k.lift_damping = counted_damping(-k.e.alpha_rate_per_alpha, p_.pitch);
  k.side_force_damping = counted_damping(-k.e.beta_rate_per_beta, p_.yaw);
  k.qbar_ratio = std::max(s.dynamic_pressure_Pa / k.e.dynamic_pressure_Pa, kMinDynamicPressureRatio);
  k.g = s.gravity_mps2 > 0.0 ? s.gravity_mps2 : gravity_;
  // Rates relative to the local level frame (on a rotating Earth the gyros also sense the Earth
  // and transport rates, which no damper should oppose).
  k.rates = s.omega_body - s.navigation_rate_body;
  // Body rates of a coordinated level turn at the present bank (psi_dot = g tan(phi) / V): the
  // rate dampers must not fight a turn.
  k.sphi = std::sin(s.phi);
  k.cos_phi = std::cos(s.phi);
  k.cphi = std::max(k.cos_phi, kMinCosBank);
  k.sth = std::sin(s.theta);
  k.cth = std::cos(s.theta);
  const double turn_rate = k.g * k.sphi / (k.cphi * k.V);
  k.rates_turn = Vec3(-turn_rate * k.sth, turn_rate * k.sphi * k.cth, turn_rate * k.cphi * k.cth);
  k.h_dot = -s.v_ned_mps.z();
  k.air = mean_air_motion(s, wind_.at(s.altitude_m));
  k.path = path_target(t, s, k.air.tas_mps, x[as::kPitchSpeed]);
  return k;
}

ControlCommands Autopilot::law(double t, double hint, const TruthSample& s, std::span<const double> x,
                               std::span<double> xdot, const ControlCommands& extra) const {
  const LawPoint k = law_point(t, s, x);
  ControlCommands c;
  c.surfaces.elevator = pitch_loop(t, hint, s, k, x, xdot, extra);
  lateral_loop(t, hint, s, k, x, xdot, extra, c);
  const double throttle = speed_loop(s, k, x, xdot, extra);
  for (int e = 0; e < engine_count_; ++e) c.throttle[static_cast<size_t>(e)] = throttle;
  return c;
}

// ---- Pitch. An alpha-like error e (rad) and its rate, blended from the basic mode to a
// manoeuvre's. The altitude hold asks for a vertical acceleration, and a pitch-up may ask for
// a load factor: their errors count as the alpha error that would cause them. The rate is
// alpha_dot for these (a pull-up or a turn needs a steady pitch rate, which a pitch-rate damper
// would oppose with a steady error), the pitch rate for the attitude hold; the blend's own
// slope is part of it, so that a ramp of the target is followed without a lag.
Autopilot::PitchError Autopilot::pitch_base_error(double t, const TruthSample& s, const LawPoint& k) const {
  const double e_attitude = s.theta - trim_truth_.theta, rate_attitude = k.rates.y() - k.rates_turn.y();
  // The weight of the vertical-acceleration law: 1 with the altitude hold, else it blends in
  // with the first climb (which brings its own capture) from the attitude hold.
  double w_path = 1.0, w_path_rate = 0.0, w_path_acc = 0.0;
  if (!p_.altitude_hold) {
    w_path = 0.0;
    if (path_.size() > 1) {
      const PathSegment& first = path_[1];
      w_path = blend(t, first.start, first.entry_end);
      w_path_rate = blend_rate(t, first.start, first.entry_end);
      w_path_acc = blend_acceleration(t, first.start, first.entry_end);
    }
  }
  PitchError b;
  b.error = e_attitude;
  b.rate = rate_attitude;
  b.feedforward = 0.0;
  b.path_weight = w_path;
  if (w_path > 0.0) {
    const double h_ddot =
        vertical_acceleration(s, k.sphi, k.cos_phi, k.sth, k.cth, k.g) - vertical_acceleration_trim_;
    const double a_max = p_.max_vertical_acceleration_g * k.g;
    const double h_ddot_cmd = smooth_limit((k.path.h_dot - k.h_dot) / p_.vertical_speed_time_constant_s, a_max);
    // Less the lift of the gusts' alpha: the path is flown relative to the mean air (its rate too).
    const double e_path = (h_ddot - h_ddot_cmd) / (k.g * k.cphi * k.e.load_factor_per_alpha * k.qbar_ratio) -
                          (s.alpha - k.air.alpha);
    b.error = (1.0 - w_path) * e_attitude + w_path * e_path;
    b.rate = (1.0 - w_path) * rate_attitude + w_path * k.air.alpha_dot + w_path_rate * (e_path - e_attitude);
    b.feedforward = -w_path_acc * (e_path - e_attitude);
  }
  // The altitude hold integrates its error more slowly than a manoeuvre: the vertical-speed loop
  // around it would otherwise see the integrator's lag.
  b.integral_rate = (1.0 - w_path) / p_.pitch.integral_time_s + w_path / p_.path_integral_time_s;
  b.integrand = b.error * b.integral_rate;
  b.alpha_like_rate = w_path * k.air.alpha_dot;  // the alpha rate the lift damps
  return b;
}

Autopilot::PitchError Autopilot::pitch_error(double t, double hint, const TruthSample& s, const LawPoint& k) const {
  const PitchError base = pitch_base_error(t, s, k);
  for (const PitchPlan& pp : pitch_plans_) {
    if (!pp.window.contains(hint)) continue;
    const double w = pp.window.weight(t), w_rate = pp.window.weight_rate(t);
    const double w_acc = pp.window.weight_acceleration(t);
    const double n = -s.f_cg_body.z() / k.g;
    const double n_alpha = k.e.load_factor_per_alpha * k.qbar_ratio;
    const double e_m = pp.alpha ? s.alpha - pp.target : (n - pp.target) / n_alpha;
    // A load factor also changes with the dynamic pressure (n ~ qbar alpha): its rate counts the
    // speed's change too, or a pull-up that bleeds speed would hold a steady error.
    const double rate_m = pp.alpha ? s.alpha_dot : s.alpha_dot + n * 2.0 * s.tas_dot / k.V / n_alpha;
    PitchError m = base;
    m.error = (1.0 - w) * base.error + w * e_m;
    m.rate = (1.0 - w) * base.rate + w * rate_m + w_rate * (e_m - base.error);
    // The blended error at a blended rate: tracking the blend well, the integrand is 0.
    m.integrand = m.error * ((1.0 - w) * base.integral_rate + w / p_.pitch.integral_time_s);
    m.alpha_like_rate = (1.0 - w) * base.path_weight * k.air.alpha_dot + w * s.alpha_dot;
    m.feedforward = (1.0 - w) * base.feedforward - w_acc * (e_m - base.error);
    return m;
  }
  return base;
}

double Autopilot::pitch_loop(double t, double hint, const TruthSample& s, const LawPoint& k,
                             std::span<const double> x, std::span<double> xdot, const ControlCommands& extra) const {
  const PitchError pe = pitch_error(t, hint, s, k);
  const ControlEffectiveness& e = k.e;
  const double k_pitch = p_.pitch.bandwidth_radps * p_.pitch.bandwidth_radps;
  // alpha_dot = q - Z_alpha alpha: the pitch acceleration that gives the asked alpha_ddot is
  // larger by Z_alpha alpha_dot (the lift's own damping of alpha is not counted twice).
  const double q_dot = -2.0 * p_.pitch.damping * p_.pitch.bandwidth_radps * pe.rate - k_pitch * pe.error +
                       pe.feedforward + k.lift_damping * pe.alpha_like_rate;
  const double b_pitch = e.pitch_per_elevator * k.qbar_ratio;
  // The aircraft's own pitch stiffness and damping are cancelled (the elevator then carries the
  // trim change of a new alpha, and the pitch rate of a pull-up, at once, not through the
  // integrator), and so is the moment of the thrust line (the autothrottle would pitch the
  // aircraft).
  // Scheduling: the aerodynamic moments scale with dynamic pressure (the damping with dynamic
  // pressure over speed), the thrust moment does not: at a lower dynamic pressure the trim thrust
  // itself pitches the aircraft more than the trim elevator balanced.
  double thrust_excess = 0.0;
  for (int i = 0; i < engine_count_; ++i)
    thrust_excess += s.thrust_N[static_cast<size_t>(i)] - k.qbar_ratio * trim_truth_.thrust_N[static_cast<size_t>(i)];
  const double natural_q_dot =
      (e.pitch_per_alpha * (k.air.alpha - trim_truth_.alpha) +
       e.pitch_per_pitch_rate * speed_ref_ / k.V * (k.rates.y() - trim_rates_.y())) * k.qbar_ratio +
      e.pitch_per_thrust * thrust_excess;
  const double elevator = x[as::kElevator] + (q_dot - natural_q_dot) / b_pitch;
  xdot[as::kElevator] =
      -k_pitch * pe.integrand / b_pitch +
      clipped(elevator + extra.surfaces.elevator, elevator_.min_rad, elevator_.max_rad) / p_.anti_windup_time_s;
  return elevator;
}

// ---- Roll and yaw: bank and sideslip commands with their rates, blended the same way.
Autopilot::LateralCommand Autopilot::lateral_command(double t, double hint, const TruthSample& s, const LawPoint& k,
                                                     std::span<const double> x) const {
  const double heading_error = wrap_angle(x[as::kHeading] - s.psi);
  const double bank_base =
      p_.heading_hold
          ? smooth_limit(k.V * heading_error / (k.g * p_.heading_time_constant_s), p_.max_bank_rad)
          : trim_truth_.phi;
  LateralCommand c;
  c.bank = bank_base;
  c.beta = trim_truth_.beta;
  // Coordination holds the sideslip to the mean air; a sideslip manoeuvre's target is the true one.
  c.beta_measured = k.air.beta;
  c.beta_measured_rate = k.air.beta_dot;
  for (const LateralPlan& lp : lateral_plans_) {
    if (!lp.window.contains(hint)) continue;
    const double w = lp.window.weight(t), w_rate = lp.window.weight_rate(t);
    const double w_acc = lp.window.weight_acceleration(t);
    double bank_m = 0.0, bank_m_rate = 0.0, bank_m_acc = 0.0, beta_m = trim_truth_.beta;  // sideslip: wings level
    switch (lp.kind) {
      case LateralKind::bank: bank_m = lp.bank; break;
      case LateralKind::turn_rate:
        bank_m = bank_base + lp.bank;
        c.heading_ref_rate = w * lp.turn_rate;
        break;
      case LateralKind::bank_to_bank:
        bank_m = bank_to_bank_command(lp.rolls, lp.transition_s, t);
        bank_m_rate = bank_to_bank_rate(lp.rolls, lp.transition_s, t);
        bank_m_acc = bank_to_bank_acceleration(lp.rolls, lp.transition_s, t);
        break;
      case LateralKind::sideslip: beta_m = lp.beta; break;
    }
    // The heading reference follows the heading while a manoeuvre holds the lateral axis (the
    // hold takes the heading reached), or turns at a turn's rate.
    if (lp.kind != LateralKind::turn_rate) c.heading_ref_rate = w * s.psi_dot;
    c.bank = (1.0 - w) * bank_base + w * bank_m;
    c.bank_rate = w_rate * (bank_m - bank_base) + w * bank_m_rate;
    c.bank_acc = w_acc * (bank_m - bank_base) + 2.0 * w_rate * bank_m_rate + w * bank_m_acc;
    c.beta = (1.0 - w) * trim_truth_.beta + w * beta_m;
    c.beta_rate = w_rate * (beta_m - trim_truth_.beta);
    c.beta_acc = w_acc * (beta_m - trim_truth_.beta);
    if (lp.kind == LateralKind::sideslip) {
      c.beta_measured = (1.0 - w) * k.air.beta + w * s.beta;
      c.beta_measured_rate = (1.0 - w) * k.air.beta_dot + w * s.beta_dot + w_rate * (s.beta - k.air.beta);
    }
    break;
  }
  return c;
}

void Autopilot::lateral_loop(double t, double hint, const TruthSample& s, const LawPoint& k,
                             std::span<const double> x, std::span<double> xdot, const ControlCommands& extra,
                             ControlCommands& c) const {
  const LateralCommand lc = lateral_command(t, hint, s, k, x);
  const ControlEffectiveness& e = k.e;
  // Roll: bank error, damped on the roll rate (about the turn's own). Yaw: sideslip error, damped
  // on beta_dot like alpha in pitch (a steady sideslip or turn needs a steady yaw rate); with
  // beta_dot ~ -r + Y_beta beta, the yaw acceleration for a wanted beta_ddot is minus it, plus
  // Y_beta beta_dot.
  const double k_roll = p_.roll.bandwidth_radps * p_.roll.bandwidth_radps;
  const double k_yaw = p_.yaw.bandwidth_radps * p_.yaw.bandwidth_radps;
  const double e_roll = s.phi - lc.bank;
  const double e_yaw = lc.beta_measured - lc.beta;
  const Eigen::Vector2d accel(
      lc.bank_acc - 2.0 * p_.roll.damping * p_.roll.bandwidth_radps * (k.rates.x() - k.rates_turn.x() - lc.bank_rate) -
          k_roll * e_roll,
      -lc.beta_acc + 2.0 * p_.yaw.damping * p_.yaw.bandwidth_radps * (lc.beta_measured_rate - lc.beta_rate) +
          k_yaw * e_yaw - k.side_force_damping * lc.beta_measured_rate);
  const Eigen::Vector2d integral(-k_roll * e_roll / p_.roll.integral_time_s,
                                 k_yaw * e_yaw / p_.yaw.integral_time_s);
  // Dihedral effect, weathercock stability and the roll and yaw damping cancelled, as in pitch.
  const Eigen::Vector2d lateral_rates(k.rates.x() - trim_rates_.x(), k.rates.z() - trim_rates_.z());
  const Eigen::Vector2d natural = (e.lateral_per_beta * (k.air.beta - trim_truth_.beta) +
                                   e.lateral_per_rates * lateral_rates * (speed_ref_ / k.V)) *
                                  k.qbar_ratio;
  const Eigen::Vector2d surf = k.lateral_inverse * ((accel - natural) / k.qbar_ratio);
  const Eigen::Vector2d surf_rate = k.lateral_inverse * integral / k.qbar_ratio;
  // A surface on its stop takes the other's share with it (lateral_allocation.hpp).
  const LateralAtStops at = lateral_at_stops(
      e.lateral, Eigen::Vector2d(x[as::kAileron], x[as::kRudder]) + surf,
      Eigen::Vector2d(extra.surfaces.aileron, extra.surfaces.rudder),
      Eigen::Vector2d(aileron_.min_rad, rudder_.min_rad), Eigen::Vector2d(aileron_.max_rad, rudder_.max_rad));
  c.surfaces.aileron = at.command.x();
  c.surfaces.rudder = at.command.y();
  xdot[as::kAileron] = surf_rate.x() + at.clipped.x() / p_.anti_windup_time_s;
  xdot[as::kRudder] = surf_rate.y() + at.clipped.y() / p_.anti_windup_time_s;
  xdot[as::kHeading] = p_.heading_hold ? lc.heading_ref_rate : 0.0;
}

// ---- Speed: the error as an acceleration, plus the along-path gravity of the commanded climb,
// so that the throttle leads a climb instead of following the speed loss. (Of the commanded,
// not the actual, vertical speed: fed back, the actual one couples the throttle into the
// phugoid.)
// A climb at a throttle sets its share of the throttle; the autothrottle has the rest, and
// while it has none its integrator tracks the throttle set (the hand-back is bumpless).
double Autopilot::speed_loop(const TruthSample& s, const LawPoint& k, std::span<const double> x,
                             std::span<double> xdot, const ControlCommands& extra) const {
  const PathTarget& path = k.path;
  const double tw = path.thrust_weight;
  double throttle_speed = x[as::kThrottle];
  xdot[as::kThrottle] = 0.0;
  const double e_speed = path.speed_ref - k.air.tas_mps;
  if (p_.speed_hold) {
    // The thrust per throttle falls with the density (engine.hpp): so does the loop's gain.
    const double lapse = density_lapse_exponent_ == 0.0
                             ? 1.0
                             : std::pow(s.rho_kgpm3 / trim_truth_.rho_kgpm3, density_lapse_exponent_);
    const double b_throttle = k.e.speed_per_throttle * lapse;
    const double v_dot = e_speed / p_.speed_time_constant_s + path.speed_ref_rate +
                         k.g * (path.h_dot - vertical_speed_trim_) / k.V;
    throttle_speed += v_dot / b_throttle;
    const double total = path.throttle + (1.0 - tw) * throttle_speed;
    xdot[as::kThrottle] =
        (1.0 - tw) * e_speed / (p_.speed_time_constant_s * p_.speed_integral_time_s) / b_throttle +
        tw * (total - throttle_speed) / p_.anti_windup_time_s +
        clipped(total + extra.throttle[0], throttle_min_, throttle_max_) / p_.anti_windup_time_s;
  }
  // Speed on the pitch: the integral while the pitch flies the speed, else it tracks the
  // still-air estimate of the acceleration (so that the pitch takes the speed over without a
  // jump in the vertical speed asked).
  xdot[as::kPitchSpeed] =
      tw * e_speed / (p_.pitch_speed_time_constant_s * p_.pitch_speed_integral_time_s) +
      (1.0 - tw) * (still_air_acceleration(s, k.V, k.g) - x[as::kPitchSpeed]) / p_.anti_windup_time_s;
  return path.throttle + (1.0 - tw) * throttle_speed;
}

ControlCommands Autopilot::commands(double t, double segment_hint, const TruthSample& s,
                                    std::span<const double> x, std::span<double> xdot) const {
  const ControlCommands extra = open_loop_.commands(t, segment_hint);
  ControlCommands c = law(t, segment_hint, s, x, xdot, extra);
  c.surfaces.elevator += extra.surfaces.elevator;
  c.surfaces.aileron += extra.surfaces.aileron;
  c.surfaces.rudder += extra.surfaces.rudder;
  for (int e = 0; e < engine_count_; ++e) c.throttle[static_cast<size_t>(e)] += extra.throttle[static_cast<size_t>(e)];
  return c;
}

std::vector<double> Autopilot::initial_state() const {
  // The law is affine in its integrator states: evaluate it with them at zero, then each state is
  // what is missing to the trim command.
  std::vector<double> x(as::kCount, 0.0), xdot(as::kCount, 0.0);
  x[as::kHeading] = trim_truth_.psi;
  const ControlCommands c = law(0.0, 0.0, trim_truth_, x, xdot, ControlCommands{});
  x[as::kElevator] = trim_commands_.surfaces.elevator - c.surfaces.elevator;
  x[as::kAileron] = trim_commands_.surfaces.aileron - c.surfaces.aileron;
  x[as::kRudder] = trim_commands_.surfaces.rudder - c.surfaces.rudder;
  x[as::kThrottle] = trim_commands_.throttle[0] - c.throttle[0];
  const double g = trim_truth_.gravity_mps2 > 0.0 ? trim_truth_.gravity_mps2 : gravity_;
  x[as::kPitchSpeed] = still_air_acceleration(trim_truth_, std::max(trim_truth_.tas_mps, kMinSpeedMps), g);
  return x;
}

double Autopilot::typical_state(int i) const {
  switch (i) {
    case as::kThrottle: return 0.01 * (throttle_max_ - throttle_min_);
    case as::kPitchSpeed: return 0.01;  // m/s^2
    default: return 0.01;  // rad
  }
}

std::vector<double> Autopilot::breakpoints(double t0, double t1) const {
  std::vector<double> b = open_loop_.breakpoints(t0, t1);
  for (const Manoeuvre& m : manoeuvres_)
    for (double x : manoeuvre_breakpoints(m, p_, t0, t1)) b.push_back(x);
  std::sort(b.begin(), b.end());
  b.erase(std::unique(b.begin(), b.end(), [](double x, double y) { return std::abs(x - y) < 1e-12; }),
          b.end());
  return b;
}

}  // namespace fdi
