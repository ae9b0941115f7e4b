#include "fdi/estimators/debounce.hpp"

#include <cmath>

namespace fdi {
namespace {
// Frame times are sums of a rounded dt: 0.3 s after t = 0.07 may read 0.29999999999999993.
constexpr double kSlack_s = 1e-9;
}  // namespace

void Debounce::reset() {
  active_ = false;
  raw_since_ = std::numeric_limits<double>::quiet_NaN();
  last_active_raw_ = std::numeric_limits<double>::quiet_NaN();
}

bool Debounce::update(double t, bool raw) {
  if (raw) {
    if (std::isnan(raw_since_)) raw_since_ = t;
  } else {
    raw_since_ = std::numeric_limits<double>::quiet_NaN();
  }
  if (raw && t - raw_since_ >= confirm_s_ - kSlack_s) {
    active_ = true;
    last_active_raw_ = t;
  } else {
    // A raw run too short to confirm does not extend the memory of the last confirmed one.
    active_ = active_ && t - last_active_raw_ < hold_s_ - kSlack_s;
  }
  return active_;
}

}  // namespace fdi
