// Recorded flights (source: in a flight file): every bad flight file and CSV in
// tests/data/bad-recorded/ is refused when the flight file is loaded, before anything runs, with
// the exact message a user reads: the flight file's line, column and key path for a bad map, the
// CSV's row and column for a bad value.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "fdi/config/flight_file.hpp"
#include "fdi/parsing/config_error.hpp"
#include "test_support.hpp"

namespace fdi {
namespace recorded_flight_errors_test {

namespace fs = std::filesystem;

struct BadRecordedCase {
  std::string file;      // the flight file under tests/data/bad-recorded/
  std::string expected;  // the message after the file it names
  // The file the message names when it is not the flight file: its CSV (under the same folder).
  std::string reported = "";
  // The CSV the flight reads, when the message names the flight file and the CSV is its own.
  std::string reads = "";
};

void PrintTo(const BadRecordedCase& c, std::ostream* os) { *os << c.file; }

std::string bad_path(const std::string& name) { return test::data_path("bad-recorded/" + name); }
// A CSV is named as the flight file's folder joined with its reference, normalised.
std::string resolved_path(const std::string& name) {
  return (fs::path(test::data_path("bad-recorded")) / name).lexically_normal().string();
}

std::string load_error(const std::string& path) {
  try {
    load_flight_file(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(loaded without an error)";
}

const std::vector<BadRecordedCase>& bad_files() {
  static const std::vector<BadRecordedCase> cases = {
      // Values: strict numbers, no gaps in a truth, the CSV's row (its line) and column named.
      {"csv_not_a_number.yaml", ": row 5, column \"alpha\": expected a number, found \"abc\"",
       "csv_not_a_number.csv"},
      {"csv_number_with_unit.yaml", ": row 4, column \"alpha\": expected a number, found \"0.05deg\"",
       "csv_number_with_unit.csv"},
      {"csv_infinite.yaml", ": row 4, column \"V_tas\": expected a finite number, found \"inf\"",
       "csv_infinite.csv"},
      {"csv_nan.yaml", ": row 3, column \"q\": NaN (a recorded truth has no gaps)", "csv_nan.csv"},
      {"csv_empty_cell.yaml", ": row 6, column \"theta\": empty cell (a recorded truth has no gaps)",
       "csv_empty_cell.csv"},
      {"measurements_nan_without_gaps.yaml",
       ": row 4, column \"alpha_1\": NaN (gaps: true in the column's map entry allows them)",
       "measurements_nan.csv"},
      // The shape of the file.
      {"csv_short_row.yaml", ": row 5: expected 17 values (one per column of the header), found 16",
       "csv_short_row.csv"},
      {"csv_blank_row.yaml", ": row 4: blank row inside the data", "csv_blank_row.csv"},
      {"csv_empty.yaml", ": expected a header row of column names on row 1, found an empty file",
       "csv_empty.csv"},
      {"csv_one_row.yaml", ": expected at least 2 rows of data, found 1", "csv_one_row.csv"},
      {"csv_duplicate_column.yaml",
       ": column \"alpha\" appears twice in the header (columns 4 and 18)", "csv_duplicate_column.csv"},
      // Time: strictly increasing, evenly spaced (a missing row is a gap, not filled in).
      {"csv_time_repeated.yaml",
       ": row 5, column \"t\": time not increasing: 0.02 s after 0.02 s on row 4",
       "csv_time_repeated.csv"},
      {"csv_time_backwards.yaml",
       ": row 5, column \"t\": time not increasing: 0.02 s after 0.03 s on row 4",
       "csv_time_backwards.csv"},
      {"csv_gap.yaml",
       ": row 5, column \"t\": a gap of 0.02 s after t = 0.02 s: rows must be evenly spaced at the "
       "file's interval, 0.01 s (100 Hz)",
       "csv_gap.csv"},
      {"csv_irregular.yaml",
       ": row 5, column \"t\": an interval of 0.005 s after t = 0.02 s: rows must be evenly spaced at "
       "the file's interval, 0.01 s (100 Hz)",
       "csv_irregular.csv"},
      {"csv_no_time_column.yaml",
       ":3:9: source: no column \"t\" in " + resolved_path("csv_no_time_column.csv") +
           " (name the time column with source.time)",
       "", "csv_no_time_column.csv"},
      // A derivation the file's values do not allow.
      {"csv_altitude_outside_atmosphere.yaml",
       ": row 4, column \"h\": altitude 25000 m outside the atmosphere model ([-1000, 20000] m), "
       "which gives Ps and Ts where the file has none",
       "csv_altitude_outside_atmosphere.csv"},
      // A sign or a unit that every format check passes (truth_plausibility.hpp).
      {"truth_fz_load_factor_sign.yaml",
       ": column \"fz_cg\": the specific force along gravity, f . g_hat (body axes, from phi and theta), has a "
       "median of +0.996 g over the file; in any flight it is about -1 g ([-1.5, -0.6] g accepted): +1 g is the "
       "load factor's sign: the specific force is the acceleration minus gravity, about -1 g along gravity, so "
       "fz_cg = -n_z g in level flight (negate the column)",
       "truth_fz_load_factor_sign.csv"},
      {"truth_fz_in_g.yaml",
       ": column \"fz_cg\": the specific force along gravity, f . g_hat (body axes, from phi and theta), has a "
       "median of -0.102 g over the file; in any flight it is about -1 g ([-1.5, -0.6] g accepted): a specific "
       "force in g read as m/s2 (give the column unit: g)",
       "truth_fz_in_g.csv"},
      {"truth_alpha_in_degrees.yaml",
       ": column \"alpha\": alpha differs from theta - gamma (gamma the flight-path angle of vn, ve, vd) by a "
       "median of +163.3 deg on the wings-level rows, more than the 8 deg a vertical wind explains (median alpha "
       "166.2 deg): alpha in degrees read as radians (give the column unit: deg)",
       "truth_alpha_in_degrees.csv"},
      {"truth_vtas_in_knots.yaml",
       ": column \"V_tas\": V_tas differs from the ground speed |(vn, ve, vd)| by a median of 223.0 m/s (V_tas / "
       "ground speed 1.94); no wind is stronger than 120 m/s: V_tas in kt read as m/s (give the column unit: kt)",
       "truth_vtas_in_knots.csv"},
      // Missing columns: named by the map key, with the file.
      {"csv_missing_required.yaml",
       ":3:9: source: no column for 'alpha' in " + resolved_path("csv_missing_required.csv") +
           " (a recorded truth needs h, V_tas, alpha, beta, phi, theta, psi, p, q, r, fx_cg, fy_cg, "
           "fz_cg, and vn, ve, vd or wn, we, wd; without source.columns the columns are read by "
           "their names in the truth CSV of fdibench simulate)",
       "", "csv_missing_required.csv"},
      {"map_column_not_in_file.yaml",
       ":6:29: source.columns.alpha.column: no column \"AOA\" in " + resolved_path("truth_minimal.csv")},
      {"map_default_column_not_in_file.yaml",
       ":6:163: source.columns.Ps: no column \"Ps\" in " + resolved_path("truth_minimal.csv") +
           " (the column defaults to the key's name)"},
      {"map_missing_required.yaml",
       ":6:12: source.columns: no column for 'fx_cg' (a recorded truth needs h, V_tas, alpha, beta, "
       "phi, theta, psi, p, q, r, fx_cg, fy_cg, fz_cg, and vn, ve, vd or wn, we, wd)"},
      {"map_no_velocity.yaml",
       ":6:12: source.columns: no column for the ground velocity (vn, ve, vd) or the wind (wn, we, "
       "wd) (give one, the other is derived)"},
      {"map_partial_vector.yaml",
       ":6:12: source.columns: found vn, ve only (give all of vn, ve, vd or none)"},
      {"measurements_no_signal.yaml",
       ":4:3: source: no signal column in " + resolved_path("truth_minimal.csv") +
           " (expected columns named as the frames CSV: alpha_1, ..., eng_tt, or a source.columns "
           "map)"},
      // The map's keys and units.
      {"map_key_typo.yaml", ":6:13: source.columns.alhpa: unknown key 'alhpa'; did you mean 'alpha'?"},
      {"map_entry_key_typo.yaml",
       ":6:21: source.columns.alpha.colunm: unknown key 'colunm'; did you mean 'column'?"},
      {"map_time_in_columns.yaml", ":6:16: source.columns.t: the time column is given by source.time"},
      {"map_unit_of_another_dimension.yaml",
       ":6:27: source.columns.alpha.unit: expected an angle unit (rad, deg), found 'kt'"},
      {"map_unknown_unit.yaml",
       ":6:27: source.columns.alpha.unit: expected an angle unit (rad, deg), found 'degrees'"},
      {"map_time_unit_wrong.yaml",
       ":6:27: source.time.unit: expected a time unit (s, ms, min), found 'deg'"},
      {"map_gaps_on_truth.yaml",
       ":6:27: source.columns.alpha.gaps: only for kind: measurements_csv (a recorded truth has a "
       "value on every row, each a sample)"},
      {"measurements_rate_above_file.yaml",
       ":6:32: source.columns.alpha_1.rate_hz: expected a rate up to the file's, 100 Hz, found 200"},
      {"measurements_fresh_and_rate.yaml",
       ":6:50: source.columns.alpha_1.rate_hz: give only one of fresh, rate_hz"},
      {"measurements_unknown_fresh.yaml",
       ":6:30: source.columns.alpha_1.fresh: expected one of every_row, on_change, found 'sometimes'"},
      // The source block, and the keys of a simulated flight.
      {"source_file_not_found.yaml",
       ":3:33: source.file: file not found: " + resolved_path("no_such_file.csv")},
      {"source_unknown_kind.yaml",
       ":3:16: source.kind: expected one of truth_csv, measurements_csv, found 'truth'"},
      {"source_key_typo.yaml", ":3:52: source.colums: unknown key 'colums'; did you mean 'columns'?"},
      {"recorded_with_initial.yaml",
       ":4:10: initial: a recorded flight (source:) takes its states from its file; 'initial' is for "
       "a simulated flight"},
      {"recorded_with_rate.yaml",
       ":4:10: rate_hz: a recorded flight (source:) takes its rate and duration from its file; "
       "'rate_hz' is for a simulated flight"},
      {"recorded_with_wind.yaml",
       ":4:37: air.wind_ned_mps: a recorded flight's wind is in its file (wn, we, wd, or derived from "
       "vn, ve, vd)"},
      {"recorded_with_atmosphere_table.yaml",
       ":7:5: air.atmosphere_table: a recorded flight's Ps and Ts come from constant offsets "
       "(delta_isa_K, baro_correction_m)"},
  };
  return cases;
}

class BadRecordedFlight : public ::testing::TestWithParam<BadRecordedCase> {};

TEST_P(BadRecordedFlight, IsRefusedWithTheExactMessage) {
  const BadRecordedCase& c = GetParam();
  const std::string named = c.reported.empty() ? bad_path(c.file) : resolved_path(c.reported);
  EXPECT_EQ(load_error(bad_path(c.file)), named + c.expected);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadRecordedFlight, ::testing::ValuesIn(bad_files()),
                         [](const ::testing::TestParamInfo<BadRecordedCase>& info) {
                           std::string name = fs::path(info.param.file).stem().string();
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

// A bad file added to the folder without a case would never be checked: every flight file has a
// case, and every CSV is the one some case's message names or the one a case's flight reads.
TEST(BadRecordedCorpus, EveryFileHasACase) {
  std::set<std::string> listed;
  for (const auto& c : bad_files()) {
    listed.insert(c.file);
    if (!c.reported.empty()) listed.insert(c.reported);
    if (!c.reads.empty()) listed.insert(c.reads);
  }
  listed.insert("truth_minimal.csv");         // the valid truth the map cases read
  listed.insert("measurements_minimal.csv");  // the valid measurements the rate cases read
  std::set<std::string> on_disk;
  for (const auto& entry : fs::directory_iterator(test::data_path("bad-recorded")))
    on_disk.insert(entry.path().filename().string());
  EXPECT_EQ(on_disk, listed);
}

}  // namespace recorded_flight_errors_test
}  // namespace fdi
