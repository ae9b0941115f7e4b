#pragma once
// The cruise of scenarios/flights/cruise.yaml simulated once and recorded through the default
// sensor suite, frame by frame, with the truth beside each frame and the sensor budget an
// estimator is built from: the frame streams of the tests that run every estimator over a flight.
#include <cstdint>
#include <functional>
#include <vector>

#include "fdi/config/flight_file.hpp"
#include "fdi/models/faults/fault_spec.hpp"
#include "fdi/models/sensors/error_budget.hpp"
#include "fdi/models/sensors/sensor_suite.hpp"
#include "fdi/models/simulation.hpp"
#include "test_support.hpp"

namespace fdi::test {

struct CruiseFrames {
  SensorErrorBudget budget;
  AircraftParams aircraft;
  std::vector<TruthSample> truth;
  std::vector<MeasurementFrame> frames;
};

// `duration_s` of the cruise, the sensors drawn from `seed` with `faults`; `alter`, when given,
// changes each frame as it is recorded (bad numbers on the bus).
inline CruiseFrames cruise_frames(double duration_s, std::uint64_t seed, const FaultCase& faults,
                                  const std::function<void(MeasurementFrame&)>& alter = {}) {
  CruiseFrames r;
  FlightSpec spec = load_flight_file(source_path("scenarios/flights/cruise.yaml"));
  spec.duration_s = duration_s;
  const PreparedFlight flight = prepare_flight(spec);
  const SensorGeometry geometry = sensor_geometry(spec.aircraft);
  r.budget = error_budget(SensorSuiteSpec{}, geometry, spec.rate_hz);
  r.aircraft = spec.aircraft;
  SensorSuite suite(SensorSuiteSpec{}, geometry, spec.rate_hz, seed, faults);
  simulate(flight.setup, [&](const TruthSample& s) {
    MeasurementFrame f = suite.step(s);
    if (alter) alter(f);
    r.truth.push_back(s);
    r.frames.push_back(f);
    return true;
  });
  return r;
}

}  // namespace fdi::test
