#include "fdi/runner/loaded_campaign.hpp"

#include <fmt/format.h>

#include "fdi/config/fault_file.hpp"
#include "fdi/config/sensor_file.hpp"
#include "fdi/parsing/source_files.hpp"
#include "fdi/parsing/yaml_decoder.hpp"
#include "fdi/recorded/recorded_flight.hpp"
#include "campaign_checks.hpp"

namespace fdi {
namespace {

// A file the campaign is made of: its text joins the campaign's hash and is stored with the results
// (fdibench replay reads it from there).
void add_file(LoadedCampaign& c, const std::string& path) {
  std::string text = read_source_file(path);
  c.resolved_text += (c.resolved_text.empty() ? "--- " : "\n--- ") + path + "\n" + text;
  c.files.emplace_back(path, std::move(text));
}

std::string scalar_label(const YAML::Node& n) { return n.Scalar(); }

}  // namespace

YAML::Node expand_estimator_variants(const YAML::Node& estimators, const std::string& file, const std::string& path) {
  if (!estimators.IsSequence()) fail_at_node(estimators, file, path, "expected a list of estimators");
  YAML::Node out(YAML::NodeType::Sequence);
  for (std::size_t i = 0; i < estimators.size(); ++i) {
    const YAML::Node block = estimators[i];
    if (!block.IsMap()) {
      out.push_back(block);  // the estimator decoder reports it
      continue;
    }
    std::vector<std::pair<std::string, YAML::Node>> lists;
    for (auto it = block.begin(); it != block.end(); ++it) {
      const YAML::Node v = it->second;
      if (!v.IsSequence()) continue;
      if (v.size() == 0)
        fail_at_node(v, file, fmt::format("{}[{}].{}", path, i, it->first.Scalar()), "expected at least one value");
      for (std::size_t k = 0; k < v.size(); ++k)
        if (!v[k].IsScalar())
          fail_at_node(v[k], file, fmt::format("{}[{}].{}[{}]", path, i, it->first.Scalar(), k),
                       "a list of values makes variants: expected plain values");
      lists.emplace_back(it->first.Scalar(), v);
    }
    if (lists.empty()) {
      out.push_back(block);
      continue;
    }
    std::size_t count = 1;
    for (const auto& l : lists) count *= l.second.size();
    if (count > 1000)
      fail_at_node(block, file, fmt::format("{}[{}]", path, i), fmt::format("{} variants: at most 1000", count));
    const std::string base = block["name"] ? block["name"].Scalar() : (block["type"] ? block["type"].Scalar() : "");
    for (std::size_t c = 0; c < count; ++c) {
      YAML::Node variant = YAML::Clone(block);
      std::string label;
      std::size_t rest = c;
      std::vector<std::string> parts(lists.size());
      for (std::size_t l = lists.size(); l-- > 0;) {
        const YAML::Node& values = lists[l].second;
        const YAML::Node v = values[rest % values.size()];
        rest /= values.size();
        variant[lists[l].first] = YAML::Clone(v);
        parts[l] = lists[l].first + "=" + scalar_label(v);
      }
      for (const auto& p : parts) label += (label.empty() ? "" : ",") + p;
      variant["name"] = base + "[" + label + "]";
      out.push_back(variant);
    }
  }
  return out;
}

LoadedCampaign load_campaign(const std::string& path) {
  LoadedCampaign c;
  c.spec = load_campaign_file(path);
  add_file(c, path);
  for (const auto& f : c.spec.flights) {
    c.flights.push_back(load_flight_file(f.file));
    add_file(c, f.file);
    add_file(c, c.flights.back().aircraft_file);
    // A recorded flight's CSV shapes its runs as much as its YAML does.
    if (c.flights.back().recorded) add_file(c, c.flights.back().recorded->csv_file);
  }
  c.sensors = load_sensor_file(c.spec.sensors_file);
  add_file(c, c.spec.sensors_file);
  {
    const YAML::Node root = load_yaml_file(c.spec.estimators_file);
    MapDecoder d(root, c.spec.estimators_file, "");
    const YAML::Node seq = d.sequence("estimators");
    d.finish();
    c.estimators = decode_estimators(expand_estimator_variants(seq, c.spec.estimators_file, "estimators"),
                                     c.spec.estimators_file, "estimators");
    add_file(c, c.spec.estimators_file);
  }
  for (const auto& fc : c.spec.fault_cases) {
    FaultCase loaded;
    if (!fc.file.empty()) {
      loaded = load_fault_file(fc.file);
      add_file(c, fc.file);
    }
    loaded.name = fc.name;
    c.fault_cases.push_back(std::move(loaded));
  }
  for (std::size_t i = 0; i < c.flights.size(); ++i) {
    std::string why;
    if (!c.sensors.rates_fit(c.flights[i].rate_hz, &why))
      throw ConfigError(c.spec.file, 0, 0, "flights",
                        fmt::format("the sensors of {} cannot be sampled by the frames of flight '{}' ({:g} Hz): {}",
                                    c.spec.sensors_file, c.spec.flights[i].name, c.flights[i].rate_hz, why));
  }
  check_dispersions(c);
  check_faults_on_recorded_frames(c);
  return c;
}

}  // namespace fdi
