#pragma once
// The wind-aware kinematic AEKF (beyond both papers; docs/wind-kinematic-aekf.md): the FDI logic of
// Van Eykeren & Chu (S factors from the windowed innovations, 1/S fusion, threshold T, window N,
// re-admission: ScaleFactorFdi, the same code as kinematic_aekf's) on a filter that also knows
// the wind (NED states, aided by the GPS ground velocity) and, optionally, the lift reference (an
// alpha that a gust cannot fool). Monitors the same eleven sensors as kinematic_aekf.
#include <string>
#include <string_view>

#include "fdi/estimators/estimator.hpp"
#include "fdi/estimators/kinematic_aekf_params.hpp"
#include "fdi/estimators/lift_reference.hpp"
#include "fdi/estimators/scale_factor_fdi.hpp"
#include "fdi/estimators/wind_kinematic_filter.hpp"
#include "fdi/models/aircraft.hpp"
#include "fdi/models/sensors/sensor_error_budget.hpp"

namespace fdi {

struct WindKinematicAekfParams {
  // window, threshold, fusion, ... and the kinematic filter's tuning, as kinematic_aekf's; its
  // model_error.turbulence is the design turbulence of the wind process.
  KinematicAekfParams fdi;
  WindModelParams wind;
  LiftReferenceParams lift;

  WindKinematicAekfParams();  // the defaults: moderate design turbulence
  bool is_valid(std::string* why) const;
};

class WindKinematicAekf final : public Estimator {
 public:
  // Throws std::invalid_argument when params.is_valid() fails.
  WindKinematicAekf(const WindKinematicAekfParams& params, const SensorErrorBudget& budget,
                    const AircraftParams& nominal);

  std::string_view type() const override { return "wind_kinematic_aekf"; }
  void reset(const MeasurementFrame& first) override;
  const EstimatorOutput& step(const MeasurementFrame& frame) override;
  int confirm_samples() const override { return params_.fdi.monitor.confirm_samples; }

  const WindKinematicAekfParams& params() const { return params_; }
  const WindKinematicFilter& filter() const { return filter_; }
  double scale_factor(int slot) const { return fdi_.scale_factor(slot); }

 private:
  WindKinematicAekfParams params_;
  WindKinematicFilter filter_;
  ScaleFactorFdi fdi_;
  EstimatorOutput out_;
};

}  // namespace fdi
