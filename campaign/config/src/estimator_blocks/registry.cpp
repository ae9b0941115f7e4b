// The estimator registry: one line per type. A new type is a *_block.cpp beside this file (its
// decoder and builder), its declaration in estimator_blocks.hpp and its line here.
#include "estimator_blocks.hpp"

namespace fdi {

const std::vector<EstimatorType>& estimator_types() {
  static const std::vector<EstimatorType> types = {
      kinematic_aekf_block(),
      ekf_chi2_block(),
      triplex_voter_block(),
      airdata_aekf_block(),
      wind_kinematic_aekf_block(),
  };
  return types;
}

const EstimatorType* find_estimator_type(std::string_view name) {
  for (const EstimatorType& t : estimator_types())
    if (t.name == name) return &t;
  return nullptr;
}

}  // namespace fdi
