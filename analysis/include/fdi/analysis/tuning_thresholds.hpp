#pragma once
// The threshold grid of `fdibench tune --thresholds`: "FROM:TO:STEP" (FROM, FROM + STEP, ... up
// to TO included) or a comma-separated list ("1,2,5,10"). The grid comes back sorted, without
// repeats.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fdi {

inline constexpr std::size_t kMaxThresholds = 10000;

// nullopt, with `why` saying what is wrong, for a bad text.
std::optional<std::vector<double>> parse_thresholds(std::string_view text, std::string* why);

}  // namespace fdi
