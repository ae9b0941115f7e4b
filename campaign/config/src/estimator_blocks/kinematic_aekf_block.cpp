// `type: kinematic_aekf` (Van Eykeren & Chu section 3): window (N of eq. (20), samples), threshold (T on S,
// eq. (23)), confirm_samples (M), readmit, recovery_threshold, recovery_hold_samples, fusion
// (fused_measurement | separate_measurements), exclude_flagged, s_floor, filter: {...}.
#include <fmt/format.h>

#include <memory>

#include "estimator_blocks.hpp"
#include "fdi/estimators/kinematic_aekf.hpp"

namespace fdi {
namespace {

std::any decode(MapDecoder& d) {
  KinematicAekfParams p;
  decode_kinematic_aekf(d, p);
  require_valid(d, p);
  return p;
}

std::unique_ptr<Estimator> build(const std::any& p, const EstimatorContext& context) {
  return std::make_unique<KinematicAekf>(std::any_cast<const KinematicAekfParams&>(p), context.budget);
}

}  // namespace

void decode_kinematic_aekf(MapDecoder& d, KinematicAekfParams& p) {
  p.window_samples = integer_or(d, "window", p.window_samples, 1, 1'000'000);
  MonitorParams& m = p.monitor;
  m.threshold = d.number_or("threshold", m.threshold, Range{1.0, 1e300, true, false});  // S ~ 1 when healthy
  refuse_renamed(d, {kRenamedRecoveryHold});
  m.confirm_samples = integer_or(d, "confirm_samples", m.confirm_samples, 1, 1'000'000);
  m.readmit = d.boolean_or("readmit", m.readmit);
  if (!m.readmit) refuse_without_readmit(d, {"recovery_threshold", "recovery_hold_samples"});
  m.recovery_threshold = d.number_or("recovery_threshold", m.recovery_threshold, Range::positive());
  if (m.readmit && m.recovery_threshold > m.threshold)
    d.fail_at("recovery_threshold", fmt::format("expected a number in (0, threshold = {:g}], found {:g}",
                                                m.threshold, m.recovery_threshold));
  m.recovery_hold_samples = integer_or(d, "recovery_hold_samples", m.recovery_hold_samples, 1, 1'000'000);
  const std::string fusion = d.choice_or(
      "fusion", {"fused_measurement", "separate_measurements"},
      p.fusion == FusionMode::separate_measurements ? "separate_measurements" : "fused_measurement");
  p.fusion = fusion == "separate_measurements" ? FusionMode::separate_measurements : FusionMode::fused_measurement;
  p.exclude_flagged = d.boolean_or("exclude_flagged", p.exclude_flagged);
  p.s_floor = d.number_or("s_floor", p.s_floor, Range::positive());
  p.windowed_covariance = d.boolean_or("windowed_covariance", p.windowed_covariance);
  p.model_failure_check = d.boolean_or("model_failure_check", p.model_failure_check);
  if (auto f = d.optional_map("filter")) decode_kinematic_filter(*f, p.filter);
}

EstimatorType kinematic_aekf_block() {
  return {"kinematic_aekf", "adaptive EKF on the kinematic relations, S factors and 1/S fusion (Van Eykeren & Chu)",
          &decode, &build};
}

}  // namespace fdi
