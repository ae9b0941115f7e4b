#include "fdi/campaign/run_table.hpp"

#include <algorithm>
#include <iterator>
#include <set>

#include <fmt/format.h>

#include "fdi/models/random.hpp"

namespace fdi {

std::uint64_t stream_seed(const FlightSample& s, const std::string& stream) { return derive_seed(s.seed, stream); }

namespace {
constexpr const char* kNominal = "nominal";  // the one sample of a campaign without dispersions
}

RunTable build_run_table(const CampaignSpec& spec) {
  std::vector<DesignSample> design = expand_parametric(spec.parametric);
  {
    std::vector<DesignSample> mc = draw_monte_carlo(spec.monte_carlo, derive_seed(spec.seed, "monte_carlo"));
    design.insert(design.end(), std::make_move_iterator(mc.begin()), std::make_move_iterator(mc.end()));
  }
  if (design.empty()) design.push_back({kNominal, {}});
  RunTable t;
  t.samples.reserve(spec.flights.size() * design.size());
  for (int f = 0; f < static_cast<int>(spec.flights.size()); ++f) {
    const bool last = f + 1 == static_cast<int>(spec.flights.size());
    for (DesignSample& d : design) {
      FlightSample s;
      s.key = spec.flights[f].name + "/" + d.key;
      s.flight = f;
      s.values = last ? std::move(d.values) : d.values;
      s.seed = derive_seed(spec.seed, s.key);
      t.samples.push_back(std::move(s));
    }
  }
  std::size_t runs = 0;
  for (const auto& fc : spec.fault_cases) runs += fc.flights.size() * design.size();
  t.runs.reserve(runs);
  for (int i = 0; i < static_cast<int>(t.samples.size()); ++i) {
    const std::string& flight = spec.flights[t.samples[i].flight].name;
    for (int c = 0; c < static_cast<int>(spec.fault_cases.size()); ++c) {
      const auto& fc = spec.fault_cases[c];
      if (std::find(fc.flights.begin(), fc.flights.end(), flight) == fc.flights.end()) continue;
      t.runs.push_back({t.samples[i].key + "/" + fc.name, i, c});
    }
  }
  return t;
}

std::vector<std::string> history_run_keys(const CampaignSpec& spec) {
  std::vector<std::string> keys = spec.history_runs;
  const std::size_t parametric = spec.parametric.size(), per_flight = spec.samples_per_flight();
  const auto design_key = [&](std::size_t i) {
    if (parametric + static_cast<std::size_t>(std::max(0, spec.monte_carlo.runs)) == 0) return std::string(kNominal);
    return i < parametric ? parametric_key(i) : monte_carlo_key(i - parametric);
  };
  // The table runs sample by sample (flights, then the design), each with its fault cases.
  for (const auto& fc : spec.fault_cases) {
    int taken = 0;
    for (const auto& flight : spec.flights) {
      if (std::find(fc.flights.begin(), fc.flights.end(), flight.name) == fc.flights.end()) continue;
      for (std::size_t i = 0; i < per_flight && taken < spec.histories_per_case; ++i, ++taken)
        keys.push_back(flight.name + "/" + design_key(i) + "/" + fc.name);
    }
  }
  return keys;
}

RunTable shard_of(const RunTable& table, int k, int n) {
  RunTable out;
  std::vector<int> new_index(table.samples.size(), -1);
  for (int i = 0; i < static_cast<int>(table.samples.size()); ++i) {
    if (i % n != k - 1) continue;
    new_index[i] = static_cast<int>(out.samples.size());
    out.samples.push_back(table.samples[i]);
  }
  for (const RunEntry& r : table.runs) {
    if (new_index[r.sample] < 0) continue;
    RunEntry e = r;
    e.sample = new_index[r.sample];
    out.runs.push_back(e);
  }
  return out;
}

void write_run_table_csv(const CampaignSpec& spec, const RunTable& table, std::ostream& out) {
  std::vector<std::string> params;
  for (const auto& s : table.samples)
    for (const auto& v : s.values)
      if (std::find(params.begin(), params.end(), v.name) == params.end()) params.push_back(v.name);
  out << "run,flight,sample,fault_case,seed";
  for (const auto& p : params) out << ',' << p;
  out << '\n';
  for (const RunEntry& r : table.runs) {
    const FlightSample& s = table.samples[r.sample];
    const std::string sample = s.key.substr(s.key.find('/') + 1);
    out << r.key << ',' << spec.flights[s.flight].name << ',' << sample << ',' << spec.fault_cases[r.fault_case].name
        << ',' << s.seed;
    for (const auto& p : params) {
      out << ',';
      for (const auto& v : s.values)
        if (v.name == p) out << fmt::format("{:.17g}", v.value);
    }
    out << '\n';
  }
}

}  // namespace fdi
