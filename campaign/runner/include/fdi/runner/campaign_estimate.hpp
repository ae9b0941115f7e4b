#pragma once
// What a campaign will cost before it runs (fdibench validate): its CPU time, its wall time on
// this machine's cores and the size of its results database, from one flight sample of each
// flight flown now for two short lengths, extrapolated to the flight's duration and the
// campaign's count of samples. A measurement on this machine at this moment: a shared machine's
// speed moves 1.5-2x from day to day, so it is an order of magnitude, not a prediction.
#include <cstddef>
#include <string>
#include <vector>

#include "fdi/runner/loaded_campaign.hpp"
#include "fdi/runner/run_table.hpp"

namespace fdi {

// One flight sample of a flight, with all its runs, flown for t1_s and t2_s of flight time (both
// the whole duration for a recorded flight, whose length is its file's).
struct FlightProbe {
  std::string flight;
  double duration_s = 0.0;          // the flight's
  std::size_t samples = 0, runs = 0, histories = 0;  // of this flight in the campaign
  std::size_t probe_runs = 0;       // runs of the probed sample
  double t1_s = 0.0, t2_s = 0.0;
  double cpu1_s = 0.0, cpu2_s = 0.0;          // the sample's CPU time, all its runs
  double bytes1 = 0.0, bytes2 = 0.0;          // its runs' stored records (keys, parameters, scores)
  double history1 = 0.0, history2 = 0.0;      // one run's stored time history
  std::string failure;              // the probe's run failed (its reason): its flight is not estimated
};

struct CampaignEstimate {
  double cpu_s = 0.0;              // all the runs
  double wall_s = 0.0;             // on `cores` cores, every core busy (at least the longest sample)
  int cores = 1;
  double database_bytes = 0.0;     // records and scores, their keys indexed
  double history_bytes = 0.0;      // the stored time histories, within database_bytes
  std::vector<std::string> unestimated;  // "FLIGHT: REASON" for each failed probe
};

// The arithmetic, apart from the measurement: each quantity is a + b * t through the probe's two
// lengths (constant when they are one), at the flight's duration.
CampaignEstimate extrapolate(const std::vector<FlightProbe>& probes, int cores);

// Flies the probes (the first sample of each flight of `table`) and extrapolates.
CampaignEstimate estimate_campaign(const LoadedCampaign& campaign, const RunTable& table, int cores);

// The estimate as validate prints it, with a warning line for each figure that is large (over an
// hour of wall time, over a gigabyte of database).
std::string estimate_text(const CampaignEstimate& e);

}  // namespace fdi
