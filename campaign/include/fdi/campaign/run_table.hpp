#pragma once
// The runs of a campaign, resolved: every flight sample (a flight with one set of dispersed values,
// simulated once) and every run (a flight sample x a fault case that flies it). A pure function of
// the campaign spec, so the table — and each run's seed — is the same on every machine, thread
// count, resume and shard.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "fdi/campaign/campaign_spec.hpp"

namespace fdi {

struct FlightSample {
  std::string key;         // "cruise/p007", "cruise/mc042", "cruise/nominal"
  int flight = 0;          // index into CampaignSpec::flights
  ParameterSet values;     // the dispersed values of this sample
  std::uint64_t seed = 0;  // derive_seed(campaign seed, key): every stream of the sample derives from it
};

struct RunEntry {
  std::string key;  // "cruise/p007/seed-000-case-3"
  int sample = 0;   // index into RunTable::samples
  int fault_case = 0;
};

struct RunTable {
  std::vector<FlightSample> samples;
  std::vector<RunEntry> runs;
};

RunTable build_run_table(const CampaignSpec& spec);

// Shard K of N (1-based K): the flight samples whose index is K-1 modulo N, with all their runs
// (a flight is simulated once, so its fault cases stay together).
RunTable shard_of(const RunTable& table, int k, int n);

// `fdibench run --dry-run`: one CSV row per run: key, flight, sample, fault case, seed, then one
// column per dispersed parameter (empty where a sample does not set it).
void write_run_table_csv(const CampaignSpec& spec, const RunTable& table, std::ostream& out);

// The runs whose time history is kept: the first `histories_per_case` runs of each fault case in
// the order of the whole campaign's table (so that a shard keeps the same ones), and the listed
// ones. Computed from the spec, without building the table.
std::vector<std::string> history_run_keys(const CampaignSpec& spec);

// Named random streams of a flight sample.
std::uint64_t stream_seed(const FlightSample& s, const std::string& stream);

}  // namespace fdi
