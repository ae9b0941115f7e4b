#pragma once
// The kinematic adaptive EKF of Van Eykeren & Chu (ADDSAFE, TU Delft): an EKF on the kinematic relations
// (eqs. 5-19) whose windowed innovation statistics give a scale factor S per redundant sensor
// (eqs. 20-23), a fusion of the three sensors of a channel weighted by 1/S (eq. 24), and
// detection/isolation by a threshold on S. Monitors V_TAS, alpha and beta of the three ADIRUs
// (and phi, theta of the IRU); docs/kinematic-aekf.md has the equations and the choices.
#include <string_view>

#include "fdi/estimators/estimator.hpp"
#include "fdi/estimators/kinematic_aekf_params.hpp"
#include "fdi/estimators/kinematic_filter.hpp"
#include "fdi/estimators/scale_factor_fdi.hpp"
#include "fdi/models/sensors/sensor_error_budget.hpp"

namespace fdi {

class KinematicAekf final : public Estimator {
 public:
  // Throws std::invalid_argument when params.is_valid() fails.
  KinematicAekf(const KinematicAekfParams& params, const SensorErrorBudget& budget);

  std::string_view type() const override { return "kinematic_aekf"; }
  void reset(const MeasurementFrame& first) override;
  const EstimatorOutput& step(const MeasurementFrame& frame) override;
  int confirm_samples() const override { return params_.monitor.confirm_samples; }

  const KinematicAekfParams& params() const { return params_; }
  const KinematicFilter& filter() const { return filter_; }
  // S of eq. (23) for a measurement slot (KinematicFilter::slot order), NaN before any sample.
  double scale_factor(int slot) const { return fdi_.scale_factor(slot); }

 private:
  KinematicAekfParams params_;
  KinematicFilter filter_;
  ScaleFactorFdi fdi_;
  EstimatorOutput out_;
};

}  // namespace fdi
