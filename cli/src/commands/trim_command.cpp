// fdibench trim: the trimmed state, controls and thrust of an aircraft at a flight condition.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "fdi/config/aircraft_file.hpp"
#include "commands.hpp"
#include "fdi/config/flight_file.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/linearization.hpp"
#include "fdi/models/trim.hpp"

namespace fdi::cli {
namespace {

struct TrimOptions {
  std::string aircraft;
  double altitude_m = 0.0;
  std::optional<double> tas_mps, mach;
  double gamma_deg = 0.0, heading_deg = 0.0, turn_rate_dps = 0.0, delta_isa_K = 0.0;
  std::optional<double> gravity;
  std::string configuration;  // a name of the aircraft's configurations; empty: its first
  bool json = false;
  bool modes = false;
};

// The modes of the model linearised at the trim (short period, phugoid, Dutch roll, roll, spiral).
nlohmann::json modes_json(const Aircraft& ac, const Environment& env, const TrimResult& r) {
  const LinearModel lin = linearize(ac, env, r);
  const LongitudinalModes lo = longitudinal_modes(lin.longitudinal);
  const LateralModes la = lateral_modes(lin.lateral);
  auto osc = [](const std::optional<Oscillation>& o) {
    return o ? nlohmann::json{{"omega_n_radps", o->omega_n_radps}, {"zeta", o->zeta}}
             : nlohmann::json(nullptr);
  };
  auto real = [](const std::optional<Subsidence>& s) {
    return s ? nlohmann::json{{"eigenvalue_per_s", s->eigenvalue}} : nlohmann::json(nullptr);
  };
  return {{"short_period", osc(lo.short_period)}, {"phugoid", osc(lo.phugoid)},
          {"dutch_roll", osc(la.dutch_roll)}, {"roll", real(la.roll)}, {"spiral", real(la.spiral)}};
}

void print_modes(const nlohmann::json& m) {
  fmt::print("  modes of the linearised model (effectors held):\n");
  for (const char* k : {"short_period", "phugoid", "dutch_roll"}) {
    if (m[k].is_null()) fmt::print("    {:<13} none (real roots)\n", k);
    else fmt::print("    {:<13} omega_n {:.4f} rad/s, zeta {:.4f}\n", k,
                    m[k]["omega_n_radps"].get<double>(), m[k]["zeta"].get<double>());
  }
  for (const char* k : {"roll", "spiral"})
    if (!m[k].is_null()) fmt::print("    {:<13} eigenvalue {:.5f} 1/s\n", k, m[k]["eigenvalue_per_s"].get<double>());
}

nlohmann::json to_json(const AircraftParams& ac, const TrimResult& r, const TrimOptions& o,
                       const Environment& env, const std::string& configuration) {
  nlohmann::json j;
  j["aircraft"] = ac.name;
  j["condition"] = {{"altitude_m", o.altitude_m}, {"tas_mps", r.tas_mps}, {"mach", r.mach},
                    {"cas_mps", r.truth.cas_mps}, {"gamma_rad", o.gamma_deg * kDegToRad},
                    {"turn_rate_radps", o.turn_rate_dps * kDegToRad},
                    {"delta_isa_K", env.atmosphere.delta_isa_K}, {"gravity_mps2", env.gravity_mps2}};
  j["state"] = {{"u_mps", r.truth.v_body_mps.x()}, {"v_mps", r.truth.v_body_mps.y()},
                {"w_mps", r.truth.v_body_mps.z()}, {"alpha_rad", r.alpha}, {"beta_rad", r.beta},
                {"phi_rad", r.phi}, {"theta_rad", r.theta}, {"psi_rad", r.psi},
                {"p_radps", r.truth.omega_body.x()}, {"q_radps", r.truth.omega_body.y()},
                {"r_radps", r.truth.omega_body.z()}};
  j["controls"] = {{"elevator_rad", r.commands.surfaces.elevator},
                   {"aileron_rad", r.commands.surfaces.aileron},
                   {"rudder_rad", r.commands.surfaces.rudder}};
  nlohmann::json thr = nlohmann::json::array(), thrust = nlohmann::json::array();
  for (size_t e = 0; e < ac.engines.size(); ++e) {
    thr.push_back(r.commands.throttle[e]);
    thrust.push_back(r.thrust_N[e]);
  }
  j["controls"]["throttle"] = thr;
  j["thrust_N"] = thrust;
  j["coefficients"] = {{"CL", r.truth.lift_coefficient}, {"CD", r.truth.drag_coefficient}};
  j["configuration"] = configuration;
  j["residual"] = r.residual;
  j["iterations"] = r.iterations;
  return j;
}

void print_text(const AircraftParams& ac, const TrimResult& r, const TrimOptions& o, const std::string& configuration) {
  const auto deg = [](double x) { return x * kRadToDeg; };
  fmt::print("trim of {} at {:.1f} m, TAS {:.3f} m/s (Mach {:.4f}, CAS {:.3f} m/s), gamma {:.2f} deg, {}\n",
             ac.name, o.altitude_m, r.tas_mps, r.mach, r.truth.cas_mps, o.gamma_deg,
             o.turn_rate_dps == 0.0 ? std::string("wings level")
                                    : fmt::format("turning at {:.3f} deg/s", o.turn_rate_dps));
  fmt::print("  alpha     {:12.6f} deg  {:14.9f} rad\n", deg(r.alpha), r.alpha);
  fmt::print("  beta      {:12.6f} deg  {:14.9f} rad\n", deg(r.beta), r.beta);
  fmt::print("  theta     {:12.6f} deg  {:14.9f} rad\n", deg(r.theta), r.theta);
  fmt::print("  phi       {:12.6f} deg  {:14.9f} rad\n", deg(r.phi), r.phi);
  fmt::print("  u, v, w   {:.6f}, {:.6f}, {:.6f} m/s\n", r.truth.v_body_mps.x(),
             r.truth.v_body_mps.y(), r.truth.v_body_mps.z());
  fmt::print("  elevator  {:12.6f} deg  {:14.9f} rad\n", deg(r.commands.surfaces.elevator),
             r.commands.surfaces.elevator);
  fmt::print("  aileron   {:12.6f} deg  {:14.9f} rad\n", deg(r.commands.surfaces.aileron),
             r.commands.surfaces.aileron);
  fmt::print("  rudder    {:12.6f} deg  {:14.9f} rad\n", deg(r.commands.surfaces.rudder),
             r.commands.surfaces.rudder);
  for (size_t e = 0; e < ac.engines.size(); ++e)
    fmt::print("  engine {}  throttle {:.7f}, thrust {:.1f} N\n", e + 1, r.commands.throttle[e],
               r.thrust_N[e]);
  fmt::print("  CL {:.6f}, CD {:.6f}, configuration {}\n", r.truth.lift_coefficient, r.truth.drag_coefficient,
             configuration);
  fmt::print("  residual  {:.2e} (max |d state/dt|), {} Newton iterations\n", r.residual,
             r.iterations);
}

}  // namespace

Command add_trim_command(CLI::App& app) {
  auto o = std::make_shared<TrimOptions>();
  CLI::App* sub = app.add_subcommand("trim", "Trim an aircraft: steady wings-level flight or a steady coordinated turn");
  sub->add_option("--aircraft", o->aircraft, "Aircraft file (scenarios/aircraft/*.yaml)")
      ->required()->check(CLI::ExistingFile);
  sub->add_option("--altitude-m", o->altitude_m, "Geopotential altitude, m")->required()
      ->check(CLI::Range(-1000.0, 20000.0));
  auto* tas = sub->add_option("--tas-mps", o->tas_mps, "True airspeed, m/s")->check(CLI::PositiveNumber);
  auto* mach = sub->add_option("--mach", o->mach, "Mach number (subsonic)")->check(CLI::Range(0.0, 0.999));
  tas->excludes(mach);
  sub->add_option("--gamma-deg", o->gamma_deg, "Flight-path angle, deg (climb positive)")
      ->check(CLI::Range(-29.0, 29.0));
  sub->add_option("--heading-deg", o->heading_deg, "Heading, deg")->check(CLI::Range(-360.0, 360.0));
  sub->add_option("--turn-rate-dps", o->turn_rate_dps, "Turn rate, deg/s (0: wings level)")
      ->check(CLI::Range(-10.0, 10.0));
  sub->add_option("--delta-isa-K", o->delta_isa_K, "ISA temperature offset dISA, K")
      ->check(CLI::Range(-60.0, 60.0));
  sub->add_option("--gravity-mps2", o->gravity, "Gravity (default: the aircraft model's own, else 9.80665)")
      ->check(CLI::Range(9.7, 9.9));
  sub->add_option("--configuration", o->configuration,
                  "High-lift configuration, one of the aircraft file's (b747: clean, flaps_20, landing; default: its "
                  "first)");
  sub->add_flag("--json", o->json, "Print the result as JSON");
  sub->add_flag("--modes", o->modes, "Also linearise at the trim and print the modes");
  return [o, sub, tas, mach]() -> int {
    if (tas->count() == 0 && mach->count() == 0) {
      std::cerr << "fdibench trim: give the speed with --tas-mps or --mach\n" << sub->help();
      return kExitUsage;
    }
    const AircraftParams params = load_aircraft_file(o->aircraft);
    const Aircraft aircraft(params);
    Environment env;
    env.gravity_mps2 = o->gravity.value_or(default_gravity(params));
    env.atmosphere.delta_isa_K = o->delta_isa_K;
    TrimRequest rq;
    rq.altitude_m = o->altitude_m;
    rq.tas_mps = o->tas_mps;
    rq.mach = o->mach;
    rq.gamma_rad = o->gamma_deg * kDegToRad;
    rq.heading_rad = o->heading_deg * kDegToRad;
    rq.turn_rate_radps = o->turn_rate_dps * kDegToRad;
    if (!o->configuration.empty()) {
      const std::vector<std::string> names = configuration_names(aircraft.aero());
      const auto found = std::find(names.begin(), names.end(), o->configuration);
      if (found == names.end()) {
        std::cerr << fmt::format("fdibench trim: --configuration {}: expected one of {}\n", o->configuration,
                                 fmt::join(names, ", "));
        return kExitUsage;
      }
      rq.configuration = static_cast<double>(found - names.begin());
    }
    const TrimResult r = trim(aircraft, env, rq);
    const std::string configuration = aircraft.aero().configuration_name(static_cast<int>(rq.configuration));
    if (o->json) {
      nlohmann::json j = to_json(params, r, *o, env, configuration);
      if (o->modes) j["modes"] = modes_json(aircraft, env, r);
      std::cout << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';  // a name not in UTF-8: U+FFFD (analysis/src/json_text.hpp says why)
    } else {
      print_text(params, r, *o, configuration);
      if (o->modes) print_modes(modes_json(aircraft, env, r));
    }
    return kExitOk;
  };
}

}  // namespace fdi::cli
