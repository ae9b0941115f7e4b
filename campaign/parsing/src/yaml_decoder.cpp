#include "fdi/parsing/yaml_decoder.hpp"

#include "fdi/parsing/source_files.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>

#include "fdi/models/constants.hpp"

namespace fdi {
namespace {

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsSequence()) return "a sequence";
  if (n.IsMap()) return "a mapping";
  if (n.Tag() == "!") return "the quoted string \"" + n.Scalar() + "\"";
  return "'" + n.Scalar() + "'";
}

// A plain decimal number: no quotes ("600" is a string), no hex, no inf/nan.
bool to_number(const YAML::Node& n, double& out) {
  if (!n.IsScalar() || n.Tag() == "!") return false;  // "!" marks a quoted scalar
  const std::string& s = n.Scalar();
  if (s.empty()) return false;
  const char* first = s.data();
  if (*first == '+') ++first;  // from_chars does not take a leading '+'
  const auto [end, ec] = std::from_chars(first, s.data() + s.size(), out, std::chars_format::general);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(out);
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::optional<std::string> nearest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_d = 1000;
  for (const auto& k : candidates) {
    const size_t d = edit_distance(word, k);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  // A typo: at most two edits, or a third of the word's letters for a long one.
  if (!best.empty() && best_d <= std::max<size_t>(2, word.size() / 3)) return best;
  return std::nullopt;
}

}  // namespace

[[noreturn]] void fail_at_node(const YAML::Node& node, const std::string& file,
                               const std::string& path, const std::string& message) {
  const YAML::Mark m = node.Mark();
  const bool known = m.line >= 0 && !m.is_null();
  throw ConfigError(file, known ? m.line + 1 : 0, known ? m.column + 1 : 0, path, message);
}

YAML::Node load_yaml_file(const std::string& path) {
  const std::string text = read_source_file(path);
  try {
    YAML::Node n = YAML::Load(text);
    if (!n.IsMap()) throw ConfigError(path, 1, 1, "", "expected a mapping at the top of the file, found " + describe(n));
    return n;
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path, e.mark.line + 1, e.mark.column + 1, "", "YAML syntax error: " + e.msg);
  }
}

bool Range::contains(double v) const {
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::describe() const {
  const bool has_lo = lo > -1e299, has_hi = hi < 1e299;
  if (has_lo && has_hi)
    return fmt::format("a number in {}{:g}, {:g}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]");
  if (has_lo) return fmt::format("a number {} {:g}", lo_open ? ">" : ">=", lo);
  if (has_hi) return fmt::format("a number {} {:g}", hi_open ? "<" : "<=", hi);
  return "a number";
}

MapDecoder::MapDecoder(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) fail_at_node(node_, file_, path_, "expected a mapping, found " + describe(node_));
  // yaml-cpp keeps duplicate keys and lookups see only the first: a second value would be
  // silently ignored.
  std::map<std::string, YAML::Mark> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const auto [first, inserted] = seen.emplace(it->first.Scalar(), it->first.Mark());
    if (!inserted)
      fail_at_node(it->first, file_, child_path(it->first.Scalar()),
                   fmt::format("duplicate key (first given on line {})", first->second.line + 1));
  }
}

std::string MapDecoder::child_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void MapDecoder::fail(const std::string& message) const { fail_at_node(node_, file_, path_, message); }

void MapDecoder::fail_at(const std::string& key, const std::string& message) const {
  const YAML::Node& n = node_;
  const YAML::Node v = n[key];
  // An empty value carries the position of whatever follows it (the next key, or past the end of
  // the file): point at its key instead.
  if (v.IsDefined() && v.IsNull())
    for (auto it = n.begin(); it != n.end(); ++it)
      if (it->first.Scalar() == key) fail_at_node(it->first, file_, child_path(key), message);
  fail_at_node(v.IsDefined() ? v : node_, file_, child_path(key), message);
}

void MapDecoder::missing(const std::string& key, const std::string& expected) const {
  // A key not read yet that is a typo of the missing one is the likely mistake (`fault_case:` for
  // fault_cases, `onset:` for onset_s). Asked, not asserted: it may be a valid key that is read
  // after this one.
  std::string hint;
  for (auto it = node_.begin(); it != node_.end() && hint.empty(); ++it) {
    const std::string k = it->first.Scalar();
    if (!used_.count(k) && (nearest(key, {k}) || nearest(k, {key})))
      hint = fmt::format("; is '{}' on line {} a misspelling of it?", k, it->first.Mark().line + 1);
  }
  fail(fmt::format("missing key '{}' (expected {}){}", key, expected, hint));
}

bool MapDecoder::has(const std::string& key) const {
  const YAML::Node& n = node_;
  return static_cast<bool>(n[key]);
}

YAML::Node MapDecoder::get(const std::string& key) {
  used_.insert(key);
  const YAML::Node& n = node_;
  return n[key];
}

std::string MapDecoder::one_of(const std::vector<std::string>& keys) const {
  std::vector<std::string> present;
  for (const auto& k : keys)
    if (has(k)) present.push_back(k);
  if (present.size() == 1) return present[0];
  if (present.empty()) fail(fmt::format("expected one of the keys {}, found none", fmt::join(keys, ", ")));
  fail_at(present[1], fmt::format("give only one of {}, found {}", fmt::join(keys, ", "), fmt::join(present, ", ")));
}

double MapDecoder::number(const std::string& key, Range r) {
  const YAML::Node v = get(key);
  if (!v.IsDefined()) missing(key, r.describe());
  double x = 0;
  if (!to_number(v, x)) fail_at(key, "expected " + r.describe() + ", found " + describe(v));
  if (!r.contains(x)) fail_at(key, "expected " + r.describe() + ", found " + v.Scalar());
  return x;
}

std::optional<double> MapDecoder::optional_number(const std::string& key, Range r) {
  if (!has(key)) {
    used_.insert(key);
    return std::nullopt;
  }
  return number(key, r);
}

double MapDecoder::number_or(const std::string& key, double fallback, Range r) {
  return optional_number(key, r).value_or(fallback);
}

int MapDecoder::integer(const std::string& key, int lo, int hi) {
  const YAML::Node v = get(key);
  const std::string expected = fmt::format("an integer in [{}, {}]", lo, hi);
  if (!v.IsDefined()) missing(key, expected);
  double x = 0;
  if (!to_number(v, x)) fail_at(key, "expected " + expected + ", found " + describe(v));
  if (x != std::floor(x) || x < lo || x > hi) fail_at(key, "expected " + expected + ", found " + v.Scalar());
  return static_cast<int>(x);
}

bool MapDecoder::boolean_or(const std::string& key, bool fallback) {
  const YAML::Node v = get(key);
  if (!v.IsDefined()) return fallback;
  if (v.IsScalar()) {
    const std::string& s = v.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  fail_at(key, "expected true or false, found " + describe(v));
}

std::string MapDecoder::string(const std::string& key) {
  const YAML::Node v = get(key);
  if (!v.IsDefined()) missing(key, "a string");
  if (!v.IsScalar() || v.Scalar().empty()) fail_at(key, "expected a string, found " + describe(v));
  return v.Scalar();
}

std::string MapDecoder::string_or(const std::string& key, const std::string& fallback) {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  return string(key);
}

std::string MapDecoder::choice(const std::string& key, const std::vector<std::string>& allowed) {
  const YAML::Node v = get(key);
  if (!v.IsDefined()) missing(key, fmt::format("one of {}", fmt::join(allowed, ", ")));
  if (v.IsScalar() && std::find(allowed.begin(), allowed.end(), v.Scalar()) != allowed.end())
    return v.Scalar();
  const auto near = v.IsScalar() ? nearest(v.Scalar(), allowed) : std::nullopt;
  fail_at(key, fmt::format("expected one of {}, found {}{}", fmt::join(allowed, ", "), describe(v),
                           near ? "; did you mean '" + *near + "'?" : ""));
}

std::string MapDecoder::choice_or(const std::string& key, const std::vector<std::string>& allowed,
                                  const std::string& fallback) {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  return choice(key, allowed);
}

Vec3 MapDecoder::vec3(const std::string& key, Range r) {
  const YAML::Node v = get(key);
  if (!v.IsDefined()) missing(key, "a sequence of 3 numbers");
  if (!v.IsSequence() || v.size() != 3)
    fail_at(key, "expected a sequence of 3 numbers, found " +
                     (v.IsSequence() ? fmt::format("{} values", v.size()) : describe(v)));
  Vec3 out;
  for (size_t i = 0; i < 3; ++i) {
    double x = 0;
    if (!to_number(v[i], x) || !r.contains(x))
      fail_at_node(v[i], file_, fmt::format("{}[{}]", child_path(key), i),
                   "expected " + r.describe() + ", found " + describe(v[i]));
    out[static_cast<Eigen::Index>(i)] = x;
  }
  return out;
}

Vec3 MapDecoder::vec3_or(const std::string& key, const Vec3& fallback, Range r) {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  return vec3(key, r);
}

MapDecoder MapDecoder::map(const std::string& key) {
  const YAML::Node v = get(key);
  if (!v.IsDefined()) missing(key, "a mapping");
  if (!v.IsMap()) fail_at(key, "expected a mapping, found " + describe(v));
  return MapDecoder(v, file_, child_path(key));
}

std::optional<MapDecoder> MapDecoder::optional_map(const std::string& key) {
  if (!has(key)) {
    used_.insert(key);
    return std::nullopt;
  }
  return map(key);
}

YAML::Node MapDecoder::sequence(const std::string& key) {
  const YAML::Node v = get(key);
  if (!v.IsDefined()) missing(key, "a sequence");
  if (!v.IsSequence()) fail_at(key, "expected a sequence, found " + describe(v));
  return v;
}

std::optional<YAML::Node> MapDecoder::optional_sequence(const std::string& key) {
  if (!has(key)) {
    used_.insert(key);
    return std::nullopt;
  }
  return sequence(key);
}

namespace {
// A quantity in degrees-based units (KEY + deg_suffix, converted) or radians (KEY + rad_suffix).
std::optional<double> optional_in_degrees(MapDecoder& d, std::set<std::string>& used,
                                          const std::string& kd, const std::string& kr, Range r) {
  used.insert(kd);
  used.insert(kr);
  if (d.has(kd) && d.has(kr)) d.fail_at(kr, "give only one of " + kd + ", " + kr);
  if (d.has(kd)) return d.number(kd, r) * kDegToRad;
  if (d.has(kr)) return d.number(kr, Range{r.lo * kDegToRad, r.hi * kDegToRad, r.lo_open, r.hi_open});
  return std::nullopt;
}
}  // namespace

std::optional<double> MapDecoder::optional_angle(const std::string& base, Range deg_range) {
  return optional_in_degrees(*this, used_, base + "_deg", base + "_rad", deg_range);
}

std::optional<double> MapDecoder::optional_angular_rate(const std::string& base, Range dps_range) {
  return optional_in_degrees(*this, used_, base + "_dps", base + "_radps", dps_range);
}

void MapDecoder::finish() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (used_.count(key)) continue;
    fail_at_node(it->first, file_, child_path(key),
                 "unknown key '" + key + "'" + did_you_mean(key, std::vector<std::string>(used_.begin(), used_.end())));
  }
}

std::vector<double> number_list(const YAML::Node& seq, const std::string& file, const std::string& path, Range r) {
  if (!seq.IsSequence() || seq.size() == 0)
    fail_at_node(seq, file, path, "expected a list of numbers ([a, b, ...]), found " + describe(seq));
  std::vector<double> out;
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const std::string at = path + "[" + std::to_string(i) + "]";
    double x = 0;
    if (!to_number(seq[i], x)) fail_at_node(seq[i], file, at, "expected " + r.describe() + ", found " + describe(seq[i]));
    if (!r.contains(x)) fail_at_node(seq[i], file, at, "expected " + r.describe() + ", found " + seq[i].Scalar());
    out.push_back(x);
  }
  return out;
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates, const std::string& noun) {
  if (const auto best = nearest(word, candidates)) return "; did you mean '" + *best + "'?";
  if (!candidates.empty()) return fmt::format("; valid {}: {}", noun, fmt::join(candidates, ", "));
  return "";
}

std::vector<MapDecoder> sequence_of_maps(const YAML::Node& seq, const std::string& file,
                                         const std::string& path) {
  std::vector<MapDecoder> out;
  for (size_t i = 0; i < seq.size(); ++i) out.emplace_back(seq[i], file, fmt::format("{}[{}]", path, i));
  return out;
}

std::string resolve_path(const std::string& base_file, const std::string& relative) {
  const std::filesystem::path r(relative);
  if (r.is_absolute()) return r.string();
  return (std::filesystem::path(base_file).parent_path() / r).lexically_normal().string();
}

}  // namespace fdi
