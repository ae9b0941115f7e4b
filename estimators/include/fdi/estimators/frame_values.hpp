#pragma once
// Reading a MeasurementFrame's values the way every estimator does: a value is usable when its
// unit marks it valid and it is finite; a triplex channel is summarised by the mean or the median
// of its usable sensors.
#include <cmath>

#include "fdi/models/sensors/measurement_frame.hpp"

namespace fdi {

inline bool usable(const MeasurementFrame& f, int signal) {
  return (f.flags[signal] & kValid) && std::isfinite(f.value[signal]);
}
inline bool usable(const MeasurementFrame& f, Channel c) { return usable(f, signal_index(c)); }

// Median of n <= 3 values: the middle of three, the mean of two, the one; NaN for none.
double median_of_three(const double* v, int n);
// Mean of the usable values of a channel's sensors (NaN when none).
double channel_mean(const MeasurementFrame& f, Channel c);
// Median of the usable values of a triplex channel: robust to one faulty unit (the mean of two,
// the one; NaN when none).
double channel_median(const MeasurementFrame& f, Channel c);

}  // namespace fdi
