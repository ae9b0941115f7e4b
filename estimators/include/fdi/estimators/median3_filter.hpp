#pragma once
// Running median of the last three samples: removes a single-sample spike entirely (and delays a
// step or a ramp by one sample), allocation-free. Ahead of a high-pass it keeps one wild sample
// from leaving its tail -A dt / tau exp(-t / tau): a spike 25 times a threshold would otherwise
// hold the high-pass beyond it for tau ln(A dt / (tau J)) after the spike itself.
#include <algorithm>
#include <array>

namespace fdi {

inline double median_of_three(double a, double b, double c) {
  return std::max(std::min(a, b), std::min(std::max(a, b), c));
}

class Median3Filter {
 public:
  void reset() { n_ = 0; }
  // The median of the last three samples (of the ones seen, while fewer than three: the latest).
  double update(double x);

 private:
  std::array<double, 3> x_{};
  int n_ = 0;
};

}  // namespace fdi
