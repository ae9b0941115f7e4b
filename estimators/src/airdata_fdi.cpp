#include "fdi/estimators/airdata_fdi.hpp"

#include <algorithm>
#include <cmath>

#include "fdi/models/atmosphere.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {
namespace {

constexpr int kAlpha = airdata_quantity_index(AirdataQuantity::alpha);
constexpr int kPs = airdata_quantity_index(AirdataQuantity::ps);
constexpr int kPt = airdata_quantity_index(AirdataQuantity::pt);
constexpr int kTt = airdata_quantity_index(AirdataQuantity::tt);

bool any_fresh(const AirdataFdiInputs& in, int q) {
  for (int i = 0; i < kAirdataProbeCount; ++i) {
    if (in.fresh[q][i]) return true;
  }
  return false;
}

bool finite(double x) { return std::isfinite(x); }

}  // namespace

AirdataFdi::AirdataFdi(const AirdataFdiParams& p)
    : params_(p),
      mach_hf_(p.high_pass_cutoff_hz, p.mach_hf.confirm_s, p.mach_hf.hold_s),
      zp_hf_(p.high_pass_cutoff_hz, p.zp_hf.confirm_s, p.zp_hf.hold_s),
      ground_speed_hp_(p.high_pass_cutoff_hz),
      b_cl_slope_(p.slope.derivative_time_constant_s),
      reconfiguration_(p.probes) {
  ps_probe_hf_.fill(zp_hf_);
  pt_probe_hf_.fill(mach_hf_);
  alpha_probe_hf_.fill(AirdataFdiHfIndicator(p.high_pass_cutoff_hz, p.alpha_hf.confirm_s, p.alpha_hf.hold_s));
  tt_difference_lag_.time_constant_s = p.tt.smoothing_time_constant_s;
  reset();
}

void AirdataFdi::restart_signal_indicators() {
  // After a reconfiguration the consolidated values change source: the high-passes start again
  // from the new source instead of reading the switch as a variation, and the memory of the
  // signature that led to the isolation has served.
  mach_hf_.reset();
  zp_hf_.reset();
  for (auto& f : ps_probe_hf_) f.reset();
  for (auto& f : pt_probe_hf_) f.reset();
  for (auto& f : alpha_probe_hf_) f.reset();
  tt_difference_median_.reset();
  ground_speed_hp_.reset();
  tt_difference_started_ = false;
  i_tt_.reset();
  residual_pt_.reset();
  residual_pl_.reset();
  residual_tl_.reset();
  raw_tt_ = false;
  raw_eps_pt_ = raw_eps_pl_ = raw_eps_tl_ = false;
}

void AirdataFdi::reset() {
  const AirdataFdiParams& p = params_;
  decision_ = AirdataFdiDecision{};
  for (auto& row : decision_.probe_threshold) row.fill(p.probes.exclude_score);
  for (auto& row : decision_.probe_score) row.fill(kNaN);
  detection_ = Debounce(p.cl.confirm_s, 0.0);
  i_tt_ = Debounce(p.tt.confirm_s, 0.0);
  residual_pt_ = residual_pl_ = residual_tl_ = Debounce(p.residuals.confirm_s, 0.0);
  restart_signal_indicators();
  b_cl_slope_.reset();
  t_fast_slope_ = kNaN;
  slow_detection_ = false;
  was_detected_ = false;
  scheme_ = AirdataFdiSchemeState{};
  reconfiguration_.reset();
  for (auto& row : usable_) row.fill(false);
  value_.fill(kNaN);
  started_ = false;
  probes_changed_ = false;
}

void AirdataFdi::update_slope_indicator(double t, const AirdataFdiInputs& in, bool b_cl_frozen) {
  AirdataFdiDecision& d = decision_;
  const double b = in.b_cl;
  if (!finite(b) || !finite(d.j_cl) || b_cl_frozen) {
    // A frozen b_CL carries no information: no detection (section 4).
    detection_.update(t, false);
    d.detected = false;
    return;
  }
  d.b_cl_slope = b_cl_slope_.update(t, b);
  if (d.b_cl_slope * (b > 0.0 ? 1.0 : -1.0) > d.j_sl) t_fast_slope_ = t;
  // Hysteresis: a detection lasts until |b_CL| falls below release_fraction J_CL.
  const double level = detection_.active() ? params_.cl.release_fraction * d.j_cl : d.j_cl;
  d.detected = detection_.update(t, std::abs(b) > level);
  if (d.detected && !was_detected_) {
    const double window = params_.slope.slow_build_up_time_constants * mach_hf_.time_constant_s();
    slow_detection_ = !(t - t_fast_slope_ <= window);  // NaN (never fast) counts as slow
    if (!finite(d.t_first_detection)) d.t_first_detection = t;
  }
  d.i_sl = d.detected && slow_detection_;
}

const AirdataFdiDecision& AirdataFdi::step(const AirdataFdiInputs& in) {
  const AirdataFdiParams& p = params_;
  AirdataFdiDecision& d = decision_;
  const double t = in.t;
  d.verdict = AirdataFdiVerdict::none;

  // Probes: usable samples, scores against the prediction, consolidated values. A quantity is
  // looked at when one of its probes delivers a new sample (held values between samples carry no
  // news), or when the probes in use changed.
  std::array<bool, kAirdataQuantityCount> fresh{};
  for (int q = 0; q < kAirdataQuantityCount; ++q) {
    fresh[q] = any_fresh(in, q) || !started_ || probes_changed_;
    if (!fresh[q]) continue;
    std::array<bool, kAirdataProbeCount> use{};
    // The filter applied the previous decision: on the engine, its prediction carries the
    // engine's error.
    const double sigma =
        d.use_engine[q] ? std::hypot(in.predicted_sigma[q], airdata_fdi_engine_error(static_cast<AirdataQuantity>(q), p.probes))
                        : in.predicted_sigma[q];
    for (int i = 0; i < kAirdataProbeCount; ++i) {
      usable_[q][i] = in.valid[q][i] && finite(in.probe[q][i]);
      d.probe_score[q][i] = airdata_fdi_probe_score(in.probe[q][i], usable_[q][i], in.predicted[q], sigma);
      use[i] = usable_[q][i] && !reconfiguration_.excluded()[q][i];
    }
    value_[q] = airdata_fdi_consolidate(in.probe[q], use);
    if (!finite(value_[q])) value_[q] = in.predicted[q];
  }
  if (!started_) t_start_ = t;
  started_ = true;
  const AirdataProbeFlags& usable = usable_;
  const std::array<double, kAirdataQuantityCount>& value = value_;

  // Static temperature of eq. (3) with the held healthy dISA (section 3.2), for eq. (9.2) and the
  // thresholds' scales.
  if (!finite(d.delta_isa_healthy_K)) d.delta_isa_healthy_K = in.delta_isa_K;
  if (!finite(d.b_cl_healthy)) d.b_cl_healthy = in.b_cl;
  const double disa = finite(d.delta_isa_healthy_K) ? d.delta_isa_healthy_K : 0.0;
  const double T_s = finite(in.z_g_m) ? isa_temperature(in.z_g_m) + disa : kNaN;
  const double a = finite(T_s) && T_s > 0.0 ? speed_of_sound(T_s) : kNaN;
  const double tau = mach_hf_.time_constant_s();
  const double mach_ref = finite(in.mach) ? in.mach : d.mach_p;

  // While the FDI is suspended the consolidated values are the reconverging estimate's (or a
  // newly re-admitted probe's): the signal indicators start again only once it has converged.
  const bool starting = t - t_start_ < p.start_suspension_s;
  const bool suspended = starting || reconfiguration_.suspended(t);
  if (suspended) {
    restart_signal_indicators();
    d.mach_hf = d.mach_hf_threshold = d.zp_minus_zg_hf_m = d.zp_minus_zg_hf_threshold_m = kNaN;
    d.tt_minus_engine_K = d.eps_pt = d.eps_pl = d.eps_tl = kNaN;
  }

  // I_PT: the high-passed Mach of eq. (9.1), threshold in (dV_g, V_gz) (section 3.3, Fig. 4).
  const bool pressures_fresh = !suspended && (any_fresh(in, kPt) || any_fresh(in, kPs));
  if (pressures_fresh && finite(value[kPt]) && finite(value[kPs]) && value[kPs] > 0.0) {
    const double m2 = airdata_fdi_mach_squared_from_pressures(value[kPt], value[kPs]);
    d.mach_p = std::sqrt(std::max(m2, 0.0));
    const double dvg = finite(in.ground_speed_mps) ? ground_speed_hp_.update(t, in.ground_speed_mps) : 0.0;
    d.mach_hf_threshold =
        airdata_fdi_mach_hf_threshold(dvg, in.vgz_mps, finite(mach_ref) ? mach_ref : d.mach_p, a, T_s, tau, p.mach_hf);
    d.mach_hf = mach_hf_.sample(t, d.mach_p, d.mach_hf_threshold);
    // The same signal from each Pt probe with the consolidated Ps: which Pt probes moved.
    for (int i = 0; i < kAirdataProbeCount; ++i) {
      if (!usable[kPt][i]) {
        pt_probe_hf_[i].reset();  // starts again on the probe's next usable sample
        continue;
      }
      const double m2_i = airdata_fdi_mach_squared_from_pressures(in.probe[kPt][i], value[kPs]);
      pt_probe_hf_[i].sample(t, std::sqrt(std::max(m2_i, 0.0)), d.mach_hf_threshold);
    }
  }
  d.i_pt = mach_hf_.update(t);
  for (int i = 0; i < kAirdataProbeCount; ++i) d.probe_signal[kPt][i] = pt_probe_hf_[i].update(t);

  // I_PS: the high-passed z_P - z_G, threshold in V_gz (section 3.3, Fig. 5).
  if (!suspended && any_fresh(in, kPs) && finite(value[kPs]) && value[kPs] > 0.0 && finite(in.z_g_m)) {
    const double zp = isa_pressure_altitude(value[kPs]);  // eq. (3) inverted: the standard z_P
    d.zp_minus_zg_hf_threshold_m = airdata_fdi_pressure_altitude_hf_threshold(in.vgz_mps, in.z_g_m, disa, value[kPs],
                                                                              T_s, tau, p.zp_hf);
    d.zp_minus_zg_hf_m = zp_hf_.sample(t, zp - in.z_g_m, d.zp_minus_zg_hf_threshold_m);
    // The same signal from each Ps probe alone: which Ps probes moved against the GPS altitude.
    for (int i = 0; i < kAirdataProbeCount; ++i) {
      if (!usable[kPs][i] || !(in.probe[kPs][i] > 0.0)) {
        ps_probe_hf_[i].reset();
        continue;
      }
      if (!in.fresh[kPs][i]) continue;
      ps_probe_hf_[i].sample(t, isa_pressure_altitude(in.probe[kPs][i]) - in.z_g_m, d.zp_minus_zg_hf_threshold_m);
    }
  }
  d.i_ps = zp_hf_.update(t);
  for (int i = 0; i < kAirdataProbeCount; ++i) d.probe_signal[kPs][i] = ps_probe_hf_[i].update(t);

  // Each vane's own high-passed alpha: which vanes moved. Not against the filter's predicted
  // alpha: the vanes are its only fast alpha information, and the prediction follows the vanes in
  // use within a second (two faulty vanes pull it 2/3 of their bias towards them, so the healthy
  // vane would show the larger step). The aircraft's own alpha changes move every vane alike;
  // like the other per-probe signals it decides nothing alone.
  if (!suspended && any_fresh(in, kAlpha)) {
    const double tas = finite(mach_ref) && finite(a) ? mach_ref * a : in.ground_speed_mps;
    const double j = airdata_fdi_alpha_hf_threshold(in.predicted_sigma[kAlpha], tas, p.alpha_hf);
    for (int i = 0; i < kAirdataProbeCount; ++i) {
      if (!usable[kAlpha][i]) {
        alpha_probe_hf_[i].reset();
        continue;
      }
      if (in.fresh[kAlpha][i]) alpha_probe_hf_[i].sample(t, in.probe[kAlpha][i], j);
    }
  }
  for (int i = 0; i < kAirdataProbeCount; ++i) d.probe_signal[kAlpha][i] = alpha_probe_hf_[i].update(t);

  // Tt against the engine's Tt (section 3.3), at the TAT probes' own rate: at the engine's
  // (faster) ticks a held Tt sample would fill the median and let its spike through.
  if (!suspended && any_fresh(in, kTt) && finite(value[kTt]) && finite(in.eng_tt_K)) {
    const double diff = tt_difference_median_.update(value[kTt] - in.eng_tt_K);
    if (!tt_difference_started_) {
      tt_difference_lag_.start(diff);
      tt_difference_started_ = true;
    } else {
      tt_difference_lag_.step(diff, t - tt_difference_t_);
    }
    tt_difference_t_ = t;
    d.tt_minus_engine_K = tt_difference_lag_.y;
    d.tt_threshold_K = airdata_fdi_tt_threshold(in.vgz_mps, p.tt);
    raw_tt_ = std::abs(d.tt_minus_engine_K) > d.tt_threshold_K;
  }
  d.i_tt = i_tt_.update(t, raw_tt_);

  // Eqs. (9)-(10) and Table 1 (section 3.2).
  const bool residual_inputs_fresh =
      !suspended && (pressures_fresh || any_fresh(in, kTt) || any_fresh(in, kAlpha));
  if (residual_inputs_fresh && finite(value[kPt]) && finite(value[kPs]) && finite(value[kTt]) &&
      finite(value[kAlpha]) && finite(T_s) && finite(in.nz) && finite(in.nx) && finite(in.lift_scale_Pa) &&
      finite(in.cl_at_measured_alpha) && finite(mach_ref)) {
    const double cl = in.cl_at_measured_alpha +
                      (p.residuals.lift_uses_b_cl && finite(d.b_cl_healthy) ? d.b_cl_healthy : 0.0);
    AirdataMachSquared m2;
    m2.p = airdata_fdi_mach_squared_from_pressures(value[kPt], value[kPs]);
    m2.t = airdata_fdi_mach_squared_from_temperature(value[kTt], T_s);
    m2.l = airdata_fdi_mach_squared_from_lift(in.lift_scale_Pa, value[kAlpha], in.nz, in.nx, value[kPs], cl);
    const AirdataMachResiduals eps = airdata_fdi_residuals(m2);
    const double nz_eff = in.nz - in.nx * std::tan(value[kAlpha]);
    const AirdataMachResiduals j = airdata_fdi_residual_thresholds(value[kPt], value[kPs], value[kTt], T_s,
                                                                   mach_ref * mach_ref, nz_eff, p.residuals);
    d.eps_pt = eps.pt;
    d.eps_pl = eps.pl;
    d.eps_tl = eps.tl;
    d.j_pt = j.pt;
    d.j_pl = j.pl;
    d.j_tl = j.tl;
    raw_eps_pt_ = std::abs(eps.pt) > j.pt;
    raw_eps_pl_ = std::abs(eps.pl) > j.pl;
    raw_eps_tl_ = std::abs(eps.tl) > j.tl;
  }
  const bool eps_pt = residual_pt_.update(t, raw_eps_pt_);
  const bool eps_pl = residual_pl_.update(t, raw_eps_pl_);
  const bool eps_tl = residual_tl_.update(t, raw_eps_tl_);
  d.table1 = airdata_fdi_table1(eps_pt, eps_pl, eps_tl);

  // EKF-based detection: J_CL on b_CL, I_SL from its pseudo-derivative (section 3.1).
  d.j_cl = airdata_fdi_cl_threshold(in.mach, in.configuration, in.b_cl_sigma, p.cl);
  d.j_sl = airdata_fdi_slope_threshold(d.j_cl, tau, p.slope);
  update_slope_indicator(t, in, reconfiguration_.all_lost(AirdataQuantity::pt, usable));

  // The decision scheme (Fig. 3), then the reconfiguration it orders.
  AirdataFdiIndicators ind;
  ind.detected = d.detected;
  ind.i_sl = d.i_sl;
  ind.i_pt = d.i_pt;
  ind.i_ps = d.i_ps;
  ind.i_tt = d.i_tt;
  ind.table1_alpha = eps_pl && !eps_pt;
  ind.suspended = suspended;
  const AirdataFdiSchemeResult r = airdata_fdi_decide(t, ind, scheme_, p.scheme);
  scheme_ = r.next;
  d.verdict = r.verdict;
  d.unidentified_fault = scheme_.unidentified;

  bool changed = false;
  if (p.enabled) {
    auto isolate = [&](int q) {
      // Alpha, Ps and Pt: the probes whose own signal shows the fault, when the signals tell them
      // apart (Tt has no per-probe signal).
      std::array<bool, kAirdataProbeCount> which{true, true, true};
      if (p.probes.isolate_by_own_signal && q != kTt) {
        std::array<bool, kAirdataProbeCount> in_use{};
        for (int i = 0; i < kAirdataProbeCount; ++i) in_use[i] = usable[q][i] && !reconfiguration_.excluded()[q][i];
        which = airdata_fdi_probes_to_isolate(d.probe_signal[q], in_use, in.probe[q], in.predicted_sigma[q], p.probes);
      }
      if (reconfiguration_.isolate(static_cast<AirdataQuantity>(q), t, which)) {
        d.t_isolated[q] = t;
        changed = true;
      }
    };
    switch (r.verdict) {
      case AirdataFdiVerdict::alpha: isolate(kAlpha); break;
      case AirdataFdiVerdict::ps: isolate(kPs); break;
      case AirdataFdiVerdict::pt: isolate(kPt); break;
      default: break;
    }
    if (r.isolate_tt) isolate(kTt);
    changed = reconfiguration_.update(t, d.probe_score, usable, !starting && !reconfiguration_.suspended(t), fresh) ||
              changed;
  }
  if (changed) restart_signal_indicators();
  probes_changed_ = changed;

  d.excluded = reconfiguration_.excluded();
  for (int q = 0; q < kAirdataQuantityCount; ++q) {
    // The AoA has no engine pseudo-measurement: with every vane lost the filter runs on its model.
    d.use_engine[q] = q != kAlpha && reconfiguration_.all_lost(static_cast<AirdataQuantity>(q), usable);
  }
  d.freeze_b_cl = reconfiguration_.all_lost(AirdataQuantity::pt, usable);
  d.suspended = starting || reconfiguration_.suspended(t);

  // What section 3.2 calls "previous estimated values provided by the EKF in healthy conditions"
  // (while the filter converges after its start, its latest estimate is the best there is).
  if (starting || (!d.detected && !d.suspended && std::isnan(scheme_.pending_since) && !scheme_.unidentified)) {
    if (finite(in.delta_isa_K)) d.delta_isa_healthy_K = in.delta_isa_K;
    if (finite(in.b_cl) && !d.freeze_b_cl) d.b_cl_healthy = in.b_cl;
  }
  was_detected_ = d.detected;
  return d;
}

}  // namespace fdi
