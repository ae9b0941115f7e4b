#include "fdi/estimators/wind_kinematic_aekf.hpp"

#include <stdexcept>

namespace fdi {

WindKinematicAekfParams::WindKinematicAekfParams() {
  // Design gusts of moderate turbulence (MIL-F-8785C) at the current altitude: the wind states
  // must follow the gusts a transport meets in climbs and descents, not only light cruise air.
  fdi.filter.model_error.turbulence = TurbulenceIntensity::moderate;
  fdi.windowed_covariance = true;
  fdi.model_failure_check = true;
}

bool WindKinematicAekfParams::is_valid(std::string* why) const {
  return fdi.is_valid(why) && wind.is_valid(why) && lift.is_valid(why);
}

namespace {
const WindKinematicAekfParams& checked(const WindKinematicAekfParams& p) {
  std::string why;
  if (!p.is_valid(&why)) throw std::invalid_argument("wind_kinematic_aekf: " + why);
  return p;
}
}  // namespace

WindKinematicAekf::WindKinematicAekf(const WindKinematicAekfParams& params, const SensorErrorBudget& budget,
                                     const AircraftParams& nominal)
    : params_(checked(params)),
      filter_(params.fdi.filter, params.wind, params.lift, budget, nominal),
      fdi_(params_.fdi) {}

void WindKinematicAekf::reset(const MeasurementFrame& first) {
  filter_.reset(first);
  fdi_.reset();
  filter_.start_output(out_, params_.fdi.monitor.threshold);
}

const EstimatorOutput& WindKinematicAekf::step(const MeasurementFrame& frame) {
  filter_.predict(frame);
  // The aiding first: the slots' fused updates then start from the wind- and lift-aided state
  // (their innovations, and so S, are those of the prior either way).
  filter_.update_aiding();
  const bool alpha_failed = out_.estimates[kin::kAlpha].model_failure;
  std::array<bool, kKinematicSlots> was_flagged{};
  for (int i = 0; i < kKinematicSlots; ++i) was_flagged[i] = out_.sensors[i].fault;
  fdi_.step(filter_, frame, out_);
  if (out_.estimates[kin::kAlpha].model_failure && !alpha_failed) filter_.reinflate_lift_bias();
  for (int i = 0; i < kKinematicSlots; ++i)
    if (out_.sensors[i].fault && !was_flagged[i]) filter_.reinflate_state(filter_.slot(i).state());
  return out_;
}

}  // namespace fdi
