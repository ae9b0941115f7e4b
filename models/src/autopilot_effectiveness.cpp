#include "fdi/models/autopilot_effectiveness.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "fdi/models/rigid_body.hpp"

namespace fdi {
namespace {

// Perturbations: small enough to stay in the linear range of any model, large enough that the
// differences are far above rounding (derivatives of order 1 to 10 per unit).
constexpr double kSurfaceStepRad = 1e-3;
constexpr double kThrottleStepFraction = 1e-3;  // of the throttle range
constexpr double kAngleStepRad = 1e-4;  // alpha and beta
constexpr double kRateStepRadps = 1e-4;
// Below these an axis is uncontrollable for the law's purpose (a normalised gain would explode).
constexpr double kMinAngularAuthority = 1e-3;  // 1/s^2 per rad
constexpr double kMinSpeedAuthority = 1e-3;    // m/s^2 per throttle unit

struct Evaluation {
  std::vector<double> ydot;
  TruthSample truth;
};

Evaluation evaluate(const Aircraft& ac, const Environment& env, const std::vector<double>& y,
                    const ControlCommands& cmd) {
  Evaluation e;
  e.ydot.assign(y.size(), 0.0);
  const RhsStatus st = rigid_body_derivative(ac, env, 0.0, y, cmd, e.ydot, &e.truth);
  if (st != RhsStatus::ok)
    throw std::invalid_argument(fmt::format("control effectiveness: {} near the trim", to_string(st)));
  return e;
}

}  // namespace

ControlEffectiveness control_effectiveness(const Aircraft& ac, const Environment& env,
                                           const TrimResult& trim) {
  ControlEffectiveness ce;
  ce.dynamic_pressure_Pa = trim.truth.dynamic_pressure_Pa;
  const std::vector<double>& y0 = trim.state;

  // Surfaces: the positions are states, so perturb the states (the commands only drive the
  // actuators); angular accelerations respond at once.
  auto surface_column = [&](int surface) {
    std::vector<double> yp = y0, ym = y0;
    yp[static_cast<size_t>(state::kSurf + surface)] += kSurfaceStepRad;
    ym[static_cast<size_t>(state::kSurf + surface)] -= kSurfaceStepRad;
    const Evaluation p = evaluate(ac, env, yp, trim.commands), m = evaluate(ac, env, ym, trim.commands);
    return Vec3((p.truth.omega_dot_body - m.truth.omega_dot_body) / (2.0 * kSurfaceStepRad));
  };
  const Vec3 d_elevator = surface_column(0), d_aileron = surface_column(1), d_rudder = surface_column(2);
  ce.pitch_per_elevator = d_elevator.y();
  ce.lateral << d_aileron.x(), d_rudder.x(), d_aileron.z(), d_rudder.z();

  // Throttle: the steady thrust of a throttle change on every engine, put into the thrust states.
  {
    std::vector<double> yp = y0, ym = y0;
    double step = 0.0;
    for (int e = 0; e < ac.engine_count(); ++e) {
      const EngineParams& ep = ac.engine(e);
      const double h = kThrottleStepFraction * (ep.throttle_max - ep.throttle_min);
      const double thr = trim.commands.throttle[static_cast<size_t>(e)];
      const double rho = trim.truth.rho_kgpm3;
      const double dt_dthr = (thrust_command(thr + h, rho, ep) - thrust_command(thr - h, rho, ep)) / (2.0 * h);
      // The same throttle step on every engine: scale each engine's thrust step by its own slope.
      if (e == 0) step = h;
      yp[static_cast<size_t>(state::kThrust + e)] += dt_dthr * step;
      ym[static_cast<size_t>(state::kThrust + e)] -= dt_dthr * step;
    }
    const Evaluation p = evaluate(ac, env, yp, trim.commands), m = evaluate(ac, env, ym, trim.commands);
    ce.speed_per_throttle = (p.truth.tas_dot - m.truth.tas_dot) / (2.0 * step);
    double thrust_step = 0.0;
    for (int e = 0; e < ac.engine_count(); ++e)
      thrust_step += yp[static_cast<size_t>(state::kThrust + e)] - ym[static_cast<size_t>(state::kThrust + e)];
    ce.pitch_per_thrust = (p.truth.omega_dot_body.y() - m.truth.omega_dot_body.y()) / thrust_step;
  }

  // Alpha and beta: rotate the air-relative velocity (speed kept) and read the responses; the
  // angles themselves from the truth, so the step is exact whatever the wind.
  auto with_velocity = [&](const Vec3& va) {
    std::vector<double> y = y0;
    const Vec3& va0 = trim.truth.v_air_body_mps;
    for (int i = 0; i < 3; ++i) y[static_cast<size_t>(state::kVel + i)] += va[i] - va0[i];
    return evaluate(ac, env, y, trim.commands).truth;
  };
  {
    auto with_alpha = [&](double d) {
      const Vec3& va = trim.truth.v_air_body_mps;
      const double c = std::cos(d), s = std::sin(d);
      return with_velocity(Vec3(c * va.x() - s * va.z(), va.y(), s * va.x() + c * va.z()));
    };
    const TruthSample p = with_alpha(kAngleStepRad), m = with_alpha(-kAngleStepRad);
    const double da = p.alpha - m.alpha;
    ce.load_factor_per_alpha = (-p.f_cg_body.z() + m.f_cg_body.z()) / env.gravity_mps2 / da;
    ce.pitch_per_alpha = (p.omega_dot_body.y() - m.omega_dot_body.y()) / da;
    ce.alpha_rate_per_alpha = (p.alpha_dot - m.alpha_dot) / da;
  }
  {
    auto with_q = [&](double d) {
      std::vector<double> y = y0;
      y[static_cast<size_t>(state::kOmega + 1)] += d;
      return evaluate(ac, env, y, trim.commands).truth;
    };
    ce.pitch_per_pitch_rate =
        (with_q(kRateStepRadps).omega_dot_body.y() - with_q(-kRateStepRadps).omega_dot_body.y()) /
        (2.0 * kRateStepRadps);
  }
  auto rate_column = [&](int axis) {
    std::vector<double> yp = y0, ym = y0;
    yp[static_cast<size_t>(state::kOmega + axis)] += kRateStepRadps;
    ym[static_cast<size_t>(state::kOmega + axis)] -= kRateStepRadps;
    const Vec3 d = (evaluate(ac, env, yp, trim.commands).truth.omega_dot_body -
                    evaluate(ac, env, ym, trim.commands).truth.omega_dot_body) / (2.0 * kRateStepRadps);
    return Eigen::Vector2d(d.x(), d.z());
  };
  ce.lateral_per_rates.col(0) = rate_column(0);
  ce.lateral_per_rates.col(1) = rate_column(2);
  {
    auto with_beta = [&](double d) {
      const Vec3& va = trim.truth.v_air_body_mps;
      const double c = std::cos(d), s = std::sin(d);
      return with_velocity(Vec3(c * va.x() - s * va.y(), s * va.x() + c * va.y(), va.z()));
    };
    const TruthSample p = with_beta(kAngleStepRad), m = with_beta(-kAngleStepRad);
    const double db = p.beta - m.beta;
    ce.lateral_per_beta = Eigen::Vector2d(p.omega_dot_body.x() - m.omega_dot_body.x(),
                                          p.omega_dot_body.z() - m.omega_dot_body.z()) / db;
    ce.beta_rate_per_beta = (p.beta_dot - m.beta_dot) / db;
  }

  if (!(std::abs(ce.pitch_per_elevator) > kMinAngularAuthority))
    throw std::invalid_argument(fmt::format(
        "control effectiveness: the elevator gives {:.3g} 1/s^2 of pitch acceleration per rad", ce.pitch_per_elevator));
  if (!(std::abs(ce.lateral.determinant()) > kMinAngularAuthority * kMinAngularAuthority))
    throw std::invalid_argument(fmt::format(
        "control effectiveness: aileron and rudder do not control roll and yaw independently "
        "(determinant {:.3g} 1/s^4)", ce.lateral.determinant()));
  if (!(ce.speed_per_throttle > kMinSpeedAuthority))
    throw std::invalid_argument(fmt::format(
        "control effectiveness: the throttle gives {:.3g} m/s^2 per unit", ce.speed_per_throttle));
  if (!(ce.load_factor_per_alpha > 0))
    throw std::invalid_argument("control effectiveness: the load factor does not rise with alpha");
  return ce;
}

ControlEffectiveness refer_to(const ControlEffectiveness& e, const TruthSample& at,
                              const TruthSample& ref, double lapse_exponent) {
  const double q = ref.dynamic_pressure_Pa / at.dynamic_pressure_Pa;  // per dynamic pressure
  const double qv = q * at.tas_mps / ref.tas_mps;                     // per dynamic pressure / speed
  ControlEffectiveness r = e;
  r.dynamic_pressure_Pa = ref.dynamic_pressure_Pa;
  r.pitch_per_elevator *= q;
  r.lateral *= q;
  r.speed_per_throttle *= std::pow(ref.rho_kgpm3 / at.rho_kgpm3, lapse_exponent);
  r.load_factor_per_alpha *= q;
  r.alpha_rate_per_alpha *= qv;
  r.pitch_per_alpha *= q;
  r.pitch_per_pitch_rate *= qv;
  r.lateral_per_beta *= q;
  r.lateral_per_rates *= qv;
  r.beta_rate_per_beta *= qv;
  return r;  // pitch_per_thrust: a lever arm over an inertia, the same everywhere
}

ControlEffectiveness mix(const ControlEffectiveness& a, const ControlEffectiveness& b, double w) {
  auto lerp = [w](const auto& x, const auto& y) { return (1.0 - w) * x + w * y; };
  ControlEffectiveness r;
  r.dynamic_pressure_Pa = a.dynamic_pressure_Pa;
  r.pitch_per_elevator = lerp(a.pitch_per_elevator, b.pitch_per_elevator);
  r.lateral = lerp(a.lateral, b.lateral);
  r.speed_per_throttle = lerp(a.speed_per_throttle, b.speed_per_throttle);
  r.pitch_per_thrust = lerp(a.pitch_per_thrust, b.pitch_per_thrust);
  r.load_factor_per_alpha = lerp(a.load_factor_per_alpha, b.load_factor_per_alpha);
  r.alpha_rate_per_alpha = lerp(a.alpha_rate_per_alpha, b.alpha_rate_per_alpha);
  r.pitch_per_alpha = lerp(a.pitch_per_alpha, b.pitch_per_alpha);
  r.pitch_per_pitch_rate = lerp(a.pitch_per_pitch_rate, b.pitch_per_pitch_rate);
  r.lateral_per_beta = lerp(a.lateral_per_beta, b.lateral_per_beta);
  r.lateral_per_rates = lerp(a.lateral_per_rates, b.lateral_per_rates);
  r.beta_rate_per_beta = lerp(a.beta_rate_per_beta, b.beta_rate_per_beta);
  return r;
}

EffectivenessSchedule::EffectivenessSchedule(ControlEffectiveness reference, double reference_mach)
    : mach_{reference_mach}, eff_{reference} {}

void EffectivenessSchedule::add(double mach, const ControlEffectiveness& referred, double min_spacing) {
  for (double m : mach_)
    if (std::abs(m - mach) < min_spacing) return;
  const auto it = std::lower_bound(mach_.begin(), mach_.end(), mach);
  const auto i = it - mach_.begin();
  mach_.insert(it, mach);
  eff_.insert(eff_.begin() + i, referred);
}

ControlEffectiveness EffectivenessSchedule::at(double m) const {
  if (mach_.size() == 1 || !(m > mach_.front())) return eff_.front();
  if (!(m < mach_.back())) return eff_.back();
  const size_t hi = static_cast<size_t>(std::upper_bound(mach_.begin(), mach_.end(), m) - mach_.begin());
  const size_t lo = hi - 1;
  return mix(eff_[lo], eff_[hi], (m - mach_[lo]) / (mach_[hi] - mach_[lo]));
}

}  // namespace fdi
