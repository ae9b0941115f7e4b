// Every dispersible parameter reaches what the runner builds: set a value away from the nominal
// one on a flight sample, build the sample exactly as a run does (build_flight_sample: flight
// trimmed, each run's sensor suite and fault injector), and read the value back from the built
// objects. A parameter drawn but never applied fails here.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "fdi/models/aircraft.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/parsing/config_error.hpp"
#include "fdi/runner/flight_sample_build.hpp"
#include "test_support.hpp"

namespace fdi {
namespace parameters_test {

// A sensor suite where every error the parameters scale is non-zero (the default has no attitude
// bias, for one), so that each scale factor has something to act on.
SensorSuiteSpec sensors_with_every_error() {
  SensorSuiteSpec s;
  for (int i = 0; i < kChannelCount; ++i) {
    ChannelSpec& c = s.channel(static_cast<Channel>(i));
    if (c.noise_sigma == 0) c.noise_sigma = 0.01 * std::max(1.0, c.range.max);
    if (c.bias_sigma == 0) c.bias_sigma = 0.02 * std::max(1.0, c.range.max);
    if (c.gm_sigma == 0) {
      c.gm_sigma = 0.01 * std::max(1.0, c.range.max);
      c.gm_tau_s = 100.0;
    }
    if (c.scale_sigma == 0) c.scale_sigma = 1e-3;
  }
  return s;
}

FaultSpec oscillation(int sensor, double amplitude_deg, double frequency_hz, double onset_s) {
  FaultSpec f;
  f.channel = Channel::alpha;
  f.sensors = {sensor == 1, sensor == 2, sensor == 3};
  f.type = FaultType::oscillation;
  f.amplitude = amplitude_deg * kDegToRad;
  f.frequency_hz = frequency_hz;
  f.onset_s = onset_s;
  return f;
}

// One cruise flight; a case of four oscillations (one per vane, two on vane 3, the last one with
// a recovery) so that every fault parameter, by index too, has a fault to act on; a fault-free
// case beside it.
class DispersedParameters : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    c_ = new LoadedCampaign;
    c_->spec.flights = {{"cruise", test::source_path("scenarios/flights/cruise.yaml"), {}}};
    c_->flights = {load_flight_file(c_->spec.flights[0].file)};
    c_->sensors = sensors_with_every_error();
    FaultCase osc;
    osc.name = "oscillations";
    osc.max_detection_time_s = 4;
    osc.faults = {oscillation(1, 1.0, 1.0, 30), oscillation(2, 1.5, 0.5, 31), oscillation(3, 0.8, 2.0, 32),
                  oscillation(3, 0.6, 3.0, 33)};
    osc.faults[3].end_s = 60;
    c_->fault_cases = {osc, FaultCase{"fault-free", 0, {}}};
    c_->spec.fault_cases = {{"oscillations", "", {"cruise"}}, {"fault-free", "", {"cruise"}}};
  }
  static void TearDownTestSuite() { delete c_; }

  // The sample with `values`, built as the runner builds it, both fault cases.
  static FlightSampleBuild build(const ParameterSet& values) {
    RunTable t = build_run_table(c_->spec);  // the nominal sample with both fault cases
    t.samples.set_values(0, values);
    return build_flight_sample(*c_, t, 0, {0, 1});
  }

  static LoadedCampaign* c_;
};
LoadedCampaign* DispersedParameters::c_ = nullptr;

// A value of each parameter away from its nominal one, inside its range.
double probe_value(const DispersibleParameter& p) {
  static const std::map<std::string, double> flight = {
      {"altitude_ft", 31000.0}, {"altitude_m", 9000.0},  {"mach", 0.74},          {"tas_kt", 455.0},
      {"tas_mps", 231.0},       {"heading_deg", 37.0},   {"delta_isa_K", 12.0},   {"mass_kg", 265000.0},
      {"xcg_pct_mac", 31.0},    {"cl_alpha_scale", 1.1}, {"cm_alpha_scale", 0.8}, {"alpha_bias_deg", 0.3},
      {"beta_bias_deg", -0.2},  {"alpha_calibration_factor", 1.03}, {"beta_calibration_factor", 0.97},
      {"iru_misalignment_sigma_deg", 0.2}, {"tat_recovery_factor", 0.98}};
  if (auto it = flight.find(p.name); it != flight.end()) return it->second;
  if (p.name.ends_with("_scale")) return 1.7;
  if (p.name.ends_with(".onset_s")) return 37.5;
  if (p.name.ends_with(".frequency_hz")) return 2.5;
  return std::nan("");
}

TEST_F(DispersedParameters, EveryValueReachesTheBuiltFlightSuiteOrInjector) {
  const FlightSampleBuild nominal = build({});
  std::set<std::string> probed;
  for (const DispersibleParameter& p : dispersible_parameters()) {
    SCOPED_TRACE(p.name);
    const double v = probe_value(p);
    ASSERT_FALSE(std::isnan(v)) << "no probe value for " << p.name;
    ASSERT_TRUE(p.range.contains(v));
    const FlightSampleBuild built = build({{p.name, v}});
    for (const RunFrames& r : built.runs) ASSERT_EQ(r.error, "");
    EXPECT_NEAR(p.observe(built.view()), v, 1e-6 * std::max(1.0, std::abs(v)));
    // The nominal sample does not already have it (the probe proves something).
    EXPECT_GT(std::abs(p.observe(nominal.view()) - v), 1e-3 * std::max(1.0, std::abs(v)));
    probed.insert(p.name);
  }
  EXPECT_EQ(probed.size(), dispersible_parameters().size());
}

// The all-faults parameters act on every fault of the case, a numbered one on that fault only,
// and a recovery keeps its duration when the onset moves.
TEST_F(DispersedParameters, FaultParametersActOnTheFaultsTheyName) {
  const FlightSampleBuild all = build({{"fault.onset_s", 45.0}, {"fault.frequency_hz", 4.0}});
  const FlightSampleBuild third = build({{"fault3.amplitude_scale", 2.0}});
  const FaultInjector& a = *all.runs[0].faults();
  const FaultInjector& t = *third.runs[0].faults();
  const FaultCase& nominal = c_->fault_cases[0];
  const int s1 = signal_index(Channel::alpha, 0), s2 = signal_index(Channel::alpha, 1), s3 = signal_index(Channel::alpha, 2);
  ASSERT_EQ(a.fault_count(s3), 2);
  for (auto [signal, k] : {std::pair{s1, 0}, {s2, 0}, {s3, 0}, {s3, 1}}) {
    EXPECT_EQ(a.fault(signal, k).onset_s, 45.0);
    EXPECT_EQ(a.fault(signal, k).frequency_hz, 4.0);
  }
  EXPECT_EQ(*a.fault(s3, 1).end_s, 45.0 + (60.0 - 33.0));
  EXPECT_DOUBLE_EQ(t.fault(s3, 0).amplitude, 2.0 * nominal.faults[2].amplitude);
  EXPECT_EQ(t.fault(s3, 1).amplitude, nominal.faults[3].amplitude);
  EXPECT_EQ(t.fault(s1, 0).amplitude, nominal.faults[0].amplitude);
  // The fault-free case stays fault-free.
  for (int s = 0; s < kSignalCount; ++s) EXPECT_EQ(all.runs[1].faults()->fault_count(s), 0);
}

// The measurement side is the sample's: both fault cases are built with the same dispersed sensors.
TEST_F(DispersedParameters, EveryFaultCaseOfASampleHasTheSameSensors) {
  const FlightSampleBuild b = build({{"alpha_noise_scale", 3.0}, {"alpha_bias_deg", 0.25}});
  for (const RunFrames& r : b.runs) {
    EXPECT_EQ(r.suite->spec().air_data.alpha.noise_sigma, 3.0 * c_->sensors.air_data.alpha.noise_sigma);
    EXPECT_DOUBLE_EQ(r.suite->spec().air_data.alpha_calibration.offset_rad, 0.25 * kDegToRad);
    for (int s = 0; s < kSignalCount; ++s)
      EXPECT_EQ(r.suite->pipeline(s).turn_on_bias(), b.runs[0].suite->pipeline(s).turn_on_bias());
  }
}

// The estimators are told the run's gross weight (an FMS knows it) but the nominal aerodynamics:
// a dispersed lift slope stays the truth's alone, for Alcalay et al.'s b_CL to absorb.
TEST_F(DispersedParameters, EstimatorsKnowTheRunsMassButNotItsDispersedAerodynamics) {
  const FlightSampleBuild b = build({{"mass_kg", 265000.0}, {"cl_alpha_scale", 1.1}});
  const AircraftParams known = b.estimator_knowledge().aircraft;
  EXPECT_EQ(known.mass_kg, 265000.0);
  EXPECT_NE(b.nominal.flight.aircraft.mass_kg, 265000.0);
  // The lift slope of each model over alpha 3-5 deg at M 0.8.
  auto slope = [](const AircraftParams& a) {
    const Aircraft aircraft(a);
    AeroInput in;
    in.mach = 0.8;
    in.tas = 240.0;
    in.alpha = 3.0 * kDegToRad;
    const double low = aircraft.aero().coefficients(in).lift;
    in.alpha = 5.0 * kDegToRad;
    return (aircraft.aero().coefficients(in).lift - low) / (2.0 * kDegToRad);
  };
  EXPECT_EQ(slope(known), slope(b.nominal.flight.aircraft));
  EXPECT_NEAR(slope(b.inputs.flight.aircraft) / slope(b.nominal.flight.aircraft), 1.1, 1e-9);
}

TEST(DispersibleParameters, ACoefficientTheModelLacksIsRefused) {
  RunInputs rcam{load_flight_file(test::source_path("scenarios/flights/approach.yaml")), {}, {}};
  const DispersibleParameter& p = *find_parameter("cm_alpha_scale");
  EXPECT_EQ(p.inapplicable(rcam), "cm_alpha_scale applies to the b747 aerodynamic model only (aircraft " +
                                      rcam.flight.aircraft_file + ")");
  try {
    p.apply(rcam, 1.1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "cm_alpha_scale applies to the b747 aerodynamic model only");
  }
}

}  // namespace parameters_test
}  // namespace fdi
