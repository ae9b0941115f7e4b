#include "fdi/models/configuration.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "fdi/models/validation.hpp"

namespace fdi {
namespace {

double smoothstep(double s) { return s * s * (3.0 - 2.0 * s); }

}  // namespace

ConfigurationBlend configuration_blend(double position, int count) {
  if (count <= 1 || !(position > 0.0)) return {0, 0.0};
  if (!(position < count - 1)) return {count - 1, 0.0};
  const int lower = static_cast<int>(std::floor(position));
  return {lower, smoothstep(position - lower)};
}

int configuration_for_speed(const std::vector<double>& min_cas_mps, double cas_mps) {
  for (size_t i = 0; i < min_cas_mps.size(); ++i)
    if (cas_mps >= min_cas_mps[i]) return static_cast<int>(i);
  return min_cas_mps.empty() ? 0 : static_cast<int>(min_cas_mps.size()) - 1;
}

bool ConfigurationChange::is_valid(std::string* why) const {
  if (at_s.has_value() + cas_above_mps.has_value() + cas_below_mps.has_value() != 1)
    return invalid(why, "give exactly one trigger: a time (at_s), cas_above_kt or cas_below_kt");
  if (at_s && !(*at_s >= 0.0)) return invalid(why, "the time must be >= 0 s");
  if (cas_above_mps && !(*cas_above_mps > 0.0)) return invalid(why, "the airspeed must be > 0");
  if (cas_below_mps && !(*cas_below_mps > 0.0)) return invalid(why, "the airspeed must be > 0");
  return true;
}

bool ConfigurationPlan::is_valid(int count, std::string* why) const {
  auto in_range = [count](int s) { return s >= 0 && s < count; };
  if (!in_range(initial))
    return invalid(why, fmt::format("the initial setting {} is not one of the aircraft's {} configurations",
                                    initial, count));
  std::string sub;
  for (size_t i = 0; i < changes.size(); ++i) {
    if (!changes[i].is_valid(&sub)) return invalid(why, fmt::format("change {}: {}", i, sub));
    if (!in_range(changes[i].setting))
      return invalid(why, fmt::format("change {}: setting {} is not one of the aircraft's {} configurations", i,
                                      changes[i].setting, count));
  }
  return true;
}

int ConfigurationPlan::lowest() const {
  int s = initial;
  for (const auto& c : changes) s = std::min(s, c.setting);
  return s;
}

int ConfigurationPlan::highest() const {
  int s = initial;
  for (const auto& c : changes) s = std::max(s, c.setting);
  return s;
}

ConfigurationSchedule::ConfigurationSchedule(ConfigurationPlan plan, double travel_s)
    : plan_(std::move(plan)), travel_s_(travel_s), lever_(plan_.initial) {}

double ConfigurationSchedule::position(double t) const {
  double p = plan_.initial;
  for (const Move& m : moves_) {
    if (t <= m.start_s) break;
    const double s = m.duration_s > 0.0 ? std::min((t - m.start_s) / m.duration_s, 1.0) : 1.0;
    p = m.from + (m.to - m.from) * smoothstep(s);
  }
  return p;
}

bool ConfigurationSchedule::update(double t, double cas_mps) {
  if (next_ >= plan_.changes.size()) return false;
  const ConfigurationChange& c = plan_.changes[next_];
  const bool fire = (c.at_s && t >= *c.at_s - 1e-9) || (c.cas_above_mps && cas_mps > *c.cas_above_mps) ||
                    (c.cas_below_mps && cas_mps < *c.cas_below_mps);
  if (!fire) return false;
  ++next_;
  lever_ = c.setting;
  const double from = position(t);
  moves_.push_back({t, from, static_cast<double>(c.setting), std::abs(c.setting - from) * travel_s_});
  return true;
}

}  // namespace fdi
