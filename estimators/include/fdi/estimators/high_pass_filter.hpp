#pragma once
// First-order high-pass filter H(s) = tau s / (1 + tau s), for samples at irregular times.
//
// It is the input minus its first-order lag (FirstOrderLag, exact for an input linear between
// samples), so with a = exp(-dt/tau) one step is
//   y_k = a y_{k-1} + (tau / dt) (1 - a) (u_k - u_{k-1}),
// the exact response of the continuous filter to the piecewise-linear interpolation of the
// samples, whatever the intervals: a ramp of slope r gives y = r tau (1 - exp(-t/tau)) at every
// sample, and a step between two samples is read as a ramp over that interval. The first sample
// only initialises the filter (output 0: the filter starts in equilibrium, so the level a
// signal has when monitoring starts is not a "variation"). Allocation-free, O(1) per sample.
#include "fdi/models/sensors/first_order_lag.hpp"

namespace fdi {

class HighPassFilter {
 public:
  // cutoff_hz > 0: the -3 dB frequency 1 / (2 pi tau).
  explicit HighPassFilter(double cutoff_hz = 0.05);

  // Forget the history: the next sample starts the filter again.
  void reset() { started_ = false; y_ = 0.0; }
  // A new sample u at time t (t strictly after the previous sample's; an equal or earlier t only
  // replaces the held input, as a zero-length interval carries no dynamics). Returns the output.
  double update(double t, double u);

  double output() const { return y_; }
  bool started() const { return started_; }
  double time_constant_s() const { return lag_.time_constant_s; }

 private:
  FirstOrderLag lag_{};
  bool started_ = false;
  double t_last_ = 0.0;
  double y_ = 0.0;
};

}  // namespace fdi
