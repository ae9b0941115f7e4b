// The air-data AEKF of Alcalay et al. (airdata_aekf.hpp) on the B747's take-off and climb
// (scenarios/flights/takeoff-climb.yaml, the first 300 s: winds to 15 m/s, moderate turbulence,
// dISA -40 K, z_C 900 m) through the default sensor suite, with its decisions set by hand
// (override_decision) to test the filter alone:
//  - fault-free: the wind, dISA and z_C estimates converge to the truth, alpha-hat and CAS-hat
//    stay within bounds, P stays symmetric positive definite, and the errors are consistent with
//    the variances the filter reports;
//  - a drift on Ps probes 1 and 2, both excluded: the estimate is exactly that of the fault-free
//    run with the same exclusions (the drift never enters), and without the exclusion it would
//    have been pulled away;
//  - a drift on all three Pt probes, all excluded: the engine's Pt = G(Ps_eng, M_eng) takes over
//    and the CAS error stays bounded.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <Eigen/Eigenvalues>

#include "estimator_flights.hpp"
#include "fdi/estimators/airdata_aekf.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {
namespace airdata_aekf_test {

using namespace airdata;

constexpr double kSettle_s = 60.0;  // errors are measured after this

FaultSpec drift(Channel c, std::array<bool, 3> sensors, double rate, double onset) {
  FaultSpec f;
  f.channel = c;
  f.sensors = sensors;
  f.common = true;
  f.type = FaultType::drift;
  f.rate = rate;
  f.onset_s = onset;
  return f;
}

FaultCase with_faults(std::vector<FaultSpec> faults) {
  FaultCase c;
  c.name = "test";
  c.max_detection_time_s = 1.0;
  c.faults = std::move(faults);
  return c;
}

constexpr double kConvergedStay_s = 30.0;

// Errors of one lane against the truth after the settling time.
struct Errors {
  double from_s = kSettle_s;
  double alpha_rms_deg = 0, alpha_max_deg = 0, cas_rms = 0, cas_max = 0;
  double cas_max_sigmas = 0;  // the largest CAS error in the filter's own standard deviations
  double wind_h_rms = 0, wind_d_rms = 0, disa_max = 0, zc_max = 0;
  double alpha_nees = 0, cas_nees = 0;  // mean of e^2 / variance
  double min_eig = 1e300, max_asym = 0;
  int n = 0;
  void add(const AirdataAekf& f, const EstimatorOutput& out, const TruthSample& s, const FlightSpec& spec) {
    if (s.t < from_s) return;
    const AtmosphereOffsets o = spec.environment.atmosphere_at(s.altitude_m);
    const ChannelEstimate* a = out.estimate(Channel::alpha);
    const ChannelEstimate* c = out.estimate(Channel::cas);
    const double ea = a->value - s.alpha, ec = c->value - s.cas_mps;
    const Vec3 ew = f.wind_ned_mps() - s.wind_ned_mps;
    alpha_rms_deg += ea * ea;
    alpha_max_deg = std::max(alpha_max_deg, std::abs(ea) * kRadToDeg);
    cas_rms += ec * ec;
    cas_max = std::max(cas_max, std::abs(ec));
    cas_max_sigmas = std::max(cas_max_sigmas, std::abs(ec) / std::sqrt(c->variance));
    wind_h_rms += ew.head<2>().squaredNorm() / 2;
    wind_d_rms += ew.z() * ew.z();
    disa_max = std::max(disa_max, std::abs(f.delta_isa_K() - o.delta_isa_K));
    zc_max = std::max(zc_max, std::abs(f.z_c_m() - o.baro_correction_m));
    alpha_nees += ea * ea / a->variance;
    cas_nees += ec * ec / c->variance;
    if (n % 100 == 0) {
      const AirdataMatrix& P = f.kalman().P();
      max_asym = std::max(max_asym, (P - P.transpose()).cwiseAbs().maxCoeff());
      min_eig = std::min(min_eig, Eigen::SelfAdjointEigenSolver<AirdataMatrix>(P).eigenvalues().minCoeff());
    }
    ++n;
  }
  void finish() {
    alpha_rms_deg = std::sqrt(alpha_rms_deg / n) * kRadToDeg;
    cas_rms = std::sqrt(cas_rms / n);
    wind_h_rms = std::sqrt(wind_h_rms / n);
    wind_d_rms = std::sqrt(wind_d_rms / n);
    alpha_nees /= n;
    cas_nees /= n;
  }
  void print(const char* what) const {
    std::printf("[          ] %s: alpha rms %.3f max %.3f deg, CAS rms %.3f max %.3f m/s (%.1f sigmas), wind rms %.2f / %.2f m/s, "
                "|dISA err| <= %.3f K, |z_C err| <= %.1f m, NEES alpha %.2f CAS %.2f\n",
                what, alpha_rms_deg, alpha_max_deg, cas_rms, cas_max, cas_max_sigmas, wind_h_rms, wind_d_rms, disa_max, zc_max,
                alpha_nees, cas_nees);
  }
};

// Lanes of one flight: each its own filter and fault case, its decision set by hand (the FDI
// logic bypassed): nothing excluded before `exclude_from_s`, `decision` from then on.
struct Lane {
  FaultCase faults;
  AirdataFdiDecision decision{};
  double exclude_from_s = 1e300;
  bool own_fdi = false;  // true: the estimator's own FDI logic decides (no override)
  // Offsets on the first frame's probes and GPS velocity: a filter that starts off the truth.
  double first_tt_K = 0.0, first_ps_Pa = 0.0, first_vn_mps = 0.0;
  // When every error came back within (0.5 K, 40 m, 2 m/s of horizontal wind) to stay there for
  // kConvergedStay_s (NaN: never). Not "for good": in moderate turbulence the wind error against
  // the gusty truth passes 2 m/s for moments long after the start (the take-off climb: at 266 s).
  double t_converged_s = std::nan("");
  bool converged = false;
  // The mass the filter is given (the crew's gross-weight entry); NaN: the flight's own.
  double filter_mass_kg = std::nan("");
  std::unique_ptr<AirdataAekf> filter{};
  Errors errors{};
  // After kSettle_s: means of b_CL and of the FDI's C_L at the measured alpha; any detection.
  double b_cl_sum = 0.0, cl_sum = 0.0;
  int b_cl_n = 0;
  bool ever_detected = false;
  std::vector<double> cas{}, alpha{};  // every output, to compare lanes
  EstimatorOutput last{};
};

void fly(const FlightSpec& spec, std::vector<Lane>& lanes, double duration_s) {
  FlightSpec s = spec;
  s.duration_s = duration_s;
  const SensorErrorBudget budget = test::default_budget(s);
  std::vector<FaultCase> cases;
  for (Lane& l : lanes) {
    AircraftParams known = s.aircraft;
    if (std::isfinite(l.filter_mass_kg)) known.mass_kg = l.filter_mass_kg;
    l.filter = std::make_unique<AirdataAekf>(AirdataAekfParams{}, budget, known);
    cases.push_back(l.faults);
  }
  std::vector<bool> started(lanes.size(), false);
  test::fly_with_sensors(s, cases, 7, [&](int k, const TruthSample& t, const MeasurementFrame& fr) {
    Lane& l = lanes[static_cast<size_t>(k)];
    if (!started[static_cast<size_t>(k)]) {
      MeasurementFrame first = fr;
      for (int i = 0; i < kAdiruCount; ++i) {
        first.value[signal_index(Channel::tt, i)] += l.first_tt_K;
        first.value[signal_index(Channel::ps, i)] += l.first_ps_Pa;
      }
      first.value[signal_index(Channel::gps_vn)] += l.first_vn_mps;
      l.filter->reset(first);
      started[static_cast<size_t>(k)] = true;
      return;
    }
    if (!l.own_fdi) l.filter->override_decision(t.t >= l.exclude_from_s ? l.decision : AirdataFdiDecision{});
    const EstimatorOutput& out = l.filter->step(fr);
    l.errors.add(*l.filter, out, t, s);
    if (t.t >= kSettle_s) {
      l.b_cl_sum += l.filter->b_cl();
      l.cl_sum += l.filter->fdi_inputs().cl_at_measured_alpha;
      ++l.b_cl_n;
      l.ever_detected = l.ever_detected || l.filter->decision().detected;
    }
    const AtmosphereOffsets o = s.environment.atmosphere_at(t.altitude_m);
    const bool within = std::abs(l.filter->delta_isa_K() - o.delta_isa_K) < 0.5 &&
                        std::abs(l.filter->z_c_m() - o.baro_correction_m) < 40.0 &&
                        (l.filter->wind_ned_mps() - t.wind_ned_mps).head<2>().norm() < 2.0;
    if (!l.converged) {
      if (!within) l.t_converged_s = std::nan("");
      else if (std::isnan(l.t_converged_s)) l.t_converged_s = t.t;
      else if (t.t - l.t_converged_s >= kConvergedStay_s) l.converged = true;
    }
    l.cas.push_back(out.estimate(Channel::cas)->value);
    l.alpha.push_back(out.estimate(Channel::alpha)->value);
    l.last = out;
  });
  for (Lane& l : lanes) l.errors.finish();
}

const FlightSpec& climb() {
  static const FlightSpec spec = test::flight_spec("takeoff-climb");
  return spec;
}

TEST(AirdataAekf, ConvergesOnTheTakeOffAndClimb) {
  std::vector<Lane> lanes(2);
  // The second starts 10 K, 2 kPa (~170 m of z_C) and 5 m/s of wind away from the first frame's
  // state: 5, 3.4 and 1.7 initial sigmas.
  lanes[1] = Lane{.faults = {}, .first_tt_K = 10.0, .first_ps_Pa = 2000.0, .first_vn_mps = 5.0};
  fly(climb(), lanes, 300.0);
  std::printf("[          ] converged for good (0.5 K, 40 m, 2 m/s) at %.2f s from the first frame's state, %.2f s "
              "from a state 10 K, 2 kPa, 5 m/s off\n", lanes[0].t_converged_s, lanes[1].t_converged_s);
  EXPECT_LT(lanes[0].t_converged_s, 60.0);
  EXPECT_LT(lanes[1].t_converged_s, 60.0);
  // The CAS within 5 of the filter's own sigmas (measured: 2.05 m/s at most, 2.3 sigmas, in the
  // speed excursion after the flaps come up at 120-145 s).
  EXPECT_LT(lanes[1].errors.cas_max_sigmas, 5.0);
  const Errors& e = lanes[0].errors;
  e.print("fault-free, 60-300 s");
  EXPECT_LT(e.alpha_rms_deg, 0.15);
  EXPECT_LT(e.alpha_max_deg, 0.6);
  EXPECT_LT(e.cas_rms, 0.5);
  EXPECT_LT(e.cas_max_sigmas, 5.0);
  EXPECT_LT(e.wind_h_rms, 1.5);
  EXPECT_LT(e.wind_d_rms, 1.0);
  EXPECT_LT(e.disa_max, 1.0);
  EXPECT_LT(e.zc_max, 40.0);  // the GPS altitude's own 10 m Gauss-Markov error goes into z_C
  EXPECT_LT(e.max_asym, 1e-12);
  EXPECT_GT(e.min_eig, 0.0);
  // Consistency: the reported variances are neither far too small nor far too large.
  EXPECT_GT(e.alpha_nees, 0.05);
  EXPECT_LT(e.alpha_nees, 5.0);
  EXPECT_LT(e.cas_nees, 5.0);
  EXPECT_EQ(lanes[0].last.sensor_count, 12);
}

TEST(AirdataAekf, ExcludedStaticProbesDoNotReachTheEstimate) {
  const double onset = 100.0;
  std::vector<Lane> lanes(3);
  // The drift of Alcalay et al. section 4 on probes 1 and 2 (60 hPa/s), excluded from its onset; the
  // fault-free twin with the same exclusions; the drift left in.
  const FaultCase ps_drift = with_faults({drift(Channel::ps, {true, true, false}, 6000.0, onset)});
  AirdataFdiDecision d{};
  d.excluded[static_cast<int>(AirdataQuantity::ps)] = {true, true, false};
  lanes[0] = Lane{.faults = ps_drift, .decision = d, .exclude_from_s = onset};
  lanes[1] = Lane{.faults = {}, .decision = d, .exclude_from_s = onset};
  lanes[2] = Lane{.faults = ps_drift};
  fly(climb(), lanes, 200.0);
  ASSERT_EQ(lanes[0].cas.size(), lanes[1].cas.size());
  double diff = 0.0, pulled = 0.0;
  for (size_t k = 0; k < lanes[0].cas.size(); ++k) {
    diff = std::max(diff, std::abs(lanes[0].cas[k] - lanes[1].cas[k]) + std::abs(lanes[0].alpha[k] - lanes[1].alpha[k]));
    pulled = std::max(pulled, std::abs(lanes[2].cas[k] - lanes[1].cas[k]));
  }
  EXPECT_EQ(diff, 0.0);
  lanes[0].errors.print("Ps 1-2 drift excluded, 60-200 s");
  lanes[2].errors.print("Ps 1-2 drift used, 60-200 s");
  std::printf("[          ] CAS pulled by the drift when not excluded: up to %.1f m/s\n", pulled);
  EXPECT_GT(pulled, 5.0);
  EXPECT_LT(lanes[0].errors.cas_max_sigmas, 5.0);  // the excluded drift: as if fault-free
  EXPECT_LT(lanes[0].errors.alpha_max_deg, 0.6);
  // The status records say which probes were left out, and since when.
  const EstimatorOutput& out = lanes[0].last;
  const SensorStatus* ps1 = out.status(signal_index(Channel::ps, 0));
  const SensorStatus* ps3 = out.status(signal_index(Channel::ps, 2));
  ASSERT_TRUE(ps1 && ps3);
  EXPECT_TRUE(ps1->fault);
  EXPECT_NEAR(ps1->t_first_fault, onset, 0.011);
  EXPECT_FALSE(ps3->fault);
}

TEST(AirdataAekf, EnginePseudoMeasurementReplacesTheLostTotalPressure) {
  const double onset = 100.0;
  std::vector<Lane> lanes(2);
  AirdataFdiDecision d{};
  const int pt = static_cast<int>(AirdataQuantity::pt);
  d.excluded[pt] = {true, true, true};
  d.use_engine[pt] = true;
  const FaultCase pt_drift = with_faults({drift(Channel::pt, {true, true, true}, 10000.0, onset)});
  lanes[1] = Lane{.faults = pt_drift, .decision = d, .exclude_from_s = onset};
  d.freeze_b_cl = true;  // Alcalay et al. section 4: b_CL no longer estimated while the Pt probes are out
  lanes[0] = Lane{.faults = pt_drift, .decision = d, .exclude_from_s = onset};
  fly(climb(), lanes, 300.0);
  const Errors& e = lanes[0].errors;
  e.print("all Pt excluded from 100 s, engine Pt, b_CL frozen, 60-300 s");
  lanes[1].errors.print("all Pt excluded from 100 s, engine Pt, b_CL estimated, 60-300 s");
  EXPECT_TRUE(lanes[0].filter->engine_in_use(AirdataQuantity::pt));
  // The engine's Mach (0.005 of bias, 0.005 of noise per sample: 1.5 m/s of CAS per 0.005 near
  // M 0.4) and the lift equation with b_CL held carry the airspeed.
  EXPECT_LT(e.cas_rms, 4.0);
  EXPECT_LT(e.cas_max, 10.0);
  EXPECT_LT(lanes[1].errors.cas_max, 10.0);
  EXPECT_LT(e.alpha_max_deg, 1.0);
  const EstimatorOutput& out = lanes[0].last;
  EXPECT_TRUE(out.estimate(Channel::cas)->virtual_sensor);
  EXPECT_FALSE(out.estimate(Channel::alpha)->virtual_sensor);
}

// The estimator with its own FDI logic (airdata_fdi.hpp) on section 4's faults, each alone: the
// common drift on Ps probes 1 and 2 (60 hPa/s from 115 s) and the drift on the three Pt probes
// (100 hPa/s from 250 s). The flags are the FDI's exclusions; after them the filter runs on what is
// left (Ps probe 3; the engine's Mach), and the fault-free twin raises nothing.
TEST(AirdataAekf, WithItsFdiLogicSectionFourFaultsAreIsolated) {
  std::vector<Lane> lanes(3);
  lanes[0].own_fdi = true;
  lanes[1] = Lane{.faults = with_faults({drift(Channel::ps, {true, true, false}, 6000.0, 115.0)}), .own_fdi = true};
  lanes[2] = Lane{.faults = with_faults({drift(Channel::pt, {true, true, true}, 10000.0, 250.0)}), .own_fdi = true};
  lanes[1].errors.from_s = 115.0 + 10.0;
  lanes[2].errors.from_s = 250.0 + 10.0;
  fly(climb(), lanes, 400.0);
  auto flagged_at = [](const Lane& l, Channel c, int i) { return l.last.status(signal_index(c, i))->t_first_fault; };
  for (const SensorStatus& st : lanes[0].last.sensors) EXPECT_TRUE(std::isnan(st.t_first_fault)) << st.signal;
  for (int i = 0; i < 2; ++i) {
    EXPECT_GT(flagged_at(lanes[1], Channel::ps, i), 115.0);
    EXPECT_LT(flagged_at(lanes[1], Channel::ps, i), 120.0);
  }
  // Probe 3 kept throughout: its own z_P - z_G stayed quiet while 1-2 drifted away from it.
  EXPECT_TRUE(std::isnan(flagged_at(lanes[1], Channel::ps, 2)));
  EXPECT_FALSE(lanes[1].last.status(signal_index(Channel::ps, 2))->fault);
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(flagged_at(lanes[2], Channel::pt, i), 250.0);
    EXPECT_LT(flagged_at(lanes[2], Channel::pt, i), 255.0);
  }
  EXPECT_TRUE(lanes[2].filter->engine_in_use(AirdataQuantity::pt));
  std::printf("[          ] flagged: ps_1 %.2f s, ps_2 %.2f s, pt_1..3 %.2f s\n", flagged_at(lanes[1], Channel::ps, 0),
              flagged_at(lanes[1], Channel::ps, 1), flagged_at(lanes[2], Channel::pt, 0));
  lanes[0].errors.print("own FDI, fault-free, 60-400 s");
  lanes[1].errors.print("own FDI, Ps 1-2 drift from 115 s, 125-400 s");
  lanes[2].errors.print("own FDI, Pt 1-3 drift from 250 s, 260-400 s");
  EXPECT_LT(lanes[1].errors.cas_max, 5.0);
  EXPECT_LT(lanes[2].errors.cas_max, 10.0);
}

// Eq. (5) with the mass the filter is given: n_z m g = q S (C_L(alpha) + b_CL). A gross weight
// entered wrong by the factor k leaves the same n_z, q and alpha, so b_CL takes the error:
// b_1 - b_0 = (C_L + b_0) (k - 1). The isolated-fault campaign (docs/alcalay-results.md,
// section 4) flew 250 t with the aircraft file's 288.8 t in the filter, k = 1.155: b_CL 0.07-0.23
// above its value at the right mass, over J_CL's clean allowance (0.04, which budgets a 2 % weight
// error), detected in 10 of its 20 fault-free 250 t runs and isolated as a Pt fault in 5. This is
// why the filter must be given the flight's weight, not a nominal one.
TEST(AirdataAekf, ItsLiftBiasTakesAGrossWeightError) {
  const FlightSpec level = test::flight_spec("alcalay-level");
  const double k = 288773.0 / 250000.0;
  std::vector<Lane> lanes(2);
  lanes[0].own_fdi = lanes[1].own_fdi = true;
  lanes[1].filter_mass_kg = level.aircraft.mass_kg * k;
  fly(level, lanes, 150.0);
  const double b0 = lanes[0].b_cl_sum / lanes[0].b_cl_n, b1 = lanes[1].b_cl_sum / lanes[1].b_cl_n;
  const double cl = lanes[0].cl_sum / lanes[0].b_cl_n;
  const double expected = (cl + b0) * (k - 1.0);
  std::printf("[          ] 60-150 s: C_L %.3f, b_CL %.4f at the right mass, %.4f with k = %.3f: shift %.4f, eq. (5) "
              "%.4f\n", cl, b0, b1, k, b1 - b0, expected);
  EXPECT_NEAR(b1 - b0, expected, 0.1 * expected);
  const AirdataFdiClThresholdParams j;
  EXPECT_LT(std::abs(b0), j.clean_cl_error);  // the right mass: the lift model's error only
  EXPECT_GT(std::abs(b1), j.clean_cl_error);  // beyond what J_CL allows the lift model
  EXPECT_FALSE(lanes[0].ever_detected);
  for (const SensorStatus& st : lanes[0].last.sensors) EXPECT_TRUE(std::isnan(st.t_first_fault)) << st.signal;
}

}  // namespace airdata_aekf_test
}  // namespace fdi
