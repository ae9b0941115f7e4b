#include "fdi/estimators/kinematic_aekf.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace fdi {

bool KinematicAekfParams::is_valid(std::string* why) const {
  auto fail = [&](std::string msg) {
    if (why) *why = std::move(msg);
    return false;
  };
  if (window_samples < 1) return fail(fmt::format("window_samples must be at least 1, got {}", window_samples));
  if (!(std::isfinite(s_floor) && s_floor > 0.0)) {
    return fail(fmt::format("s_floor must be a positive number, got {}", s_floor));
  }
  return monitor.is_valid(why) && filter.is_valid(why);
}

namespace {
const KinematicAekfParams& checked(const KinematicAekfParams& p) {
  std::string why;
  if (!p.is_valid(&why)) throw std::invalid_argument("kinematic_aekf: " + why);
  return p;
}
}  // namespace

KinematicAekf::KinematicAekf(const KinematicAekfParams& params, const SensorErrorBudget& budget)
    : params_(checked(params)), filter_(params.filter, budget), fdi_(params_) {}

void KinematicAekf::reset(const MeasurementFrame& first) {
  filter_.reset(first);
  fdi_.reset();
  filter_.start_output(out_, params_.monitor.threshold);
}

const EstimatorOutput& KinematicAekf::step(const MeasurementFrame& frame) {
  filter_.predict(frame);
  fdi_.step(filter_, frame, out_);
  return out_;
}

}  // namespace fdi
