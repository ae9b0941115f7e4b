#pragma once
// A boolean condition debounced in time: it becomes active once the raw condition has held
// continuously for confirm_s, and stays active for hold_s after the raw condition last held while
// active (a memory, so that an indicator raised by a short fault signature is still seen when a
// slower detector fires). Time-based rather than sample-based because the signals it watches come
// at 2, 8, 16 or 50 Hz and are held in between: "held for confirm_s" means the same thing for all.
#include <limits>

namespace fdi {

class Debounce {
 public:
  Debounce() = default;
  Debounce(double confirm_s, double hold_s) : confirm_s_(confirm_s), hold_s_(hold_s) {}

  void reset();
  // The raw condition at time t (times non-decreasing). Returns active().
  bool update(double t, bool raw);

  bool active() const { return active_; }
  // When the raw condition last became true (NaN while it is false).
  double raw_since() const { return raw_since_; }

 private:
  double confirm_s_ = 0.0;
  double hold_s_ = 0.0;
  bool active_ = false;
  double raw_since_ = std::numeric_limits<double>::quiet_NaN();
  double last_active_raw_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace fdi
