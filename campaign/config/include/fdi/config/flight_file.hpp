#pragma once
// Flight files (scenarios/flights/*.yaml): aircraft, initial condition, air, duration, base rate,
// integrator, the open-loop control schedule and, optionally, the autopilot and its manoeuvres.
// Everything is checked before anything runs.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fdi/models/aircraft.hpp"
#include "fdi/models/autopilot_params.hpp"
#include "fdi/models/control_schedule.hpp"
#include "fdi/models/dryden_turbulence.hpp"
#include "fdi/models/environment.hpp"
#include "fdi/models/manoeuvre.hpp"
#include "fdi/models/ode_solver.hpp"
#include "fdi/models/simulation.hpp"
#include "fdi/models/trim.hpp"

namespace fdi {

struct RecordedFlight;  // recorded_flight.hpp

struct FlightSpec {
  std::string file;
  std::string aircraft_file;
  AircraftParams aircraft;
  Environment environment;
  TrimRequest initial;
  double duration_s = 0.0;
  double rate_hz = 100.0;
  IntegratorOptions integrator;
  std::vector<ControlInput> inputs;  // added to the trim commands, or to the autopilot's
  // Without an autopilot the flight is open loop: the trim commands plus the inputs.
  std::optional<AutopilotParams> autopilot;
  std::vector<Manoeuvre> manoeuvres;  // flown by the autopilot
  // The flap lever (`configuration:`): its setting at the trim and its moves; by default the
  // aircraft's first configuration throughout. initial.configuration is its initial setting.
  ConfigurationPlan configuration;
  // `initial: by_speed`: the crew's configuration at the initial speed (the first whose minimum
  // CAS it reaches, the aircraft file's min_cas_kt), chosen by prepare_flight for each run.
  bool configuration_by_speed = false;
  // Dryden turbulence (air.turbulence); the field is built by prepare_flight, oriented along the
  // initial heading. Its seed may be replaced (fdibench simulate --seed) before that.
  std::optional<DrydenSpec> turbulence;
  // Where `initial:` is written, so that an initial condition that cannot be trimmed is reported
  // at its place in the file (line 0: not from a file).
  int initial_line = 0, initial_column = 0;
  // A recorded flight (`source:`, docs/recorded-flights.md): its truth or its measurements come
  // from a CSV, read and checked by load_flight_file (duration_s and rate_hz are then the file's);
  // null for a simulated flight. Shared, immutable, by every run of the flight.
  std::shared_ptr<const RecordedFlight> recorded;
};

FlightSpec load_flight_file(const std::string& path);

// The flight ready to run: the aircraft built, trimmed, the schedule set on the trim commands (or
// the autopilot engaged at the trim, its states appended to the initial state).
struct PreparedFlight {
  std::unique_ptr<Aircraft> aircraft;
  TrimResult trim;
  SimulationSetup setup;
  // A recorded flight: nothing trimmed, no commands; run it with run_flight (flight_truth.hpp).
  std::shared_ptr<const RecordedFlight> recorded;
};

// Throws ConfigError (at the `initial:` block; TrimError when the spec is not from a file) when
// the initial condition cannot be trimmed, std::invalid_argument when the
// autopilot cannot fly this aircraft (no control authority on an axis).
PreparedFlight prepare_flight(const FlightSpec& spec);

// True when the flight's frames come from its file rather than from a sensor suite on its truth.
bool has_recorded_measurements(const FlightSpec& spec);

// Gravity for a flight: the aircraft model's own if it defines one, else standard gravity.
double default_gravity(const AircraftParams& aircraft);

}  // namespace fdi
