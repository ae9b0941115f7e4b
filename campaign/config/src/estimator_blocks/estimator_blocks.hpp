#pragma once
// The registry's entries, one function per estimator type (each in its own *_block.cpp), and what
// the blocks share: the kinematic filter's tuning (kinematic_aekf and ekf_chi2), integer keys,
// re-admission keys that mean nothing without `readmit: true`, and the params' own validation.
#include <initializer_list>
#include <string>

#include "fdi/config/estimator_file.hpp"
#include "fdi/estimators/kinematic_aekf_params.hpp"
#include "fdi/estimators/kinematic_filter_params.hpp"
#include "fdi/parsing/yaml_decoder.hpp"

namespace fdi {

EstimatorType triplex_voter_block();
EstimatorType kinematic_aekf_block();
EstimatorType ekf_chi2_block();
EstimatorType airdata_aekf_block();
EstimatorType wind_kinematic_aekf_block();

// kinematic_aekf's keys (window, threshold, confirm_samples, readmit, recovery_*, fusion,
// exclude_flagged, s_floor, filter), each defaulting to `p`'s value; wind_kinematic_aekf has them too.
void decode_kinematic_aekf(MapDecoder& d, KinematicAekfParams& p);

// `filter: {gravity_mps2, integrator, lever_arm_correction, rate_derivative_samples,
// lag_compensation, vane_rate_correction, initial_sigma_*, min_airspeed_mps, model_error: {...}}`,
// each key defaulting to `p`'s value.
void decode_kinematic_filter(MapDecoder d, KinematicFilterParams& p);

// An integer key in [lo, hi], `fallback` when absent.
int integer_or(MapDecoder& d, const std::string& key, int fallback, int lo, int hi);

// Refuses the first of `keys` present in the block: they only act with `readmit: true`.
void refuse_without_readmit(const MapDecoder& d, std::initializer_list<const char*> keys);

// A key of an older file format, refused at its place with the key that replaced it and how to
// convert its value (the monitors count scored samples, docs/estimators.md).
struct RenamedKey {
  const char* old_key;
  const char* new_key;
  const char* conversion;
};
void refuse_renamed(const MapDecoder& d, std::initializer_list<RenamedKey> keys);
// The kinematic estimators' hold, in each sensor's own samples.
inline constexpr RenamedKey kRenamedRecoveryHold = {"recovery_hold_s", "recovery_hold_samples",
                                                    "the sensor's samples: 1 + seconds x its rate"};

// Cross-field checks of a params struct, reported at the block.
template <class Params>
void require_valid(const MapDecoder& d, const Params& p) {
  std::string why;
  if (!p.is_valid(&why)) d.fail(why);
}

}  // namespace fdi
