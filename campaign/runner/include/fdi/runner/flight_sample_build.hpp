#pragma once
// What the runner builds for one flight sample before it steps anything: the dispersed inputs,
// the prepared flight and, for each run of the sample, where its frames come from (a sensor suite
// on the truth, or the recorded frames with the run's faults added). Kept apart from the stepping
// so that a test reads every dispersed value back from the very objects a run uses
// (parameters.hpp, BuiltRun).
#include <memory>
#include <string>
#include <vector>

#include "fdi/config/parameters.hpp"
#include "fdi/models/sensors/sensor_suite.hpp"
#include "fdi/recorded/recorded_measurements.hpp"
#include "fdi/runner/estimator_knowledge.hpp"
#include "fdi/runner/loaded_campaign.hpp"
#include "fdi/runner/run_table.hpp"

namespace fdi {

// The measurement side of one run.
class RunFrames {
 public:
  std::unique_ptr<SensorSuite> suite;              // truth -> frames; null for recorded frames
  std::unique_ptr<RecordedMeasurements> recorded;  // recorded frames; null otherwise
  std::unique_ptr<FaultInjector> recorded_faults;  // the run's faults on the recorded frames
  std::string error;                               // non-empty: it could not be built (the run fails)

  const FaultInjector* faults() const { return suite ? &suite->faults() : recorded_faults.get(); }
  // The next frame: of the suite on `truth`, or the next recorded row (null after the last).
  const MeasurementFrame* next(const TruthSample* truth);

 private:
  MeasurementFrame recorded_frame_;
};

struct FlightSampleBuild {
  RunInputs nominal;  // the campaign's flight, sensors and the fault cases of the runs
  RunInputs inputs;   // with the sample's dispersed values (the flight's `fixed` ones left out)
  PreparedFlight flight;
  std::vector<RunFrames> runs;  // in the order of `runs`

  BuiltRun view() const;
  // What the estimators of the sample's runs are told (estimator_knowledge.hpp).
  EstimatorKnowledge estimator_knowledge() const;
};

// The sample's inputs, nominal and dispersed (no simulation built yet).
void sample_inputs(const LoadedCampaign& c, const RunTable& table, int sample, const std::vector<int>& runs,
                   RunInputs& nominal, RunInputs& dispersed);

// Throws when the flight cannot be built (a parameter that does not apply, a trim that fails); a
// run whose frames cannot be built keeps its reason in RunFrames::error.
FlightSampleBuild build_flight_sample(const LoadedCampaign& c, const RunTable& table, int sample,
                                      const std::vector<int>& runs);

}  // namespace fdi
