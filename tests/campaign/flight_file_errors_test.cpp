// Flight and aircraft files: every bad file in tests/data/bad/ must be refused before anything
// runs, with the exact message a user reads (file:line:column: key.path: what was expected), and
// the real scenarios must load with their values intact (units converted, nothing dropped).
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "fdi/config/aircraft_file.hpp"
#include "fdi/config/flight_file.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/parsing/config_error.hpp"
#include "test_support.hpp"

namespace fdi {
namespace flight_file_errors_test {

namespace fs = std::filesystem;

enum class Kind { flight, aircraft };

struct BadFileCase {
  std::string file;      // under tests/data/bad/
  Kind kind;             // which loader reads it
  std::string expected;  // the message after the file name: ":line:column: key.path: message"
  // The file the message names when it is not `file` itself (an error inside a referenced file).
  std::string reported = "";
};

// gtest prints the case by its file name, not as bytes.
void PrintTo(const BadFileCase& c, std::ostream* os) { *os << c.file; }

// The file name as the loader prints it: what was passed in, or, for a file reached through
// another one, the referring file's folder joined with the reference and normalised.
std::string bad_path(const std::string& name) { return test::data_path("bad/" + name); }
std::string resolved_bad_path(const std::string& name) {
  return (fs::path(test::data_path("bad")) / name).lexically_normal().string();
}

std::string load_error(const BadFileCase& c) {
  try {
    if (c.kind == Kind::flight)  // as `fdibench simulate` does before anything runs
      prepare_flight(load_flight_file(bad_path(c.file)));
    else
      load_aircraft_file(bad_path(c.file));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(loaded without an error)";
}

const std::vector<BadFileCase>& bad_files() {
  static const std::vector<BadFileCase> cases = {
      // Unknown keys: the nearest valid key when one is close, else the list of valid keys.
      {"flight_top_level_key_typo.yaml", Kind::flight,
       ":5:1: contols: unknown key 'contols'; did you mean 'controls'?"},
      {"flight_nested_key_typo.yaml", Kind::flight,
       ":3:41: initial.headng_deg: unknown key 'headng_deg'; did you mean 'heading_deg'?"},
      // A condition with no steady flight is refused at its place in the file, before a run.
      {"flight_initial_too_slow.yaml", Kind::flight,
       ":3:10: initial: cannot be trimmed: no steady flight found at 600 m, 50.00 m/s (required CL "
       "= 3.133): too slow for this mass, or outside the model's range"},
      {"flight_nested_key_unknown.yaml", Kind::flight,
       ":4:32: air.humidity_pct: unknown key 'humidity_pct'; valid keys: atmosphere_table, "
       "baro_correction_m, delta_isa_K, shear_reference_altitude_m, turbulence, wind_ned_mps, "
       "wind_shear_ned_per_m, wind_table"},
      {"flight_turbulence_not_a_mapping.yaml", Kind::flight,
       ":4:44: air.turbulence: expected a mapping, found 'moderate'"},
      // The turbulence band's edge (DrydenSpec::max_frequency_hz): positive, given one way.
      {"flight_turbulence_band_zero.yaml", Kind::flight,
       ":4:56: air.turbulence.max_frequency_hz: expected a number in (0, 50], found 0"},
      {"flight_turbulence_band_twice.yaml", Kind::flight,
       ":4:71: air.turbulence.max_frequency_hz: give the band's edge either as max_frequency_hz or "
       "as omega_max, not both"},
      {"flight_rotating_earth_with_gravity.yaml", Kind::flight,
       ":4:58: earth.gravity_mps2: the rotating Earth uses WGS-84 gravity; gravity_mps2 is for "
       "model: flat"},
      // An optional key read only on one branch (engine, for throttle inputs) is still offered.
      {"flight_throttle_engine_typo.yaml", Kind::flight,
       ":6:68: controls[0].engin: unknown key 'engin'; did you mean 'engine'?"},
      // Wrong types.
      {"flight_duration_is_text.yaml", Kind::flight,
       ":4:13: duration_s: expected a number in (0, 86400], found 'two minutes'"},
      {"flight_controls_is_mapping.yaml", Kind::flight,
       ":6:3: controls: expected a sequence, found a mapping"},
      {"flight_duration_hex.yaml", Kind::flight,
       ":4:13: duration_s: expected a number in (0, 86400], found '0x10'"},
      {"flight_altitude_quoted.yaml", Kind::flight,
       ":3:23: initial.altitude_m: expected a number in [-1000, 20000], found the quoted string "
       "\"600\""},
      {"flight_wind_table_not_increasing.yaml", Kind::flight,
       ":7:20: air.wind_table[1].altitude_m: expected altitudes in increasing order, found 400 "
       "after 500"},
      // ISA offsets by altitude (AtmosphereProfile): the table or the constants, rows in order.
      {"flight_atmosphere_table_with_constant.yaml", Kind::flight,
       ":5:16: air.delta_isa_K: give the offsets either as constants or in atmosphere_table's rows, "
       "not both"},
      {"flight_atmosphere_table_not_increasing.yaml", Kind::flight,
       ":7:20: air.atmosphere_table[1].altitude_m: expected altitudes in increasing order, found 0 "
       "after 3000"},
      {"flight_atmosphere_table_row_key_typo.yaml", Kind::flight,
       ":7:7: air.atmosphere_table[1]: missing key 'baro_correction_m' (expected a number in [-1000, "
       "1000]); is 'baro_corection_m' on line 7 a misspelling of it?"},
      {"flight_atmosphere_table_offset_out_of_range.yaml", Kind::flight,
       ":6:60: air.atmosphere_table[0].baro_correction_m: expected a number in [-1000, 1000], found "
       "1500"},
      {"flight_wind_two_components.yaml", Kind::flight,
       ":4:21: air.wind_ned_mps: expected a sequence of 3 numbers, found 2 values"},
      {"flight_top_level_sequence.yaml", Kind::flight,
       ":1:1: expected a mapping at the top of the file, found a sequence"},
      // An empty value is reported at its key, not at whatever follows it.
      {"flight_empty_value.yaml", Kind::flight,
       ":4:1: duration_s: expected a number in (0, 86400], found nothing"},
      {"flight_initial_empty.yaml", Kind::flight, ":4:1: initial: expected a mapping, found nothing"},
      // Out of range.
      {"flight_negative_duration.yaml", Kind::flight,
       ":4:13: duration_s: expected a number in (0, 86400], found -5"},
      {"flight_zero_rate.yaml", Kind::flight,
       ":5:10: rate_hz: expected a number in [1, 10000], found 0"},
      {"flight_altitude_too_high.yaml", Kind::flight,
       ":3:23: initial.altitude_m: expected a number in [-1000, 20000], found 30000"},
      {"flight_supersonic_mach.yaml", Kind::flight,
       ":3:34: initial.mach: expected a number in (0, 1), found 1.2"},
      {"flight_amplitude_out_of_range.yaml", Kind::flight,
       ":6:79: controls[0].amplitude_deg: expected a number in [-60, 60], found 90"},
      // Missing, doubled and conflicting keys.
      {"flight_missing_duration.yaml", Kind::flight,
       ":2:1: missing key 'duration_s' (expected a number in (0, 86400])"},
      {"flight_missing_initial.yaml", Kind::flight, ":2:1: missing key 'initial' (expected a mapping)"},
      {"flight_both_altitudes.yaml", Kind::flight,
       ":3:41: initial.altitude_ft: give only one of altitude_m, altitude_ft, found altitude_m, "
       "altitude_ft"},
      {"flight_no_speed.yaml", Kind::flight,
       ":3:10: initial: expected one of the keys tas_mps, tas_kt, mach, found none"},
      {"flight_duplicate_key.yaml", Kind::flight,
       ":6:1: duration_s: duplicate key (first given on line 4)"},
      {"flight_turn_without_rate.yaml", Kind::flight,
       ":3:10: initial: a turn trim needs a non-zero turn_rate_dps"},
      // Files.
      {"flight_missing_aircraft_file.yaml", Kind::flight,
       ":2:11: aircraft: aircraft file not found: " + resolved_bad_path("no_such_aircraft.yaml")},
      {"flight_yaml_syntax_error.yaml", Kind::flight,
       ":4:11: YAML syntax error: end of map flow not found"},
      {"flight_bad_aircraft.yaml", Kind::flight,
       ":9:36: actuators.elevator.max_deg: expected max_deg above min_deg",
       "aircraft_min_above_max.yaml"},
      // The control schedule and the integrator.
      {"flight_bad_channel.yaml", Kind::flight,
       ":6:15: controls[0].channel: expected one of elevator, aileron, rudder, throttle, found "
       "'flaps'"},
      {"flight_bad_shape.yaml", Kind::flight,
       ":7:31: controls[1].shape: expected one of step, pulse, doublet, ramp, found 'sine'"},
      {"flight_doublet_without_width.yaml", Kind::flight,
       ":6:5: controls[0]: missing key 'width_s' (expected a number > 0)"},
      {"flight_step_with_width.yaml", Kind::flight, ":6:58: controls[0].width_s: a step has no width"},
      {"flight_start_after_end.yaml", Kind::flight,
       ":6:48: controls[0].start_s: expected a start before the end of the flight (120 s)"},
      {"flight_throttle_engine_3.yaml", Kind::flight,
       ":6:76: controls[0].engine: the aircraft has 2 engines"},
      {"flight_bad_integrator.yaml", Kind::flight,
       ":5:22: integrator.method: expected one of cvode_adams, cvode_bdf, arkode_erk, rk4, found "
       "'euler'"},
      // Aircraft files.
      {"aircraft_min_above_max.yaml", Kind::aircraft,
       ":9:36: actuators.elevator.max_deg: expected max_deg above min_deg"},
      {"aircraft_inertia_not_positive_definite.yaml", Kind::aircraft,
       ":4:64: inertia_kgm2.ixz: the inertia matrix is not positive definite (needs ixx izz > "
       "ixz^2)"},
      {"aircraft_gravity_key_typo.yaml", Kind::aircraft,
       ":5:1: gravity_mps: unknown key 'gravity_mps'; did you mean 'gravity_mps2'?"},
      {"aircraft_no_engines.yaml", Kind::aircraft, ":12:10: engines: expected 1 to 4 engines, found 0"},
      {"aircraft_negative_mass.yaml", Kind::aircraft,
       ":3:10: mass_kg: expected a number > 0, found -120000"},
      {"aircraft_cg_two_components.yaml", Kind::aircraft,
       ":6:14: cg_struct_m: expected a sequence of 3 numbers, found 2 values"},
      {"aircraft_unknown_aero_model.yaml", Kind::aircraft,
       ":18:10: aerodynamics.model: expected one of rcam, b747, found 'dhc2'"},
      {"aircraft_missing_rudder.yaml", Kind::aircraft,
       ":9:3: actuators: missing key 'rudder' (expected a mapping)"},
      // The flap lever.
      {"configuration_unknown_setting.yaml", Kind::flight,
       ":5:26: configuration.initial: expected one of clean, flaps_20, landing, by_speed, found 'flaps_30'; did you mean 'flaps_20'?"},
      {"configuration_two_triggers.yaml", Kind::flight,
       ":8:32: configuration.changes[0].cas_above_kt: give only one of at_s, cas_above_kt, cas_below_kt, found "
       "at_s, cas_above_kt"},
      {"configuration_too_slow_clean.yaml", Kind::flight,
       ":3:10: initial: cannot be trimmed: too slow: steady flight at 100.32 m/s needs alpha = 28.49 deg "
       "(CL = 1.043), beyond the model's stall limit 19.56 deg (configuration 'clean'; the flap lever, "
       "configuration: {initial: NAME | by_speed}, selects another)"},
      // The autopilot and its manoeuvres.
      {"autopilot_key_typo.yaml", Kind::flight,
       ":5:34: autopilot.heading_hld: unknown key 'heading_hld'; did you mean 'heading_hold'?"},
      {"autopilot_hold_not_boolean.yaml", Kind::flight,
       ":6:15: autopilot.speed_hold: expected true or false, found 'on'"},
      {"autopilot_gain_out_of_range.yaml", Kind::flight,
       ":5:36: autopilot.pitch_bandwidth_radps: expected a number in (0, 20], found -1.5"},
      {"autopilot_altitude_hold_in_climb.yaml", Kind::flight,
       ":5:12: autopilot: the altitude hold needs a level initial trim (gamma 0); fly a climb "
       "manoeuvre from a level trim, or set altitude_hold: false to hold the trim's pitch attitude "
       "(altitude_hold is on by default)"},
      {"autopilot_manoeuvres_without_autopilot.yaml", Kind::flight,
       ":6:3: manoeuvres: manoeuvres need an 'autopilot:' section (the autopilot flies them)"},
      {"autopilot_unknown_manoeuvre.yaml", Kind::flight,
       ":8:12: manoeuvres[1].type: expected one of pitch_up, sideslip, turn, bank_to_bank, climb, "
       "found 'barrel_roll'"},
      {"autopilot_alpha_beyond_stall.yaml", Kind::flight,
       ":7:53: manoeuvres[0].target_alpha_deg: expected an alpha below the aircraft model's stall "
       "(18 deg), found 20 deg"},
      {"autopilot_two_targets.yaml", Kind::flight,
       ":7:77: manoeuvres[0].target_load_factor: give only one of target_alpha_deg, "
       "target_load_factor"},
      {"autopilot_key_of_another_type.yaml", Kind::flight,
       ":7:67: manoeuvres[0].bank_deg: unknown key 'bank_deg'; valid keys: hold_s, start_s, "
       "target_beta_deg, target_beta_rad, transition_s, type"},
      {"autopilot_overlap.yaml", Kind::flight,
       ":9:31: manoeuvres[2].start_s: starts at 45 s, while manoeuvres[0] (turn) holds the lateral "
       "axis until 48 s"},
      {"autopilot_climb_without_altitude_hold.yaml", Kind::flight,
       ":7:12: manoeuvres[0].type: a climb needs the altitude hold (autopilot.altitude_hold: true): "
       "it captures the target"},
      {"autopilot_climb_below.yaml", Kind::flight,
       ":8:65: manoeuvres[1].target_altitude_m: a climb needs a target above the altitude held "
       "before it (800 m), found 700 m"},
      {"autopilot_bank_to_bank_short_period.yaml", Kind::flight,
       ":7:63: manoeuvres[0].period_s: the period (12 s) must be at least 4 transitions (20 s)"},
      // The B747 model's flight-condition tables.
      {"aircraft_b747_mach_not_increasing.yaml", Kind::aircraft,
       ":34:13: aerodynamics.conditions[1].mach: expected conditions in increasing Mach order, "
       "found 0.65 after 0.8"},
      {"aircraft_b747_missing_derivative.yaml", Kind::aircraft,
       ":32:14: aerodynamics.conditions[0].yaw: missing key 'r' (expected a number)"},
      {"aircraft_b747_cl_max_below_break.yaml", Kind::aircraft,
       ":27:109: aerodynamics.conditions[0].lift.max: expected CL_max above the lift at the break "
       "(0.8601)"},
      {"aircraft_b747_negative_min_drag.yaml", Kind::aircraft,
       ":28:35: aerodynamics.conditions[0].drag.alpha: the induced-drag polar through this CD and "
       "CD_alpha has a negative minimum drag (-0.0102); expected CD_alpha below 0.6470"},
  };
  return cases;
}

class BadFile : public ::testing::TestWithParam<BadFileCase> {};

TEST_P(BadFile, IsRefusedWithTheExactMessage) {
  const BadFileCase& c = GetParam();
  const std::string named = c.reported.empty() ? bad_path(c.file) : resolved_bad_path(c.reported);
  EXPECT_EQ(load_error(c), named + c.expected);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadFile, ::testing::ValuesIn(bad_files()),
                         [](const ::testing::TestParamInfo<BadFileCase>& info) {
                           std::string name = fs::path(info.param.file).stem().string();
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

// A bad file added to the corpus without a case here would never be checked.
TEST(BadFileCorpus, EveryFileHasACase) {
  std::set<std::string> listed;
  for (const auto& c : bad_files()) listed.insert(c.file);
  std::set<std::string> on_disk;
  for (const auto& entry : fs::directory_iterator(test::data_path("bad")))
    on_disk.insert(entry.path().filename().string());
  EXPECT_EQ(on_disk, listed);
}

// The error carries its position as numbers too, for tools that jump to it.
TEST(ConfigErrorFields, CarryThePositionAndTheKeyPath) {
  try {
    load_flight_file(bad_path("flight_supersonic_mach.yaml"));
    FAIL() << "the file loaded";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), bad_path("flight_supersonic_mach.yaml"));
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 34);
    EXPECT_EQ(e.key_path(), "initial.mach");
    EXPECT_EQ(e.message(), "expected a number in (0, 1), found 1.2");
  }
}

TEST(ConfigErrorFields, UnreadableFileHasNoPosition) {
  const std::string path = bad_path("no_such_flight.yaml");
  try {
    load_flight_file(path);
    FAIL() << "a missing file loaded";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot open the file");
    EXPECT_EQ(e.line(), 0);
  }
}

// The shipped scenarios: every value arrives, in SI units and radians.
TEST(ShippedScenarios, ApproachFlightLoads) {
  const std::string path = test::source_path("scenarios/flights/approach.yaml");
  const FlightSpec f = load_flight_file(path);
  EXPECT_EQ(f.file, path);
  EXPECT_EQ(f.aircraft_file,
            fs::path(test::source_path("scenarios/aircraft/rcam.yaml")).lexically_normal().string());
  EXPECT_DOUBLE_EQ(f.duration_s, 120.0);
  EXPECT_DOUBLE_EQ(f.rate_hz, 100.0);
  EXPECT_DOUBLE_EQ(f.initial.altitude_m, 600.0);
  ASSERT_TRUE(f.initial.tas_mps.has_value());
  EXPECT_DOUBLE_EQ(*f.initial.tas_mps, 80.0);
  EXPECT_FALSE(f.initial.mach.has_value());
  EXPECT_DOUBLE_EQ(f.initial.gamma_rad, 0.0);
  EXPECT_DOUBLE_EQ(f.initial.turn_rate_radps, 0.0);
  EXPECT_EQ(f.environment.wind.constant_ned_mps, Vec3::Zero());
  EXPECT_TRUE(f.environment.wind.is_uniform());
  EXPECT_DOUBLE_EQ(f.environment.atmosphere.delta_isa_K, 0.0);
  // RCAM's own g reaches the flight's environment.
  EXPECT_DOUBLE_EQ(f.environment.gravity_mps2, 9.81);
  EXPECT_EQ(f.integrator.method, IntegratorMethod::cvode_adams);
  EXPECT_DOUBLE_EQ(f.integrator.rtol, 1e-8);

  ASSERT_EQ(f.inputs.size(), 3u);
  const ControlChannel channels[] = {ControlChannel::elevator, ControlChannel::aileron,
                                     ControlChannel::rudder};
  const double starts[] = {10.0, 40.0, 70.0};
  const double amplitudes_deg[] = {2.0, 5.0, 5.0};
  for (size_t i = 0; i < 3; ++i) {
    SCOPED_TRACE("controls[" + std::to_string(i) + "]");
    EXPECT_EQ(f.inputs[i].channel, channels[i]);
    EXPECT_EQ(f.inputs[i].shape, InputShape::doublet);
    EXPECT_DOUBLE_EQ(f.inputs[i].start_s, starts[i]);
    EXPECT_DOUBLE_EQ(f.inputs[i].width_s, 1.5);
    EXPECT_DOUBLE_EQ(f.inputs[i].amplitude, amplitudes_deg[i] * kPi / 180.0);
    EXPECT_EQ(f.inputs[i].engine, -1);
  }
}

TEST(ShippedScenarios, RcamAircraftLoads) {
  const AircraftParams a = load_aircraft_file(test::source_path("scenarios/aircraft/rcam.yaml"));
  EXPECT_EQ(a.name, "rcam");
  EXPECT_DOUBLE_EQ(a.mass_kg, 120000.0);
  EXPECT_DOUBLE_EQ(a.ixx_kgm2, 4808400.0);
  EXPECT_DOUBLE_EQ(a.iyy_kgm2, 7680000.0);
  EXPECT_DOUBLE_EQ(a.izz_kgm2, 11990400.0);
  EXPECT_DOUBLE_EQ(a.ixz_kgm2, 251076.0);
  ASSERT_TRUE(a.gravity_mps2.has_value());
  EXPECT_DOUBLE_EQ(*a.gravity_mps2, 9.81);
  EXPECT_EQ(a.cg_struct_m, Vec3(1.518, 0.0, 0.66));
  // Actuator limits arrive in radians.
  EXPECT_DOUBLE_EQ(a.elevator.min_rad, -25.0 * kPi / 180.0);
  EXPECT_DOUBLE_EQ(a.elevator.max_rad, 10.0 * kPi / 180.0);
  EXPECT_DOUBLE_EQ(a.rudder.rate_max_radps, 25.0 * kPi / 180.0);
  ASSERT_EQ(a.engines.size(), 2u);
  EXPECT_EQ(a.engines[0].position_struct_m, Vec3(0.0, -7.94, -1.9));
  EXPECT_EQ(a.engines[1].position_struct_m, Vec3(0.0, 7.94, -1.9));
  for (const auto& e : a.engines) {
    EXPECT_DOUBLE_EQ(e.thrust_per_throttle_N, 1177200.0);
    EXPECT_DOUBLE_EQ(e.time_constant_s, 1.5);
  }
  const auto& aero = std::get<RcamAeroParams>(a.aero);
  EXPECT_FALSE(aero.fixed_density_kgpm3.has_value());  // flown in ISA density (rcam.yaml says why)
  EXPECT_TRUE(aero.ports_moment_transfer);
  EXPECT_DOUBLE_EQ(aero.wing_area_m2, 260.0);
  EXPECT_DOUBLE_EQ(aero.alpha_max_rad, 18.0 * kPi / 180.0);
  std::string why;
  EXPECT_TRUE(a.is_valid(&why)) << why;
}

}  // namespace flight_file_errors_test
}  // namespace fdi
