#include "fdi/estimators/frame_values.hpp"

#include <algorithm>
#include <limits>

namespace fdi {

double channel_mean(const MeasurementFrame& f, Channel c) {
  double sum = 0.0;
  int n = 0;
  for (int i = 0; i < sensor_count(c); ++i) {
    const int s = signal_index(c, i);
    if (usable(f, s)) {
      sum += f.value[s];
      ++n;
    }
  }
  return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

double median_of_three(const double* v, int n) {
  if (n == 0) return std::numeric_limits<double>::quiet_NaN();
  if (n == 1) return v[0];
  if (n == 2) return 0.5 * (v[0] + v[1]);
  return std::max(std::min(v[0], v[1]), std::min(std::max(v[0], v[1]), v[2]));
}

double channel_median(const MeasurementFrame& f, Channel c) {
  double v[kAdiruCount];
  int n = 0;
  for (int i = 0; i < kAdiruCount; ++i) {
    const int s = signal_index(c, i);
    if (usable(f, s)) v[n++] = f.value[s];
  }
  return median_of_three(v, n);
}

}  // namespace fdi
