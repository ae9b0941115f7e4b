#include "fdi/runner/campaign_estimate.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "fdi/runner/campaign_runner.hpp"

namespace fdi {
namespace {

// The probes' two lengths: long enough for the trim, the first samples and the scoring to be
// timed apart from the per-second cost, short enough that a campaign of many flights validates
// in seconds.
constexpr double kProbeShort_s = 4.0, kProbeLong_s = 8.0;
constexpr double kLargeWall_s = 3600.0, kLargeDatabase_bytes = 1e9;

double at_duration(double t1, double v1, double t2, double v2, double duration) {
  if (t2 <= t1) return v1;
  return v1 + (v2 - v1) / (t2 - t1) * (duration - t1);
}

double stored_bytes(const StoredRun& r) {
  // Each key is stored in its table and again in its primary-key index (runs, timing, scores); a
  // timing row's number is 8 bytes, a score row's (detected ... dtp) about 48.
  double b = 2.0 * r.run_key.size() + r.flight.size() + r.sample.size() + r.fault_case.size() +
             r.parameters_json.size() + r.error.size() + (2.0 * r.run_key.size() + 8.0);
  for (const StoredScore& s : r.estimators) b += 2.0 * (r.run_key.size() + s.estimator.size()) + 48.0 + s.score_json.size();
  return b;
}

// The runs of sample i: the table keeps a sample's runs together, in sample order.
std::vector<int> runs_of_sample(const RunTable& table, int sample) {
  const auto lo = std::lower_bound(table.runs.begin(), table.runs.end(), sample,
                                   [](const RunEntry& r, int s) { return r.sample < s; });
  std::vector<int> out;
  for (auto it = lo; it != table.runs.end() && it->sample == sample; ++it)
    out.push_back(static_cast<int>(it - table.runs.begin()));
  return out;
}

// What one probe measured: the sample's CPU time, its records' bytes, the first run's history
// bytes, and why a run failed (empty when none did).
struct ProbeMeasurement {
  double cpu_s = 0.0, bytes = 0.0, history = 0.0;
  std::string failure;
};

// Flies sample `sample` of `c` cut to `length_s` (nothing cut when the flight is recorded).
ProbeMeasurement fly_probe(LoadedCampaign& c, const RunTable& table, int sample, const std::vector<int>& runs,
                           double length_s) {
  const int f = table.samples.flight(static_cast<std::size_t>(sample));
  const double duration = c.flights[f].duration_s;
  if (!c.flights[f].recorded) c.flights[f].duration_s = length_s;
  const RunEntry& first = table.runs[runs.front()];
  const std::vector<StoredRun> records = run_flight_sample(
      c, table, sample, runs, [&](const RunEntry& e) { return e.sample == first.sample && e.fault_case == first.fault_case; });
  c.flights[f].duration_s = duration;
  ProbeMeasurement m;
  for (const StoredRun& r : records) {
    m.cpu_s += r.cpu_s;
    m.bytes += stored_bytes(r);
    m.history += static_cast<double>(r.history_csv.size());
    if (!r.ok && m.failure.empty()) m.failure = r.error;
  }
  return m;
}

}  // namespace

CampaignEstimate extrapolate(const std::vector<FlightProbe>& probes, int cores) {
  CampaignEstimate e;
  e.cores = std::max(1, cores);
  double longest_sample = 0.0;
  for (const FlightProbe& p : probes) {
    if (!p.failure.empty()) {
      e.unestimated.push_back(p.flight + ": " + p.failure);
      continue;
    }
    const double sample_cpu = at_duration(p.t1_s, p.cpu1_s, p.t2_s, p.cpu2_s, p.duration_s);
    const double run_bytes =
        at_duration(p.t1_s, p.bytes1, p.t2_s, p.bytes2, p.duration_s) / static_cast<double>(std::max<std::size_t>(1, p.probe_runs));
    const double history = at_duration(p.t1_s, p.history1, p.t2_s, p.history2, p.duration_s);
    e.cpu_s += sample_cpu * static_cast<double>(p.samples);
    e.history_bytes += history * static_cast<double>(p.histories);
    e.database_bytes += run_bytes * static_cast<double>(p.runs);
    longest_sample = std::max(longest_sample, sample_cpu);
  }
  e.database_bytes += e.history_bytes;
  e.wall_s = std::max(e.cpu_s / e.cores, longest_sample);
  return e;
}

namespace {

// Per flight: its samples, runs and kept histories in the table, and its first sample (-1: none).
std::vector<FlightProbe> flight_counts(const LoadedCampaign& c, const RunTable& table, std::vector<int>& first_sample) {
  std::vector<FlightProbe> probes(c.spec.flights.size());
  first_sample.assign(probes.size(), -1);
  for (std::size_t i = 0; i < table.samples.size(); ++i) {
    const int f = table.samples.flight(i);
    if (probes[f].samples++ == 0) first_sample[f] = static_cast<int>(i);
  }
  for (const RunEntry& r : table.runs) ++probes[table.samples.flight(r.sample)].runs;
  // A kept history's run key starts with its flight's name ("cruise/p007/case-3").
  for (const std::string& key : history_run_keys(c.spec))
    for (std::size_t f = 0; f < probes.size(); ++f)
      if (key.rfind(c.spec.flights[f].name + "/", 0) == 0) ++probes[f].histories;
  for (std::size_t f = 0; f < probes.size(); ++f) {
    probes[f].flight = c.spec.flights[f].name;
    probes[f].duration_s = c.flights[f].duration_s;
  }
  return probes;
}

}  // namespace

CampaignEstimate estimate_campaign(const LoadedCampaign& campaign, const RunTable& table, int cores) {
  LoadedCampaign c = campaign;  // the probes shorten its flights
  std::vector<int> first_sample;
  std::vector<FlightProbe> probes = flight_counts(c, table, first_sample);
  for (std::size_t f = 0; f < probes.size(); ++f) {
    FlightProbe& p = probes[f];
    if (first_sample[f] < 0) continue;  // no sample of this flight
    const std::vector<int> runs = runs_of_sample(table, first_sample[f]);
    p.probe_runs = runs.size();
    const bool whole = c.flights[f].recorded != nullptr || p.duration_s <= kProbeLong_s;
    p.t1_s = whole ? p.duration_s : kProbeShort_s;
    p.t2_s = whole ? p.duration_s : kProbeLong_s;
    const ProbeMeasurement short_probe = fly_probe(c, table, first_sample[f], runs, p.t1_s);
    const ProbeMeasurement long_probe = whole ? short_probe : fly_probe(c, table, first_sample[f], runs, p.t2_s);
    p.cpu1_s = short_probe.cpu_s, p.bytes1 = short_probe.bytes, p.history1 = short_probe.history;
    p.cpu2_s = long_probe.cpu_s, p.bytes2 = long_probe.bytes, p.history2 = long_probe.history;
    p.failure = short_probe.failure.empty() ? long_probe.failure : short_probe.failure;
  }
  return extrapolate(probes, cores);
}

namespace {

std::string duration_text(double s) {
  if (s < 120.0) return fmt::format("{:.0f} s", s);
  if (s < 7200.0) return fmt::format("{:.0f} min", s / 60.0);
  if (s < 172800.0) return fmt::format("{:.1f} h", s / 3600.0);
  return fmt::format("{:.1f} days", s / 86400.0);
}

std::string bytes_text(double b) {
  if (b < 1e6) return fmt::format("{:.0f} kB", b / 1e3);
  if (b < 1e9) return fmt::format("{:.0f} MB", b / 1e6);
  return fmt::format("{:.1f} GB", b / 1e9);
}

}  // namespace

std::string estimate_text(const CampaignEstimate& e) {
  std::string out = fmt::format(
      "estimate (one sample of each flight flown {:.0f} s and {:.0f} s now, extrapolated; this machine's speed "
      "varies, so read it as an order of magnitude):\n"
      "  CPU time   {}\n  wall time  {} on {} cores\n  database   {}",
      kProbeShort_s, kProbeLong_s, duration_text(e.cpu_s), duration_text(e.wall_s), e.cores, bytes_text(e.database_bytes));
  out += e.history_bytes > 0.0 ? fmt::format(" ({} of it time histories)\n", bytes_text(e.history_bytes)) : "\n";
  for (const std::string& u : e.unestimated) out += "  not estimated (its probe failed): " + u + "\n";
  if (e.wall_s > kLargeWall_s)
    out += fmt::format("warning: about {} of wall time on this machine: split it with --shard K/N over several "
                       "machines, or thin the dispersions\n",
                       duration_text(e.wall_s));
  if (e.database_bytes > kLargeDatabase_bytes)
    out += fmt::format("warning: a results database of about {}: check the room on the disk of --db{}\n",
                       bytes_text(e.database_bytes),
                       e.history_bytes > 0.5 * e.database_bytes ? " (most of it time histories: histories.per_fault_case)" : "");
  return out;
}

}  // namespace fdi
