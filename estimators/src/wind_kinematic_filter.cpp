#include "fdi/estimators/wind_kinematic_filter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "fdi/estimators/frame_values.hpp"
#include "fdi/estimators/kinematic_ekf.hpp"
#include "fdi/estimators/kinematic_measurement.hpp"
#include "fdi/estimators/measurement_noise.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {

bool WindModelParams::is_valid(std::string* why) const {
  auto fail = [&](std::string msg) {
    if (why) *why = std::move(msg);
    return false;
  };
  if (!(vertical_gradient_per_s >= 0.0 && std::isfinite(vertical_gradient_per_s)))
    return fail(fmt::format("wind.vertical_gradient_per_s must be >= 0, got {}", vertical_gradient_per_s));
  if (!(horizontal_gradient_per_s >= 0.0 && std::isfinite(horizontal_gradient_per_s)))
    return fail(fmt::format("wind.horizontal_gradient_per_s must be >= 0, got {}", horizontal_gradient_per_s));
  if (!(initial_sigma_wind_mps > 0.0 && std::isfinite(initial_sigma_wind_mps)))
    return fail(fmt::format("wind.initial_sigma_wind_mps must be positive, got {}", initial_sigma_wind_mps));
  if (!(initial_sigma_psi_deg > 0.0 && std::isfinite(initial_sigma_psi_deg)))
    return fail(fmt::format("wind.initial_sigma_psi_deg must be positive, got {}", initial_sigma_psi_deg));
  return true;
}

namespace {

constexpr Channel kGps[3] = {Channel::gps_vn, Channel::gps_ve, Channel::gps_vd};
// Without a GPS velocity in the first frame the wind starts at zero, this uncertain.
constexpr double kFallbackSigmaWindMps = 20.0;

}  // namespace

WindKinematicFilter::WindKinematicFilter(const KinematicFilterParams& kinematic, const WindModelParams& wind,
                                         const LiftReferenceParams& lift, const SensorErrorBudget& budget,
                                         const AircraftParams& nominal)
    : params_(kinematic), wind_params_(wind), budget_(budget), front_(kinematic, budget, "wind kinematic filter") {
  std::string why;
  if (!wind.is_valid(&why) || !lift.is_valid(&why)) throw std::invalid_argument("wind kinematic filter: " + why);
  lift_ = LiftReference(lift, nominal, budget);
}

void WindKinematicFilter::reset(const MeasurementFrame& first) {
  x_.setZero();
  x_.head<kKinematicStates>() = kinematic_state_from(first, params_.min_airspeed_mps);
  if (usable(first, Channel::psi)) x_[wind::kPsi] = first(Channel::psi);
  bool gps = true;
  Vec3 v_ground;
  for (int i = 0; i < 3; ++i) {
    gps = gps && usable(first, kGps[i]);
    v_ground[i] = first(kGps[i]);
  }
  // The wind that makes the first frame's air data and ground velocity agree.
  if (gps) x_.segment<3>(wind::kWn) = v_ground - predict_ground_velocity(x_).v_ned;
  P_.setZero();
  P_.topLeftCorner<kKinematicStates, kKinematicStates>() = kinematic_initial_covariance(params_);
  const double sigma_psi = wind_params_.initial_sigma_psi_deg * kDegToRad;
  P_(wind::kPsi, wind::kPsi) = sigma_psi * sigma_psi;
  const double sigma_w = gps ? wind_params_.initial_sigma_wind_mps : kFallbackSigmaWindMps;
  for (int i = 0; i < 3; ++i) P_(wind::kWn + i, wind::kWn + i) = sigma_w * sigma_w;
  const double sigma_b = lift_.params().bias_sigma;
  P_(wind::kLiftBias, wind::kLiftBias) = sigma_b * sigma_b;
  front_.reset(first);
  qbar_Pa_ = 0.0;
  for (auto& a : aiding_) a = AidingSample{};
  x_prior_ = x_;
  lin_ = WindLinearization{};
}

WindMatrix WindKinematicFilter::continuous_model_noise(const KinematicState& rate_error_psd) const {
  using namespace kin;
  WindMatrix Qc = WindMatrix::Zero();
  const ModelErrorParams& me = params_.model_error;
  if (!me.enabled) return Qc;
  // The kinematic states keep the rate-error densities of kinematic_aekf (IRU, Earth rotation,
  // gravity; KinematicNoiseModel without turbulence), psi phi's; the turbulence is the wind's
  // now, not white noise on their rates.
  Qc.diagonal().head<kKinematicStates>() = rate_error_psd;
  Qc(wind::kPsi, wind::kPsi) = rate_error_psd[kPhi];
  const double k2 = me.lag_fraction * me.lag_fraction;
  // The wind: the gust rate of the design turbulence at this altitude (Dryden, white above V / L:
  // 2 sigma_u^2 V / L_u along the path, 3 sigma^2 V / L across it), and the mean wind's change.
  const double V = std::max(x_[kV], 1.0);
  const DrydenScales& s = front_.turbulence();
  Vec3 q = Vec3::Zero();
  if (s.length_m.minCoeff() > 0.0) {
    const double q_u = 2.0 * s.sigma_mps.x() * s.sigma_mps.x() * V / s.length_m.x();
    const double q_v = 3.0 * s.sigma_mps.y() * s.sigma_mps.y() * V / s.length_m.y();
    q << std::max(q_u, q_v), std::max(q_u, q_v), 3.0 * s.sigma_mps.z() * s.sigma_mps.z() * V / s.length_m.z();
  }
  // A steady wind rate g_v |h_dot| + g_h V, by the lag rule of the rate errors at the GPS rate.
  const WindNoiseGeometry geo = wind_noise_geometry(x_);
  const double climb = std::abs(geo.v_ned.z());
  const double rate = wind_params_.vertical_gradient_per_s * climb + wind_params_.horizontal_gradient_per_s * V;
  const double f_gps = budget_[Channel::gps_vn].rate_hz > 0.0 ? budget_[Channel::gps_vn].rate_hz : 1.0;
  q += Vec3::Constant(rate * rate / (k2 * f_gps));
  // B q B^T by its blocks: B is -J^-1 C_bn on the air-relative states, I on the wind.
  const Mat3& Ba = geo.air_block;
  const Mat3 BaQ = Ba * q.asDiagonal();
  Qc.topLeftCorner<3, 3>() += BaQ * Ba.transpose();
  Qc.block<3, 3>(0, wind::kWn) = BaQ;
  Qc.block<3, 3>(wind::kWn, 0) = BaQ.transpose();
  Qc.block<3, 3>(wind::kWn, wind::kWn) = q.asDiagonal();
  Qc(wind::kLiftBias, wind::kLiftBias) = lift_.bias_psd(front_.iru().omega_dot().y(), qbar_Pa_);
  return Qc;
}

void WindKinematicFilter::propagate(double dt) {
  const double g = params_.gravity_mps2, tau = lift_.params().bias_tau_s;
  const KinematicInput& u = front_.input();
  const IruInputConditioner& iru = front_.iru();
  // Without turbulence: the input noise and the rate-error densities only.
  const KinematicNoise noise = front_.noise_model().evaluate(kinematic_part(x_), iru.f_iru(), iru.omega(), DrydenScales{});
  const KinematicInputCovariance& input_cov = noise.input_cov;
  const WindMatrix Qc = continuous_model_noise(noise.model_psd);
  lin_ = wind_kinematic_linearization(x_, u, g, tau);  // eq. (13) at x(k-1|k-1)
  x_ = integrate_held_input(x_, lin_.xdot, dt, params_.integrator,
                            [&](const WindState& x) { return wind_kinematic_derivative(x, u, g, tau); });
  // F = blockdiag(F_6, 0_3, -1 / tau): the kinematic states and psi, the wind, b_L
  // (wind_kinematic_linearization); Phi and its integral are block-diagonal alike, and the
  // propagation of eqs. (11), (14), (15) is written by blocks (a 10 x 10 product costs 3 times
  // the whole step otherwise).
  constexpr int K = kKinematicStates + 1, R = kWindStates - K;
  using Matrix6 = Eigen::Matrix<double, K, K>;
  const EkfTransition<K> tr = ekf_transition<K>(lin_.F.topLeftCorner<K, K>(), dt, kTransitionOrder);
  const double decay = std::exp(-dt / tau), decay_integral = tau * (1.0 - decay);
  Eigen::Matrix<double, R, 1> d_rest, d_rest_integral;  // Phi and int Phi of the wind and b_L
  d_rest << 1.0, 1.0, 1.0, decay;
  d_rest_integral << dt, dt, dt, decay_integral;
  const Eigen::Matrix<double, K, 6> gamma = tr.phi_integral * lin_.G.topRows<K>();  // eq. (15)
  const Matrix6 P66 = P_.topLeftCorner<K, K>();
  const Eigen::Matrix<double, K, R> P6r = P_.topRightCorner<K, R>();
  // eq. (11) with eq. (14) and the model-error term, (int Phi) (Q_c / dt) (int Phi)^T.
  P_.topLeftCorner<K, K>() = tr.phi * P66 * tr.phi.transpose() + gamma * input_cov * gamma.transpose() +
                             tr.phi_integral * (Qc.topLeftCorner<K, K>() / dt) * tr.phi_integral.transpose();
  P_.topRightCorner<K, R>() = tr.phi * P6r * d_rest.asDiagonal() +
                              tr.phi_integral * Qc.topRightCorner<K, R>() * (d_rest_integral / dt).asDiagonal();
  P_.bottomRightCorner<R, R>() = d_rest.asDiagonal() * P_.bottomRightCorner<R, R>() * d_rest.asDiagonal() +
                                 d_rest_integral.asDiagonal() * (Qc.bottomRightCorner<R, R>() / dt) *
                                     d_rest_integral.asDiagonal();
  P_.bottomLeftCorner<R, K>() = P_.topRightCorner<K, R>().transpose();
  P_.bottomRightCorner<R, R>() = 0.5 * (P_.bottomRightCorner<R, R>() + P_.bottomRightCorner<R, R>().transpose()).eval();
  P_.topLeftCorner<K, K>() = 0.5 * (P_.topLeftCorner<K, K>() + P_.topLeftCorner<K, K>().transpose()).eval();
  x_[kin::kV] = std::max(x_[kin::kV], params_.min_airspeed_mps);
}

void WindKinematicFilter::predict(const MeasurementFrame& frame) {
  const double dt = front_.advance(frame);
  if (std::isfinite(dt) && dt > 0.0) propagate(dt);
  x_prior_ = x_;
  front_.evaluate_slots(frame, kinematic_part(x_), P_.topLeftCorner<kKinematicStates, kKinematicStates>(),
                        lin_.kinematic);
  evaluate_aiding(frame);
}

void WindKinematicFilter::evaluate_aiding(const MeasurementFrame& frame) {
  for (auto& a : aiding_) a = AidingSample{};
  auto fresh = [&](Channel c) {
    if (!frame.fresh(c)) return false;
    if (usable(frame, c)) return true;
    front_.count_skipped();
    return false;
  };
  if (fresh(Channel::psi)) {
    AidingSample& a = aiding_[0];
    a.present = true;
    a.innovation = wrapped_angle(frame(Channel::psi) - x_[wind::kPsi]);
    a.r = measurement_variance(budget_[Channel::psi], x_[wind::kPsi], true);
    a.H[wind::kPsi] = 1.0;
  }
  const GroundVelocityPrediction v = predict_ground_velocity(x_);
  for (int i = 0; i < 3; ++i) {
    if (!fresh(kGps[i])) continue;
    AidingSample& a = aiding_[1 + i];
    a.present = true;
    a.innovation = frame(kGps[i]) - v.v_ned[i];
    a.r = measurement_variance(budget_[kGps[i]], frame(kGps[i]));
    a.H = v.H.row(i);
  }
  const KinematicInput& u = front_.input();
  const LiftMeasurement m = lift_.measure(frame, u[kin::kAx], u[kin::kAz], u[kin::kQ]);
  if (m.present) {
    const LiftPrediction p = lift_.predict(x_, m);
    qbar_Pa_ = p.qbar_Pa;
    AidingSample& a = aiding_[4];
    a.present = true;
    a.innovation = m.z - p.z_hat;
    const DrydenScales& s = front_.turbulence();
    a.r = lift_.variance(x_, m, p, s.sigma_mps.z(), s.length_m.z());
    a.H = p.H;
  }
}

void WindKinematicFilter::update_aiding() {
  for (const AidingSample& a : aiding_) {
    if (a.present) update_full(a.H, a.innovation - a.H.dot(x_ - x_prior_), a.r);
  }
}

void WindKinematicFilter::reinflate_lift_bias() {
  const double s = lift_.params().bias_sigma;
  P_(wind::kLiftBias, wind::kLiftBias) += s * s;
}

void WindKinematicFilter::reinflate_state(int state) {
  P_(state, state) += kinematic_initial_covariance(params_)(state, state);
}

bool WindKinematicFilter::update_full(const WindRow& H, double innovation, double r) {
  if (!std::isfinite(innovation) || !(r > 0.0) || !std::isfinite(r)) return false;
  ekf_scalar_update(x_, P_, H, innovation, r);
  x_[kin::kV] = std::max(x_[kin::kV], params_.min_airspeed_mps);
  return true;
}

bool WindKinematicFilter::update(const KinematicRow& H, double innovation, double r) {
  return update_full(padded_row(H), innovation, r);
}

double WindKinematicFilter::current_innovation(int slot) const {
  const SlotInnovation& in = innovation(slot);
  return in.innovation - in.H.dot(kinematic_part(x_) - kinematic_part(x_prior_));
}

bool WindKinematicFilter::update_slot(int slot, double r) {
  return innovation(slot).present && update(innovation(slot).H, current_innovation(slot), r);
}

void WindKinematicFilter::write_estimates(EstimatorOutput& out,
                                          const std::array<bool, kKinematicStates>& virtual_sensor) const {
  write_kinematic_estimates(out, kinematic_part(x_), P_.topLeftCorner<kKinematicStates, kKinematicStates>(),
                            virtual_sensor, front_.skipped());
}

void WindKinematicFilter::start_output(EstimatorOutput& out, double threshold) const {
  front_.slots().start_output(out, front_.t(), threshold);
  write_estimates(out, {});
}

}  // namespace fdi
