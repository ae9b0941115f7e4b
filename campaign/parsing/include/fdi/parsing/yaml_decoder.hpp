#pragma once
// The one place YAML becomes typed values. A MapDecoder wraps one mapping: each read names a key,
// checks its type and range, and converts units named in the key (_deg -> rad, _ft -> m); finish()
// refuses keys nobody read, suggesting the nearest valid one. Every error is a ConfigError with
// file:line:column and the key path.
#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "fdi/models/linear_algebra.hpp"
#include "fdi/parsing/config_error.hpp"

namespace fdi {

// Loads a YAML file; syntax errors and unreadable files become ConfigErrors.
YAML::Node load_yaml_file(const std::string& path);

struct Range {
  double lo = -1e300, hi = 1e300;
  bool lo_open = false, hi_open = false;
  static Range positive() { return {0.0, 1e300, true, false}; }
  static Range non_negative() { return {0.0, 1e300, false, false}; }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range any() { return {}; }
  bool contains(double v) const;
  std::string describe() const;
};

class MapDecoder {
 public:
  // `node` must be a mapping (else a ConfigError at its position).
  MapDecoder(YAML::Node node, std::string file, std::string path);

  bool has(const std::string& key) const;
  // Exactly one of the keys (error naming both when none or several are present).
  std::string one_of(const std::vector<std::string>& keys) const;

  double number(const std::string& key, Range r = Range::any());
  std::optional<double> optional_number(const std::string& key, Range r = Range::any());
  double number_or(const std::string& key, double fallback, Range r = Range::any());
  int integer(const std::string& key, int lo, int hi);
  bool boolean_or(const std::string& key, bool fallback);
  std::string string(const std::string& key);
  std::string string_or(const std::string& key, const std::string& fallback);
  // One of the allowed words.
  std::string choice(const std::string& key, const std::vector<std::string>& allowed);
  std::string choice_or(const std::string& key, const std::vector<std::string>& allowed,
                        const std::string& fallback);
  Vec3 vec3(const std::string& key, Range r = Range::any());
  Vec3 vec3_or(const std::string& key, const Vec3& fallback, Range r = Range::any());

  // Nested mapping / sequence (marks the key as read).
  MapDecoder map(const std::string& key);
  std::optional<MapDecoder> optional_map(const std::string& key);
  YAML::Node sequence(const std::string& key);
  std::optional<YAML::Node> optional_sequence(const std::string& key);

  // An angle given as KEY_deg (converted) or KEY_rad; the plain name of the quantity is `base`.
  std::optional<double> optional_angle(const std::string& base, Range deg_range = Range::any());
  // An angular rate given as KEY_dps (deg/s, converted) or KEY_radps, returned in rad/s.
  std::optional<double> optional_angular_rate(const std::string& base, Range dps_range = Range::any());

  // Errors at this mapping or at one of its keys.
  [[noreturn]] void fail(const std::string& message) const;
  [[noreturn]] void fail_at(const std::string& key, const std::string& message) const;

  void finish() const;  // unknown keys

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  std::string child_path(const std::string& key) const;
  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node get(const std::string& key);
  // "missing key 'K' (expected ...)", asking whether a key of this mapping not read yet that is a
  // typo of K (two edits, a third of a long word) is meant.
  [[noreturn]] void missing(const std::string& key, const std::string& expected) const;
  YAML::Node node_;
  std::string file_, path_;
  std::set<std::string> used_;
};

// An error at any node.
[[noreturn]] void fail_at_node(const YAML::Node& node, const std::string& file,
                               const std::string& path, const std::string& message);
// Mapping decoders for each element of a sequence ("path[i]").
std::vector<MapDecoder> sequence_of_maps(const YAML::Node& seq, const std::string& file,
                                         const std::string& path);
// "; did you mean 'x'?" for the candidate nearest to `word`, or "; valid: a, b, c" when none is
// near: the tail of an "unknown ..." message, the same for keys, names and types.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates,
                         const std::string& noun = "keys");
// A number list (`[1, 2.5]`), each element checked as MapDecoder::number checks one.
std::vector<double> number_list(const YAML::Node& seq, const std::string& file, const std::string& path,
                                Range r = Range::any());
// Path of `relative` against the folder of `base_file`.
std::string resolve_path(const std::string& base_file, const std::string& relative);

}  // namespace fdi
