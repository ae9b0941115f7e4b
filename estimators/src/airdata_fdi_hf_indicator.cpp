#include "fdi/estimators/airdata_fdi_hf_indicator.hpp"

#include <cmath>

namespace fdi {

AirdataFdiHfIndicator::AirdataFdiHfIndicator(double cutoff_hz, double confirm_s, double hold_s)
    : high_pass_(cutoff_hz), debounce_(confirm_s, hold_s) {}

void AirdataFdiHfIndicator::reset() {
  median_.reset();
  high_pass_.reset();
  debounce_.reset();
  raw_ = false;
}

double AirdataFdiHfIndicator::sample(double t, double x, double threshold) {
  const double hf = high_pass_.update(t, median_.update(x));
  raw_ = std::abs(hf) > threshold;
  return hf;
}

}  // namespace fdi
