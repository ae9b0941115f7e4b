#pragma once
// The columns of the truth CSV, in order, each with its TruthSample field and its dimension: the
// one list behind the writer (fdibench simulate --out) and the reader of recorded truth
// (source: truth_csv), so that what is written is what is read back.
#include <string>
#include <string_view>

#include "fdi/models/truth_sample.hpp"
#include "fdi/recorded/units.hpp"

namespace fdi {

struct TruthColumn {
  std::string_view name;  // completed by the engine number for a column per engine
  int engine = 0;         // 0: a column of the aircraft, else the engine (1-based): "throttle_2"
  Dimension dimension = Dimension::dimensionless;
  int component = 0;      // 0: a scalar, 1..3: x, y, z of a vector (read all three or none)
};

// "throttle_2" for an engine's column, else the name.
inline std::string column_name(const TruthColumn& c) {
  return c.engine ? std::string(c.name) + "_" + std::to_string(c.engine) : std::string(c.name);
}

// Calls f(column, field) for each column in order. Sample is TruthSample or const TruthSample.
template <class Sample, class F>
void for_each_truth_column(Sample& s, int engines, F&& f) {
  using D = Dimension;
  const auto scalar = [&](std::string_view name, D d, auto& v) { f(TruthColumn{name, 0, d, 0}, v); };
  const auto vec = [&](std::string_view x, std::string_view y, std::string_view z, D d, auto& v) {
    f(TruthColumn{x, 0, d, 1}, v[0]);
    f(TruthColumn{y, 0, d, 2}, v[1]);
    f(TruthColumn{z, 0, d, 3}, v[2]);
  };
  scalar("t", D::time, s.t);
  scalar("x_n", D::length, s.pos_ned_m[0]);
  scalar("y_e", D::length, s.pos_ned_m[1]);
  scalar("h", D::length, s.altitude_m);
  vec("u", "v", "w", D::speed, s.v_body_mps);
  scalar("V_tas", D::speed, s.tas_mps);
  scalar("alpha", D::angle, s.alpha);
  scalar("beta", D::angle, s.beta);
  scalar("phi", D::angle, s.phi);
  scalar("theta", D::angle, s.theta);
  scalar("psi", D::angle, s.psi);
  vec("p", "q", "r", D::angular_rate, s.omega_body);
  vec("fx_cg", "fy_cg", "fz_cg", D::acceleration, s.f_cg_body);
  vec("pdot", "qdot", "rdot", D::angular_acceleration, s.omega_dot_body);
  scalar("Ps", D::pressure, s.p_static_Pa);
  scalar("Pt", D::pressure, s.p_total_Pa);
  scalar("Ts", D::temperature, s.T_static_K);
  scalar("Tt", D::temperature, s.T_total_K);
  scalar("mach", D::dimensionless, s.mach);
  scalar("cas", D::speed, s.cas_mps);
  vec("vn", "ve", "vd", D::speed, s.v_ned_mps);
  vec("wn", "we", "wd", D::speed, s.wind_ned_mps);
  scalar("elevator", D::angle, s.surfaces.elevator);
  scalar("aileron", D::angle, s.surfaces.aileron);
  scalar("rudder", D::angle, s.surfaces.rudder);
  for (int e = 0; e < engines; ++e)
    f(TruthColumn{"throttle", e + 1, D::dimensionless, 0}, s.throttle[static_cast<size_t>(e)]);
  for (int e = 0; e < engines; ++e)
    f(TruthColumn{"thrust", e + 1, D::force, 0}, s.thrust_N[static_cast<size_t>(e)]);
  scalar("V_tas_dot", D::acceleration, s.tas_dot);
  scalar("alpha_dot", D::angular_rate, s.alpha_dot);
  scalar("beta_dot", D::angular_rate, s.beta_dot);
  scalar("phi_dot", D::angular_rate, s.phi_dot);
  scalar("theta_dot", D::angular_rate, s.theta_dot);
  scalar("psi_dot", D::angular_rate, s.psi_dot);
  vec("fx_iru", "fy_iru", "fz_iru", D::acceleration, s.f_iru_body);
  scalar("rho", D::density, s.rho_kgpm3);
  scalar("CL", D::dimensionless, s.lift_coefficient);
  scalar("CD", D::dimensionless, s.drag_coefficient);
  scalar("latitude", D::angle, s.latitude_rad);
  scalar("longitude", D::angle, s.longitude_rad);
  // The rest of the sample, so that a truth CSV read back is the simulated truth, every field.
  scalar("g", D::acceleration, s.gravity_mps2);
  scalar("qbar", D::pressure, s.dynamic_pressure_Pa);
  vec("u_air", "v_air", "w_air", D::speed, s.v_air_body_mps);
  vec("u_air_dot", "v_air_dot", "w_air_dot", D::acceleration, s.v_air_dot_body);
  vec("wn_dot", "we_dot", "wd_dot", D::acceleration, s.wind_dot_ned_mps2);
  vec("p_gust", "q_gust", "r_gust", D::angular_rate, s.gust_rates_body);
  vec("p_earth", "q_earth", "r_earth", D::angular_rate, s.earth_rate_body);
  vec("p_nav", "q_nav", "r_nav", D::angular_rate, s.navigation_rate_body);
  vec("ax_kin", "ay_kin", "az_kin", D::acceleration, s.kinematic_accel_correction_body);
  scalar("configuration", D::dimensionless, s.configuration);  // the flaps' position (configuration.hpp)
}

}  // namespace fdi
