#include "fdi/estimators/airdata_aekf.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fdi/estimators/frame_values.hpp"
#include "fdi/estimators/measurement_noise.hpp"
#include "fdi/models/air_data.hpp"
#include "fdi/models/atmosphere.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {
namespace {

using namespace airdata;

constexpr double kGbar = (kGammaAir - 1.0) / 2.0;
constexpr int kAlphaQ = static_cast<int>(AirdataQuantity::alpha);
constexpr int kPsQ = static_cast<int>(AirdataQuantity::ps);
constexpr int kPtQ = static_cast<int>(AirdataQuantity::pt);
constexpr int kTtQ = static_cast<int>(AirdataQuantity::tt);

// Estimates, in this order.
constexpr std::array<Channel, 7> kEstimateChannels = {Channel::alpha, Channel::cas, Channel::mach, Channel::vtas,
                                                      Channel::ps,    Channel::pt,  Channel::tt};

// Fallback prior when the first frame has no usable value for a state: wide enough for any flight.
constexpr double kFallbackSigmaWind = 20.0, kFallbackSigmaDisa = 30.0, kFallbackSigmaZc = 1000.0;

const AirdataAekfParams& checked(const AirdataAekfParams& p) {
  std::string why;
  if (!p.is_valid(&why)) throw std::invalid_argument("airdata_aekf: " + why);
  return p;
}

}  // namespace

AirdataAekf::AirdataAekf(const AirdataAekfParams& params, const SensorErrorBudget& budget,
                         const AircraftParams& aircraft)
    : params_(checked(params)),
      budget_(budget),
      lift_(aircraft),
      inputs_(budget, params),
      noise_(params, budget),
      fdi_(params.fdi) {
  for (int i = 0; i < kAdiruCount; ++i) {
    aoa_arms_[i] = params.vane_rate_correction ? budget.aoa_vane_arms_body_m[i] : Vec3::Zero();
    beta_arms_[i] = params.vane_rate_correction ? budget.sideslip_vane_arms_body_m[i] : Vec3::Zero();
  }
  aoa_mean_arm_ = params.vane_rate_correction ? budget.aoa_vane_arm_body_m : Vec3::Zero();
  reinflation_ << params.initial_sigma_wind_mps, params.initial_sigma_wind_mps, params.initial_sigma_wind_mps,
      params.b_cl_sigma, params.initial_sigma_delta_isa_K, params.initial_sigma_z_c_m;
  reinflation_ = reinflation_.cwiseProduct(reinflation_);
  // R must not vanish: a probe without noise would be trusted absolutely.
  const bool ok = measurement_variance(budget[Channel::alpha], 0.0) > 0.0 &&
                  measurement_variance(budget[Channel::ps], 0.0) > 0.0 &&
                  measurement_variance(budget[Channel::pt], 0.0) > 0.0 &&
                  measurement_variance(budget[Channel::tt], 0.0) > 0.0 &&
                  noise_.load_factor_variance(Vec3(0.0, 0.0, -9.8)) > 0.0;
  if (!ok) throw std::invalid_argument("airdata_aekf: the budget gives no noise for alpha, ps, pt, tt or the accelerometers");
  if (params.use_beta && !(measurement_variance(budget[Channel::beta], 0.0) > 0.0))
    throw std::invalid_argument("airdata_aekf: the budget gives no noise for beta (or set use_beta: false)");

  out_.sensor_count = kAirdataProbeSlots;
  for (int q = 0; q < kAirdataQuantityCount; ++q)
    for (int i = 0; i < kAirdataProbeCount; ++i)
      out_.sensors[q * kAirdataProbeCount + i].signal = signal_index(airdata_channel(static_cast<AirdataQuantity>(q)), i);
  out_.estimate_count = static_cast<int>(kEstimateChannels.size());
  for (size_t k = 0; k < kEstimateChannels.size(); ++k) out_.estimates[k].channel = kEstimateChannels[k];
}

double AirdataAekf::sigma(int state) const { return std::sqrt(kalman_.P()(state, state)); }

double AirdataAekf::probe_variance(AirdataQuantity q, double value) const {
  return measurement_variance(budget_[airdata_channel(q)], value);
}

void AirdataAekf::reset(const MeasurementFrame& first) {
  inputs_.reset(first);
  t_ = first.t;
  skipped_ = 0;
  turbulence_height_m_ = kNaN;
  fdi_.reset();
  decision_ = AirdataFdiDecision{};
  for (auto& q : excluded_before_) q.fill(false);
  engine_.fill(false);
  for (int q = 0; q < kAirdataQuantityCount; ++q)
    for (int i = 0; i < kAirdataProbeCount; ++i)
      last_valid_[q][i] = usable(first, signal_index(airdata_channel(static_cast<AirdataQuantity>(q)), i));

  // The state that explains the first frame's medians: Mach from Pt/Ps (eq. 9.1), Ts from Tt
  // (eq. 5), dISA from eq. (3), z_C from eqs. (3)-(4), the wind from eq. (6) with V = M a(Ts).
  const AirdataTrustedInputs& z = inputs_.z();
  const double alpha = channel_median(first, Channel::alpha), beta = channel_median(first, Channel::beta);
  const double ps = channel_median(first, Channel::ps), pt = channel_median(first, Channel::pt),
               tt = channel_median(first, Channel::tt);
  AirdataState x0 = AirdataState::Zero();
  AirdataState sigma0;
  sigma0 << kFallbackSigmaWind, kFallbackSigmaWind, kFallbackSigmaWind, params_.b_cl_sigma, kFallbackSigmaDisa,
      kFallbackSigmaZc;
  const bool pressures = ps > 0.0 && pt > ps;
  const double mach = pressures ? mach_from_pressures(pt, ps) : kNaN;
  if (std::isfinite(tt) && tt > 0.0 && std::isfinite(mach)) {
    const double ts = tt / (1.0 + budget_.tat_recovery_factor * kGbar * mach * mach);
    x0[kDeltaIsa] = ts - isa_temperature(z.z_g_m);
    sigma0[kDeltaIsa] = params_.initial_sigma_delta_isa_K;
    if (std::isfinite(alpha)) {
      const double b = std::isfinite(beta) ? beta : 0.0;
      const Vec3 v_air = tas_from_mach(mach, ts) *
                         Vec3(std::cos(alpha) * std::cos(b), std::sin(b), std::sin(alpha) * std::cos(b));
      x0.head<3>() = z.v_ground_ned - z.c_bn.transpose() * v_air;
      sigma0.head<3>().setConstant(params_.initial_sigma_wind_mps);
    }
  }
  if (pressures) {
    x0[kZc] = airdata_pressure_altitude(z.z_g_m, x0[kDeltaIsa], 0.0).zp_m - isa_pressure_altitude(ps);
    sigma0[kZc] = params_.initial_sigma_z_c_m;
  }
  kalman_.reset(x0, sigma0.cwiseProduct(sigma0).asDiagonal());
  x_prior_ = x0;

  for (SensorStatus& st : out_.sensors) {
    st.innovation = st.innovation_variance = st.score = st.threshold = st.t_first_fault = kNaN;
    st.fault = st.used = false;
  }
  out_.t = first.t;
  point_ = airdata_point(x0, z);
  write_outputs();
}

void AirdataAekf::read_probes(const MeasurementFrame& frame) {
  for (int q = 0; q < kAirdataQuantityCount; ++q) {
    const Channel c = airdata_channel(static_cast<AirdataQuantity>(q));
    for (int i = 0; i < kAirdataProbeCount; ++i) {
      Sample& s = sample_[q][i];
      s = Sample{};
      const int signal = signal_index(c, i);
      if (!(frame.flags[signal] & kFresh)) continue;  // held: processed when it arrived
      last_valid_[q][i] = usable(frame, signal);
      if (!last_valid_[q][i]) {
        ++skipped_;
        continue;
      }
      s.present = true;
      s.z = frame.value[signal];
    }
  }
}

void AirdataAekf::predict_observations() {
  const AirdataTrustedInputs& z = inputs_.z();
  point_ = airdata_point(x_prior_, z);
  for (int i = 0; i < kAdiruCount; ++i) h_alpha_[i] = alpha_vane_observation(point_, z.omega_body, aoa_arms_[i]);
  h_alpha_mean_ = alpha_vane_observation(point_, z.omega_body, aoa_mean_arm_);
  h_ps_ = static_pressure_observation(point_);
  h_pt_ = total_pressure_observation(point_);
  h_mach_ = mach_observation(point_);
  h_tt_ = total_temperature_observation(point_, budget_.tat_recovery_factor);
  // The engine's total temperature sensor reads Tt itself (recovery 1, sensor_suite).
  h_tt_engine_ = total_temperature_observation(point_, 1.0);
  h_nz_ = load_factor_observation(point_, x_prior_, z, lift_, params_.gravity_mps2);
}

void AirdataAekf::fill_fdi_inputs(const MeasurementFrame& frame) {
  AirdataFdiInputs& in = fdi_in_;
  in.t = frame.t;
  for (int q = 0; q < kAirdataQuantityCount; ++q) {
    const Channel c = airdata_channel(static_cast<AirdataQuantity>(q));
    for (int i = 0; i < kAirdataProbeCount; ++i) {
      const int s = signal_index(c, i);
      in.probe[q][i] = frame.value[s];
      in.fresh[q][i] = frame.flags[s] & kFresh;
      in.valid[q][i] = frame.flags[s] & kValid;
    }
  }
  const AirdataObservation* h[kAirdataQuantityCount] = {&h_alpha_mean_, &h_ps_, &h_pt_, &h_tt_};
  for (int q = 0; q < kAirdataQuantityCount; ++q) {
    in.predicted[q] = h[q]->value;
    in.predicted_sigma[q] =
        std::sqrt(kalman_.variance(h[q]->H) + probe_variance(static_cast<AirdataQuantity>(q), h[q]->value));
  }
  auto value_or_nan = [&](Channel c) { return usable(frame, c) ? frame(c) : kNaN; };
  in.eng_ps_Pa = value_or_nan(Channel::eng_ps);
  in.eng_mach = value_or_nan(Channel::eng_mach);
  in.eng_tt_K = value_or_nan(Channel::eng_tt);
  in.eng_fresh = frame.fresh(Channel::eng_ps) || frame.fresh(Channel::eng_mach) || frame.fresh(Channel::eng_tt);

  const AirdataTrustedInputs& z = inputs_.z();
  in.nz = inputs_.n_z();
  in.nx = z.n_x;
  in.ground_speed_mps = z.v_ground_ned.norm();
  in.vgz_mps = -z.v_ground_ned.z();
  in.z_g_m = z.z_g_m;
  in.lift_scale_Pa = 2.0 * lift_.mass_kg() * params_.gravity_mps2 / (kGammaAir * lift_.wing_area_m2());
  // The consolidated measured alpha (median of the vanes in use), taken to the CG with the
  // filter's own local-flow offset, in the filter's C_L at its Mach (eq. 9.3).
  double v[kAdiruCount];
  int n = 0;
  for (int i = 0; i < kAdiruCount; ++i) {
    const int s = signal_index(Channel::alpha, i);
    if (usable(frame, s) && !decision_.excluded[kAlphaQ][i]) v[n++] = frame.value[s];
  }
  if (n > 0) {
    const double alpha_cg = median_of_three(v, n) - (h_alpha_mean_.value - point_.alpha);
    const double q_hat = z.omega_body.y() * lift_.chord_m() / (2.0 * point_.tas_mps);
    in.cl_at_measured_alpha = lift_.lift(alpha_cg, point_.mach, q_hat, z.configuration).cl;
  } else {
    in.cl_at_measured_alpha = kNaN;
  }
  in.b_cl = x_prior_[kBcl];
  in.b_cl_sigma = std::sqrt(kalman_.P()(kBcl, kBcl));
  in.delta_isa_K = x_prior_[kDeltaIsa];
  in.z_c_m = x_prior_[kZc];
  in.mach = point_.mach;
  in.configuration = lift_.high_lift_class(z.configuration);  // from the flaps' lift curve
}

bool AirdataAekf::update(const AirdataObservation& h, double z, double r) {
  // Every observation is linearised at the prior: nu - H (x - x_prior) makes the sequence of scalar
  // updates equal to the batch update.
  const double nu = z - h.value - h.H.dot(kalman_.x() - x_prior_);
  return kalman_.update(h.H, nu, r, gain_mask_);
}

void AirdataAekf::update_probes() {
  const AirdataObservation* shared[kAirdataQuantityCount] = {nullptr, &h_ps_, &h_pt_, &h_tt_};
  // The status records against the prior, before any update changes P.
  // Without the FDI logic's scores (a decision set from outside), the filter's own normalised
  // innovation |nu| / sqrt(H P H^T + R) is the probe's score.
  const bool own_scores = override_.has_value();
  for (int q = 0; q < kAirdataQuantityCount; ++q) {
    bool all_out = true;
    for (int i = 0; i < kAirdataProbeCount; ++i) {
      SensorStatus& st = out_.sensors[q * kAirdataProbeCount + i];
      const AirdataObservation& h = q == kAlphaQ ? h_alpha_[i] : *shared[q];
      const Sample& s = sample_[q][i];
      st.fault = decision_.excluded[q][i];
      if (st.fault && std::isnan(st.t_first_fault)) st.t_first_fault = out_.t;
      all_out = all_out && (st.fault || !last_valid_[q][i]);
      st.used = false;
      st.innovation = st.innovation_variance = kNaN;
      st.score = kNaN;
      st.threshold = own_scores ? kNaN : decision_.probe_threshold[q][i];
      if (!s.present) continue;  // a score only for a new sample (held values were judged on arrival)
      st.innovation = s.z - h.value;
      st.innovation_variance = kalman_.variance(h.H) + probe_variance(static_cast<AirdataQuantity>(q), h.value);
      st.score = own_scores ? std::abs(st.innovation) / std::sqrt(st.innovation_variance) : decision_.probe_score[q][i];
    }
    engine_[q] = q != kAlphaQ && (decision_.use_engine[q] || all_out);
  }
  if (!inputs_.ready()) return;
  for (int q = 0; q < kAirdataQuantityCount; ++q) {
    if (q == kAlphaQ && !airborne_) continue;  // vanes mean nothing on the ground
    for (int i = 0; i < kAirdataProbeCount; ++i) {
      const Sample& s = sample_[q][i];
      if (!s.present || decision_.excluded[q][i]) continue;  // a probe judged faulty is skipped
      const AirdataObservation& h = q == kAlphaQ ? h_alpha_[i] : *shared[q];
      out_.sensors[q * kAirdataProbeCount + i].used =
          update(h, s.z, probe_variance(static_cast<AirdataQuantity>(q), h.value));
    }
  }
}

void AirdataAekf::update_beta(const MeasurementFrame& frame) {
  if (!params_.use_beta || !airborne_) return;
  double v[kAdiruCount];
  int idx[kAdiruCount];
  int n = 0;
  for (int i = 0; i < kAdiruCount; ++i) {
    const int s = signal_index(Channel::beta, i);
    if (!(frame.flags[s] & kFresh)) continue;
    if (!usable(frame, s)) {
      ++skipped_;
      continue;
    }
    idx[n] = i;
    v[n++] = frame.value[s];
  }
  if (n == 0) return;
  // The median vane's own local flow (the mean of the arms for two).
  Vec3 arm = beta_arms_[idx[0]];
  if (n == 2) arm = 0.5 * (beta_arms_[idx[0]] + beta_arms_[idx[1]]);
  if (n == 3) {
    const double m = median_of_three(v, 3);
    for (int k = 0; k < 3; ++k)
      if (v[k] == m) arm = beta_arms_[idx[k]];
  }
  const AirdataObservation h = beta_vane_observation(point_, inputs_.z().omega_body, arm);
  update(h, median_of_three(v, n), measurement_variance(budget_[Channel::beta], h.value));
}

void AirdataAekf::update_engine(const MeasurementFrame& frame) {
  if (!inputs_.ready()) return;
  if (engine_[kPsQ] && frame.fresh(Channel::eng_ps) && usable(frame, Channel::eng_ps))
    update(h_ps_, frame(Channel::eng_ps), measurement_variance(budget_[Channel::eng_ps], h_ps_.value));
  if (engine_[kPtQ] && frame.fresh(Channel::eng_mach) && usable(frame, Channel::eng_mach)) {
    // P_t^eng = G(P_s, M^eng) (Alcalay et al. section 2) with the filter's own Ps, i.e. the Mach
    // observation M(X) = M^eng of eq. (7). G(P_s^eng, M^eng) would add the nacelle's static-pressure
    // error (its bias alone is 100 Pa: ~110 Pa of Pt, 2-3 m/s of CAS near M 0.4) to the ADIRUs'
    // good Ps; when the Ps probes are out too, the filter's Ps is the engine's anyway.
    update(h_mach_, frame(Channel::eng_mach), measurement_variance(budget_[Channel::eng_mach], h_mach_.value));
  }
  if (engine_[kTtQ] && frame.fresh(Channel::eng_tt) && usable(frame, Channel::eng_tt))
    update(h_tt_engine_, frame(Channel::eng_tt), measurement_variance(budget_[Channel::eng_tt], h_tt_engine_.value));
}

const EstimatorOutput& AirdataAekf::step(const MeasurementFrame& frame) {
  skipped_ += inputs_.update(frame);
  const AirdataTrustedInputs& z = inputs_.z();
  const double dt = frame.t - t_;
  if (std::isfinite(dt) && dt > 0.0) {
    // The turbulence scales change with height only: re-evaluated every 10 m.
    if (!(std::abs(z.z_g_m - turbulence_height_m_) < 10.0)) {
      turbulence_height_m_ = z.z_g_m;
      turbulence_ = noise_.turbulence_scales(z.z_g_m);
    }
    const AirdataState psd = noise_.random_walk_psd(turbulence_, point_.tas_mps, z.v_ground_ned);
    kalman_.predict(noise_.step(dt, psd, decision_.freeze_b_cl));
    t_ = frame.t;
  }
  out_.t = frame.t;
  x_prior_ = kalman_.x();
  predict_observations();
  read_probes(frame);
  airborne_ = inputs_.ready() && point_.tas_mps >= params_.min_airspeed_mps;

  fill_fdi_inputs(frame);
  decision_ = override_ ? *override_ : fdi_.step(fdi_in_);
  bool newly_excluded = false;
  for (int q = 0; q < kAirdataQuantityCount; ++q)
    for (int i = 0; i < kAirdataProbeCount; ++i) {
      newly_excluded = newly_excluded || (decision_.excluded[q][i] && !excluded_before_[q][i]);
      excluded_before_[q][i] = decision_.excluded[q][i];
    }
  if (newly_excluded && params_.reinflate_on_exclusion) kalman_.inflate(reinflation_);
  gain_mask_.setOnes();
  if (decision_.freeze_b_cl) {
    // b_CL is not estimated (Alcalay et al. section 4): a consider state, held at its last healthy value
    // (the estimate at the isolation has been pulled by the fault); n_z still informs the others.
    gain_mask_[kBcl] = 0.0;
    if (std::isfinite(decision_.b_cl_healthy)) kalman_.set_state(kBcl, decision_.b_cl_healthy);
  }

  update_probes();
  update_beta(frame);
  if (airborne_ && inputs_.force_fresh())
    update(h_nz_, inputs_.n_z(), noise_.load_factor_variance(inputs_.f_iru_body()));
  update_engine(frame);

  point_ = airdata_point(kalman_.x(), z);
  write_outputs();
  return out_;
}

void AirdataAekf::write_outputs() {
  const AirdataPoint& p = point_;
  const bool alpha_out = [&] {
    for (int i = 0; i < kAirdataProbeCount; ++i)
      if (!decision_.excluded[kAlphaQ][i] && last_valid_[kAlphaQ][i]) return false;
    return true;
  }();
  const bool ps_v = engine_[kPsQ], pt_v = engine_[kPtQ], tt_v = engine_[kTtQ];
  const AirdataObservation obs[7] = {alpha_observation(p),
                                     cas_observation(p),
                                     mach_observation(p),
                                     tas_observation(p),
                                     static_pressure_observation(p),
                                     total_pressure_observation(p),
                                     total_temperature_observation(p, budget_.tat_recovery_factor)};
  const bool virt[7] = {alpha_out, ps_v || pt_v, ps_v || pt_v, ps_v || pt_v || tt_v, ps_v, pt_v, tt_v};
  for (int k = 0; k < 7; ++k) {
    ChannelEstimate& e = out_.estimates[k];
    e.publish(obs[k].value, kalman_.variance(obs[k].H));
    e.virtual_sensor = virt[k];
  }
  out_.skipped_measurements = skipped_;
}

}  // namespace fdi
