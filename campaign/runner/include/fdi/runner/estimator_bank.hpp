#pragma once
// The estimators of one run fed its frames in time order: the one frame -> estimator loop of
// fdibench run (each lane of the runner) and fdibench estimate. The first frame initialises them
// (Estimator::reset); every later frame steps each of them on that same frame.
#include <cstddef>
#include <memory>
#include <vector>

#include "fdi/config/estimator_file.hpp"
#include "fdi/estimators/estimator.hpp"

namespace fdi {

class EstimatorBank {
 public:
  EstimatorBank() = default;
  // One estimator per spec, in their order. Throws what build_estimator throws.
  EstimatorBank(const std::vector<EstimatorSpec>& specs, const EstimatorContext& context);

  // The first frame resets every estimator and returns false: nothing is estimated yet. A later
  // frame steps them all and returns true; outputs() then holds their outputs at that frame.
  // Allocates nothing.
  bool feed(const MeasurementFrame& frame);

  std::size_t size() const { return estimators_.size(); }
  const Estimator& estimator(std::size_t i) const { return *estimators_[i]; }
  // In the order of the specs; null before the first step.
  const std::vector<const EstimatorOutput*>& outputs() const { return outputs_; }

 private:
  std::vector<std::unique_ptr<Estimator>> estimators_;
  std::vector<const EstimatorOutput*> outputs_;
  bool first_ = true;
};

}  // namespace fdi
