#include "fdi/models/rigid_body.hpp"

#include <cmath>

#include "fdi/models/air_data.hpp"
#include "fdi/models/atmosphere.hpp"
#include "fdi/models/earth.hpp"

namespace fdi {

const char* to_string(RhsStatus s) {
  switch (s) {
    case RhsStatus::ok: return "ok";
    case RhsStatus::non_finite_state: return "non-finite state";
    case RhsStatus::airspeed_too_low: return "airspeed below 1 m/s";
    case RhsStatus::outside_atmosphere: return "altitude outside the atmosphere model (-1000 to 20000 m)";
  }
  return "unknown";
}

Vec3 specific_force_at(const TruthSample& s, const Vec3& r) {
  return s.f_cg_body + s.omega_dot_body.cross(r) + s.omega_body.cross(s.omega_body.cross(r));
}

NavigationFrame navigation_frame(const Environment& env, const Vec3& pos, const Vec3& v_ned,
                                 const Mat3& c_bn) {
  NavigationFrame f;
  if (!env.earth.rotating()) {
    f.gravity = env.gravity_mps2;
    return f;
  }
  const double lat = pos.x(), h = -pos.z();
  const Vec3 omega_ie = earth_rate_ned(lat);
  f.gravity = wgs84_gravity(lat, h);
  f.earth_rate_body = c_bn * omega_ie;
  f.rate_body = c_bn * (omega_ie + transport_rate_ned(lat, h, v_ned));
  return f;
}

void make_state(const Aircraft& ac, const Environment& env, const Vec3& pos_ned,
                const EulerAngles& att, const Vec3& v_air_body, const ControlCommands& cmd,
                std::span<double> y) {
  const Vec4 q = quaternion_from_euler(att);
  const Mat3 c_nb = dcm_body_to_ned(q);
  const Vec3 v_body = v_air_body + c_nb.transpose() * env.wind.at(-pos_ned.z()).wind_ned_mps;
  for (int i = 0; i < 3; ++i) {
    y[state::kPos + i] = pos_ned[i];
    y[state::kVel + i] = v_body[i];
  }
  if (env.earth.rotating()) {
    // On the rotating Earth the position is (latitude, longitude, -h); the aircraft starts at the
    // flight's origin, and holding its attitude means turning with the local frame.
    y[state::kPos + 0] = env.earth.latitude0_rad;
    y[state::kPos + 1] = env.earth.longitude0_rad;
  }
  const NavigationFrame nav =
      navigation_frame(env, Vec3(y[state::kPos], y[state::kPos + 1], y[state::kPos + 2]),
                       c_nb * v_body, c_nb.transpose());
  for (int i = 0; i < 3; ++i) y[state::kOmega + i] = nav.rate_body[i];
  for (int i = 0; i < 4; ++i) y[state::kQuat + i] = q[i];
  const auto& p = ac.params();
  y[state::kSurf + 0] = clamp_command(cmd.surfaces.elevator, p.elevator);
  y[state::kSurf + 1] = clamp_command(cmd.surfaces.aileron, p.aileron);
  y[state::kSurf + 2] = clamp_command(cmd.surfaces.rudder, p.rudder);
  AirState air;
  const double rho = atmosphere_unchecked(-pos_ned.z(), env.atmosphere_at(-pos_ned.z()), air) ? air.rho_kgpm3 : kIsaRho0;
  for (int e = 0; e < ac.engine_count(); ++e)
    y[state::kThrust + e] = thrust_command(cmd.throttle[e], rho, ac.engine(e));
}

namespace {

// Fixed commands as a source, for the aircraft-alone overload.
class FixedCommands final : public CommandSource {
 public:
  explicit FixedCommands(const ControlCommands& c) : c_(c) {}
  ControlCommands commands(double, double, const TruthSample&, std::span<const double>,
                           std::span<double>) const override {
    return c_;
  }
  std::vector<double> breakpoints(double, double) const override { return {}; }
  bool reads_truth() const override { return false; }

 private:
  const ControlCommands& c_;
};

}  // namespace

StateLayout make_layout(const Aircraft& ac, const Environment& env, const CommandSource& src) {
  return StateLayout{ac.engine_count(), env.turbulence ? 3 : 0, src.state_size()};
}

std::vector<double> full_state(std::span<const double> aircraft_state, const StateLayout& layout,
                               std::span<const double> command_state) {
  std::vector<double> y(static_cast<size_t>(layout.size()), 0.0);
  std::copy(aircraft_state.begin(), aircraft_state.begin() + layout.aircraft_size(), y.begin());
  std::copy(command_state.begin(), command_state.end(), y.begin() + layout.commands());
  return y;
}

FlightModel make_flight_model(const Aircraft& ac, const Environment& env, const CommandSource& src) {
  return {&ac, &env, &src, make_layout(ac, env, src)};
}

RhsStatus rigid_body_derivative(const Aircraft& ac, const Environment& env, double t,
                                std::span<const double> y, const ControlCommands& cmd,
                                std::span<double> ydot, TruthSample* out) {
  const FixedCommands src(cmd);
  if (!env.turbulence) {
    FlightModel m = make_flight_model(ac, env, src);
    m.fixed_configuration = cmd.configuration;
    return flight_derivative(m, t, t, y, ydot, out);
  }
  Environment calm = env;
  calm.turbulence.reset();
  FlightModel m = make_flight_model(ac, calm, src);
  m.fixed_configuration = cmd.configuration;
  return flight_derivative(m, t, t, y, ydot, out);
}

RhsStatus flight_derivative(const FlightModel& model, double t, double segment_hint,
                            std::span<const double> y, std::span<double> ydot, TruthSample* out) {
  const Aircraft& ac = *model.aircraft;
  const Environment& env = *model.environment;
  const int n = model.layout.size();
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(y[i])) return RhsStatus::non_finite_state;
  // A control law reads the truth (CommandSource::reads_truth); it is filled below when asked for.
  TruthSample local;
  TruthSample& s = out ? *out : local;
  const Vec3 pos(y[state::kPos], y[state::kPos + 1], y[state::kPos + 2]);
  const Vec3 v_body(y[state::kVel], y[state::kVel + 1], y[state::kVel + 2]);
  const Vec4 quat(y[state::kQuat], y[state::kQuat + 1], y[state::kQuat + 2], y[state::kQuat + 3]);
  const Vec3 w(y[state::kOmega], y[state::kOmega + 1], y[state::kOmega + 2]);
  const SurfacePositions surf{y[state::kSurf], y[state::kSurf + 1], y[state::kSurf + 2]};

  const double h = -pos.z();
  AirState air;
  if (!atmosphere_unchecked(h, env.atmosphere_at(h), air)) return RhsStatus::outside_atmosphere;

  const Mat3 c_nb = dcm_body_to_ned(quat);
  const Mat3 c_bn = c_nb.transpose();
  const Vec3 v_ned = c_nb * v_body;
  const NavigationFrame nav = navigation_frame(env, pos, v_ned, c_bn);
  const Vec3 w_nb = w - nav.rate_body;  // rotation relative to the local frame and the air mass
  const Vec3 g_body = c_bn * Vec3(0.0, 0.0, nav.gravity);
  // The air: the mean wind at this altitude, plus turbulence along the path flown.
  const WindSample mean = env.wind.at(h);
  Vec3 wind_ned = mean.wind_ned_mps;
  Vec3 w_air_rates = Vec3::Zero();  // the air's equivalent rotation (rotational gusts)
  DrydenField::Sample gust;
  DrydenScales scales;
  const int xi0 = model.layout.environment();
  if (env.turbulence) {
    const Vec3 xi(y[xi0], y[xi0 + 1], y[xi0 + 2]);
    gust = env.turbulence->sample(xi, h);
    scales = env.turbulence->scales(h);
    wind_ned += env.turbulence->to_ned(gust.gust_G_mps);
    w_air_rates = gust.rates_gust_radps;
  }
  const Vec3 wind_body = c_bn * wind_ned;
  const Vec3 v_air = v_body - wind_body;
  const double V = v_air.norm();
  if (!(V >= 1.0)) return RhsStatus::airspeed_too_low;
  if (env.turbulence)
    for (int i = 0; i < 3; ++i) ydot[xi0 + i] = V / scales.length_m[i];  // Taylor: frozen field
  const double alpha = std::atan2(v_air.z(), v_air.x());
  const double beta = std::asin(v_air.y() / V);
  const double mach = V / air.a_mps;

  const AeroModel& aero = ac.aero();
  const AeroReference& ref = aero.reference();
  AeroInput ain;
  ain.alpha = alpha;
  ain.beta = beta;
  ain.tas = V;
  ain.mach = mach;
  const Vec3 w_rel = w_nb - w_air_rates;  // rotation relative to the air
  ain.p_hat = w_rel.x() * ref.span_m / (2.0 * V);
  ain.q_hat = w_rel.y() * ref.chord_m / (2.0 * V);
  ain.r_hat = w_rel.z() * ref.span_m / (2.0 * V);
  ain.surfaces = surf;
  ain.configuration = model.configuration_at(t);
  const AeroCoefficients c = aero.coefficients(ain);

  const double rho_aero = ref.fixed_density_kgpm3 ? *ref.fixed_density_kgpm3 : air.rho_kgpm3;
  const double qbar = 0.5 * rho_aero * V * V;
  const double qs = qbar * ref.area_m2;
  Vec3 force = qs * c.force_body;
  const Vec3 m_ref = qs * Vec3(ref.span_m * c.moment_body.x(), ref.chord_m * c.moment_body.y(),
                               ref.span_m * c.moment_body.z());
  // M_cg = M_ref + r_(cg->ref) x F  (sign of r per AeroReference::moment_transfer_sign)
  Vec3 moment = m_ref + ac.aero_moment_arm().cross(force);

  const auto& params = ac.params();
  double thrust[kMaxEngineCount] = {};
  for (int e = 0; e < ac.engine_count(); ++e) {
    thrust[e] = y[state::kThrust + e];
    const Vec3 f_e = thrust[e] * ac.engine(e).thrust_axis_body;
    force += f_e;
    moment += ac.engine_arm(e).cross(f_e);
  }

  const Vec3 f_cg = force / ac.mass();
  // Newton in the body frame, Euler's equation for the inertial rates. On the rotating Earth the
  // velocity is Earth-relative and the attitude is relative to the local NED frame, which turns at
  // omega_in = Earth rate + transport rate: v_dot = f + g - (omega_ib + Omega_ie) x v (from
  // v_dot_n = C_nb f + g_n - (2 Omega_ie + omega_en) x v_n), and the quaternion follows
  // omega_nb = omega_ib - omega_in.
  const Vec3 w_dot = ac.inertia_inverse() * (moment - w.cross(ac.inertia() * w));
  const Vec3 v_dot = f_cg + g_body - (w + nav.earth_rate_body).cross(v_body);
  const Vec4 q_dot = quaternion_rate(quat, w_nb);
  Vec3 pos_dot = v_ned;
  if (env.earth.rotating()) {
    const EarthRadii r = wgs84_radii(pos.x());
    pos_dot.x() = v_ned.x() / (r.meridian_m + h);
    pos_dot.y() = v_ned.y() / ((r.transverse_m + h) * std::cos(pos.x()));
  }

  for (int i = 0; i < 3; ++i) {
    ydot[state::kPos + i] = pos_dot[i];
    ydot[state::kVel + i] = v_dot[i];
    ydot[state::kOmega + i] = w_dot[i];
  }
  for (int i = 0; i < 4; ++i) ydot[state::kQuat + i] = q_dot[i];

  // The rest of the truth only when someone reads it: the open-loop right-hand side, which the
  // integrator calls most, does not need it.
  if (out != nullptr || model.commands->reads_truth()) {
    s.t = t;
    if (env.earth.rotating()) {
      s.latitude_rad = pos.x();
      s.longitude_rad = pos.y();
      const EarthRadii r0 = wgs84_radii(env.earth.latitude0_rad);
      s.pos_ned_m = Vec3((pos.x() - env.earth.latitude0_rad) * r0.meridian_m,
                         (pos.y() - env.earth.longitude0_rad) * r0.transverse_m *
                             std::cos(env.earth.latitude0_rad),
                         pos.z());
    } else {
      s.pos_ned_m = pos;
      s.latitude_rad = env.earth.latitude0_rad;
      s.longitude_rad = env.earth.longitude0_rad;
    }
    s.altitude_m = h;
    s.gravity_mps2 = nav.gravity;
    s.earth_rate_body = nav.earth_rate_body;
    s.navigation_rate_body = nav.rate_body;
    s.v_body_mps = v_body;
    s.v_ned_mps = v_ned;
    s.wind_ned_mps = wind_ned;
    // The wind along the path: d(wind)/dt = d(wind)/dh * dh/dt, plus for turbulence the field's
    // change along each path coordinate (DrydenField::sample).
    const double h_dot = -v_ned.z();
    s.wind_dot_ned_mps2 = mean.gradient_ned_per_m * h_dot;
    if (env.turbulence) {
      Vec3 dgust_dt = gust.dgust_dh_G_per_s * h_dot;
      for (int i = 0; i < 3; ++i) dgust_dt[i] += gust.dgust_dxi_G_mps[i] * V / scales.length_m[i];
      s.wind_dot_ned_mps2 += env.turbulence->to_ned(dgust_dt);
    }
    s.gust_rates_body = w_air_rates;
    s.v_air_body_mps = v_air;
    s.tas_mps = V;
    s.alpha = alpha;
    s.beta = beta;
    const EulerAngles e = euler_from_quaternion(quat);
    const EulerAngles ed = euler_rates_from_quaternion(quat, q_dot);
    s.phi = e.phi;
    s.theta = e.theta;
    s.psi = e.psi;
    s.phi_dot = ed.phi;
    s.theta_dot = ed.theta;
    s.psi_dot = ed.psi;
    s.omega_body = w;
    s.omega_dot_body = w_dot;
    s.f_cg_body = f_cg;
    s.f_iru_body = specific_force_at(s, ac.iru_arm());
    // d(C_bn wind_ned)/dt = -omega_nb x wind_body + C_bn d(wind_ned)/dt.
    const Vec3 va_dot = v_dot + w_nb.cross(wind_body) - c_bn * s.wind_dot_ned_mps2;
    s.v_air_dot_body = va_dot;
    // What the kinematic relations (flat Earth, steady uniform air, gyro rates) leave out: their
    // d(v_air)/dt is f + g - omega_ib x v_air; the rest is -Omega_ie x v_air
    // - (2 Omega_ie + omega_en) x wind - C_bn d(wind)/dt, written out from the terms above.
    s.kinematic_accel_correction_body = -nav.earth_rate_body.cross(v_air) -
                                        (nav.earth_rate_body + nav.rate_body).cross(wind_body) -
                                        c_bn * s.wind_dot_ned_mps2;
    const double uw2 = v_air.x() * v_air.x() + v_air.z() * v_air.z();
    s.tas_dot = v_air.dot(va_dot) / V;
    s.alpha_dot = (v_air.x() * va_dot.z() - v_air.z() * va_dot.x()) / uw2;
    s.beta_dot = (va_dot.y() * V - v_air.y() * s.tas_dot) / (V * std::sqrt(uw2));
    s.p_static_Pa = air.p_Pa;
    s.T_static_K = air.T_K;
    s.rho_kgpm3 = air.rho_kgpm3;
    s.mach = mach;
    s.p_total_Pa = total_pressure(air.p_Pa, mach);
    s.T_total_K = total_temperature(air.T_K, mach);
    s.cas_mps = cas_from_pressures(s.p_total_Pa, air.p_Pa);
    s.dynamic_pressure_Pa = qbar;
    s.surfaces = surf;
    s.engine_count = ac.engine_count();
    for (int i = 0; i < kMaxEngineCount; ++i) s.thrust_N[i] = i < ac.engine_count() ? thrust[i] : 0.0;
    s.lift_coefficient = c.lift;
    s.drag_coefficient = c.drag;
    s.configuration = ain.configuration;
  }

  // The commands act on the effectors only: everything above follows from the state.
  const int cs = model.layout.commands(), cn = model.layout.command_states;
  const ControlCommands cmd =
      model.commands->commands(t, segment_hint, s, y.subspan(static_cast<size_t>(cs), static_cast<size_t>(cn)),
                               ydot.subspan(static_cast<size_t>(cs), static_cast<size_t>(cn)));
  ydot[state::kSurf + 0] = actuator_rate(surf.elevator, cmd.surfaces.elevator, params.elevator);
  ydot[state::kSurf + 1] = actuator_rate(surf.aileron, cmd.surfaces.aileron, params.aileron);
  ydot[state::kSurf + 2] = actuator_rate(surf.rudder, cmd.surfaces.rudder, params.rudder);
  // One pow for the engines that share a lapse exponent (the B747's four: 3 of its 8 pow calls
  // per evaluation).
  double lapse = 1.0, lapse_exponent = 0.0;
  for (int e = 0; e < ac.engine_count(); ++e) {
    const EngineParams& engine = ac.engine(e);
    if (e == 0 || engine.density_lapse_exponent != lapse_exponent) {
      lapse = density_lapse(air.rho_kgpm3, engine);
      lapse_exponent = engine.density_lapse_exponent;
    }
    s.throttle[static_cast<size_t>(e)] = cmd.throttle[static_cast<size_t>(e)];
    ydot[state::kThrust + e] = thrust_rate(
        thrust[e], thrust_command_at_lapse(cmd.throttle[static_cast<size_t>(e)], lapse, engine), engine);
  }
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(ydot[i])) return RhsStatus::non_finite_state;
  return RhsStatus::ok;
}

}  // namespace fdi
