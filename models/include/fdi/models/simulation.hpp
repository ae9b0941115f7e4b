#pragma once
// One simulated flight: from an initial state, open-loop inputs, to the truth at the base rate.
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fdi/models/aircraft.hpp"
#include "fdi/models/command_source.hpp"
#include "fdi/models/configuration.hpp"
#include "fdi/models/environment.hpp"
#include "fdi/models/ode_solver.hpp"
#include "fdi/models/rigid_body.hpp"
#include "fdi/models/truth_sample.hpp"

namespace fdi {

struct SimError {
  double t = 0.0;      // time reached
  std::string reason;  // what failed
};

struct SimulationSetup {
  const Aircraft* aircraft = nullptr;
  Environment environment;
  std::vector<double> initial_state;  // rigid_body.hpp StateLayout (see full_state)
  std::shared_ptr<const CommandSource> commands;
  double duration_s = 0.0;
  double rate_hz = 100.0;  // truth output rate
  IntegratorOptions integrator;
  // The flap lever's plan as flown (each run fires it afresh from a copy); by default the
  // aircraft's first configuration throughout.
  ConfigurationSchedule configuration;
};

// The setup's flight as an ODE model, its flap schedule as set up (no lever moved yet): for
// derivatives outside simulate() (tests, benchmarks, equilibria).
FlightModel make_flight_model(const SimulationSetup& s);

struct SimulationStats {
  IntegratorStats integrator;
  long samples = 0;
};

// Receives each truth sample in time order; returning false stops the simulation.
using TruthSink = std::function<bool(const TruthSample&)>;

// Runs the flight, streaming samples to the sink. Never throws for a failed integration: the
// error (time and reason) is returned and the samples before it have been delivered.
std::optional<SimError> simulate(const SimulationSetup& setup, const TruthSink& sink,
                                 SimulationStats* stats = nullptr);

struct Trajectory {
  std::vector<TruthSample> samples;
  std::optional<SimError> error;
  SimulationStats stats;
};

// Runs the flight and keeps every sample in memory.
Trajectory simulate(const SimulationSetup& setup);

// Typical magnitude of each state, for absolute tolerances.
std::vector<double> typical_state_magnitudes(const Aircraft& aircraft, const Environment& env,
                                             const CommandSource& commands);

}  // namespace fdi
