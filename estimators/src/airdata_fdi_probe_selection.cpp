#include "fdi/estimators/airdata_fdi_probe_selection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "airdata_fdi_param_checks.hpp"
#include "fdi/estimators/median3_filter.hpp"

namespace fdi {

bool AirdataFdiProbeParams::is_valid(std::string* why) const {
  namespace c = airdata_fdi_checks;
  if (!c::positive(why, "probes.exclude_score", exclude_score)) return false;
  if (!c::in_left_open(why, "probes.readmit_score (<= exclude_score)", readmit_score, 0.0, exclude_score)) return false;
  return c::non_negative(why, "probes.minority_confirm_s", minority_confirm_s) &&
         c::non_negative(why, "probes.readmit_hold_s", readmit_hold_s) &&
         c::non_negative(why, "probes.reconvergence_s", reconvergence_s) &&
         c::non_negative(why, "probes.engine_ps_error_Pa", engine_ps_error_Pa) &&
         c::non_negative(why, "probes.engine_pt_error_Pa", engine_pt_error_Pa) &&
         c::non_negative(why, "probes.engine_tt_error_K", engine_tt_error_K);
}

double airdata_fdi_engine_error(AirdataQuantity q, const AirdataFdiProbeParams& p) {
  switch (q) {
    case AirdataQuantity::alpha: return 0.0;
    case AirdataQuantity::ps: return p.engine_ps_error_Pa;
    case AirdataQuantity::pt: return p.engine_pt_error_Pa;
    case AirdataQuantity::tt: return p.engine_tt_error_K;
  }
  return 0.0;
}

double airdata_fdi_probe_score(double x, bool usable, double predicted, double sigma) {
  if (!usable || !std::isfinite(x) || !std::isfinite(predicted) || !(std::isfinite(sigma) && sigma > 0.0)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return std::abs(x - predicted) / sigma;
}

double airdata_fdi_consolidate(const std::array<double, kAirdataProbeCount>& x,
                               const std::array<bool, kAirdataProbeCount>& use) {
  std::array<double, kAirdataProbeCount> v{};
  int n = 0;
  for (int i = 0; i < kAirdataProbeCount; ++i) {
    if (use[i] && std::isfinite(x[i])) v[n++] = x[i];
  }
  if (n == 0) return std::numeric_limits<double>::quiet_NaN();
  if (n == 1) return v[0];
  if (n == 2) return 0.5 * (v[0] + v[1]);
  return median_of_three(v[0], v[1], v[2]);
}

bool airdata_fdi_minority_disagrees(const std::array<double, kAirdataProbeCount>& score,
                                    const std::array<bool, kAirdataProbeCount>& use, int i,
                                    const AirdataFdiProbeParams& p) {
  if (!use[i] || !(score[i] > p.exclude_score)) return false;
  for (int j = 0; j < kAirdataProbeCount; ++j) {
    if (j != i && use[j] && score[j] < p.readmit_score) return true;
  }
  return false;
}

std::array<bool, kAirdataProbeCount> airdata_fdi_probes_to_isolate(const std::array<bool, kAirdataProbeCount>& own_signal,
                                                                   const std::array<bool, kAirdataProbeCount>& in_use,
                                                                   const std::array<double, kAirdataProbeCount>& x,
                                                                   double sigma, const AirdataFdiProbeParams& p) {
  bool some_show = false, some_quiet = false, apart = std::isfinite(sigma) && sigma > 0.0;
  for (int i = 0; i < kAirdataProbeCount; ++i) {
    if (!in_use[i]) continue;
    (own_signal[i] ? some_show : some_quiet) = true;
    for (int j = 0; j < kAirdataProbeCount; ++j) {
      if (!in_use[j] || !own_signal[i] || own_signal[j]) continue;
      // NaN (a probe without a value) keeps them together.
      apart = apart && std::abs(x[i] - x[j]) > p.exclude_score * sigma;
    }
  }
  const bool two_groups = some_show && some_quiet && apart;
  std::array<bool, kAirdataProbeCount> out{};
  for (int i = 0; i < kAirdataProbeCount; ++i) out[i] = in_use[i] && (own_signal[i] || !two_groups);
  return out;
}

}  // namespace fdi
