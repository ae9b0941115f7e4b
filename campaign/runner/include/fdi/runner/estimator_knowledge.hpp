#pragma once
// What the estimators of a run are told, the same for fdibench run and fdibench estimate: the
// nominal sensors' error budget (on the nominal geometry, at the run's rate: a dispersed sensor
// is one the filter was not tuned for) and the nominal aircraft (aerodynamics, geometry; the run's
// dispersed coefficients stay unknown to them: Alcalay et al.'s b_CL absorbs the difference) with
// the run's gross weight, which a real aircraft's FMS knows from its weight and balance (Alcalay et
// al. eq. (5) divides the lift by it; J_CL budgets a 2 % weight error, docs/airdata-fdi.md).
#include "fdi/config/estimator_file.hpp"
#include "fdi/config/parameters.hpp"
#include "fdi/models/aircraft.hpp"
#include "fdi/models/sensors/sensor_error_budget.hpp"

namespace fdi {

struct EstimatorKnowledge {
  SensorErrorBudget budget;
  AircraftParams aircraft;

  // Refers to this object's members: keep it alive while the context is used.
  EstimatorContext context() const { return {budget, aircraft}; }
};

// `nominal`: the campaign's flight and sensors; `run`: the run's, dispersed. A run without
// dispersion (fdibench estimate) passes its inputs as both.
EstimatorKnowledge estimator_knowledge(const RunInputs& nominal, const RunInputs& run);

}  // namespace fdi
