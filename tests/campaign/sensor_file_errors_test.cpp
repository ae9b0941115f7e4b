// Sensor files: every bad file in tests/data/bad-sensors/ is refused with the exact message a user
// reads (file:line:column: key.path: what was expected), and the shipped default.yaml loads to the
// built-in defaults, every number converted from the unit its key names.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "fdi/config/sensor_file.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/parsing/config_error.hpp"
#include "test_support.hpp"

namespace fdi {
namespace sensor_file_errors_test {

namespace fs = std::filesystem;

struct BadSensorFile {
  std::string file;      // under tests/data/bad-sensors/
  std::string expected;  // the message after the file name: ":line:column: key.path: message"
};

void PrintTo(const BadSensorFile& c, std::ostream* os) { *os << c.file; }

std::string bad_path(const std::string& name) { return test::data_path("bad-sensors/" + name); }

std::string load_error(const BadSensorFile& c) {
  try {
    load_sensor_file(bad_path(c.file));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(loaded without an error)";
}

const std::vector<BadSensorFile>& bad_files() {
  static const std::vector<BadSensorFile> cases = {
      // Unknown keys: the nearest valid key when one is close.
      {"top_level_key_typo.yaml", ":3:1: air_dta: unknown key 'air_dta'; did you mean 'air_data'?"},
      {"nested_key_typo.yaml",
       ":2:23: iru.gyro.noise_sigma_dsp: unknown key 'noise_sigma_dsp'; did you mean "
       "'noise_sigma_dps'?"},
      // The unit is part of the key: a wrong unit is an unknown key, with the right one offered.
      {"unit_suffix_wrong.yaml",
       ":3:11: air_data.alpha.noise_sigma_rad: unknown key 'noise_sigma_rad'; did you mean "
       "'noise_sigma_deg'?"},
      {"mach_with_unit.yaml",
       ":3:10: engine.mach.noise_sigma_mps: unknown key 'noise_sigma_mps'; did you mean "
       "'noise_sigma'?"},
      // Wrong types and values.
      {"negative_noise.yaml",
       ":2:24: air_data.ps.noise_sigma_Pa: expected a number >= 0, found -5"},
      {"zero_rate.yaml", ":2:17: air_data.tt.rate_hz: expected a number > 0, found 0"},
      {"rate_is_text.yaml", ":2:23: gps.velocity.rate_hz: expected a number > 0, found 'fast'"},
      {"scale_sigma_too_large.yaml",
       ":2:24: air_data.alpha.scale_sigma: expected a number in [0, 0.5], found 5"},
      {"channel_not_a_mapping.yaml", ":2:7: air_data.ps: expected a mapping, found '5'"},
      {"range_as_sequence.yaml",
       ":3:15: air_data.pt.range_Pa: expected a mapping, found a sequence"},
      {"range_missing_max.yaml", ":3:14: engine.tt.range_K: missing key 'max' (expected a number)"},
      {"range_min_above_max.yaml",
       ":3:31: air_data.alpha.range_deg.max: expected max > min, found min 30 and max -30"},
      {"recovery_factor_above_one.yaml",
       ":2:25: air_data.tt.recovery_factor: expected a number in (0, 1], found 1.2"},
      {"calibration_factor_zero.yaml",
       ":3:27: air_data.beta.calibration.factor: expected a number in (0, 10], found 0"},
      // Combinations the pipeline cannot run.
      {"gauss_markov_without_tau.yaml",
       ":2:40: gps.altitude.gm_tau_s: a Gauss-Markov bias (gm_sigma_m > 0) needs a correlation "
       "time gm_tau_s > 0"},
      {"gauss_markov_tau_missing.yaml",
       ":2:7: air_data.ps: a Gauss-Markov bias (gm_sigma_Pa > 0) needs a correlation time "
       "gm_tau_s > 0"},
      {"delay_too_long.yaml",
       ":2:33: air_data.alpha.delay_s: a delay of 5 s is 80 samples at 16 Hz; at most 64 are held"},
      {"iru_rates_differ.yaml",
       ":4:9: iru.gyro: the accelerometers (50 Hz) and the gyros (100 Hz) of one IRU sample "
       "together: give both the same rate_hz"},
      // Files that are not a sensor mapping.
      {"yaml_syntax_error.yaml", ":3:7: YAML syntax error: end of map flow not found"},
      {"top_level_sequence.yaml",
       ":1:1: expected a mapping at the top of the file, found a sequence"},
      {"duplicate_key.yaml", ":3:3: air_data.ps: duplicate key (first given on line 2)"},
  };
  return cases;
}

class BadSensorFileTest : public ::testing::TestWithParam<BadSensorFile> {};

TEST_P(BadSensorFileTest, IsRefusedWithTheExactMessage) {
  const BadSensorFile& c = GetParam();
  EXPECT_EQ(load_error(c), bad_path(c.file) + c.expected);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadSensorFileTest, ::testing::ValuesIn(bad_files()),
                         [](const ::testing::TestParamInfo<BadSensorFile>& info) {
                           std::string name = fs::path(info.param.file).stem().string();
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

TEST(BadSensorFileCorpus, EveryFileHasACase) {
  std::set<std::string> listed;
  for (const auto& c : bad_files()) listed.insert(c.file);
  EXPECT_EQ(listed.size(), bad_files().size()) << "a file is listed twice";
  for (const auto& entry : fs::directory_iterator(test::data_path("bad-sensors")))
    EXPECT_TRUE(listed.count(entry.path().filename().string()))
        << entry.path().filename() << " has no expected message in bad_files()";
}

void expect_same(const ChannelSpec& a, const ChannelSpec& b, const std::string& what) {
  EXPECT_DOUBLE_EQ(a.rate_hz, b.rate_hz) << what;
  EXPECT_DOUBLE_EQ(a.scale_sigma, b.scale_sigma) << what;
  EXPECT_DOUBLE_EQ(a.bias_sigma, b.bias_sigma) << what;
  EXPECT_DOUBLE_EQ(a.gm_sigma, b.gm_sigma) << what;
  EXPECT_DOUBLE_EQ(a.gm_tau_s, b.gm_tau_s) << what;
  EXPECT_DOUBLE_EQ(a.noise_sigma, b.noise_sigma) << what;
  EXPECT_DOUBLE_EQ(a.lag_s, b.lag_s) << what;
  EXPECT_DOUBLE_EQ(a.delay_s, b.delay_s) << what;
  EXPECT_DOUBLE_EQ(a.quantum, b.quantum) << what;
  EXPECT_DOUBLE_EQ(a.range.min, b.range.min) << what;
  EXPECT_DOUBLE_EQ(a.range.max, b.range.max) << what;
}

// default.yaml documents the built-in defaults: the two must agree number for number.
TEST(ShippedSensorFile, DefaultYamlIsTheBuiltInSuite) {
  const SensorSuiteSpec file = load_sensor_file(test::source_path("scenarios/sensors/default.yaml"));
  const SensorSuiteSpec builtin;
  for (int i = 0; i < kChannelCount; ++i) {
    const Channel c = static_cast<Channel>(i);
    expect_same(file.channel(c), builtin.channel(c), std::string(channel_name(c)));
  }
  EXPECT_DOUBLE_EQ(file.iru.misalignment_sigma_rad, builtin.iru.misalignment_sigma_rad);
  EXPECT_EQ(file.air_data.tat_recovery_factor, builtin.air_data.tat_recovery_factor);
  EXPECT_EQ(file.air_data.alpha_calibration.factor, builtin.air_data.alpha_calibration.factor);
  EXPECT_EQ(file.air_data.beta_calibration.offset_rad, builtin.air_data.beta_calibration.offset_rad);
}

// Units named in the keys are converted; what a file does not state keeps its default.
TEST(SensorFile, ConvertsUnitsAndKeepsTheRest) {
  const fs::path dir = fs::temp_directory_path() / ("fdibench-sensor-file-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / "s.yaml";
  {
    std::ofstream out(p);
    out << "iru:\n  gyro: {noise_sigma_dps: 0.02, rate_hz: 100}\n  accelerometer: {rate_hz: 100}\n"
           "  misalignment_sigma_deg: 0.1\n"
           "air_data:\n  alpha: {range_deg: {min: -10, max: 40}, calibration: {factor: 1.1, offset_deg: 0.5}}\n"
           "  tt: {recovery_factor: 0.98, lag_s: 0}\n  mach: {quantum: 0.001}\n";
  }
  const SensorSuiteSpec s = load_sensor_file(p.string());
  fs::remove_all(dir);
  const SensorSuiteSpec d;
  EXPECT_DOUBLE_EQ(s.iru.gyro.noise_sigma, 0.02 * kDegToRad);
  EXPECT_EQ(s.iru.gyro.rate_hz, 100.0);
  EXPECT_EQ(s.iru.gyro.bias_sigma, d.iru.gyro.bias_sigma);
  EXPECT_DOUBLE_EQ(s.iru.misalignment_sigma_rad, 0.1 * kDegToRad);
  EXPECT_DOUBLE_EQ(s.air_data.alpha.range.min, -10.0 * kDegToRad);
  EXPECT_DOUBLE_EQ(s.air_data.alpha.range.max, 40.0 * kDegToRad);
  EXPECT_EQ(s.air_data.alpha.noise_sigma, d.air_data.alpha.noise_sigma);
  EXPECT_EQ(s.air_data.alpha_calibration.factor, 1.1);
  EXPECT_DOUBLE_EQ(s.air_data.alpha_calibration.offset_rad, 0.5 * kDegToRad);
  EXPECT_EQ(s.air_data.tat_recovery_factor, 0.98);
  EXPECT_EQ(s.air_data.tt.lag_s, 0.0);
  EXPECT_EQ(s.air_data.mach.quantum, 0.001);
  EXPECT_EQ(s.gps.altitude.gm_sigma, d.gps.altitude.gm_sigma);
}

}  // namespace sensor_file_errors_test
}  // namespace fdi
