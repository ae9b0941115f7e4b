#include "fdi/estimators/lift_reference.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "fdi/estimators/frame_values.hpp"
#include "fdi/models/air_data.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {

bool LiftReferenceParams::is_valid(std::string* why) const {
  auto fail = [&](std::string msg) {
    if (why) *why = std::move(msg);
    return false;
  };
  if (!(bias_sigma > 0.0 && std::isfinite(bias_sigma))) return fail(fmt::format("lift_reference.bias_sigma must be positive, got {}", bias_sigma));
  if (!(bias_tau_s > 0.0 && std::isfinite(bias_tau_s))) return fail(fmt::format("lift_reference.bias_tau_s must be positive, got {}", bias_tau_s));
  if (!(lag_chords >= 0.0 && std::isfinite(lag_chords))) return fail(fmt::format("lift_reference.lag_chords must be >= 0, got {}", lag_chords));
  if (!(manoeuvre_time_s > 0.0 && std::isfinite(manoeuvre_time_s))) return fail(fmt::format("lift_reference.manoeuvre_time_s must be positive, got {}", manoeuvre_time_s));
  if (!(min_dynamic_pressure_Pa > 0.0)) return fail(fmt::format("lift_reference.min_dynamic_pressure_Pa must be positive, got {}", min_dynamic_pressure_Pa));
  return true;
}

namespace {
double white_variance(const ChannelErrorSpec& s) { return s.noise_sigma * s.noise_sigma + s.quantum * s.quantum / 12.0; }
}  // namespace

LiftReference::LiftReference(const LiftReferenceParams& params, const AircraftParams& nominal,
                             const SensorErrorBudget& budget)
    : params_(params), model_(nominal) {
  // The vanes' distance ahead of the CG (the mean of the three) plus the lift's build-up length.
  lag_length_m_ = params.lag_chords * model_.chord_m() + std::max(0.0, budget.aoa_vane_arm_body_m.x());
  iyy_kgm2_ = nominal.iyy_kgm2;
  // kappa by central differences of the nominal model at alpha 3 deg, M 0.5, elevator +-1 deg.
  const Aircraft aircraft(nominal);
  AeroInput in;
  in.alpha = 3.0 * kDegToRad;
  in.mach = 0.5;
  in.tas = 160.0;
  in.surfaces.elevator = kDegToRad;
  const AeroCoefficients up = aircraft.aero().coefficients(in);
  in.surfaces.elevator = -kDegToRad;
  const AeroCoefficients down = aircraft.aero().coefficients(in);
  const double dcm = up.moment_body.y() - down.moment_body.y();
  elevator_lift_per_moment_ = std::abs(dcm) > 0.0 ? std::abs((up.lift - down.lift) / dcm) : 0.0;
  var_fz_ = white_variance(budget[Channel::fz]);
  var_ps_ = white_variance(budget[Channel::ps]);
  var_pt_ = white_variance(budget[Channel::pt]);
}

LiftMeasurement LiftReference::measure(const MeasurementFrame& frame, double a_x, double a_z, double q_rate) const {
  LiftMeasurement m;
  if (!params_.enabled || !(frame.fresh(Channel::fz) && usable(frame, Channel::fz))) return m;
  m.z = -a_z;
  m.a_x = a_x;
  m.q_rate = q_rate;
  m.configuration = frame.configuration;
  m.var_z = var_fz_;
  const double ps = channel_median(frame, Channel::ps), pt = channel_median(frame, Channel::pt);
  if (!(std::isfinite(ps) && std::isfinite(pt) && ps > 0.0 && pt > ps)) return m;
  m.mach = mach_from_pressures(pt, ps);
  if (model_.fixed_density_kgpm3()) {
    m.qbar_Pa = 0.0;  // from the state's V (predict)
  } else {
    m.qbar_Pa = 0.7 * ps * m.mach * m.mach;  // gamma / 2 ps M^2
    if (m.qbar_Pa < params_.min_dynamic_pressure_Pa) return m;
    // For the impact pressure q_c = pt - ps that sets M, d(qbar)/qbar ~ d(q_c)/q_c (exact at low
    // Mach, within 20 % at M 0.8).
    const double qc = pt - ps;
    m.rel_var_qbar = (var_ps_ + var_pt_) / (qc * qc);
  }
  m.present = true;
  return m;
}

LiftPrediction LiftReference::predict(const WindState& x, const LiftMeasurement& m) const {
  LiftPrediction p;
  const double V = x[kin::kV], alpha = x[kin::kAlpha];
  WindRow dq = WindRow::Zero();
  p.qbar_Pa = m.qbar_Pa;
  if (const auto& rho = model_.fixed_density_kgpm3()) {
    p.qbar_Pa = 0.5 * *rho * V * V;
    dq[kin::kV] = *rho * V;
  }
  const double q_hat = m.q_rate * model_.chord_m() / (2.0 * V);
  const LiftCoefficient cl = model_.lift(alpha, m.mach, q_hat, m.configuration);
  const double c = cl.cl + x[wind::kLiftBias];
  const double k = model_.wing_area_m2() / model_.mass_kg();
  const double ca = std::cos(alpha), ta = std::tan(alpha);
  // Alcalay et al. eq. (5), solved for the body normal specific force.
  p.z_hat = k * p.qbar_Pa * c / ca - m.a_x * ta;
  WindRow dc = WindRow::Zero();
  dc[kin::kAlpha] = cl.dcl_dalpha;
  dc[kin::kV] = cl.dcl_dqhat * (-q_hat / V);
  dc[wind::kLiftBias] = 1.0;
  p.H = (k / ca) * (p.qbar_Pa * dc + c * dq);
  p.H[kin::kAlpha] += k * p.qbar_Pa * c * ta / ca - m.a_x / (ca * ca);
  return p;
}

double LiftReference::bias_psd(double q_dot, double qbar_Pa) const {
  double q = 2.0 * params_.bias_sigma * params_.bias_sigma / params_.bias_tau_s;
  const double qsc = qbar_Pa * model_.wing_area_m2() * model_.chord_m();
  if (qsc > 0.0) {
    const double dcl = elevator_lift_per_moment_ * iyy_kgm2_ * std::abs(q_dot) / qsc;
    q += dcl * dcl / params_.manoeuvre_time_s;
  }
  return q;
}

double LiftReference::variance(const WindState& x, const LiftMeasurement& m, const LiftPrediction& p,
                               double sigma_w_mps, double length_w_m) const {
  const double V = std::max(x[kin::kV], 1.0);
  const double lift_part = p.z_hat + m.a_x * std::tan(x[kin::kAlpha]);  // qbar S C / (m cos alpha)
  double r = m.var_z + lift_part * lift_part * m.rel_var_qbar;
  // The lag: of a first-order gust of RMS sigma_w / V (in alpha) and correlation length L_w, the
  // part faster than the lag length is lost; its RMS is about sigma min(1, lag / L_w).
  if (length_w_m > 0.0) {
    const double frac = std::min(1.0, lag_length_m_ / length_w_m);
    const double d_alpha = sigma_w_mps / V * frac;
    const double dz = p.H[kin::kAlpha] * d_alpha;
    r += dz * dz;
  }
  return r;
}

}  // namespace fdi
