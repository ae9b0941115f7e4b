#include "fdi/config/aircraft_file.hpp"

#include <fmt/format.h>

#include <cmath>

#include "fdi/models/constants.hpp"

namespace fdi {
namespace {

ActuatorParams decode_actuator(MapDecoder d) {
  ActuatorParams a;
  a.min_rad = d.number("min_deg", Range::closed(-90, 90)) * kDegToRad;
  a.max_rad = d.number("max_deg", Range::closed(-90, 90)) * kDegToRad;
  if (!(a.min_rad < a.max_rad)) d.fail_at("max_deg", "expected max_deg above min_deg");
  a.rate_max_radps = d.number("rate_limit_dps", Range::positive()) * kDegToRad;
  a.time_constant_s = d.number("time_constant_s", Range{0.0, 10.0, true, false});
  d.finish();
  return a;
}

EngineParams decode_engine(MapDecoder d) {
  EngineParams e;
  e.position_struct_m = d.vec3("position_struct_m");
  e.thrust_per_throttle_N = d.number("thrust_per_throttle_N", Range::positive());
  e.throttle_min = d.number("throttle_min");
  e.throttle_max = d.number("throttle_max");
  if (!(e.throttle_min < e.throttle_max)) d.fail_at("throttle_max", "expected throttle_max above throttle_min");
  e.density_lapse_exponent = d.number_or("density_lapse_exponent", 0.0, Range::closed(0, 3));
  // Thrust line inclined nose-up from the body x axis in the x-z plane (B747: CR-2144's 2.5 deg).
  const double incl = d.optional_angle("thrust_inclination", Range::closed(-15, 15)).value_or(0.0);
  e.thrust_axis_body = Vec3(std::cos(incl), 0.0, -std::sin(incl));
  e.time_constant_s = d.number("time_constant_s", Range{0.0, 60.0, true, false});
  d.finish();
  return e;
}

RcamAeroParams decode_rcam(MapDecoder& d) {
  RcamAeroParams p;
  const std::string density = d.choice("density", {"constant", "isa"});
  if (density == "constant")
    p.fixed_density_kgpm3 = d.number("density_kgpm3", Range{0.0, 2.0, true, false});
  else
    p.fixed_density_kgpm3.reset();
  p.ports_moment_transfer = d.choice("moment_transfer", {"ports", "consistent"}) == "ports";
  p.wing_area_m2 = d.number("wing_area_m2", Range::positive());
  p.tail_area_m2 = d.number("tail_area_m2", Range::positive());
  p.chord_m = d.number("chord_m", Range::positive());
  p.tail_arm_m = d.number("tail_arm_m", Range::positive());
  p.aero_centre_struct_m = d.vec3("aero_centre_struct_m");
  p.downwash_gradient = d.number("downwash_gradient", Range::closed(0, 1));
  p.alpha_zero_lift_rad = d.number("alpha_zero_lift_deg", Range::closed(-30, 10)) * kDegToRad;
  p.lift_slope = d.number("lift_slope_per_rad", Range::positive());
  const Vec3 cubic = d.vec3("cubic_a3_a2_a1");
  p.cubic_a3 = cubic[0];
  p.cubic_a2 = cubic[1];
  p.cubic_a1 = cubic[2];
  p.cubic_a0 = d.number("cubic_a0");
  p.alpha_switch_rad = d.number("alpha_switch_deg", Range::closed(0, 30)) * kDegToRad;
  p.cd_min = d.number("cd_min", Range::positive());
  p.alpha_min_rad = d.number("alpha_min_deg", Range::closed(-30, 0)) * kDegToRad;
  p.alpha_max_rad = d.number("alpha_max_deg", Range::closed(0, 40)) * kDegToRad;
  p.lift_scale = d.number_or("lift_scale", 1.0, Range::positive());
  p.drag_scale = d.number_or("drag_scale", 1.0, Range::positive());
  return p;
}

// One CR-2144 flight condition: trim values and stability-axis derivatives (per rad), each
// coefficient in its own mapping.
B747FlightCondition decode_b747_condition(MapDecoder& d) {
  B747FlightCondition c;
  c.name = d.string("name");
  c.mach = d.number("mach", Range{0.0, 1.0, true, true});
  c.alpha_trim_rad = d.number("alpha_trim_deg", Range::closed(-10, 20)) * kDegToRad;
  {
    MapDecoder m = d.map("lift");
    c.cl_trim = m.number("trim", Range::positive());
    c.cl_alpha = m.number("alpha", Range::positive());
    c.cl_q = m.number("q");
    c.cl_mach = m.number("mach");
    c.cl_elevator = m.number("elevator");
    c.alpha_break_rad = m.number("break_alpha_deg", Range::closed(-10, 30)) * kDegToRad;
    if (!(c.alpha_break_rad > c.alpha_trim_rad))
      m.fail_at("break_alpha_deg", fmt::format("expected a break above the trim alpha ({:g} deg): the "
                                               "tabulated trim lies on the straight lift line",
                                               c.alpha_trim_rad * kRadToDeg));
    c.cl_max = m.number("max", Range::positive());
    if (!(c.cl_max > c.cl_at_break()))
      m.fail_at("max", fmt::format("expected CL_max above the lift at the break ({:.4f})", c.cl_at_break()));
    m.finish();
  }
  {
    MapDecoder m = d.map("drag");
    c.cd_trim = m.number("trim", Range::positive());
    c.cd_alpha = m.number("alpha", Range::positive());
    c.cd_mach = m.number("mach");
    if (!(c.cd_min() > 0.0))
      m.fail_at("alpha", fmt::format("the induced-drag polar through this CD and CD_alpha has a "
                                     "negative minimum drag ({:.4f}); expected CD_alpha below {:.4f}",
                                     c.cd_min(), 2.0 * c.cl_alpha * c.cd_trim / c.cl_trim));
    m.finish();
  }
  {
    MapDecoder m = d.map("pitch");
    c.cm_trim = m.number("trim");
    c.cm_alpha = m.number("alpha");
    c.cm_q = m.number("q");
    c.cm_alphadot = m.number("alphadot");
    c.cm_mach = m.number("mach");
    c.cm_elevator = m.number("elevator");
    m.finish();
  }
  {
    MapDecoder m = d.map("side_force");
    c.cy_beta = m.number("beta");
    c.cy_rudder = m.number("rudder");
    m.finish();
  }
  {
    MapDecoder m = d.map("roll");
    c.croll_beta = m.number("beta");
    c.croll_p = m.number("p");
    c.croll_r = m.number("r");
    c.croll_aileron = m.number("aileron");
    c.croll_rudder = m.number("rudder");
    m.finish();
  }
  {
    MapDecoder m = d.map("yaw");
    c.cn_beta = m.number("beta");
    c.cn_p = m.number("p");
    c.cn_r = m.number("r");
    c.cn_aileron = m.number("aileron");
    c.cn_rudder = m.number("rudder");
    m.finish();
  }
  d.finish();
  return c;
}

// A configuration's flight conditions, in increasing Mach order.
std::vector<B747FlightCondition> decode_b747_conditions(MapDecoder& d, double alpha_min_rad) {
  std::vector<B747FlightCondition> out;
  const YAML::Node seq = d.sequence("conditions");
  if (seq.size() < 1) d.fail_at("conditions", "expected at least one flight condition");
  for (MapDecoder& c : sequence_of_maps(seq, d.file(), d.child_path("conditions"))) {
    out.push_back(decode_b747_condition(c));
    const auto& cur = out.back();
    if (out.size() > 1 && !(cur.mach > out[out.size() - 2].mach))
      c.fail_at("mach", fmt::format("expected conditions in increasing Mach order, found {:g} after {:g}",
                                    cur.mach, out[out.size() - 2].mach));
    if (!(alpha_min_rad < cur.alpha_trim_rad)) c.fail_at("alpha_trim_deg", "expected a trim alpha above alpha_min_deg");
  }
  return out;
}

B747AeroParams decode_b747(MapDecoder& d) {
  B747AeroParams p;
  p.wing_area_m2 = d.number("wing_area_m2", Range::positive());
  p.span_m = d.number("span_m", Range::positive());
  p.chord_m = d.number("chord_m", Range::positive());
  p.moment_reference_struct_m = d.vec3("moment_reference_struct_m");
  p.alpha_min_rad = d.number("alpha_min_deg", Range::closed(-30, 0)) * kDegToRad;
  // One configuration as `conditions:`, or several as `configurations:` (by increasing flap).
  const bool several = d.has("configurations");
  if (several && d.has("conditions"))
    d.fail_at("conditions", "expected either conditions (one configuration) or configurations, not both");
  if (several) {
    const YAML::Node seq = d.sequence("configurations");
    if (seq.size() < 1) d.fail_at("configurations", "expected at least one configuration");
    for (MapDecoder& k : sequence_of_maps(seq, d.file(), d.child_path("configurations"))) {
      B747Configuration c;
      c.name = k.string("name");
      for (const auto& other : p.configurations)
        if (other.name == c.name) k.fail_at("name", fmt::format("configuration '{}' is given twice", c.name));
      c.conditions = decode_b747_conditions(k, p.alpha_min_rad);
      c.min_cas_mps = k.number_or("min_cas_kt", 0.0, Range::non_negative()) * kKtToMps;
      k.finish();
      p.configurations.push_back(std::move(c));
    }
    p.configuration_travel_s = d.number("configuration_travel_s", Range::positive());
  } else {
    p.configurations.push_back({"clean", decode_b747_conditions(d, p.alpha_min_rad)});
  }
  return p;
}

}  // namespace

AircraftParams decode_aircraft(MapDecoder& d) {
  AircraftParams a;
  a.name = d.string("name");
  a.mass_kg = d.number("mass_kg", Range::positive());
  {
    MapDecoder in = d.map("inertia_kgm2");
    a.ixx_kgm2 = in.number("ixx", Range::positive());
    a.iyy_kgm2 = in.number("iyy", Range::positive());
    a.izz_kgm2 = in.number("izz", Range::positive());
    a.ixz_kgm2 = in.number("ixz");
    if (!(a.ixx_kgm2 * a.izz_kgm2 > a.ixz_kgm2 * a.ixz_kgm2))
      in.fail_at("ixz", "the inertia matrix is not positive definite (needs ixx izz > ixz^2)");
    in.finish();
  }
  a.gravity_mps2 = d.optional_number("gravity_mps2", Range::closed(9.7, 9.9));
  a.wing_span_m = d.optional_number("wing_span_m", Range{0.0, 200.0, true, false});
  a.cg_struct_m = d.vec3("cg_struct_m");
  a.iru_struct_m = d.vec3("iru_struct_m");
  if (auto probes = d.optional_map("air_data_probes")) {
    // The vanes of ADIRUs 1, 2, 3 (docs/sensors.md: the local flow at each vane).
    std::array<Vec3, 3> aoa, sideslip;
    for (int i = 0; i < 3; ++i) aoa[i] = probes->vec3(fmt::format("aoa_vane_{}_struct_m", i + 1));
    for (int i = 0; i < 3; ++i) sideslip[i] = probes->vec3(fmt::format("sideslip_vane_{}_struct_m", i + 1));
    probes->finish();
    a.aoa_vanes_struct_m = aoa;
    a.sideslip_vanes_struct_m = sideslip;
  }
  {
    MapDecoder act = d.map("actuators");
    a.elevator = decode_actuator(act.map("elevator"));
    a.aileron = decode_actuator(act.map("aileron"));
    a.rudder = decode_actuator(act.map("rudder"));
    act.finish();
  }
  const YAML::Node engines = d.sequence("engines");
  if (engines.size() < 1 || engines.size() > static_cast<size_t>(kMaxEngines))
    d.fail_at("engines", fmt::format("expected 1 to {} engines, found {}", kMaxEngines, engines.size()));
  for (MapDecoder& e : sequence_of_maps(engines, d.file(), d.child_path("engines")))
    a.engines.push_back(decode_engine(e));
  {
    MapDecoder aero = d.map("aerodynamics");
    const std::string model = aero.choice("model", {"rcam", "b747"});
    if (model == "rcam") a.aero = decode_rcam(aero);
    if (model == "b747") a.aero = decode_b747(aero);
    aero.finish();
  }
  d.finish();
  std::string why;
  if (!a.is_valid(&why)) d.fail(why);
  return a;
}

AircraftParams load_aircraft_file(const std::string& path) {
  MapDecoder d(load_yaml_file(path), path, "");
  return decode_aircraft(d);
}

}  // namespace fdi
