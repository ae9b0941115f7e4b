#include "fdi/analysis/tuning_thresholds.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

namespace fdi {
namespace {

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  for (std::size_t start = 0;;) {
    const std::size_t end = s.find(sep, start);
    out.push_back(trimmed(s.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start)));
    if (end == std::string_view::npos) return out;
    start = end + 1;
  }
}

std::optional<double> finite_number(std::string_view s) {
  double x = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(x)) return std::nullopt;
  return x;
}

}  // namespace

std::optional<std::vector<double>> parse_thresholds(std::string_view text, std::string* why) {
  auto fail = [&](std::string msg) -> std::optional<std::vector<double>> {
    if (why) *why = std::move(msg);
    return std::nullopt;
  };
  const std::string expected =
      fmt::format("expected FROM:TO:STEP or a comma-separated list of numbers, got '{}'", text);
  const bool range = text.find(':') != std::string_view::npos;
  const std::vector<std::string_view> parts = split(text, range ? ':' : ',');
  if (range && parts.size() != 3) return fail(expected);
  std::vector<double> values;
  for (std::string_view p : parts) {
    const auto x = finite_number(p);
    if (!x) return fail(p.empty() ? expected : fmt::format("'{}' is not a finite number, in '{}'", p, text));
    values.push_back(*x);
  }
  if (range) {
    const double from = values[0], to = values[1], step = values[2];
    if (!(step > 0.0)) return fail(fmt::format("STEP must be positive, got {} in '{}'", step, text));
    if (from > to) return fail(fmt::format("FROM ({}) is above TO ({}) in '{}'", from, to, text));
    // The tolerance keeps TO when (TO - FROM) / STEP is a whole number up to rounding (0:1:0.1).
    const double count = std::floor((to - from) / step + 1e-9) + 1.0;
    if (count > static_cast<double>(kMaxThresholds))
      return fail(fmt::format("'{}' gives {} thresholds; at most {}", text, count, kMaxThresholds));
    values.clear();
    for (int i = 0; i < static_cast<int>(count); ++i) values.push_back(from + i * step);
  } else if (values.size() > kMaxThresholds) {
    return fail(fmt::format("'{}' gives {} thresholds; at most {}", text, values.size(), kMaxThresholds));
  }
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

}  // namespace fdi
