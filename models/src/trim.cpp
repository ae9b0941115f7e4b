#include "fdi/models/trim.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "fdi/models/rigid_body.hpp"

namespace fdi {
namespace {

// Unknowns: alpha, beta, theta, elevator, aileron, rudder, throttle (all engines alike), and
// phi in a turn. Residuals: d(v_air)/dt, d(omega)/dt, the flight-path angle, and f_y in a turn.
constexpr int kLevelUnknowns = 7;
constexpr int kTurnUnknowns = 8;

struct Problem {
  const Aircraft& relaxed;  // the aircraft without control limits, so that trim can see beyond them
  const Environment& env;
  double tas;
  double altitude;
  double gamma;
  double heading;
  double turn_rate;
  bool turn;
  double configuration;
};

struct Point {
  std::vector<double> y;
  ControlCommands cmd;
  TruthSample truth;
  RhsStatus status = RhsStatus::ok;
};

Point evaluate(const Problem& pb, const Eigen::VectorXd& z) {
  Point pt;
  const double alpha = z[0], beta = z[1], theta = z[2];
  const double phi = pb.turn ? z[7] : 0.0;
  pt.cmd.surfaces = {z[3], z[4], z[5]};
  pt.cmd.configuration = pb.configuration;
  for (int e = 0; e < pb.relaxed.engine_count(); ++e) pt.cmd.throttle[e] = z[6];
  const Vec3 v_air(pb.tas * std::cos(alpha) * std::cos(beta), pb.tas * std::sin(beta),
                   pb.tas * std::sin(alpha) * std::cos(beta));
  pt.y.assign(static_cast<size_t>(state::size(pb.relaxed.engine_count())), 0.0);
  make_state(pb.relaxed, pb.env, Vec3(0, 0, -pb.altitude), {phi, theta, pb.heading}, v_air, pt.cmd,
             pt.y);
  // Steady turn: omega = psi_dot * (-sin theta, sin phi cos theta, cos phi cos theta).
  const Vec3 w = pb.turn_rate * Vec3(-std::sin(theta), std::sin(phi) * std::cos(theta),
                                     std::cos(phi) * std::cos(theta));
  // make_state set the rates that hold the attitude in the local frame (rotating Earth); the
  // turn adds to them.
  for (int i = 0; i < 3; ++i) pt.y[state::kOmega + i] += w[i];
  std::vector<double> yd(pt.y.size());
  pt.status = rigid_body_derivative(pb.relaxed, pb.env, 0.0, pt.y, pt.cmd, yd, &pt.truth);
  return pt;
}

Eigen::VectorXd residual(const Problem& pb, const Point& pt) {
  Eigen::VectorXd r(pb.turn ? kTurnUnknowns : kLevelUnknowns);
  if (pt.status != RhsStatus::ok) {
    r.setConstant(1e6);
    return r;
  }
  const TruthSample& s = pt.truth;
  r.segment<3>(0) = s.v_air_dot_body;
  r.segment<3>(3) = s.omega_dot_body;
  const Vec3 v_air_ned = s.v_ned_mps - s.wind_ned_mps;
  r[6] = -v_air_ned.z() / s.tas_mps - std::sin(pb.gamma);
  if (pb.turn) r[7] = s.f_cg_body.y();
  return r;
}

AircraftParams without_limits(AircraftParams p) {
  constexpr double kBig = 1e6;
  for (ActuatorParams* a : {&p.elevator, &p.aileron, &p.rudder}) {
    a->min_rad = -kBig;
    a->max_rad = kBig;
  }
  for (EngineParams& e : p.engines) {
    e.throttle_min = -kBig;
    e.throttle_max = kBig;
  }
  return p;
}

void check_limit(const char* what, double value, const ActuatorParams& a) {
  if (value < a.min_rad || value > a.max_rad)
    throw TrimError(fmt::format(
        "no trim within the control limits: {} would be {:.2f} deg, outside [{:.2f}, {:.2f}] deg",
        what, value * kRadToDeg, a.min_rad * kRadToDeg, a.max_rad * kRadToDeg));
}

}  // namespace

TrimResult trim(const Aircraft& aircraft, const Environment& env, const TrimRequest& rq) {
  std::string why;
  if (!env.is_valid(&why)) throw TrimError("environment: " + why);
  if (rq.tas_mps.has_value() == rq.mach.has_value())
    throw TrimError("trim needs exactly one of TAS and Mach");
  for (const double v : {rq.altitude_m, rq.gamma_rad, rq.heading_rad, rq.turn_rate_radps,
                         rq.tas_mps.value_or(0.0), rq.mach.value_or(0.0)})
    if (!std::isfinite(v)) throw TrimError("trim request values must be finite");
  const int configurations = aircraft.aero().configuration_count();
  if (!(rq.configuration >= 0.0 && rq.configuration <= configurations - 1))
    throw TrimError(fmt::format("configuration {:g} is not one of the aircraft's {} (0 to {})", rq.configuration,
                                configurations, configurations - 1));
  AirState air;
  if (!atmosphere(rq.altitude_m, env.atmosphere_at(rq.altitude_m), air))
    throw TrimError(fmt::format("altitude {:.0f} m is outside the atmosphere model ({:.0f} to {:.0f} m)",
                                rq.altitude_m, kAtmosphereMinAltitude, kAtmosphereMaxAltitude));
  const double tas = rq.tas_mps ? *rq.tas_mps : *rq.mach * air.a_mps;
  if (!(tas > 1.0)) throw TrimError(fmt::format("airspeed {:.3f} m/s is not a flight condition", tas));
  if (!(tas / air.a_mps < 1.0))
    throw TrimError(fmt::format("Mach {:.3f} is supersonic; the air-data model is subsonic", tas / air.a_mps));
  if (!(std::abs(rq.gamma_rad) < 30.0 * kDegToRad))
    throw TrimError("the flight-path angle must lie within +-30 deg");

  const Aircraft relaxed(without_limits(aircraft.params()));
  // Steady flight is defined in the mean wind: turbulence is left out (rigid_body_derivative's
  // fixed-command form does that).
  const bool turn = rq.turn_rate_radps != 0.0;
  const Problem pb{relaxed, env, tas, rq.altitude_m, rq.gamma_rad, rq.heading_rad,
                   rq.turn_rate_radps, turn, rq.configuration};
  const int n = turn ? kTurnUnknowns : kLevelUnknowns;

  const AeroReference& ref = aircraft.aero().reference();
  const double rho = ref.fixed_density_kgpm3 ? *ref.fixed_density_kgpm3 : air.rho_kgpm3;
  const double qs = 0.5 * rho * tas * tas * ref.area_m2;
  const double weight = aircraft.mass() * env.gravity_mps2;
  const double cl_required = weight * std::cos(rq.gamma_rad) / qs;

  // Initial guess: a few degrees of alpha, thrust for a lift-to-drag ratio of 10 plus the climb.
  Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  z[0] = 3.0 * kDegToRad;
  z[2] = z[0] + rq.gamma_rad;
  const EngineParams& e0 = aircraft.engine(0);
  z[6] = weight * (0.1 + std::sin(rq.gamma_rad)) / aircraft.engine_count() / e0.thrust_per_throttle_N;
  if (turn) z[7] = std::atan(tas * rq.turn_rate_radps / env.gravity_mps2);

  Point pt = evaluate(pb, z);
  Eigen::VectorXd r = residual(pb, pt);
  double lambda = 1e-6;
  int it = 0;
  constexpr int kMaxIterations = 100;
  for (; it < kMaxIterations && r.lpNorm<Eigen::Infinity>() > 1e-11; ++it) {
    // Jacobian by central differences; one-sided where one side leaves the model's domain.
    Eigen::MatrixXd J(n, n);
    for (int j = 0; j < n; ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(z[j]));
      Eigen::VectorXd zp = z, zm = z;
      zp[j] += h;
      zm[j] -= h;
      const Point pp = evaluate(pb, zp), pm = evaluate(pb, zm);
      const bool ok_p = pp.status == RhsStatus::ok, ok_m = pm.status == RhsStatus::ok;
      if (ok_p && ok_m)
        J.col(j) = (residual(pb, pp) - residual(pb, pm)) / (2 * h);
      else if (ok_p || ok_m)
        J.col(j) = ok_p ? Eigen::VectorXd((residual(pb, pp) - r) / h) : Eigen::VectorXd((r - residual(pb, pm)) / h);
      else
        J.col(j).setZero();
    }
    // Levenberg-Marquardt step with Marquardt's scaling (the unknowns and residuals mix units);
    // the damping falls while steps succeed.
    bool improved = false;
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::VectorXd scale = JtJ.diagonal().cwiseMax(1e-12);
    for (int tries = 0; tries < 20 && !improved; ++tries) {
      const Eigen::MatrixXd A = JtJ + Eigen::MatrixXd(lambda * scale.asDiagonal());
      Eigen::VectorXd dz = A.ldlt().solve(-J.transpose() * r);
      // Never move an angle (alpha, beta, theta, surfaces, and phi in a turn) by more than 5
      // degrees in one step.
      double big = dz.head(6).cwiseAbs().maxCoeff();
      if (turn) big = std::max(big, std::abs(dz[7]));
      if (big > 5.0 * kDegToRad) dz *= 5.0 * kDegToRad / big;
      const Eigen::VectorXd zn = z + dz;
      Point pn = evaluate(pb, zn);
      const Eigen::VectorXd rn = residual(pb, pn);
      if (pn.status == RhsStatus::ok && rn.norm() < r.norm()) {
        z = zn;
        pt = std::move(pn);
        r = rn;
        lambda = std::max(lambda * 0.1, 1e-12);
        improved = true;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;
  }

  const double r_norm = r.lpNorm<Eigen::Infinity>();
  if (!(r_norm <= 1e-9) || pt.status != RhsStatus::ok)
    throw TrimError(fmt::format(
        "no steady flight found at {:.0f} m, {:.2f} m/s (required CL = {:.3f}): too slow for this "
        "mass, or outside the model's range",
        rq.altitude_m, tas, cl_required));

  const double alpha = z[0];
  if (alpha > aircraft.aero().alpha_max())
    throw TrimError(fmt::format(
        "too slow: steady flight at {:.2f} m/s needs alpha = {:.2f} deg (CL = {:.3f}), beyond the "
        "model's stall limit {:.2f} deg",
        tas, alpha * kRadToDeg, cl_required, aircraft.aero().alpha_max() * kRadToDeg));
  if (alpha < aircraft.aero().alpha_min())
    throw TrimError(fmt::format(
        "too fast: steady flight at {:.2f} m/s needs alpha = {:.2f} deg, below the model's limit "
        "{:.2f} deg",
        tas, alpha * kRadToDeg, aircraft.aero().alpha_min() * kRadToDeg));
  const double throttle = z[6];
  for (int e = 0; e < aircraft.engine_count(); ++e) {
    const EngineParams& ep = aircraft.engine(e);
    if (throttle > ep.throttle_max)
      throw TrimError(fmt::format(
          "beyond the thrust limit: steady flight needs throttle {:.4f} per engine ({:.1f} kN), the "
          "maximum is {:.4f} ({:.1f} kN)",
          throttle, pt.truth.thrust_N[e] / 1e3, ep.throttle_max,
          thrust_command(ep.throttle_max, air.rho_kgpm3, ep) / 1e3));
    if (throttle < ep.throttle_min)
      throw TrimError(fmt::format(
          "below idle: steady flight needs throttle {:.4f} per engine, the minimum is {:.4f} "
          "(descend less steeply or fly slower)",
          throttle, ep.throttle_min));
  }
  const AircraftParams& ap = aircraft.params();
  check_limit("the elevator", z[3], ap.elevator);
  check_limit("the aileron", z[4], ap.aileron);
  check_limit("the rudder", z[5], ap.rudder);

  // Evaluate on the real aircraft: within the limits nothing changes, and this is the residual
  // the simulator will see.
  TrimResult res;
  res.tas_mps = tas;
  res.mach = tas / air.a_mps;
  res.alpha = alpha;
  res.beta = z[1];
  res.theta = z[2];
  res.phi = turn ? z[7] : 0.0;
  res.psi = std::remainder(rq.heading_rad, 2.0 * kPi);  // (-pi, pi], as in the truth
  res.commands = pt.cmd;
  res.state = pt.y;
  res.iterations = it;
  std::vector<double> yd(res.state.size());
  rigid_body_derivative(aircraft, env, 0.0, res.state, res.commands, yd, &res.truth);
  res.thrust_N = res.truth.thrust_N;
  double worst = std::max(res.truth.v_air_dot_body.lpNorm<Eigen::Infinity>(),
                          res.truth.omega_dot_body.lpNorm<Eigen::Infinity>());
  for (int i = state::kSurf; i < static_cast<int>(yd.size()); ++i) {
    const double scale = i >= state::kThrust ? 1.0 / std::max(1.0, res.thrust_N[i - state::kThrust]) : 1.0;
    worst = std::max(worst, std::abs(yd[i]) * scale);
  }
  res.residual = worst;
  return res;
}

}  // namespace fdi
