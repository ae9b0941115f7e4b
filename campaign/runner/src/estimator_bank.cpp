#include "fdi/runner/estimator_bank.hpp"

namespace fdi {

EstimatorBank::EstimatorBank(const std::vector<EstimatorSpec>& specs, const EstimatorContext& context) {
  for (const EstimatorSpec& spec : specs) estimators_.push_back(build_estimator(spec, context));
  outputs_.assign(estimators_.size(), nullptr);
}

bool EstimatorBank::feed(const MeasurementFrame& frame) {
  if (first_) {
    for (auto& e : estimators_) e->reset(frame);
    first_ = false;
    return false;
  }
  for (std::size_t i = 0; i < estimators_.size(); ++i) outputs_[i] = &estimators_[i]->step(frame);
  return true;
}

}  // namespace fdi
