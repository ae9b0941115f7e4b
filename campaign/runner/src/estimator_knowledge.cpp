#include "fdi/runner/estimator_knowledge.hpp"

#include "fdi/models/sensors/error_budget.hpp"

namespace fdi {

EstimatorKnowledge estimator_knowledge(const RunInputs& nominal, const RunInputs& run) {
  EstimatorKnowledge k{error_budget(nominal.sensors, sensor_geometry(nominal.flight.aircraft), run.flight.rate_hz),
                       nominal.flight.aircraft};
  k.aircraft.mass_kg = run.flight.aircraft.mass_kg;
  return k;
}

}  // namespace fdi
