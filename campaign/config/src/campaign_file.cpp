// The campaign file: decoded and checked in full before anything runs (docs/campaign-format.md).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include <fmt/format.h>

#include "fdi/parsing/source_files.hpp"
#include "fdi/config/campaign_spec.hpp"
#include "fdi/config/flight_file.hpp"
#include "fdi/config/parameters.hpp"
#include "fdi/parsing/yaml_decoder.hpp"

namespace fdi {
namespace {

std::string existing_file(MapDecoder& d, const std::string& key, const std::string& what) {
  const std::string p = resolve_path(d.file(), d.string(key));
  if (!source_file_exists(p)) d.fail_at(key, what + " not found: " + p);
  return p;
}

// "unknown parameter 'x'" with the nearest name; without a near one the list is too long to
// print (seventy names): point to where it is.
std::string unknown_parameter(const std::string& name) {
  std::string hint = did_you_mean(name, parameter_names(), "parameters");
  if (hint.rfind("; did you mean", 0) != 0)
    hint = "; the dispersible parameters are listed by `fdibench run --help` and docs/campaign-format.md";
  return "unknown parameter '" + name + "'" + hint;
}

// Every key of `d` is a dispersible parameter: its registry entry, or an error with the nearest
// valid name.
// Each is recorded in `sites` (the first place it is named).
std::vector<std::pair<std::string, const DispersibleParameter*>> parameter_keys(const MapDecoder& d,
                                                                               std::vector<ParameterSite>& sites) {
  std::vector<std::pair<std::string, const DispersibleParameter*>> out;
  for (auto it = d.node().begin(); it != d.node().end(); ++it) {
    const std::string name = it->first.Scalar();
    const DispersibleParameter* p = find_parameter(name);
    if (!p)
      fail_at_node(it->first, d.file(), d.child_path(name),
                   unknown_parameter(name));
    out.emplace_back(name, p);
    if (std::none_of(sites.begin(), sites.end(), [&](const ParameterSite& s) { return s.name == name; })) {
      const YAML::Mark m = it->first.Mark();
      sites.push_back({name, d.child_path(name), m.line + 1, m.column + 1});
    }
  }
  if (out.empty()) d.fail("expected at least one parameter (see `fdibench run --help` for their names)");
  return out;
}

ParameterSet decode_point(MapDecoder d, std::vector<ParameterSite>& sites) {
  ParameterSet point;
  for (const auto& [name, p] : parameter_keys(d, sites)) point.push_back({name, d.number(name, p->range)});
  d.finish();
  return point;
}

Distribution decode_distribution(MapDecoder d, const DispersibleParameter& p) {
  Distribution dist;
  const std::vector<std::string> kinds = {"uniform", "normal", "truncated_normal", "log_uniform", "choice"};
  for (auto it = d.node().begin(); it != d.node().end(); ++it) {
    const std::string k = it->first.Scalar();
    if (std::find(kinds.begin(), kinds.end(), k) == kinds.end())
      fail_at_node(it->first, d.file(), d.child_path(k), "unknown distribution '" + k + "'" + did_you_mean(k, kinds, "distributions"));
  }
  const std::string kind = d.one_of(kinds);
  const std::string at = d.child_path(kind);
  const YAML::Node seq = d.sequence(kind);
  const std::vector<double> v = number_list(seq, d.file(), at);
  auto need = [&](std::size_t n, const char* shape) {
    if (v.size() != n) fail_at_node(seq, d.file(), at, fmt::format("expected {} ({} numbers), found {}", shape, n, v.size()));
  };
  if (kind == "uniform" || kind == "log_uniform") {
    need(2, "[low, high]");
    dist.kind = kind == "uniform" ? Distribution::Kind::uniform : Distribution::Kind::log_uniform;
    dist.a = v[0];
    dist.b = v[1];
  } else if (kind == "normal") {
    need(2, "[mean, standard deviation]");
    dist.kind = Distribution::Kind::normal;
    dist.a = v[0];
    dist.b = v[1];
  } else if (kind == "truncated_normal") {
    need(4, "[mean, standard deviation, low, high]");
    dist.kind = Distribution::Kind::truncated_normal;
    dist.a = v[0];
    dist.b = v[1];
    dist.lo = v[2];
    dist.hi = v[3];
  } else {
    dist.kind = Distribution::Kind::choice;
    dist.choices = v;
  }
  std::string why;
  if (!dist.is_valid(&why)) fail_at_node(seq, d.file(), at, why);
  // The whole support must be a valid value of the parameter: a normal on a bounded parameter
  // would sooner or later draw an impossible one.
  const double lo = dist.lower_bound(), hi = dist.upper_bound();
  if (!p.range.contains(lo) || !p.range.contains(hi)) {
    std::string msg = fmt::format("{} takes {}; this distribution reaches [{:g}, {:g}]", p.name, p.range.describe(), lo, hi);
    if (dist.kind == Distribution::Kind::normal) msg += " (use truncated_normal: [mean, sd, low, high])";
    fail_at_node(seq, d.file(), at, msg);
  }
  d.finish();
  return dist;
}

void decode_parametric(MapDecoder d, ParametricDesign& out, std::vector<ParameterSite>& sites) {
  if (auto seq = d.optional_sequence("points")) {
    for (MapDecoder& m : sequence_of_maps(*seq, d.file(), d.child_path("points"))) out.points.push_back(decode_point(m, sites));
    if (out.points.empty()) d.fail_at("points", "expected at least one point");
  }
  if (auto grid = d.optional_map("grid")) {
    for (const auto& [name, p] : parameter_keys(*grid, sites))
      out.grid.emplace_back(name, number_list(grid->sequence(name), d.file(), grid->child_path(name), p->range));
    grid->finish();
  }
  if (auto ext = d.optional_map("extremes")) {
    const std::string mode = ext->choice("mode", {"min", "max", "min_max", "corners"});
    out.extremes = mode == "min"       ? ParametricDesign::Extremes::min
                   : mode == "max"     ? ParametricDesign::Extremes::max
                   : mode == "min_max" ? ParametricDesign::Extremes::min_max
                                       : ParametricDesign::Extremes::corners;
    MapDecoder over = ext->map("over");
    for (const auto& [name, p] : parameter_keys(over, sites)) {
      const YAML::Node seq = over.sequence(name);
      const auto v = number_list(seq, d.file(), over.child_path(name), p->range);
      if (v.size() != 2) fail_at_node(seq, d.file(), over.child_path(name), fmt::format("expected [low, high], found {} numbers", v.size()));
      out.extremes_over.emplace_back(name, std::array<double, 2>{v[0], v[1]});
    }
    if (out.extremes == ParametricDesign::Extremes::corners && out.extremes_over.size() > 16)
      ext->fail_at("over", fmt::format("corners of {} parameters make {} runs per point; at most 16 parameters",
                                       out.extremes_over.size(), 1ULL << out.extremes_over.size()));
    over.finish();
    ext->finish();
  }
  d.finish();
}

void decode_monte_carlo(MapDecoder d, MonteCarloDesign& out, std::vector<ParameterSite>& sites) {
  out.runs = d.integer("runs", 1, 10'000'000);
  const std::string s = d.choice_or("sampler", {"random", "latin_hypercube", "sobol"}, "random");
  out.sampler = s == "random"            ? MonteCarloDesign::Sampler::random
                : s == "latin_hypercube" ? MonteCarloDesign::Sampler::latin_hypercube
                                         : MonteCarloDesign::Sampler::sobol;
  if (!d.has("draw")) d.fail("missing key 'draw' (expected a mapping of parameter: distribution, e.g. mass_kg: {uniform: [250000, 330000]})");
  MapDecoder draw = d.map("draw");
  for (const auto& [name, p] : parameter_keys(draw, sites)) out.draws.emplace_back(name, decode_distribution(draw.map(name), *p));
  draw.finish();
  d.finish();
}

// A parameter both set by the parametric design and drawn by the Monte Carlo one is fine (they are
// separate run sets); one set twice within a design is not.
// Nor are two parameters that set one quantity (altitude_ft and altitude_m): which would win?
void refuse_repeats(const MapDecoder& d, const std::string& key, const std::vector<std::string>& names) {
  std::set<std::string> seen;
  for (const auto& n : names)
    if (!seen.insert(n).second) d.fail_at(key, "parameter '" + n + "' is set twice in one design (point, grid and extremes must not overlap)");
  for (std::size_t i = 0; i < names.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const std::string& q = find_parameter(names[i])->quantity;
      if (!q.empty() && q == find_parameter(names[j])->quantity)
        d.fail_at(key, fmt::format("'{}' and '{}' both set the {}: give one of them", names[j], names[i], q));
    }
}

}  // namespace

std::size_t CampaignSpec::samples_per_flight() const {
  const std::size_t n = parametric.size() + static_cast<std::size_t>(std::max(0, monte_carlo.runs));
  return n == 0 ? 1 : n;
}

CampaignSpec load_campaign_file(const std::string& path) {
  CampaignSpec c;
  c.file = path;
  MapDecoder d(load_yaml_file(path), path, "");
  c.name = d.string_or("name", std::filesystem::path(path).stem().string());
  // A whole 64-bit seed: read as text so that no digit is lost to a double.
  {
    const std::string s = d.has("seed") ? d.node()["seed"].Scalar() : "";
    std::size_t used = 0;
    unsigned long long v = 0;
    bool ok = !s.empty() && s[0] != '-';
    try {
      v = ok ? std::stoull(s, &used, 10) : 0;
    } catch (const std::exception&) {
      ok = false;
    }
    if (!ok || used != s.size()) {
      if (!d.has("seed")) d.fail("missing key 'seed' (expected a whole number 0 .. 18446744073709551615: every random draw derives from it)");
      d.fail_at("seed", "expected a whole number 0 .. 18446744073709551615, found '" + s + "'");
    }
    (void)d.string("seed");  // marks it read
    c.seed = v;
  }
  {
    std::set<std::string> names;
    for (MapDecoder& f : sequence_of_maps(d.sequence("flights"), path, "flights")) {
      CampaignFlight cf;
      cf.file = existing_file(f, "file", "flight file");
      cf.name = f.string_or("name", std::filesystem::path(cf.file).stem().string());
      if (cf.name.empty() || cf.name.find('/') != std::string::npos)
        f.fail_at("name", "expected a name without '/' (it is part of every run key)");
      if (!names.insert(cf.name).second) f.fail_at(f.has("name") ? "name" : "file", "two flights named '" + cf.name + "'");
      if (auto fixed = f.optional_sequence("fixed")) {
        for (std::size_t i = 0; i < fixed->size(); ++i) {
          const std::string n = (*fixed)[i].Scalar();
          if (!find_parameter(n))
            fail_at_node((*fixed)[i], path, f.child_path("fixed") + "[" + std::to_string(i) + "]",
                         unknown_parameter(n));
          cf.fixed.push_back(n);
        }
      }
      (void)load_flight_file(cf.file);  // checked now, not when the first run starts
      f.finish();
      c.flights.push_back(cf);
    }
    if (c.flights.empty()) d.fail_at("flights", "expected at least one flight");
  }
  c.sensors_file = existing_file(d, "sensors", "sensor file");
  c.estimators_file = existing_file(d, "estimators", "estimator file");
  if (auto disp = d.optional_map("dispersions")) {
    if (auto par = disp->optional_map("parametric")) {
      decode_parametric(*par, c.parametric, c.dispersed);
      // Each point with the grid and the extremes makes samples: their names together.
      const std::vector<ParameterSet> points = c.parametric.points.empty() ? std::vector<ParameterSet>{{}} : c.parametric.points;
      for (const ParameterSet& point : points) {
        std::vector<std::string> names;
        for (const auto& v : point) names.push_back(v.name);
        for (const auto& g : c.parametric.grid) names.push_back(g.first);
        for (const auto& e : c.parametric.extremes_over) names.push_back(e.first);
        refuse_repeats(*disp, "parametric", names);
      }
    }
    if (auto mc = disp->optional_map("monte_carlo")) {
      decode_monte_carlo(*mc, c.monte_carlo, c.dispersed);
      std::vector<std::string> names;
      for (const auto& dr : c.monte_carlo.draws) names.push_back(dr.first);
      refuse_repeats(*disp, "monte_carlo", names);
    }
    disp->finish();
  }
  {
    std::set<std::string> names;
    for (MapDecoder& f : sequence_of_maps(d.sequence("fault_cases"), path, "fault_cases")) {
      CampaignFaultCase fc;
      if (f.has("file")) {
        fc.file = existing_file(f, "file", "fault file");
        fc.name = f.string_or("name", std::filesystem::path(fc.file).stem().string());
      } else {
        fc.name = f.string("name");
        if (fc.name.rfind("fault-free", 0) != 0)
          f.fail_at("name", "a fault case without a 'file' is a fault-free set, and its name must start with 'fault-free'");
      }
      if (fc.name.empty() || fc.name.find('/') != std::string::npos)
        f.fail_at("name", "expected a name without '/' (it is part of every run key)");
      if (!names.insert(fc.name).second) f.fail("two fault cases named '" + fc.name + "'");
      if (auto fl = f.optional_sequence("flights")) {
        for (std::size_t i = 0; i < fl->size(); ++i) {
          const std::string n = (*fl)[i].Scalar();
          bool known = false;
          std::vector<std::string> all;
          for (const auto& cf : c.flights) {
            all.push_back(cf.name);
            known = known || cf.name == n;
          }
          if (!known)
            fail_at_node((*fl)[i], path, f.child_path("flights") + "[" + std::to_string(i) + "]",
                         "no flight named '" + n + "'" + did_you_mean(n, all, "flights"));
          fc.flights.push_back(n);
        }
      } else {
        for (const auto& cf : c.flights) fc.flights.push_back(cf.name);
      }
      f.finish();
      c.fault_cases.push_back(fc);
    }
    if (c.fault_cases.empty()) d.fail_at("fault_cases", "expected at least one fault case");
  }
  if (auto h = d.optional_map("histories")) {
    if (h->optional_number("per_fault_case", Range::closed(0, 1000))) c.histories_per_case = h->integer("per_fault_case", 0, 1000);
    if (auto runs = h->optional_sequence("runs"))
      for (std::size_t i = 0; i < runs->size(); ++i) c.history_runs.push_back((*runs)[i].Scalar());
    h->finish();
  }
  d.finish();
  return c;
}

}  // namespace fdi
