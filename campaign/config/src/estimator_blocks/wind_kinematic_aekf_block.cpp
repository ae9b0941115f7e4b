// `type: wind_kinematic_aekf` (docs/wind-kinematic-aekf.md): every key of kinematic_aekf (window,
// threshold, ..., filter: {...}; filter.model_error.turbulence is the design turbulence of the wind,
// moderate by default), and
//   wind: {vertical_gradient_per_s, horizontal_gradient_per_s, initial_sigma_wind_mps, initial_sigma_psi_deg}
//   lift_reference: {enabled, bias_sigma, bias_tau_s, lag_chords, manoeuvre_time_s, min_dynamic_pressure_Pa}
#include <memory>

#include "estimator_blocks.hpp"
#include "fdi/estimators/wind_kinematic_aekf.hpp"

namespace fdi {
namespace {

void decode_wind(MapDecoder& d, WindModelParams& w) {
  w.vertical_gradient_per_s = d.number_or("vertical_gradient_per_s", w.vertical_gradient_per_s, Range::closed(0.0, 1.0));
  w.horizontal_gradient_per_s =
      d.number_or("horizontal_gradient_per_s", w.horizontal_gradient_per_s, Range::closed(0.0, 1.0));
  w.initial_sigma_wind_mps = d.number_or("initial_sigma_wind_mps", w.initial_sigma_wind_mps, Range::positive());
  w.initial_sigma_psi_deg = d.number_or("initial_sigma_psi_deg", w.initial_sigma_psi_deg, Range::positive());
  d.finish();
}

void decode_lift(MapDecoder& d, LiftReferenceParams& l) {
  l.enabled = d.boolean_or("enabled", l.enabled);
  l.bias_sigma = d.number_or("bias_sigma", l.bias_sigma, Range{0.0, 2.0, true, false});
  l.bias_tau_s = d.number_or("bias_tau_s", l.bias_tau_s, Range{0.0, 3600.0, true, false});
  l.lag_chords = d.number_or("lag_chords", l.lag_chords, Range::closed(0.0, 20.0));
  l.manoeuvre_time_s = d.number_or("manoeuvre_time_s", l.manoeuvre_time_s, Range{0.0, 60.0, true, false});
  l.min_dynamic_pressure_Pa = d.number_or("min_dynamic_pressure_Pa", l.min_dynamic_pressure_Pa, Range::positive());
  d.finish();
}

std::any decode(MapDecoder& d) {
  WindKinematicAekfParams p;
  decode_kinematic_aekf(d, p.fdi);
  if (auto w = d.optional_map("wind")) decode_wind(*w, p.wind);
  if (auto l = d.optional_map("lift_reference")) decode_lift(*l, p.lift);
  require_valid(d, p);
  return p;
}

std::unique_ptr<Estimator> build(const std::any& p, const EstimatorContext& context) {
  return std::make_unique<WindKinematicAekf>(std::any_cast<const WindKinematicAekfParams&>(p), context.budget,
                                             context.aircraft);
}

}  // namespace

EstimatorType wind_kinematic_aekf_block() {
  return {"wind_kinematic_aekf",
          "kinematic AEKF with wind states (GPS ground velocity) and a lift reference for alpha (beyond both papers)",
          &decode, &build};
}

}  // namespace fdi
