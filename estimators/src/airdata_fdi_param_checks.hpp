#pragma once
// The checks the is_valid() of the FDI params structs share (private to estimators/src).
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "fdi/models/validation.hpp"

namespace fdi::airdata_fdi_checks {

inline bool positive(std::string* why, const char* name, double v) {
  if (std::isfinite(v) && v > 0.0) return true;
  return invalid(why, fmt::format("{} must be a positive number, got {}", name, v));
}

inline bool non_negative(std::string* why, const char* name, double v) {
  if (std::isfinite(v) && v >= 0.0) return true;
  return invalid(why, fmt::format("{} must be >= 0, got {}", name, v));
}

// lo < v < hi (open interval).
inline bool inside(std::string* why, const char* name, double v, double lo, double hi) {
  if (std::isfinite(v) && v > lo && v < hi) return true;
  return invalid(why, fmt::format("{} must be in ({}, {}), got {}", name, lo, hi, v));
}

// lo < v <= hi.
inline bool in_left_open(std::string* why, const char* name, double v, double lo, double hi) {
  if (std::isfinite(v) && v > lo && v <= hi) return true;
  return invalid(why, fmt::format("{} must be in ({}, {}], got {}", name, lo, hi, v));
}

}  // namespace fdi::airdata_fdi_checks
