// Climbs at a throttle with a speed schedule (manoeuvre_file.cpp): every bad file in
// tests/data/bad-climb/ is refused before anything runs, with the exact message a user reads
// (file:line:column: key.path: what was expected), and the shipped lift-off-to-cruise flight
// loads with its values intact (units converted, nothing dropped).
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <ostream>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "fdi/config/flight_file.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/parsing/config_error.hpp"
#include "test_support.hpp"

namespace fdi {
namespace climb_file_errors_test {

namespace fs = std::filesystem;

struct BadClimbCase {
  std::string file;      // under tests/data/bad-climb/
  std::string expected;  // the message after the file name: ":line:column: key.path: message"
};

void PrintTo(const BadClimbCase& c, std::ostream* os) { *os << c.file; }

std::string bad_path(const std::string& name) { return test::data_path("bad-climb/" + name); }

std::string load_error(const BadClimbCase& c) {
  try {
    prepare_flight(load_flight_file(bad_path(c.file)));  // as `fdibench simulate` does
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(loaded without an error)";
}

const std::vector<BadClimbCase>& bad_files() {
  static const std::vector<BadClimbCase> cases = {
      // How to climb: one way, at a throttle the engines have.
      {"climb_throttle_and_gamma.yaml",
       ":10:15: manoeuvres[0].throttle: give only one of gamma_deg, vertical_speed_mps, throttle"},
      {"climb_throttle_above_range.yaml", ":9:15: manoeuvres[0].throttle: expected a number in [0.03, 1], found 1.2"},
      {"climb_gamma_without_altitude_hold.yaml",
       ":7:11: manoeuvres[0].type: a climb needs the altitude hold (autopilot.altitude_hold: true): it captures "
       "the target"},
      {"climb_throttle_target_below.yaml",
       ":11:68: manoeuvres[1].target_altitude_ft: a climb at a throttle needs a target at or above the altitude "
       "held before it (9753.6 m), found 9448.8 m"},
      {"climb_capture_height_zero.yaml", ":5:53: autopilot.capture_height_m: expected a number > 0, found 0"},
      // The speed schedule: a list of speeds, each up to its ceiling but the last.
      {"climb_schedule_key_typo.yaml",
       ":11:5: manoeuvres[0].cas_shedule: unknown key 'cas_shedule'; did you mean 'cas_schedule'?"},
      {"climb_schedule_not_a_sequence.yaml",
       ":11:19: manoeuvres[0].cas_schedule: expected a sequence, found a mapping"},
      {"climb_schedule_empty.yaml", ":11:19: manoeuvres[0].cas_schedule: expected at least one speed"},
      {"climb_ceiling_missing.yaml",
       ":13:9: manoeuvres[0].cas_schedule[1]: missing key 'up_to_altitude_ft' (expected the altitude this speed "
       "holds up to; only the last speed has none)"},
      {"climb_last_speed_with_ceiling.yaml",
       ":13:42: manoeuvres[0].cas_schedule[1].up_to_altitude_ft: the last speed holds to the top of the climb: it "
       "takes no ceiling"},
      {"climb_accelerations_overlap.yaml",
       ":13:42: manoeuvres[0].cas_schedule[1].up_to_altitude_ft: expected a ceiling at least the acceleration "
       "height (609.6 m) above the previous one (457.2 m), found 762 m"},
      {"climb_cas_out_of_range.yaml",
       ":12:18: manoeuvres[0].cas_schedule[0].cas_kt: expected a number in [40, 400], found 600"},
      {"climb_cas_in_two_units.yaml",
       ":12:32: manoeuvres[0].cas_schedule[0].cas_mps: give only one of cas_kt, cas_mps, found cas_kt, cas_mps"},
      {"climb_mach_inside_a_speed.yaml",
       ":13:23: manoeuvres[0].cas_schedule[1].mach: unknown key 'mach'; valid keys: cas_kt, cas_mps, "
       "up_to_altitude_ft, up_to_altitude_m"},
      {"climb_mach_supersonic.yaml", ":13:11: manoeuvres[0].mach: expected a number in (0, 1), found 1.2"},
      {"climb_acceleration_without_speeds.yaml",
       ":12:29: manoeuvres[0].acceleration_height_ft: an acceleration height needs a cas_schedule of two or more "
       "speeds"},
  };
  return cases;
}

class BadClimbFile : public ::testing::TestWithParam<BadClimbCase> {};

TEST_P(BadClimbFile, IsRefusedWithTheExactMessage) {
  const BadClimbCase& c = GetParam();
  EXPECT_EQ(load_error(c), bad_path(c.file) + c.expected);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadClimbFile, ::testing::ValuesIn(bad_files()),
                         [](const ::testing::TestParamInfo<BadClimbCase>& info) {
                           std::string name = fs::path(info.param.file).stem().string();
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

// A bad file added to the corpus without a case here would never be checked.
TEST(BadClimbCorpus, EveryFileHasACase) {
  std::set<std::string> listed, on_disk;
  for (const auto& c : bad_files()) listed.insert(c.file);
  for (const auto& entry : fs::directory_iterator(test::data_path("bad-climb")))
    on_disk.insert(entry.path().filename().string());
  EXPECT_EQ(on_disk, listed);
}

TEST(ShippedScenarios, TakeoffClimbLoads) {
  const FlightSpec f = load_flight_file(test::source_path("scenarios/flights/takeoff-climb.yaml"));
  EXPECT_DOUBLE_EQ(f.initial.altitude_m, 35 * kFtToM);
  EXPECT_DOUBLE_EQ(*f.initial.tas_mps, 72.5);
  EXPECT_DOUBLE_EQ(f.initial.gamma_rad, 9 * kDegToRad);
  EXPECT_DOUBLE_EQ(f.environment.atmosphere.delta_isa_K, -40.0);
  EXPECT_DOUBLE_EQ(f.environment.atmosphere.baro_correction_m, 900.0);
  EXPECT_EQ(f.environment.wind.table.size(), 6u);
  ASSERT_TRUE(f.turbulence.has_value());
  ASSERT_TRUE(f.autopilot.has_value());
  EXPECT_FALSE(f.autopilot->altitude_hold);
  ASSERT_EQ(f.manoeuvres.size(), 2u);
  const auto& c = std::get<Climb>(f.manoeuvres[0]);
  EXPECT_DOUBLE_EQ(*c.throttle, 0.75);
  EXPECT_FALSE(c.gamma_rad || c.vertical_speed_mps);
  EXPECT_DOUBLE_EQ(c.target_altitude_m, 32000 * kFtToM);
  EXPECT_DOUBLE_EQ(*c.transition_s, 3.0);
  ASSERT_TRUE(c.speeds.has_value());
  ASSERT_EQ(c.speeds->cas.size(), 3u);
  EXPECT_DOUBLE_EQ(c.speeds->cas[0].cas_mps, 160 * kKtToMps);
  EXPECT_DOUBLE_EQ(c.speeds->cas[0].up_to_altitude_m, 1500 * kFtToM);
  EXPECT_DOUBLE_EQ(c.speeds->cas[1].cas_mps, 250 * kKtToMps);
  EXPECT_DOUBLE_EQ(c.speeds->cas[1].up_to_altitude_m, 10000 * kFtToM);
  EXPECT_DOUBLE_EQ(c.speeds->cas[2].cas_mps, 300 * kKtToMps);
  EXPECT_TRUE(std::isinf(c.speeds->cas[2].up_to_altitude_m));
  EXPECT_DOUBLE_EQ(*c.speeds->mach, 0.80);
  EXPECT_DOUBLE_EQ(c.speeds->acceleration_height_m, 2000 * kFtToM);
  // The thrust reduction: a second climb at a throttle to the same target, the schedule kept.
  const auto& r = std::get<Climb>(f.manoeuvres[1]);
  EXPECT_DOUBLE_EQ(*r.throttle, 0.66);
  EXPECT_DOUBLE_EQ(r.start_s, 40.0);
  EXPECT_DOUBLE_EQ(r.target_altitude_m, c.target_altitude_m);
  EXPECT_FALSE(r.speeds.has_value());
}

}  // namespace climb_file_errors_test
}  // namespace fdi
