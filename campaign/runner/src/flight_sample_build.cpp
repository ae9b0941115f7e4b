#include "fdi/runner/flight_sample_build.hpp"

#include <algorithm>

#include "fdi/runner/flight_truth.hpp"

namespace fdi {

const MeasurementFrame* RunFrames::next(const TruthSample* truth) {
  if (suite) return &suite->step(*truth);
  return recorded->next(recorded_frame_, recorded_faults.get()) ? &recorded_frame_ : nullptr;
}

EstimatorKnowledge FlightSampleBuild::estimator_knowledge() const { return fdi::estimator_knowledge(nominal, inputs); }

BuiltRun FlightSampleBuild::view() const {
  BuiltRun b{&flight, &nominal, {}, {}};
  for (const RunFrames& r : runs) {
    b.suites.push_back(r.suite.get());
    b.injectors.push_back(r.faults());
  }
  return b;
}

void sample_inputs(const LoadedCampaign& c, const RunTable& table, int sample_index, const std::vector<int>& runs,
                   RunInputs& nominal, RunInputs& dispersed) {
  const FlightSample s = table.samples[static_cast<std::size_t>(sample_index)];
  nominal.flight = c.flights[s.flight];
  nominal.sensors = c.sensors;
  nominal.fault_cases.clear();
  for (int r : runs) nominal.fault_cases.push_back(c.fault_cases[table.runs[r].fault_case]);
  dispersed = nominal;
  const auto& fixed = c.spec.flights[s.flight].fixed;
  for (const auto& v : s.values)
    if (std::find(fixed.begin(), fixed.end(), v.name) == fixed.end()) find_parameter(v.name)->apply(dispersed, v.value);
  if (dispersed.flight.turbulence) dispersed.flight.turbulence->seed = stream_seed(s, "turbulence");
}

FlightSampleBuild build_flight_sample(const LoadedCampaign& c, const RunTable& table, int sample_index,
                                      const std::vector<int>& runs) {
  const FlightSample s = table.samples[static_cast<std::size_t>(sample_index)];
  FlightSampleBuild b;
  sample_inputs(c, table, sample_index, runs, b.nominal, b.inputs);
  b.flight = prepare_flight(b.inputs.flight);
  const bool recorded = has_recorded_measurements(b.inputs.flight);
  const SensorGeometry geometry = sensor_geometry(b.inputs.flight.aircraft);  // the run's own (dispersed) CG
  // Every run of the sample has the same sensor streams (common random numbers).
  const std::uint64_t seed = stream_seed(s, "sensors");
  b.runs.resize(runs.size());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    RunFrames& f = b.runs[k];
    const FaultCase& faults = b.inputs.fault_cases[k];
    try {
      if (recorded) {
        // The faults on the recorded frames are seeded as a suite seeds its own.
        f.recorded = std::make_unique<RecordedMeasurements>(b.flight.recorded);
        f.recorded_faults = faults.faults.empty() ? std::make_unique<FaultInjector>()
                                                  : std::make_unique<FaultInjector>(faults, b.inputs.sensors.ranges(),
                                                                                    fault_seed(seed));
      } else {
        f.suite = std::make_unique<SensorSuite>(b.inputs.sensors, geometry, b.inputs.flight.rate_hz, seed, faults);
      }
    } catch (const std::exception& e) {
      f.error = e.what();
    }
  }
  return b;
}

}  // namespace fdi
