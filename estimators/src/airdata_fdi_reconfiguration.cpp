#include "fdi/estimators/airdata_fdi_reconfiguration.hpp"

#include <cmath>
#include <limits>

namespace fdi {
namespace {
constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
// Frame times are sums of a rounded dt (see debounce.cpp).
constexpr double kSlack_s = 1e-9;
}  // namespace

AirdataFdiReconfiguration::AirdataFdiReconfiguration(const AirdataFdiProbeParams& p) : p_(p) { reset(); }

void AirdataFdiReconfiguration::reset() {
  for (int q = 0; q < kAirdataQuantityCount; ++q) {
    for (int i = 0; i < kAirdataProbeCount; ++i) {
      excluded_[q][i] = false;
      settle_until_[q][i] = 0.0;
      clean_since_[q][i] = kNone;
      minority_[q][i] = Debounce(p_.minority_confirm_s, 0.0);
    }
  }
  suspended_until_ = 0.0;
  ever_reconfigured_ = false;
}

void AirdataFdiReconfiguration::reconfigured(double t) {
  suspended_until_ = t + p_.reconvergence_s;
  ever_reconfigured_ = true;
}

void AirdataFdiReconfiguration::exclude(int q, int i, double t) {
  excluded_[q][i] = true;
  settle_until_[q][i] = t + p_.reconvergence_s;
  clean_since_[q][i] = kNone;
  minority_[q][i].reset();
}

bool AirdataFdiReconfiguration::isolate(AirdataQuantity quantity, double t,
                                        const std::array<bool, kAirdataProbeCount>& which) {
  const int q = airdata_quantity_index(quantity);
  bool changed = false;
  for (int i = 0; i < kAirdataProbeCount; ++i) {
    if (!which[i] || excluded_[q][i]) continue;  // an excluded probe keeps its re-admission clock
    exclude(q, i, t);
    changed = true;
  }
  if (changed) reconfigured(t);
  return changed;
}

bool AirdataFdiReconfiguration::update(double t, const AirdataProbeValues& score, const AirdataProbeFlags& usable,
                                       bool may_exclude, const std::array<bool, kAirdataQuantityCount>& process) {
  bool changed = false;
  for (int q = 0; q < kAirdataQuantityCount; ++q) {
    if (!process[q]) continue;
    // The probes in use, as they are at the start of the step (one exclusion does not make the
    // next probe of the same quantity a minority within the same step).
    std::array<bool, kAirdataProbeCount> in_use{};
    for (int i = 0; i < kAirdataProbeCount; ++i) in_use[i] = !excluded_[q][i] && usable[q][i];
    for (int i = 0; i < kAirdataProbeCount; ++i) {
      if (excluded_[q][i]) {
        const bool clean = usable[q][i] && score[q][i] < p_.readmit_score;
        if (!clean || t < settle_until_[q][i]) {
          clean_since_[q][i] = kNone;
        } else if (std::isnan(clean_since_[q][i])) {
          clean_since_[q][i] = t;
        }
        if (!std::isnan(clean_since_[q][i]) && t - clean_since_[q][i] >= p_.readmit_hold_s - kSlack_s) {
          excluded_[q][i] = false;
          clean_since_[q][i] = kNone;
          changed = true;
        }
        continue;
      }
      const bool raw = p_.exclude_minority && may_exclude && airdata_fdi_minority_disagrees(score[q], in_use, i, p_);
      if (minority_[q][i].update(t, raw)) {
        exclude(q, i, t);
        changed = true;
      }
    }
  }
  if (changed) reconfigured(t);
  return changed;
}

bool AirdataFdiReconfiguration::all_lost(AirdataQuantity quantity, const AirdataProbeFlags& usable) const {
  const int q = airdata_quantity_index(quantity);
  for (int i = 0; i < kAirdataProbeCount; ++i) {
    if (!excluded_[q][i] && usable[q][i]) return false;
  }
  return true;
}

bool AirdataFdiReconfiguration::suspended(double t) const { return ever_reconfigured_ && t < suspended_until_; }

}  // namespace fdi
