#pragma once
// A campaign with every file it names read and checked: what `fdibench validate` proves and what
// `fdibench run` runs. Its text (the campaign file and every file it includes, in order) is what
// the results database's hash identifies, and what it stores for fdibench replay.
#include <string>
#include <utility>
#include <vector>

#include "fdi/config/campaign_spec.hpp"
#include "fdi/config/estimator_file.hpp"
#include "fdi/config/flight_file.hpp"
#include "fdi/models/faults/fault_spec.hpp"
#include "fdi/models/sensors/sensor_suite_spec.hpp"

namespace fdi {

struct LoadedCampaign {
  CampaignSpec spec;
  std::vector<FlightSpec> flights;        // nominal, as their files say; index as spec.flights
  SensorSuiteSpec sensors;
  std::vector<EstimatorSpec> estimators;  // variants expanded: "aekf[window=50]"
  std::vector<FaultCase> fault_cases;     // index as spec.fault_cases; fault-free sets empty
  std::string resolved_text;              // every file's text, for the campaign hash
  // The same files apart, in the order read: (path as the loaders name it, text). The campaign
  // file, each flight's file, its aircraft file and a recorded flight's CSV, the sensors, the
  // estimators, each fault file.
  std::vector<std::pair<std::string, std::string>> files;
};

// Throws ConfigError for any problem in any file, before anything runs.
LoadedCampaign load_campaign(const std::string& path);

// A list value of an estimator's top-level key (`window: [25, 50, 100]`) makes one variant per
// value, and several such keys their cartesian product; each variant is named
// "NAME[key=value,...]". Returns the expanded `estimators:` sequence.
YAML::Node expand_estimator_variants(const YAML::Node& estimators, const std::string& file, const std::string& path);

}  // namespace fdi
