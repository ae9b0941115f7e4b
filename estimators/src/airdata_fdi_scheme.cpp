#include "fdi/estimators/airdata_fdi_scheme.hpp"

#include <cmath>

#include "airdata_fdi_param_checks.hpp"

namespace fdi {

const char* airdata_fdi_verdict_name(AirdataFdiVerdict v) {
  switch (v) {
    case AirdataFdiVerdict::none: return "none";
    case AirdataFdiVerdict::alpha: return "alpha";
    case AirdataFdiVerdict::ps: return "ps";
    case AirdataFdiVerdict::pt: return "pt";
    case AirdataFdiVerdict::unidentified: return "unidentified";
  }
  return "?";
}

bool AirdataFdiSchemeParams::is_valid(std::string* why) const {
  return airdata_fdi_checks::non_negative(why, "scheme.identify_timeout_s", identify_timeout_s);
}

AirdataFdiSchemeResult airdata_fdi_decide(double t, const AirdataFdiIndicators& in, const AirdataFdiSchemeState& s,
                                          const AirdataFdiSchemeParams& p) {
  AirdataFdiSchemeResult r;
  r.next = s;
  if (in.suspended) {
    // A detection that is there while the filter reconverges belongs to the reconvergence: it
    // must end before one may lead to a verdict.
    if (in.detected) r.next.armed = false;
    return r;
  }
  r.isolate_tt = in.i_tt;
  if (!in.detected) {
    r.next = AirdataFdiSchemeState{};
    return r;
  }
  if (!s.armed) return r;
  if (std::isnan(s.detected_since)) r.next.detected_since = t;
  // Frame times are sums of a rounded dt (see debounce.cpp).
  const bool may_identify = t - r.next.detected_since <= p.identify_timeout_s + 1e-9;
  auto isolated = [&](AirdataFdiVerdict v) {
    r.verdict = v;
    r.next.armed = false;
    r.next.unidentified = false;
    r.next.pending_since = std::numeric_limits<double>::quiet_NaN();
    return r;
  };
  if (in.i_ps && may_identify) return isolated(AirdataFdiVerdict::ps);
  if (in.i_pt && may_identify) return isolated(AirdataFdiVerdict::pt);
  if (s.unidentified) return r;  // open to I_PS / I_PT within the window, never to elimination
  if (in.i_sl) {
    r.verdict = AirdataFdiVerdict::unidentified;
    r.next.unidentified = true;
    return r;
  }
  if (p.table1_confirms_alpha && in.table1_alpha) return isolated(AirdataFdiVerdict::alpha);
  if (std::isnan(s.pending_since)) r.next.pending_since = t;
  if (t - r.next.pending_since >= p.identify_timeout_s) {
    if (!p.table1_confirms_alpha) return isolated(AirdataFdiVerdict::alpha);
    r.verdict = AirdataFdiVerdict::unidentified;
    r.next.unidentified = true;
    r.next.pending_since = std::numeric_limits<double>::quiet_NaN();
  }
  return r;
}

}  // namespace fdi
