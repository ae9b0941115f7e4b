#include "fdi/estimators/pseudo_derivative.hpp"

#include "fdi/models/constants.hpp"

namespace fdi {

// tau = 1 / (2 pi f_c) of the high-pass.
PseudoDerivative::PseudoDerivative(double time_constant_s) : hp_(1.0 / (2.0 * kPi * time_constant_s)) {}

}  // namespace fdi
