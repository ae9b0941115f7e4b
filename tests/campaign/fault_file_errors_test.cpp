// Fault files: every bad file in tests/data/bad-faults/ is refused with the exact message a user
// reads (file:line:column: key.path: what was expected), and every shipped fault scenario loads
// with its values in SI (or in % of range, for the injector to resolve).
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "fdi/config/fault_file.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/faults/fault_injector.hpp"
#include "fdi/parsing/config_error.hpp"
#include "test_support.hpp"

namespace fdi {
namespace fault_file_errors_test {

namespace fs = std::filesystem;

struct BadFaultFile {
  std::string file;      // under tests/data/bad-faults/
  std::string expected;  // the message after the file name: ":line:column: key.path: message"
};

void PrintTo(const BadFaultFile& c, std::ostream* os) { *os << c.file; }

std::string bad_path(const std::string& name) { return test::data_path("bad-faults/" + name); }

std::string load_error(const std::string& path) {
  try {
    load_fault_file(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(loaded without an error)";
}

const std::vector<BadFaultFile>& bad_files() {
  static const std::vector<BadFaultFile> cases = {
      // Keys: unknown ones with the nearest valid key; a misspelt required key is reported as
      // missing (required keys are read before the unknown ones are looked for), asking about the
      // key not read yet that is a typo of it.
      {"key_typo.yaml", ":4:79: faults[0].end: unknown key 'end'; did you mean 'end_s'?"},
      {"onset_misspelt.yaml",
       ":4:5: faults[0]: missing key 'onset_s' (expected a number >= 0); is 'onset' on line 4 a misspelling of it?"},
      {"type_misspelt.yaml",
       ":4:42: faults[0].type: expected one of oscillation, runaway, extra_noise, bias, drift, "
       "stuck, spikes, intermittent, loss, scale_factor, found 'biass'; did you mean 'bias'?"},
      // Words and sensors.
      {"unknown_type.yaml",
       ":4:42: faults[0].type: expected one of oscillation, runaway, extra_noise, bias, drift, "
       "stuck, spikes, intermittent, loss, scale_factor, found 'wobble'"},
      {"unknown_channel.yaml",
       ":4:15: faults[0].channel: expected one of alpha, beta, ps, pt, tt, vtas, cas, mach, "
       "fx, fy, fz, p, q, r, phi, theta, psi, gps_vn, gps_ve, gps_vd, gps_h, eng_ps, eng_mach, "
       "eng_tt, found 'aoa'"},
      {"sensor_out_of_range.yaml",
       ":4:35: faults[0].sensors[1]: expected a sensor number 1, 2 or 3, found '4'"},
      {"sensor_twice.yaml", ":4:35: faults[0].sensors[1]: sensor 2 is listed twice"},
      {"single_sensor_channel.yaml",
       ":4:28: faults[0].sensors[0]: channel q has one sensor: expected 1, found '2'"},
      {"missing_sensors.yaml", ":4:5: faults[0]: missing key 'sensors' (expected a sequence)"},
      {"empty_sensors.yaml", ":4:31: faults[0].sensors: expected at least one sensor"},
      {"sensors_not_sequence.yaml", ":4:31: faults[0].sensors: expected a sequence, found '1'"},
      {"common_one_sensor.yaml",
       ":4:44: faults[0].common: 'common' applies to a fault on two or more sensors"},
      // Timing.
      {"end_before_onset.yaml",
       ":4:86: faults[0].end_s: expected an end after the onset (30 s), found 20"},
      {"residual_without_end.yaml",
       ":5:25: faults[0].residual_bias_hPa: a residual bias is left after a recovery: it needs "
       "end_s"},
      // Units: one per magnitude, one family per fault, only the channel's own.
      {"mixed_units.yaml",
       ":5:25: faults[0].residual_bias_deg: give every magnitude of a fault in % of range or "
       "every one in a physical unit, not both (found residual_bias_deg after "
       "amplitude_pct_range)"},
      {"mixed_pct_units.yaml",
       ":5:29: faults[0].residual_bias_pct_max: give every % magnitude of a fault in the same "
       "unit, pct_range or pct_max (found residual_bias_pct_max after amplitude_pct_range)"},
      {"two_units.yaml",
       ":4:81: faults[0].amplitude_rad: give only one of amplitude_deg, amplitude_rad, "
       "amplitude_pct_range, amplitude_pct_max, found amplitude_deg, amplitude_rad"},
      {"missing_amplitude.yaml",
       ":4:5: faults[0]: expected one of the keys amplitude_deg, amplitude_rad, "
       "amplitude_pct_range, amplitude_pct_max, found none"},
      {"unit_of_another_channel.yaml",
       ":4:60: faults[0].amplitude_deg: 'deg' is not a unit of channel ps; expected one of "
       "amplitude_Pa, amplitude_hPa, amplitude_pct_range, amplitude_pct_max"},
      // The parameters of each type.
      {"key_of_another_type.yaml",
       ":4:77: faults[0].frequency_hz: unknown key 'frequency_hz'; valid keys: channel, "
       "common, end_s, onset_s, rate_deg_per_s, rate_pct_max_per_s, rate_pct_range_per_s, "
       "rate_rad_per_s, residual_bias_deg, residual_bias_pct_max, residual_bias_pct_range, "
       "residual_bias_rad, saturate, sensors, stream, type"},
      {"negative_sigma.yaml", ":4:66: faults[0].sigma_deg: expected a number > 0, found -1"},
      {"zero_frequency.yaml",
       ":4:87: faults[0].frequency_hz: expected a number in (0, 1000], found 0"},
      {"bad_mode.yaml", ":5:12: faults[0].mode: expected one of liquid, solid, found 'gas'"},
      {"zero_rate.yaml", ":4:67: faults[0].rate_deg_per_s: expected a non-zero value, found 0"},
      {"saturate_not_boolean.yaml",
       ":4:80: faults[0].saturate: expected true or false, found 'yes'"},
      {"spike_min_above_max.yaml",
       ":5:25: faults[0].amplitude_min_deg: expected the smallest spike at most amplitude_deg "
       "(10), found 20"},
      {"scale_of_one.yaml", ":4:62: faults[0].scale: a scale factor of 1 is no fault"},
      {"stuck_in_pct.yaml",
       ":4:69: faults[0].stuck_at_pct_range: a stuck value is a level, not a magnitude: give "
       "it in the channel's unit"},
      // The case.
      {"fault_free_with_detection_time.yaml",
       ":2:23: max_detection_time_s: a fault-free case (faults: []) has no maximal detection "
       "time"},
      {"missing_detection_time.yaml",
       ":1:1: missing key 'max_detection_time_s' (expected a number > 0)"},
      {"missing_name.yaml", ":1:1: missing key 'name' (expected a string)"},
      {"faults_not_sequence.yaml", ":4:3: faults: expected a sequence, found a mapping"},
      {"negative_onset.yaml", ":4:57: faults[0].onset_s: expected a number >= 0, found -1"},
      {"intermittent_without_off.yaml",
       ":4:5: faults[0]: missing key 'off_s' (expected a number > 0)"},
  };
  return cases;
}

class BadFaultFileTest : public ::testing::TestWithParam<BadFaultFile> {};

TEST_P(BadFaultFileTest, IsRefusedWithTheExactMessage) {
  const BadFaultFile& c = GetParam();
  EXPECT_EQ(load_error(bad_path(c.file)), bad_path(c.file) + c.expected);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadFaultFileTest, ::testing::ValuesIn(bad_files()),
                         [](const ::testing::TestParamInfo<BadFaultFile>& info) {
                           std::string name = fs::path(info.param.file).stem().string();
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

// A bad file added to the corpus without a case here would never be checked.
TEST(BadFaultFileCorpus, EveryFileHasACase) {
  std::set<std::string> listed;
  for (const auto& c : bad_files()) listed.insert(c.file);
  std::set<std::string> on_disk;
  for (const auto& entry : fs::directory_iterator(test::data_path("bad-faults")))
    on_disk.insert(entry.path().filename().string());
  EXPECT_EQ(on_disk, listed);
}

// Every shipped fault scenario loads and is a valid case.
TEST(ShippedFaultScenarios, EveryFileLoads) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(test::source_path("scenarios/faults"))) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().filename().string());
    ++files;
    FaultCase c;
    ASSERT_NO_THROW(c = load_fault_file(entry.path().string()));
    std::string why;
    EXPECT_TRUE(c.is_valid(&why)) << why;
    EXPECT_FALSE(c.name.empty());
    // A run can be built from it: % units resolve, saturating runaways have their limits.
    ChannelRanges ranges{};
    for (auto& r : ranges) r = {-1.0, 1.0};
    EXPECT_NO_THROW(FaultInjector(c, ranges, 1));
  }
  EXPECT_GE(files, 6 + 1 + 5 + 1);  // Van Eykeren & Chu Table 1, Alcalay et al., the incidents, fault-free
}

FaultCase shipped(const std::string& name) {
  return load_fault_file(test::source_path("scenarios/faults/" + name));
}

// Van Eykeren & Chu Table 1, numbered as in the table.
TEST(ShippedFaultScenarios, VanEykerenChuTableOne) {
  struct Row {
    FaultType type;
    int sensors;
    double magnitude;  // % of alpha_max (per second for the runaways)
  };
  const Row table[] = {{FaultType::oscillation, 1, 4},  {FaultType::oscillation, 2, 11},
                       {FaultType::runaway, 2, 9},      {FaultType::runaway, 2, 33},
                       {FaultType::extra_noise, 1, 2},  {FaultType::extra_noise, 2, 14}};
  for (int i = 0; i < 6; ++i) {
    SCOPED_TRACE("case " + std::to_string(i + 1));
    const FaultCase c = shipped("van-eykeren-chu-case-" + std::to_string(i + 1) + ".yaml");
    ASSERT_EQ(c.faults.size(), 1u);
    const FaultSpec& f = c.faults[0];
    EXPECT_EQ(f.channel, Channel::alpha);
    EXPECT_EQ(f.type, table[i].type);
    EXPECT_EQ(f.affected_sensor_count(), table[i].sensors);
    EXPECT_EQ(f.unit, FaultUnit::pct_max);  // kept in %: the injector knows the range
    const double m = f.type == FaultType::runaway ? f.rate
                     : f.type == FaultType::extra_noise ? f.sigma
                                                        : f.amplitude;
    EXPECT_DOUBLE_EQ(m, table[i].magnitude);
    EXPECT_DOUBLE_EQ(f.onset_s, 30.0);
    EXPECT_FALSE(f.end_s.has_value());
    EXPECT_DOUBLE_EQ(c.max_detection_time_s, table[i].sensors == 1 ? 80.0 : 4.0);
  }
  const FaultSpec osc = shipped("van-eykeren-chu-case-2.yaml").faults[0];
  EXPECT_DOUBLE_EQ(osc.frequency_hz, 1.0);
  EXPECT_FALSE(osc.solid);
  EXPECT_TRUE(osc.common);
  EXPECT_TRUE(shipped("van-eykeren-chu-case-4.yaml").faults[0].saturate);
  EXPECT_FALSE(shipped("van-eykeren-chu-case-6.yaml").faults[0].common);
}

// Alcalay et al. section 4, converted to SI: mbar (hPa) -> Pa; times 80 s earlier (the paper's take-off
// at 80 s, ours at 0). The default reads the slopes per minute, the literal file per second.
TEST(ShippedFaultScenarios, AlcalayPressureFaultsPerMinute) {
  const FaultCase c = shipped("alcalay-pressure-faults.yaml");
  ASSERT_EQ(c.faults.size(), 2u);
  EXPECT_DOUBLE_EQ(c.faults[0].rate, 100.0);        // 60 mbar/min
  EXPECT_DOUBLE_EQ(c.faults[1].rate, 10000.0 / 60);  // 100 mbar/min
  EXPECT_DOUBLE_EQ(c.faults[0].onset_s, 35.0);
  EXPECT_DOUBLE_EQ(c.faults[1].onset_s, 170.0);
  ASSERT_TRUE(c.faults[1].end_s.has_value());
  EXPECT_DOUBLE_EQ(*c.faults[1].end_s, 2035.0);
  EXPECT_DOUBLE_EQ(c.faults[1].residual_bias, 100.0);
  EXPECT_DOUBLE_EQ(c.max_detection_time_s, 30.0);
}

TEST(ShippedFaultScenarios, AlcalayPressureFaultsLiteral) {
  const FaultCase c = shipped("alcalay-pressure-faults-literal.yaml");
  ASSERT_EQ(c.faults.size(), 2u);
  const FaultSpec& ps = c.faults[0];
  EXPECT_EQ(ps.channel, Channel::ps);
  EXPECT_EQ(ps.type, FaultType::drift);
  EXPECT_EQ(ps.sensors, (std::array<bool, 3>{true, true, false}));
  EXPECT_TRUE(ps.common);
  EXPECT_EQ(ps.unit, FaultUnit::si);
  EXPECT_DOUBLE_EQ(ps.rate, 6000.0);  // 60 mbar/s
  EXPECT_DOUBLE_EQ(ps.onset_s, 35.0);
  const FaultSpec& pt = c.faults[1];
  EXPECT_EQ(pt.channel, Channel::pt);
  EXPECT_EQ(pt.sensors, (std::array<bool, 3>{true, true, true}));
  EXPECT_DOUBLE_EQ(pt.rate, 10000.0);  // 100 mbar/s
  EXPECT_DOUBLE_EQ(pt.onset_s, 170.0);
  ASSERT_TRUE(pt.end_s.has_value());
  EXPECT_DOUBLE_EQ(*pt.end_s, 2035.0);
  EXPECT_DOUBLE_EQ(pt.residual_bias, 100.0);
}

TEST(ShippedFaultScenarios, IncidentsInSi) {
  const FaultCase lh = shipped("incident-lufthansa-1829.yaml");
  ASSERT_EQ(lh.faults.size(), 2u);
  EXPECT_EQ(lh.faults[0].type, FaultType::stuck);
  EXPECT_DOUBLE_EQ(*lh.faults[0].stuck_value, 4.2 * kDegToRad);
  EXPECT_DOUBLE_EQ(*lh.faults[1].stuck_value, 4.6 * kDegToRad);
  EXPECT_DOUBLE_EQ(lh.faults[1].onset_s - lh.faults[0].onset_s, 60.0);  // "a minute later"

  const FaultCase qf = shipped("incident-qantas-72.yaml");
  ASSERT_EQ(qf.faults.size(), 4u);
  for (const FaultSpec& f : qf.faults) {
    EXPECT_EQ(f.type, FaultType::spikes);
    EXPECT_EQ(f.stream, "qantas-72-adiru-1");  // one unit: the same instants on every output
    EXPECT_DOUBLE_EQ(f.spike_rate_hz, 1.0 / 1.2);
    EXPECT_DOUBLE_EQ(f.spike_amplitude_min, 0.1 * f.amplitude);
    EXPECT_EQ(f.sensors, (std::array<bool, 3>{true, false, false}));
  }
  EXPECT_DOUBLE_EQ(qf.faults[0].amplitude, 48.0 * kDegToRad);
  EXPECT_DOUBLE_EQ(qf.faults[1].amplitude, 0.128);  // Mach: no unit

  const FaultCase af = shipped("incident-af447.yaml");
  ASSERT_EQ(af.faults.size(), 2u);
  EXPECT_DOUBLE_EQ(af.faults[0].amplitude, -12200.0);
  EXPECT_DOUBLE_EQ(*af.faults[0].end_s - af.faults[0].onset_s, 29.0);
  EXPECT_DOUBLE_EQ(*af.faults[1].end_s - *af.faults[0].end_s, 13.0);

  const FaultCase ap = shipped("incident-aeroperu-603.yaml");
  ASSERT_EQ(ap.faults.size(), 1u);
  EXPECT_EQ(ap.faults[0].sensors, (std::array<bool, 3>{true, true, true}));
  EXPECT_FALSE(ap.faults[0].stuck_value.has_value());  // at the value at onset

  const FaultCase bg = shipped("incident-birgenair-301.yaml");
  ASSERT_EQ(bg.faults.size(), 1u);
  EXPECT_EQ(bg.faults[0].channel, Channel::pt);
  EXPECT_EQ(bg.faults[0].affected_sensor_count(), 1);
}

TEST(ShippedFaultScenarios, FaultFreeIsEmpty) {
  const FaultCase c = shipped("fault-free.yaml");
  EXPECT_EQ(c.name, "fault-free");
  EXPECT_TRUE(c.faults.empty());
  EXPECT_DOUBLE_EQ(c.max_detection_time_s, 0.0);
}

}  // namespace fault_file_errors_test
}  // namespace fdi
