#include "fdi/estimators/median3_filter.hpp"

namespace fdi {

double Median3Filter::update(double x) {
  x_[0] = x_[1];
  x_[1] = x_[2];
  x_[2] = x;
  if (n_ < 3) ++n_;
  if (n_ < 3) return x;
  return median_of_three(x_[0], x_[1], x_[2]);
}

}  // namespace fdi
