#include "fdi/config/flight_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "fdi/config/aircraft_file.hpp"
#include "fdi/config/environment_file.hpp"
#include "fdi/parsing/source_files.hpp"
#include "fdi/models/air_data.hpp"
#include "fdi/models/atmosphere.hpp"
#include "fdi/models/autopilot.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/rigid_body.hpp"
#include "fdi/parsing/yaml_decoder.hpp"
#include "fdi/recorded/recorded_flight.hpp"
#include "manoeuvre_file.hpp"
#include "recorded_flight_file.hpp"

namespace fdi {
namespace {

TrimRequest decode_initial(MapDecoder d) {
  TrimRequest r;
  const std::string alt = d.one_of({"altitude_m", "altitude_ft"});
  r.altitude_m = alt == "altitude_m" ? d.number("altitude_m", Range::closed(-1000, 20000))
                                     : d.number("altitude_ft", Range::closed(-3280, 65616)) * kFtToM;
  const std::string spd = d.one_of({"tas_mps", "tas_kt", "mach"});
  if (spd == "tas_mps") r.tas_mps = d.number("tas_mps", Range{0.0, 400.0, true, false});
  if (spd == "tas_kt") r.tas_mps = d.number("tas_kt", Range{0.0, 780.0, true, false}) * kKtToMps;
  if (spd == "mach") r.mach = d.number("mach", Range{0.0, 1.0, true, true});
  r.gamma_rad = d.optional_angle("gamma", Range{-30, 30, true, true}).value_or(0.0);
  r.heading_rad = d.optional_angle("heading", Range::closed(-360, 360)).value_or(0.0);
  const std::string kind = d.choice_or("trim", {"level", "turn"}, "level");
  const auto rate = d.optional_angular_rate("turn_rate", Range::closed(-10, 10));
  if (kind == "turn") {
    if (!rate || *rate == 0.0) d.fail("a turn trim needs a non-zero turn_rate_dps");
    r.turn_rate_radps = *rate;
  } else if (rate && *rate != 0.0) {
    d.fail_at(d.has("turn_rate_dps") ? "turn_rate_dps" : "turn_rate_radps", "a turn rate needs 'trim: turn'");
  }
  d.finish();
  return r;
}

ControlInput decode_input(MapDecoder d) {
  ControlInput in;
  const std::string ch = d.choice("channel", {"elevator", "aileron", "rudder", "throttle"});
  in.channel = ch == "elevator" ? ControlChannel::elevator
               : ch == "aileron" ? ControlChannel::aileron
               : ch == "rudder"  ? ControlChannel::rudder
                                 : ControlChannel::throttle;
  const std::string sh = d.choice("shape", {"step", "pulse", "doublet", "ramp"});
  in.shape = sh == "step" ? InputShape::step
             : sh == "pulse" ? InputShape::pulse
             : sh == "doublet" ? InputShape::doublet
                               : InputShape::ramp;
  in.start_s = d.number("start_s", Range::non_negative());
  if (in.shape == InputShape::step) {
    if (d.has("width_s")) d.fail_at("width_s", "a step has no width");
  } else {
    in.width_s = d.number("width_s", Range::positive());
  }
  if (in.channel == ControlChannel::throttle) {
    in.amplitude = d.number("amplitude");
    // optional_number first so that 'engine' counts as a valid key of a throttle input (for the
    // 'did you mean' of a misspelt one); integer() then checks it is a whole number.
    if (d.optional_number("engine", Range::closed(1, kMaxEngines)))
      in.engine = d.integer("engine", 1, kMaxEngines) - 1;
  } else {
    const auto a = d.optional_angle("amplitude", Range::closed(-60, 60));
    if (!a) d.fail("missing key 'amplitude_deg' (expected the input's amplitude in degrees)");
    in.amplitude = *a;
  }
  d.finish();
  return in;
}

IntegratorOptions decode_integrator(MapDecoder d) {
  IntegratorOptions o;
  const std::string m =
      d.choice_or("method", {"cvode_adams", "cvode_bdf", "arkode_erk", "rk4"}, to_string(o.method));
  parse_integrator_method(m, o.method);
  o.rtol = d.number_or("rtol", o.rtol, Range{0.0, 1e-2, true, true});
  o.atol_scale = d.number_or("atol_scale", o.atol_scale, Range::positive());
  o.rk4_step_s = d.number_or("rk4_step_s", o.rk4_step_s, Range{0.0, 0.1, true, false});
  o.max_step_s = d.number_or("max_step_s", o.max_step_s, Range::non_negative());
  o.restart_at_breakpoints = d.boolean_or("restart_at_breakpoints", o.restart_at_breakpoints);
  o.restart_interval_s = d.number_or("restart_interval_s", o.restart_interval_s, Range::non_negative());
  d.finish();
  return o;
}

// The flap lever: `configuration: {initial: NAME | by_speed, changes: [{at_s | cas_above_kt |
// cas_below_kt, setting: NAME}, ...]}`, NAME one of the aircraft's configurations; by_speed: the
// crew's choice at the initial speed (prepare_flight).
ConfigurationPlan decode_configuration(MapDecoder d, const AeroModel& aero, bool& by_speed) {
  std::vector<std::string> names = configuration_names(aero);
  auto index_of = [&](MapDecoder& m, const std::string& key) {
    const std::string name = m.choice(key, names);
    return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  ConfigurationPlan plan;
  names.push_back("by_speed");
  by_speed = d.choice("initial", names) == "by_speed";
  names.pop_back();
  if (!by_speed) plan.initial = index_of(d, "initial");
  if (auto seq = d.optional_sequence("changes")) {
    for (MapDecoder& c : sequence_of_maps(*seq, d.file(), d.child_path("changes"))) {
      ConfigurationChange ch;
      const std::string trigger = c.one_of({"at_s", "cas_above_kt", "cas_below_kt"});
      if (trigger == "at_s") ch.at_s = c.number("at_s", Range::non_negative());
      if (trigger == "cas_above_kt") ch.cas_above_mps = c.number("cas_above_kt", Range::positive()) * kKtToMps;
      if (trigger == "cas_below_kt") ch.cas_below_mps = c.number("cas_below_kt", Range::positive()) * kKtToMps;
      ch.setting = index_of(c, "setting");
      c.finish();
      plan.changes.push_back(ch);
    }
  }
  d.finish();
  return plan;
}

// The spec with the crew's configuration at its initial speed (configuration_for_speed).
FlightSpec with_configuration_by_speed(const FlightSpec& spec) {
  FlightSpec s = spec;
  s.configuration_by_speed = false;
  const auto aero = make_aero_model(s.aircraft.aero);
  std::vector<double> min_cas;
  for (int i = 0; i < aero->configuration_count(); ++i) min_cas.push_back(aero->configuration_min_cas_mps(i));
  AirState air;
  const double h = s.initial.altitude_m;
  if (!atmosphere(h, s.environment.atmosphere_at(h), air)) return s;  // trim reports it
  const double mach = s.initial.mach ? *s.initial.mach : s.initial.tas_mps.value_or(0.0) / air.a_mps;
  s.configuration.initial = configuration_for_speed(min_cas, cas_from_mach(mach, air.p_Pa));
  s.initial.configuration = s.configuration.initial;
  return s;
}

}  // namespace

double default_gravity(const AircraftParams& a) { return a.gravity_mps2.value_or(kStandardGravity); }

bool has_recorded_measurements(const FlightSpec& spec) {
  return spec.recorded && spec.recorded->kind == RecordedKind::measurements_csv;
}

FlightSpec load_flight_file(const std::string& path) {
  FlightSpec f;
  f.file = path;
  MapDecoder d(load_yaml_file(path), path, "");
  {
    const std::string rel = d.string("aircraft");
    f.aircraft_file = resolve_path(path, rel);
    if (!source_file_exists(f.aircraft_file))
      d.fail_at("aircraft", "aircraft file not found: " + f.aircraft_file);
    f.aircraft = load_aircraft_file(f.aircraft_file);
  }
  if (d.has("source")) {  // a recorded flight: its truth or measurements come from a file
    decode_recorded_flight(d, f);
    return f;
  }
  {
    MapDecoder initial = d.map("initial");
    const YAML::Mark m = initial.node().Mark();
    f.initial_line = m.line + 1;
    f.initial_column = m.column + 1;
    f.initial = decode_initial(initial);
  }
  f.environment.gravity_mps2 = default_gravity(f.aircraft);
  if (auto air = d.optional_map("air")) decode_air(*air, f.environment, f.turbulence);
  if (auto earth = d.optional_map("earth")) decode_earth(*earth, f.environment);
  f.duration_s = d.number("duration_s", Range{0.0, 86400.0, true, false});
  f.rate_hz = d.number_or("rate_hz", 100.0, Range::closed(1.0, 10000.0));
  if (auto integ = d.optional_map("integrator")) f.integrator = decode_integrator(*integ);
  if (auto seq = d.optional_sequence("controls")) {
    for (MapDecoder& in : sequence_of_maps(*seq, path, "controls")) {
      ControlInput ci = decode_input(in);
      if (ci.engine >= static_cast<int>(f.aircraft.engines.size()))
        in.fail_at("engine", fmt::format("the aircraft has {} engines", f.aircraft.engines.size()));
      if (ci.start_s >= f.duration_s)
        in.fail_at("start_s", fmt::format("expected a start before the end of the flight ({:g} s)", f.duration_s));
      f.inputs.push_back(ci);
    }
  }
  const auto aero = make_aero_model(f.aircraft.aero);
  if (auto cfg = d.optional_map("configuration"))
    f.configuration = decode_configuration(*cfg, *aero, f.configuration_by_speed);
  f.initial.configuration = f.configuration.initial;
  const ManoeuvreContext ctx{f.initial, f.duration_s, aero->alpha_max(),
                             f.aircraft.engines.at(0).throttle_min, f.aircraft.engines.at(0).throttle_max};
  if (auto ap = d.optional_map("autopilot")) f.autopilot = decode_autopilot(*ap, ctx);
  if (auto seq = d.optional_sequence("manoeuvres")) {
    if (!f.autopilot) d.fail_at("manoeuvres", "manoeuvres need an 'autopilot:' section (the autopilot flies them)");
    f.manoeuvres = decode_manoeuvres(*seq, path, *f.autopilot, ctx);
  }
  d.finish();
  return f;
}

PreparedFlight prepare_flight(const FlightSpec& spec) {
  if (spec.configuration_by_speed && !spec.recorded) return prepare_flight(with_configuration_by_speed(spec));
  PreparedFlight p;
  p.aircraft = std::make_unique<Aircraft>(spec.aircraft);
  if (spec.recorded) {  // nothing to trim or command: run_flight reads the file
    p.recorded = spec.recorded;
    p.setup.aircraft = p.aircraft.get();
    p.setup.environment = spec.environment;
    p.setup.duration_s = spec.duration_s;
    p.setup.rate_hz = spec.rate_hz;
    return p;
  }
  try {
    p.trim = trim(*p.aircraft, spec.environment, spec.initial);  // in the mean wind
  } catch (const TrimError& e) {
    if (spec.initial_line == 0) throw;
    std::string what = std::string("cannot be trimmed: ") + e.what();
    const AeroModel& aero = p.aircraft->aero();
    if (aero.configuration_count() > 1)
      what += fmt::format(" (configuration '{}'; the flap lever, configuration: {{initial: NAME | by_speed}}, "
                          "selects another)",
                          aero.configuration_name(static_cast<int>(std::lround(spec.initial.configuration))));
    throw ConfigError(spec.file, spec.initial_line, spec.initial_column, "initial", what);
  }
  p.setup.aircraft = p.aircraft.get();
  p.setup.environment = spec.environment;
  if (spec.turbulence) {
    DrydenSpec d = *spec.turbulence;
    d.heading_rad = spec.initial.heading_rad;  // gust axes along the flight's mean heading
    if (d.span_m == 0.0)
      d.span_m = spec.aircraft.wing_span_m.value_or(p.aircraft->aero().reference().span_m);
    // The band's edge at the trimmed airspeed, and tables over the path this flight can fly.
    d.reference_tas_mps = p.trim.truth.tas_mps;
    d.tabulated_xi = dryden_path_extent(d, spec.duration_s, p.trim.truth.altitude_m);
    p.setup.environment.turbulence = std::make_shared<const DrydenField>(d);
  }
  if (spec.autopilot) {
    // Engaged at the trim: its states make its commands the trim's (an equilibrium).
    auto ap = std::make_shared<Autopilot>(*p.aircraft, spec.environment, p.trim, *spec.autopilot,
                                          spec.manoeuvres, spec.inputs, spec.configuration);
    p.setup.initial_state = full_state(
        p.trim.state, make_layout(*p.aircraft, p.setup.environment, *ap), ap->initial_state());
    p.setup.commands = std::move(ap);
  } else {
    p.setup.commands = std::make_shared<OpenLoopCommands>(
        ControlSchedule(p.trim.commands, spec.inputs, p.aircraft->engine_count()));
    p.setup.initial_state =
        full_state(p.trim.state, make_layout(*p.aircraft, p.setup.environment, *p.setup.commands), {});
  }
  p.setup.duration_s = spec.duration_s;
  p.setup.rate_hz = spec.rate_hz;
  p.setup.integrator = spec.integrator;
  p.setup.configuration = ConfigurationSchedule(spec.configuration, p.aircraft->aero().configuration_travel_s());
  return p;
}

}  // namespace fdi
