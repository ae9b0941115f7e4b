// `type: airdata_aekf` (Alcalay et al.): the air-data AEKF's process noise (turbulence,
// wind_vertical_gradient_per_s, wind_horizontal_gradient_per_s, lag_fraction, b_cl_tau_s,
// b_cl_sigma, delta_isa_change_K, z_c_change_m, atmosphere_change_s), its inputs
// (gravity_mps2, lever_arm_correction, rate_derivative_samples, vane_rate_correction, use_beta,
// min_airspeed_mps) and its initial covariance (initial_sigma_wind_mps, initial_sigma_delta_isa_K,
// initial_sigma_z_c_m, reinflate_on_exclusion), and fdi: {enabled (false: the FDI logic's indicators are computed, nothing is
// excluded), isolate_by_own_signal (false: an isolation excludes every probe of the quantity)}. Built on the run's sensor budget and the NOMINAL aircraft (its lift model) with the run's gross weight (fdi/runner/estimator_knowledge.hpp).
#include <memory>
#include <string>
#include <vector>

#include "estimator_blocks.hpp"
#include "fdi/estimators/airdata_aekf.hpp"
#include "fdi/estimators/rate_differentiator.hpp"

namespace fdi {
namespace {

TurbulenceIntensity turbulence_or(MapDecoder& d, TurbulenceIntensity fallback) {
  // In the order of TurbulenceIntensity.
  static_assert(static_cast<int>(TurbulenceIntensity::severe) == 3);
  const std::vector<std::string> levels = {"none", "light", "moderate", "severe"};
  const std::string t = d.choice_or("turbulence", levels, levels[static_cast<int>(fallback)]);
  for (int i = 0; i < 4; ++i)
    if (t == levels[static_cast<size_t>(i)]) return static_cast<TurbulenceIntensity>(i);
  return fallback;
}

std::any decode(MapDecoder& d) {
  AirdataAekfParams p;
  p.gravity_mps2 = d.number_or("gravity_mps2", p.gravity_mps2, Range::closed(9.7, 9.9));
  p.turbulence = turbulence_or(d, p.turbulence);
  p.wind_vertical_gradient_per_s =
      d.number_or("wind_vertical_gradient_per_s", p.wind_vertical_gradient_per_s, Range::closed(0.0, 1.0));
  p.wind_horizontal_gradient_per_s =
      d.number_or("wind_horizontal_gradient_per_s", p.wind_horizontal_gradient_per_s, Range::closed(0.0, 1.0));
  p.lag_fraction = d.number_or("lag_fraction", p.lag_fraction, Range{0.0, 1.0, true, true});
  p.b_cl_tau_s = d.number_or("b_cl_tau_s", p.b_cl_tau_s, Range{0.0, 3600.0, true, false});
  p.b_cl_sigma = d.number_or("b_cl_sigma", p.b_cl_sigma, Range{0.0, 2.0, true, false});
  p.delta_isa_change_K = d.number_or("delta_isa_change_K", p.delta_isa_change_K, Range::closed(0.0, 100.0));
  p.z_c_change_m = d.number_or("z_c_change_m", p.z_c_change_m, Range::closed(0.0, 5000.0));
  p.atmosphere_change_s = d.number_or("atmosphere_change_s", p.atmosphere_change_s, Range::positive());
  p.lever_arm_correction = d.boolean_or("lever_arm_correction", p.lever_arm_correction);
  p.rate_derivative_samples =
      integer_or(d, "rate_derivative_samples", p.rate_derivative_samples, 2, RateDifferentiator::kMaxSamples);
  p.vane_rate_correction = d.boolean_or("vane_rate_correction", p.vane_rate_correction);
  p.use_beta = d.boolean_or("use_beta", p.use_beta);
  p.min_airspeed_mps = d.number_or("min_airspeed_mps", p.min_airspeed_mps, Range::positive());
  p.initial_sigma_wind_mps = d.number_or("initial_sigma_wind_mps", p.initial_sigma_wind_mps, Range::positive());
  p.initial_sigma_delta_isa_K =
      d.number_or("initial_sigma_delta_isa_K", p.initial_sigma_delta_isa_K, Range::positive());
  p.initial_sigma_z_c_m = d.number_or("initial_sigma_z_c_m", p.initial_sigma_z_c_m, Range::positive());
  p.reinflate_on_exclusion = d.boolean_or("reinflate_on_exclusion", p.reinflate_on_exclusion);
  if (auto f = d.optional_map("fdi")) {
    p.fdi.enabled = f->boolean_or("enabled", p.fdi.enabled);
    p.fdi.probes.isolate_by_own_signal = f->boolean_or("isolate_by_own_signal", p.fdi.probes.isolate_by_own_signal);
    f->finish();
  }
  require_valid(d, p);
  return p;
}

std::unique_ptr<Estimator> build(const std::any& p, const EstimatorContext& context) {
  return std::make_unique<AirdataAekf>(std::any_cast<const AirdataAekfParams&>(p), context.budget, context.aircraft);
}

}  // namespace

EstimatorType airdata_aekf_block() {
  return {"airdata_aekf",
          "air-data AEKF with wind, lift-bias and atmosphere states, its FDI logic and engine fall-back (Alcalay et al.)",
          &decode, &build};
}

}  // namespace fdi
