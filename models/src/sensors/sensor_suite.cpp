#include "fdi/models/sensors/sensor_suite.hpp"

#include <limits>
#include <stdexcept>
#include <string>

#include "fdi/models/sensors/adiru_air_data.hpp"
#include "fdi/models/sensors/iru_misalignment.hpp"
#include "fdi/models/sensors/local_flow.hpp"

namespace fdi {
namespace {

constexpr int index_of(Channel c) { return static_cast<int>(c); }
constexpr Channel channel_at(Channel first, int offset) { return static_cast<Channel>(index_of(first) + offset); }

FaultInjector make_injector(const FaultCase& faults, const ChannelRanges& ranges, std::uint64_t run_seed) {
  if (faults.faults.empty()) return FaultInjector();
  return FaultInjector(faults, ranges, fault_seed(run_seed));
}

}  // namespace

std::uint64_t sensor_seed(std::uint64_t run_seed) { return derive_seed(run_seed, "sensors"); }
std::uint64_t fault_seed(std::uint64_t run_seed) { return derive_seed(run_seed, "faults"); }

SensorSuite::SensorSuite(const SensorSuiteSpec& spec, const SensorGeometry& geometry, double base_rate_hz,
                         std::uint64_t run_seed, const FaultCase& faults)
    : spec_(spec), geometry_(geometry), faults_(make_injector(faults, spec.ranges(), run_seed)) {
  std::string why;
  if (!spec.is_valid(&why) || !spec.rates_fit(base_rate_hz, &why))
    throw std::invalid_argument("sensor suite: " + why);
  const std::uint64_t seed = sensor_seed(run_seed);
  for (int s = 0; s < kSignalCount; ++s) {
    const Channel c = signal_channel(s);
    pipeline_[s] = ChannelPipeline(spec.channel(c), is_circular(c), derive_seed(seed, signal_name(s)));
    faulted_[s] = faults_.affects(s);
  }
  for (int c = 0; c < kChannelCount; ++c) clock_[c] = SampleClock(spec.channel(static_cast<Channel>(c)).rate_hz);
  const double sigma = spec.iru.misalignment_sigma_rad;
  if (sigma > 0.0) {
    Rng rng(derive_seed(seed, "iru.misalignment"));
    const double a = rng.normal(), b = rng.normal(), c = rng.normal();
    c_case_body_ = misalignment_dcm(sigma * Vec3(a, b, c));
    misaligned_ = true;
  }
  frame_.value.fill(std::numeric_limits<double>::quiet_NaN());
}

void SensorSuite::sample(int s, double ideal, double dt) {
  bool ok = true;
  const double v =
      faulted_[s]
          ? pipeline_[s].sample(ideal, dt, [&](double x, bool* valid) { return faults_.apply(s, t_, x, valid); }, &ok)
          : pipeline_[s].sample(ideal, dt, NoFault{}, &ok);
  frame_.value[s] = v;
  frame_.flags[s] = ok ? (kFresh | kValid) : kFresh;
}

const MeasurementFrame& SensorSuite::step(const TruthSample& truth) {
  t_ = truth.t;
  frame_.t = truth.t;
  frame_.configuration = truth.configuration;
  for (auto& f : frame_.flags) f &= static_cast<std::uint8_t>(~kFresh);
  for (int c = 0; c < kChannelCount; ++c) due_[c] = clock_[c].due(truth.t);
  step_iru(truth);
  for (int unit = 0; unit < kAdiruCount; ++unit) step_adiru(unit, truth);
  step_gps_and_engine(truth);
  return frame_;
}

void SensorSuite::step_iru(const TruthSample& truth) {
  // Accelerometers and gyros share the IRU's clock (IruSpec::is_valid).
  if (due_[index_of(Channel::fx)]) {
    const double dt = clock_[index_of(Channel::fx)].interval_s();
    // At the IRU's own position from this run's CG: f_cg + wdot x r + w x (w x r).
    Vec3 f = specific_force_at(truth, geometry_.iru_arm_body_m);
    Vec3 w = truth.omega_body;  // inertial rates, what a gyro senses
    if (misaligned_) {
      f = c_case_body_ * f;
      w = c_case_body_ * w;
    }
    for (int i = 0; i < 3; ++i) sample(signal_index(channel_at(Channel::fx, i)), f[i], dt);
    for (int i = 0; i < 3; ++i) sample(signal_index(channel_at(Channel::p, i)), w[i], dt);
  }
  if (due_[index_of(Channel::phi)]) {
    const double dt = clock_[index_of(Channel::phi)].interval_s();
    EulerAngles e{truth.phi, truth.theta, truth.psi};
    if (misaligned_) e = misaligned_attitude(e, c_case_body_);
    sample(signal_index(Channel::phi), e.phi, dt);
    sample(signal_index(Channel::theta), e.theta, dt);
    sample(signal_index(Channel::psi), e.psi, dt);
  }
}

void SensorSuite::step_adiru(int u, const TruthSample& truth) {
  const AirDataSpec& ad = spec_.air_data;
  // The vanes move through the air with the body's rotation relative to the air mass.
  const Vec3 omega_air = truth.omega_body - truth.earth_rate_body;
  if (due_[index_of(Channel::alpha)]) {
    const Vec3 v = local_air_velocity(truth.v_air_body_mps, omega_air, geometry_.aoa_vane_arm_body_m[u]);
    const double a = ad.alpha_calibration.factor * local_alpha(v) + ad.alpha_calibration.offset_rad;
    sample(signal_index(Channel::alpha, u), a, clock_[index_of(Channel::alpha)].interval_s());
  }
  if (due_[index_of(Channel::beta)]) {
    const Vec3 v = local_air_velocity(truth.v_air_body_mps, omega_air, geometry_.sideslip_vane_arm_body_m[u]);
    const double b = ad.beta_calibration.factor * local_beta(v) + ad.beta_calibration.offset_rad;
    sample(signal_index(Channel::beta, u), b, clock_[index_of(Channel::beta)].interval_s());
  }
  if (due_[index_of(Channel::ps)])
    sample(signal_index(Channel::ps, u), truth.p_static_Pa, clock_[index_of(Channel::ps)].interval_s());
  if (due_[index_of(Channel::pt)])
    sample(signal_index(Channel::pt, u), truth.p_total_Pa, clock_[index_of(Channel::pt)].interval_s());
  if (due_[index_of(Channel::tt)])
    sample(signal_index(Channel::tt, u),
           probe_total_temperature(truth.T_static_K, truth.mach, ad.tat_recovery_factor),
           clock_[index_of(Channel::tt)].interval_s());
  // The unit's speeds from its own latest (held) pressures and temperature; faults on the speeds
  // themselves act after this computation, in their own pipelines.
  const bool vtas = due_[index_of(Channel::vtas)], cas = due_[index_of(Channel::cas)],
             mach = due_[index_of(Channel::mach)];
  if (!(vtas || cas || mach)) return;
  const AdiruSpeeds sp = adiru_speeds(frame_.value[signal_index(Channel::ps, u)], frame_.value[signal_index(Channel::pt, u)],
                                      frame_.value[signal_index(Channel::tt, u)], ad.tat_recovery_factor);
  if (vtas) sample(signal_index(Channel::vtas, u), sp.vtas_mps, clock_[index_of(Channel::vtas)].interval_s());
  if (cas) sample(signal_index(Channel::cas, u), sp.cas_mps, clock_[index_of(Channel::cas)].interval_s());
  if (mach) sample(signal_index(Channel::mach, u), sp.mach, clock_[index_of(Channel::mach)].interval_s());
}

void SensorSuite::step_gps_and_engine(const TruthSample& truth) {
  if (due_[index_of(Channel::gps_vn)]) {
    const double dt = clock_[index_of(Channel::gps_vn)].interval_s();
    for (int i = 0; i < 3; ++i) sample(signal_index(channel_at(Channel::gps_vn, i)), truth.v_ned_mps[i], dt);
  }
  if (due_[index_of(Channel::gps_h)])
    sample(signal_index(Channel::gps_h), truth.altitude_m, clock_[index_of(Channel::gps_h)].interval_s());
  if (due_[index_of(Channel::eng_ps)])
    sample(signal_index(Channel::eng_ps), truth.p_static_Pa, clock_[index_of(Channel::eng_ps)].interval_s());
  if (due_[index_of(Channel::eng_mach)])
    sample(signal_index(Channel::eng_mach), truth.mach, clock_[index_of(Channel::eng_mach)].interval_s());
  if (due_[index_of(Channel::eng_tt)])
    sample(signal_index(Channel::eng_tt), truth.T_total_K, clock_[index_of(Channel::eng_tt)].interval_s());
}

}  // namespace fdi
