// Estimator files: every bad file in tests/data/bad-estimators/ is refused with the exact message
// a user reads (file:line:column: key.path: what was expected), and the shipped
// scenarios/estimators/default.yaml decodes to exactly the defaults of each params struct and
// builds every estimator of the registry.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <unistd.h>

#include <any>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "fdi/config/aircraft_file.hpp"
#include "fdi/config/estimator_file.hpp"
#include "fdi/estimators/airdata_aekf.hpp"
#include "fdi/estimators/ekf_chi2.hpp"
#include "fdi/estimators/kinematic_aekf.hpp"
#include "fdi/estimators/triplex_voter.hpp"
#include "fdi/estimators/wind_kinematic_aekf.hpp"
#include "fdi/models/sensors/error_budget.hpp"
#include "fdi/parsing/config_error.hpp"
#include "test_support.hpp"

namespace fdi {
namespace estimator_file_errors_test {

namespace fs = std::filesystem;

struct BadEstimatorFile {
  std::string file;      // under tests/data/bad-estimators/
  std::string expected;  // the message after the file name
};

void PrintTo(const BadEstimatorFile& c, std::ostream* os) { *os << c.file; }

std::string bad_path(const std::string& name) { return test::data_path("bad-estimators/" + name); }

std::string load_error(const std::string& file) {
  try {
    load_estimator_file(bad_path(file));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(loaded without an error)";
}

const std::vector<BadEstimatorFile>& bad_files() {
  static const std::vector<BadEstimatorFile> cases = {
      // Types: the nearest known one, else the list.
      {"unknown_type_typo.yaml",
       ":3:12: estimators[0].type: unknown estimator type 'triplex_votr'; did you mean 'triplex_voter'?"},
      {"unknown_type_far.yaml",
       ":3:11: estimators[0].type: unknown estimator type 'kalman'; known types: kinematic_aekf, "
       "ekf_chi2, triplex_voter, airdata_aekf, wind_kinematic_aekf"},
      {"missing_type.yaml", ":2:5: estimators[0]: missing key 'type' (expected a string)"},
      // Keys: did you mean, or the type's own keys.
      {"voter_key_typo.yaml",
       ":3:5: estimators[0].threshold_dge: unknown key 'threshold_dge'; did you mean 'threshold_deg'?"},
      {"voter_key_of_another_type.yaml",
       ":4:5: estimators[0].window: unknown key 'window'; valid keys: confirm_samples, name, readmit, "
       "recovery_hold_samples, recovery_threshold, threshold_deg, threshold_mps, threshold_rad, type"},
      {"aekf_filter_key_typo.yaml",
       ":3:14: estimators[0].filter.integrater: unknown key 'integrater'; did you mean 'integrator'?"},
      // Names: unique, and usable as a column prefix.
      {"duplicate_default_name.yaml",
       ":4:11: estimators[1].type: two estimators are named 'triplex_voter' (the first on line 3); "
       "give each a unique 'name:'"},
      {"duplicate_name.yaml",
       ":4:28: estimators[2].name: two estimators are named 'v' (the first on line 2); give each a "
       "unique 'name:'"},
      {"name_with_space.yaml",
       ":3:11: estimators[0].name: expected a name of letters, digits, '_' and '-' (it prefixes the "
       "output columns), found 'my voter'"},
      // A variant label is key=value pairs; a campaign's list values make them.
      {"name_with_bad_variant_label.yaml",
       ":3:11: estimators[0].name: expected a name of letters, digits, '_' and '-' (it prefixes the "
       "output columns), found 'voter[threshold_deg]'"},
      // Values.
      {"voter_negative_threshold.yaml",
       ":3:20: estimators[0].threshold_deg: expected a number in (0, 30], found -1"},
      {"voter_both_threshold_units.yaml",
       ":4:20: estimators[0].threshold_rad: give only one of threshold_deg, threshold_rad"},
      {"voter_recovery_without_readmit.yaml",
       ":3:28: estimators[0].recovery_hold_samples: has no effect without 'readmit: true'"},
      {"voter_confirm_is_text.yaml",
       ":3:22: estimators[0].confirm_samples: expected a number, found 'half'"},
      // The monitors' keys of older files (one vocabulary since: counts of scored samples).
      {"voter_confirm_s_renamed.yaml",
       ":3:16: estimators[0].confirm_s: was renamed to confirm_samples (frames: 1 + seconds x frame "
       "rate, 51 for 0.5 s at 100 Hz)"},
      {"voter_recovery_ratio_renamed.yaml",
       ":4:21: estimators[0].recovery_ratio: was renamed to recovery_threshold (the same fraction of "
       "the threshold)"},
      {"voter_recovery_hold_s_renamed.yaml",
       ":4:22: estimators[0].recovery_hold_s: was renamed to recovery_hold_samples (frames: 1 + "
       "seconds x frame rate)"},
      {"aekf_recovery_hold_s_renamed.yaml",
       ":4:22: estimators[0].recovery_hold_s: was renamed to recovery_hold_samples (the sensor's "
       "samples: 1 + seconds x its rate)"},
      {"chi2_recovery_hold_s_renamed.yaml",
       ":3:22: estimators[0].recovery_hold_s: was renamed to recovery_hold_samples (the sensor's "
       "samples: 1 + seconds x its rate)"},
      {"voter_readmit_not_boolean.yaml",
       ":3:14: estimators[0].readmit: expected true or false, found 'yes'"},
      {"voter_zero_speed_threshold.yaml",
       ":3:20: estimators[0].threshold_mps: expected a number in (0, 100], found 0"},
      {"aekf_fractional_window.yaml",
       ":3:13: estimators[0].window: expected an integer in [1, 1000000], found 10.5"},
      {"aekf_recovery_above_threshold.yaml",
       ":5:25: estimators[0].recovery_threshold: expected a number in (0, threshold = 5], found 8"},
      {"aekf_threshold_below_one.yaml",
       ":4:16: estimators[0].threshold: expected a number > 1, found 0.5"},
      {"aekf_unknown_fusion.yaml",
       ":3:13: estimators[0].fusion: expected one of fused_measurement, separate_measurements, found "
       "'fused'"},
      {"chi2_unknown_turbulence.yaml",
       ":4:33: estimators[0].filter.model_error.turbulence: expected one of none, light, moderate, "
       "severe, found 'heavy'"},
      {"chi2_probability_too_large.yaml",
       ":3:30: estimators[0].false_alarm_probability: expected a number in (0, 0.5), found 0.7"},
      {"chi2_rate_derivative_too_short.yaml",
       ":4:32: estimators[0].filter.rate_derivative_samples: expected an integer in [2, 32], found 1"},
      {"airdata_key_typo.yaml",
       ":3:5: estimators[0].b_cl_tua_s: unknown key 'b_cl_tua_s'; did you mean 'b_cl_tau_s'?"},
      {"airdata_unknown_turbulence.yaml",
       ":3:17: estimators[0].turbulence: expected one of none, light, moderate, severe, found 'strong'"},
      {"airdata_lag_fraction_one.yaml", ":4:19: estimators[0].lag_fraction: expected a number in (0, 1), found 1"},
      {"airdata_zero_b_cl_time_constant.yaml",
       ":4:17: estimators[0].b_cl_tau_s: expected a number in (0, 3600], found 0"},
      // The shape of the file.
      {"empty_list.yaml", ":1:13: estimators: expected at least one estimator, found an empty list"},
      {"list_is_mapping.yaml", ":2:3: estimators: expected a sequence, found a mapping"},
      {"entry_is_word.yaml", ":2:5: estimators[0]: expected a mapping, found 'triplex_voter'"},
      {"top_level_key_typo.yaml", ":1:1: estimator: unknown key 'estimator'; did you mean 'estimators'?"},
      {"missing_list.yaml", ":2:1: name: unknown key 'name'; valid keys: estimators"},
      {"yaml_syntax_error.yaml", ":4:1: YAML syntax error: end of sequence flow not found"},
  };
  return cases;
}

class BadEstimatorFileTest : public ::testing::TestWithParam<BadEstimatorFile> {};

TEST_P(BadEstimatorFileTest, IsRefusedWithItsMessage) {
  const BadEstimatorFile& c = GetParam();
  EXPECT_EQ(load_error(c.file), bad_path(c.file) + c.expected);
}

INSTANTIATE_TEST_SUITE_P(EstimatorFiles, BadEstimatorFileTest, ::testing::ValuesIn(bad_files()),
                         [](const auto& info) {
                           std::string n = fs::path(info.param.file).stem().string();
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

// Every file of the folder is in the table, and every entry of the table is a file.
TEST(EstimatorFiles, EveryBadFileHasAnExpectedMessage) {
  std::set<std::string> on_disk, in_table;
  for (const auto& e : fs::directory_iterator(test::data_path("bad-estimators")))
    if (e.path().extension() == ".yaml") on_disk.insert(e.path().filename().string());
  for (const auto& c : bad_files()) in_table.insert(c.file);
  EXPECT_EQ(on_disk, in_table);
}

TEST(EstimatorFiles, AMissingFileIsAConfigError) {
  const std::string p = bad_path("no_such_file.yaml");
  EXPECT_EQ(load_error("no_such_file.yaml"), p + ": cannot open the file");
}

// scenarios/estimators/default.yaml states the defaults: decoded, each params struct equals a
// default-constructed one, field by field.
TEST(EstimatorFiles, DefaultFileHoldsTheDefaultsOfEveryParamsStruct) {
  const auto specs = load_estimator_file(test::source_path("scenarios/estimators/default.yaml"));
  ASSERT_EQ(specs.size(), 5u);
  EXPECT_EQ(specs[0].type, "kinematic_aekf");
  EXPECT_EQ(specs[0].name, "aekf");
  EXPECT_EQ(specs[1].type, "ekf_chi2");
  EXPECT_EQ(specs[1].name, "ekf");
  EXPECT_EQ(specs[2].type, "triplex_voter");
  EXPECT_EQ(specs[2].name, "voter");
  EXPECT_EQ(specs[3].type, "airdata_aekf");
  EXPECT_EQ(specs[3].name, "airdata");
  EXPECT_EQ(specs[4].type, "wind_kinematic_aekf");
  EXPECT_EQ(specs[4].name, "wind");

  auto expect_kinematic_aekf = [](const KinematicAekfParams& a, const KinematicAekfParams& d, auto expect_filter) {
    EXPECT_EQ(a.window_samples, d.window_samples);
    EXPECT_EQ(a.monitor.threshold, d.monitor.threshold);
    EXPECT_EQ(a.monitor.confirm_samples, d.monitor.confirm_samples);
    EXPECT_EQ(a.monitor.readmit, d.monitor.readmit);
    EXPECT_EQ(a.monitor.recovery_threshold, d.monitor.recovery_threshold);
    EXPECT_EQ(a.monitor.recovery_hold_samples, d.monitor.recovery_hold_samples);
    EXPECT_EQ(a.fusion, d.fusion);
    EXPECT_EQ(a.exclude_flagged, d.exclude_flagged);
    EXPECT_EQ(a.s_floor, d.s_floor);
    EXPECT_EQ(a.windowed_covariance, d.windowed_covariance);
    EXPECT_EQ(a.model_failure_check, d.model_failure_check);
    expect_filter(a.filter, d.filter);
  };
  auto expect_filter = [](const KinematicFilterParams& a, const KinematicFilterParams& d) {
    EXPECT_EQ(a.gravity_mps2, d.gravity_mps2);
    EXPECT_EQ(a.integrator, d.integrator);
    EXPECT_EQ(a.lever_arm_correction, d.lever_arm_correction);
    EXPECT_EQ(a.rate_derivative_samples, d.rate_derivative_samples);
    EXPECT_EQ(a.lag_compensation, d.lag_compensation);
    EXPECT_EQ(a.vane_rate_correction, d.vane_rate_correction);
    EXPECT_EQ(a.initial_sigma_vtas_mps, d.initial_sigma_vtas_mps);
    EXPECT_EQ(a.initial_sigma_alpha_deg, d.initial_sigma_alpha_deg);
    EXPECT_EQ(a.initial_sigma_beta_deg, d.initial_sigma_beta_deg);
    EXPECT_EQ(a.initial_sigma_phi_deg, d.initial_sigma_phi_deg);
    EXPECT_EQ(a.initial_sigma_theta_deg, d.initial_sigma_theta_deg);
    EXPECT_EQ(a.min_airspeed_mps, d.min_airspeed_mps);
    EXPECT_EQ(a.model_error.enabled, d.model_error.enabled);
    EXPECT_EQ(a.model_error.lag_fraction, d.model_error.lag_fraction);
    EXPECT_EQ(a.model_error.gravity_error_mps2, d.model_error.gravity_error_mps2);
    EXPECT_EQ(a.model_error.earth_rotation, d.model_error.earth_rotation);
    EXPECT_EQ(a.model_error.earth_radius_m, d.model_error.earth_radius_m);
    EXPECT_EQ(a.model_error.turbulence, d.model_error.turbulence);
  };
  expect_kinematic_aekf(std::any_cast<const KinematicAekfParams&>(specs[0].params), KinematicAekfParams{},
                        expect_filter);
  {
    const auto& a = std::any_cast<const WindKinematicAekfParams&>(specs[4].params);
    const WindKinematicAekfParams d;
    expect_kinematic_aekf(a.fdi, d.fdi, expect_filter);
    EXPECT_EQ(a.wind.vertical_gradient_per_s, d.wind.vertical_gradient_per_s);
    EXPECT_EQ(a.wind.horizontal_gradient_per_s, d.wind.horizontal_gradient_per_s);
    EXPECT_EQ(a.wind.initial_sigma_wind_mps, d.wind.initial_sigma_wind_mps);
    EXPECT_EQ(a.wind.initial_sigma_psi_deg, d.wind.initial_sigma_psi_deg);
    EXPECT_EQ(a.lift.enabled, d.lift.enabled);
    EXPECT_EQ(a.lift.bias_sigma, d.lift.bias_sigma);
    EXPECT_EQ(a.lift.bias_tau_s, d.lift.bias_tau_s);
    EXPECT_EQ(a.lift.manoeuvre_time_s, d.lift.manoeuvre_time_s);
    EXPECT_EQ(a.lift.lag_chords, d.lift.lag_chords);
    EXPECT_EQ(a.lift.min_dynamic_pressure_Pa, d.lift.min_dynamic_pressure_Pa);
  }
  {
    const auto& a = std::any_cast<const EkfChi2Params&>(specs[1].params);
    const EkfChi2Params d;
    EXPECT_EQ(a.window_samples, d.window_samples);
    EXPECT_EQ(a.false_alarm_probability, d.false_alarm_probability);
    EXPECT_EQ(a.confirm_samples, d.confirm_samples);
    EXPECT_EQ(a.readmit, d.readmit);
    EXPECT_EQ(a.recovery_hold_samples, d.recovery_hold_samples);
    EXPECT_EQ(a.exclude_flagged, d.exclude_flagged);
    expect_filter(a.filter, d.filter);
  }
  {
    const auto& a = std::any_cast<const TriplexVoterParams&>(specs[2].params);
    const TriplexVoterParams d;
    EXPECT_EQ(a.angle_threshold_rad, d.angle_threshold_rad);
    EXPECT_EQ(a.speed_threshold_mps, d.speed_threshold_mps);
    EXPECT_EQ(a.confirm_samples, d.confirm_samples);
    EXPECT_EQ(a.readmit, d.readmit);
    EXPECT_EQ(a.recovery_threshold, d.recovery_threshold);
    EXPECT_EQ(a.recovery_hold_samples, d.recovery_hold_samples);
  }
  {
    const auto& a = std::any_cast<const AirdataAekfParams&>(specs[3].params);
    const AirdataAekfParams d;
    EXPECT_EQ(a.gravity_mps2, d.gravity_mps2);
    EXPECT_EQ(a.turbulence, d.turbulence);
    EXPECT_EQ(a.wind_vertical_gradient_per_s, d.wind_vertical_gradient_per_s);
    EXPECT_EQ(a.wind_horizontal_gradient_per_s, d.wind_horizontal_gradient_per_s);
    EXPECT_EQ(a.lag_fraction, d.lag_fraction);
    EXPECT_EQ(a.b_cl_tau_s, d.b_cl_tau_s);
    EXPECT_EQ(a.b_cl_sigma, d.b_cl_sigma);
    EXPECT_EQ(a.delta_isa_change_K, d.delta_isa_change_K);
    EXPECT_EQ(a.z_c_change_m, d.z_c_change_m);
    EXPECT_EQ(a.atmosphere_change_s, d.atmosphere_change_s);
    EXPECT_EQ(a.lever_arm_correction, d.lever_arm_correction);
    EXPECT_EQ(a.rate_derivative_samples, d.rate_derivative_samples);
    EXPECT_EQ(a.vane_rate_correction, d.vane_rate_correction);
    EXPECT_EQ(a.use_beta, d.use_beta);
    EXPECT_EQ(a.min_airspeed_mps, d.min_airspeed_mps);
    EXPECT_EQ(a.initial_sigma_wind_mps, d.initial_sigma_wind_mps);
    EXPECT_EQ(a.initial_sigma_delta_isa_K, d.initial_sigma_delta_isa_K);
    EXPECT_EQ(a.initial_sigma_z_c_m, d.initial_sigma_z_c_m);
    EXPECT_EQ(a.reinflate_on_exclusion, d.reinflate_on_exclusion);
    EXPECT_EQ(a.fdi.enabled, d.fdi.enabled);
    EXPECT_EQ(a.fdi.probes.isolate_by_own_signal, d.fdi.probes.isolate_by_own_signal);
  }
  // Every type of the registry is in the file, and each builds on the default sensor suite.
  const SensorErrorBudget budget = error_budget(SensorSuiteSpec{}, SensorGeometry{}, 100.0);
  const AircraftParams aircraft = load_aircraft_file(test::source_path("scenarios/aircraft/b747.yaml"));
  std::set<std::string> types;
  for (const auto& s : specs) {
    types.insert(s.type);
    const auto e = build_estimator(s, {budget, aircraft});
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(e->type(), s.type);
  }
  EXPECT_EQ(types.size(), estimator_types().size());
}

// scenarios/estimators/van-eykeren-chu.yaml (make run's campaign) holds Van Eykeren & Chu's three estimators with
// nothing but their types and names: the defaults, which default.yaml writes out (test above).
TEST(EstimatorFiles, VanEykerenChuFileHoldsThePapersThreeEstimatorsAtTheirDefaults) {
  const std::string path = test::source_path("scenarios/estimators/van-eykeren-chu.yaml");
  const auto specs = load_estimator_file(path);
  const auto defaults = load_estimator_file(test::source_path("scenarios/estimators/default.yaml"));
  ASSERT_EQ(specs.size(), 3u);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    EXPECT_EQ(specs[i].type, defaults[i].type);
    EXPECT_EQ(specs[i].name, defaults[i].name);
  }
  const YAML::Node root = YAML::LoadFile(path);
  for (const YAML::Node& e : root["estimators"]) {
    EXPECT_EQ(e.size(), 2u);
    EXPECT_TRUE(e["type"] && e["name"]);
  }
}

// scenarios/estimators/envelope.yaml (the envelope campaign's) holds default.yaml's estimators by type
// and name, and the wind-aware AEKF once more without its lift reference.
TEST(EstimatorFiles, EnvelopeFileHoldsTheDefaultEstimatorsAndTheWindAekfWithoutItsLiftReference) {
  const auto specs = load_estimator_file(test::source_path("scenarios/estimators/envelope.yaml"));
  const auto defaults = load_estimator_file(test::source_path("scenarios/estimators/default.yaml"));
  ASSERT_EQ(specs.size(), defaults.size() + 1);
  for (std::size_t i = 0; i < defaults.size(); ++i) {
    EXPECT_EQ(specs[i].type, defaults[i].type);
    EXPECT_EQ(specs[i].name, defaults[i].name);
  }
  EXPECT_EQ(specs.back().type, "wind_kinematic_aekf");
  const auto& p = std::any_cast<const WindKinematicAekfParams&>(specs.back().params);
  EXPECT_FALSE(p.lift.enabled);
  EXPECT_TRUE(std::any_cast<const WindKinematicAekfParams&>(specs[4].params).lift.enabled);
}

// Keys reach the params with their units converted, and an omitted name is the type.
TEST(EstimatorFiles, KeysReachTheParamsInSIUnits) {
  const fs::path dir = fs::temp_directory_path() / ("fdibench-estimator-file-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "tuned.yaml";
  {
    std::ofstream out(file);
    out << "estimators:\n"
           "  - {type: triplex_voter, threshold_deg: 2, threshold_mps: 7.5, confirm_samples: 26,\n"
           "     readmit: true, recovery_threshold: 0.4, recovery_hold_samples: 301}\n"
           "  - {type: triplex_voter, name: voter-rad, threshold_rad: 0.05}\n"
           "  - {type: kinematic_aekf, window: 50, threshold: 8, confirm_samples: 3, readmit: true,\n"
           "     recovery_threshold: 1.5, recovery_hold_samples: 33, fusion: separate_measurements,\n"
           "     filter: {integrator: rk4, model_error: {turbulence: moderate}}}\n"
           "  - {type: ekf_chi2, window: 20, false_alarm_probability: 0.01, readmit: true,\n"
           "     recovery_hold_samples: 17}\n";
  }
  const auto specs = load_estimator_file(file.string());
  fs::remove_all(dir);
  ASSERT_EQ(specs.size(), 4u);
  EXPECT_EQ(specs[0].name, "triplex_voter");
  const auto& v = std::any_cast<const TriplexVoterParams&>(specs[0].params);
  EXPECT_DOUBLE_EQ(v.angle_threshold_rad, 2.0 * 3.14159265358979323846 / 180.0);
  EXPECT_EQ(v.speed_threshold_mps, 7.5);
  EXPECT_EQ(v.confirm_samples, 26);
  EXPECT_TRUE(v.readmit);
  EXPECT_EQ(v.recovery_threshold, 0.4);
  EXPECT_EQ(v.recovery_hold_samples, 301);
  EXPECT_EQ(specs[1].name, "voter-rad");
  EXPECT_EQ(std::any_cast<const TriplexVoterParams&>(specs[1].params).angle_threshold_rad, 0.05);
  const auto& a = std::any_cast<const KinematicAekfParams&>(specs[2].params);
  EXPECT_EQ(a.window_samples, 50);
  EXPECT_EQ(a.monitor.threshold, 8.0);
  EXPECT_EQ(a.monitor.confirm_samples, 3);
  EXPECT_TRUE(a.monitor.readmit);
  EXPECT_EQ(a.monitor.recovery_threshold, 1.5);
  EXPECT_EQ(a.monitor.recovery_hold_samples, 33);
  EXPECT_EQ(a.fusion, FusionMode::separate_measurements);
  EXPECT_EQ(a.filter.integrator, KinematicIntegrator::rk4);
  EXPECT_EQ(a.filter.model_error.turbulence, TurbulenceIntensity::moderate);
  const auto& c = std::any_cast<const EkfChi2Params&>(specs[3].params);
  EXPECT_EQ(c.window_samples, 20);
  EXPECT_EQ(c.false_alarm_probability, 0.01);
  EXPECT_TRUE(c.readmit);
  EXPECT_EQ(c.recovery_hold_samples, 17);
}

}  // namespace estimator_file_errors_test
}  // namespace fdi
