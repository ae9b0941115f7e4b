#include "fdi/estimators/high_pass_filter.hpp"

#include "fdi/models/constants.hpp"

namespace fdi {

HighPassFilter::HighPassFilter(double cutoff_hz) { lag_.time_constant_s = 1.0 / (2.0 * kPi * cutoff_hz); }

double HighPassFilter::update(double t, double u) {
  if (!started_) {
    lag_.start(u);
    started_ = true;
    t_last_ = t;
    y_ = 0.0;
    return y_;
  }
  const double dt = t - t_last_;
  if (dt > 0.0) t_last_ = t;
  // FirstOrderLag::step with dt <= 0 keeps its output and takes the new input: y = u - lag
  // then jumps by the change, which is the limit of a ramp over a vanishing interval.
  y_ = u - lag_.step(u, dt);
  return y_;
}

}  // namespace fdi
