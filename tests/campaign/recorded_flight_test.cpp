// Recorded flights (source: in a flight file, docs/recorded-flights.md): the units table, the CSV
// reader, a simulated truth written by fdibench's writer and read back bit for bit (and the sensor
// suite's frames on it equal to those on the simulated truth), what a minimal file lets be derived,
// and recorded measurements with their validity, fresh flags and faults on top.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "fdi/config/flight_file.hpp"
#include "fdi/models/attitude.hpp"
#include "fdi/models/sensors/sensor_suite.hpp"
#include "fdi/models/simulation.hpp"
#include "fdi/parsing/config_error.hpp"
#include "fdi/parsing/csv_reader.hpp"
#include "fdi/recorded/central_difference.hpp"
#include "fdi/recorded/recorded_flight.hpp"
#include "fdi/recorded/recorded_measurements.hpp"
#include "fdi/recorded/recorded_truth.hpp"
#include "fdi/recorded/truth_csv.hpp"
#include "fdi/recorded/units.hpp"
#include "fdi/runner/flight_frames.hpp"
#include "fdi/runner/flight_truth.hpp"
#include "test_support.hpp"

namespace fdi {
namespace recorded_flight_test {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Units: each conversion against the unit's definition, written out independently of the table.

struct UnitCase {
  Dimension dim;
  const char* unit;
  double value;
  double si;
};

TEST(Units, ConvertToSi) {
  const UnitCase cases[] = {
      {Dimension::time, "s", 2.5, 2.5},
      {Dimension::time, "ms", 20.0, 0.02},
      {Dimension::time, "min", 1.5, 90.0},
      {Dimension::length, "ft", 35000.0, 10668.0},             // 0.3048 m exactly
      {Dimension::length, "km", 1.2, 1200.0},
      {Dimension::speed, "kt", 3600.0, 1852.0},                // 1852 m per hour
      {Dimension::speed, "ft/s", 100.0, 30.48},
      {Dimension::speed, "ft/min", 1000.0, 5.08},
      {Dimension::speed, "km/h", 360.0, 100.0},
      {Dimension::acceleration, "g", 2.0, 19.6133},            // g0 = 9.80665
      {Dimension::acceleration, "ft/s2", 10.0, 3.048},
      {Dimension::angle, "deg", 180.0, 3.141592653589793},
      {Dimension::angular_rate, "deg/s", 90.0, 1.5707963267948966},
      {Dimension::angular_acceleration, "deg/s2", 45.0, 0.7853981633974483},
      {Dimension::pressure, "hPa", 1013.25, 101325.0},
      {Dimension::pressure, "mbar", 250.0, 25000.0},
      {Dimension::pressure, "kPa", 101.325, 101325.0},
      {Dimension::pressure, "inHg", 29.92, 101320.75888},      // 3386.389 Pa/inHg (ICAO)
      {Dimension::pressure, "psi", 1.0, 6894.757293168361},    // lbf / in^2
      {Dimension::temperature, "degC", -56.5, 216.65},         // the ISA tropopause
      {Dimension::force, "lbf", 1.0, 4.4482216152605},
      {Dimension::force, "kN", 250.0, 250000.0},
      {Dimension::dimensionless, "%", 85.0, 0.85},
  };
  for (const UnitCase& c : cases) {
    SCOPED_TRACE(c.unit);
    const auto u = find_unit(c.dim, c.unit);
    ASSERT_TRUE(u.has_value());
    EXPECT_NEAR(u->to_si(c.value), c.si, 1e-12 * std::abs(c.si));
  }
}

// The SI unit of each dimension leaves a value untouched, bit for bit (-0.0 too): a file in SI
// reads back exactly.
TEST(Units, SiUnitsAreTheIdentity) {
  const Dimension all[] = {Dimension::time, Dimension::length, Dimension::speed, Dimension::acceleration,
                           Dimension::angle, Dimension::angular_rate, Dimension::angular_acceleration,
                           Dimension::pressure, Dimension::temperature, Dimension::density,
                           Dimension::force, Dimension::dimensionless};
  for (Dimension d : all) {
    const auto u = find_unit(d, si_unit(d));
    ASSERT_TRUE(u.has_value()) << si_unit(d);
    EXPECT_TRUE(u->is_identity()) << si_unit(d);
    EXPECT_TRUE(std::signbit(u->to_si(-0.0))) << si_unit(d);
    EXPECT_EQ(u->to_si(0.1 + 0.2), 0.1 + 0.2);
  }
  EXPECT_EQ(si_unit(Dimension::speed), "m/s");
  EXPECT_EQ(unit_names(Dimension::angle), "rad, deg");
}

TEST(Units, AUnitOfAnotherDimensionIsNotFound) {
  EXPECT_FALSE(find_unit(Dimension::angle, "kt").has_value());
  EXPECT_FALSE(find_unit(Dimension::speed, "deg").has_value());
  EXPECT_FALSE(find_unit(Dimension::temperature, "degF").has_value());
  EXPECT_FALSE(find_unit(Dimension::pressure, "hpa").has_value());  // spelling is exact
}

// ---------------------------------------------------------------------------------------------
// The CSV reader (its refusals are the bad-recorded corpus).

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           (std::string("fdibench-recorded-") + info->test_suite_name() + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  fs::path dir_;
};

TEST(CsvLine, SplitsQuotedFieldsAndTrimsSpaces) {
  const std::vector<std::string> f = split_csv_line(R"(t, "AOA (deg), left" ,"say ""hi""",,x )");
  ASSERT_EQ(f.size(), 5u);
  EXPECT_EQ(f[0], "t");
  EXPECT_EQ(f[1], "AOA (deg), left");
  EXPECT_EQ(f[2], "say \"hi\"");
  EXPECT_EQ(f[3], "");
  EXPECT_EQ(f[4], "x");
}

using CsvTableTest = TempDir;

TEST_F(CsvTableTest, ReadsNumbersWithSignsExponentsSpacesAndCrLf) {
  const std::string path = write("a.csv", "t,\"x\",skipped\r\n0, +1.5e2 ,abc\r\n0.5,-2E-3,\r\n\n\n");
  const CsvReader csv(path);
  ASSERT_EQ(csv.header().size(), 3u);
  ASSERT_TRUE(csv.find("x").has_value());
  EXPECT_FALSE(csv.find("y").has_value());
  // Only the requested columns are parsed: "abc" in the other is never read.
  const auto cols = csv.columns({{0, false, ""}, {*csv.find("x"), false, ""}});
  ASSERT_EQ(cols.size(), 2u);
  EXPECT_EQ(cols[0].value, (std::vector<double>{0.0, 0.5}));
  EXPECT_EQ(cols[1].value, (std::vector<double>{150.0, -0.002}));
  EXPECT_TRUE(cols[1].cell.empty());  // no gaps allowed: no cell kinds kept
}

TEST_F(CsvTableTest, AColumnWithGapsTellsEmptyFromNaN) {
  const std::string path = write("g.csv", "t,x\n0,1\n1,\n2,NaN\n3,nan\n4,2\n");
  const CsvReader csv(path);
  const auto cols = csv.columns({{1, true, ""}});
  const auto& x = cols[0];
  ASSERT_EQ(x.cell.size(), 5u);
  EXPECT_EQ(x.cell[0], CsvCell::number);
  EXPECT_EQ(x.cell[1], CsvCell::empty);
  EXPECT_EQ(x.cell[2], CsvCell::nan);
  EXPECT_EQ(x.cell[3], CsvCell::nan);
  EXPECT_EQ(x.cell[4], CsvCell::number);
  EXPECT_TRUE(std::isnan(x.value[1]) && std::isnan(x.value[2]));
  EXPECT_EQ(x.value[4], 2.0);
}

// ---------------------------------------------------------------------------------------------
// The differentiator used where a truth lacks the angular acceleration.

TEST(CentralDifference, IsExactOnAQuadraticIncludingTheEnds) {
  std::vector<double> t, x;
  for (int k = 0; k < 7; ++k) {
    t.push_back(0.25 * k);
    x.push_back(3.0 + 2.0 * t.back() - 5.0 * t.back() * t.back());
  }
  const std::vector<double> d = central_difference(t, x);
  for (size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(d[k], 2.0 - 10.0 * t[k], 1e-12) << k;
  EXPECT_EQ(central_difference({0.0, 0.5}, {1.0, 2.0}), (std::vector<double>{2.0, 2.0}));
}

// ---------------------------------------------------------------------------------------------
// Truth written by fdibench and read back.

// Every field of a TruthSample, bit for bit (listed here by hand, independently of the column
// list the writer and reader share, so that a field the CSV forgets shows).
void expect_same_truth(const TruthSample& a, const TruthSample& b) {
  int checked = 0;
  const auto same = [&](const char* name, double x, double y) {
    ++checked;
    EXPECT_EQ(std::memcmp(&x, &y, sizeof x), 0) << name << " at t = " << a.t << ": " << x << " vs " << y;
  };
  const auto same3 = [&](const char* name, const Vec3& x, const Vec3& y) {
    for (int i = 0; i < 3; ++i) same(name, x[i], y[i]);
  };
  same("t", a.t, b.t);
  same3("pos_ned_m", a.pos_ned_m, b.pos_ned_m);
  same("altitude_m", a.altitude_m, b.altitude_m);
  same("latitude_rad", a.latitude_rad, b.latitude_rad);
  same("longitude_rad", a.longitude_rad, b.longitude_rad);
  same("gravity_mps2", a.gravity_mps2, b.gravity_mps2);
  same3("v_body_mps", a.v_body_mps, b.v_body_mps);
  same3("v_ned_mps", a.v_ned_mps, b.v_ned_mps);
  same3("wind_ned_mps", a.wind_ned_mps, b.wind_ned_mps);
  same3("wind_dot_ned_mps2", a.wind_dot_ned_mps2, b.wind_dot_ned_mps2);
  same3("gust_rates_body", a.gust_rates_body, b.gust_rates_body);
  same3("v_air_body_mps", a.v_air_body_mps, b.v_air_body_mps);
  same("tas_mps", a.tas_mps, b.tas_mps);
  same("alpha", a.alpha, b.alpha);
  same("beta", a.beta, b.beta);
  same("phi", a.phi, b.phi);
  same("theta", a.theta, b.theta);
  same("psi", a.psi, b.psi);
  same3("omega_body", a.omega_body, b.omega_body);
  same3("earth_rate_body", a.earth_rate_body, b.earth_rate_body);
  same3("navigation_rate_body", a.navigation_rate_body, b.navigation_rate_body);
  same3("kinematic_accel_correction_body", a.kinematic_accel_correction_body, b.kinematic_accel_correction_body);
  same3("omega_dot_body", a.omega_dot_body, b.omega_dot_body);
  same3("f_cg_body", a.f_cg_body, b.f_cg_body);
  same3("f_iru_body", a.f_iru_body, b.f_iru_body);
  same3("v_air_dot_body", a.v_air_dot_body, b.v_air_dot_body);
  same("tas_dot", a.tas_dot, b.tas_dot);
  same("alpha_dot", a.alpha_dot, b.alpha_dot);
  same("beta_dot", a.beta_dot, b.beta_dot);
  same("phi_dot", a.phi_dot, b.phi_dot);
  same("theta_dot", a.theta_dot, b.theta_dot);
  same("psi_dot", a.psi_dot, b.psi_dot);
  same("p_static_Pa", a.p_static_Pa, b.p_static_Pa);
  same("p_total_Pa", a.p_total_Pa, b.p_total_Pa);
  same("T_static_K", a.T_static_K, b.T_static_K);
  same("T_total_K", a.T_total_K, b.T_total_K);
  same("rho_kgpm3", a.rho_kgpm3, b.rho_kgpm3);
  same("mach", a.mach, b.mach);
  same("cas_mps", a.cas_mps, b.cas_mps);
  same("dynamic_pressure_Pa", a.dynamic_pressure_Pa, b.dynamic_pressure_Pa);
  same("elevator", a.surfaces.elevator, b.surfaces.elevator);
  same("aileron", a.surfaces.aileron, b.surfaces.aileron);
  same("rudder", a.surfaces.rudder, b.surfaces.rudder);
  for (int e = 0; e < kMaxEngineCount; ++e) {
    same("throttle", a.throttle[static_cast<size_t>(e)], b.throttle[static_cast<size_t>(e)]);
    same("thrust_N", a.thrust_N[static_cast<size_t>(e)], b.thrust_N[static_cast<size_t>(e)]);
  }
  EXPECT_EQ(a.engine_count, b.engine_count);
  same("lift_coefficient", a.lift_coefficient, b.lift_coefficient);
  same("drag_coefficient", a.drag_coefficient, b.drag_coefficient);
  same("configuration", a.configuration, b.configuration);
  // Every double of the struct was compared: a field added to TruthSample needs its column (and a
  // line above).
  const size_t doubles = (sizeof(TruthSample) - sizeof(int)) / sizeof(double);
  EXPECT_EQ(static_cast<size_t>(checked), doubles);
}

// A short flight of a shipped flight file, simulated.
struct Simulated {
  FlightSpec spec;
  Trajectory trajectory;
};

Simulated simulate_shipped(const std::string& flight, double duration_s) {
  Simulated s{load_flight_file(test::source_path("scenarios/flights/" + flight)), {}};
  s.spec.duration_s = duration_s;
  const PreparedFlight p = prepare_flight(s.spec);
  s.trajectory = simulate(p.setup);
  EXPECT_FALSE(s.trajectory.error.has_value());
  return s;
}

void write_truth_csv(const std::string& path, const Simulated& sim) {
  std::ofstream out(path);
  TruthCsvWriter writer(out, static_cast<int>(sim.spec.aircraft.engines.size()));
  for (const TruthSample& s : sim.trajectory.samples) writer.write(s);
}

std::vector<TruthSample> read_back(const FlightSpec& spec) {
  RecordedTruth truth(spec.recorded);
  std::vector<TruthSample> out;
  TruthSample s;
  while (truth.next(s)) out.push_back(s);
  return out;
}

using RecordedTruthTest = TempDir;

// The eastbound cruise: the 747 in turbulence on the rotating Earth, so that every field of the
// truth (gust rates, wind rate, Earth and navigation rates, the kinematic correction) is non-zero.
TEST_F(RecordedTruthTest, ASimulatedTruthReadsBackBitForBit) {
  const Simulated sim = simulate_shipped("cruise-east.yaml", 1.0);
  write_truth_csv((dir_ / "truth.csv").string(), sim);
  const std::string flight = write(
      "recorded.yaml", "aircraft: " + test::source_path("scenarios/aircraft/b747.yaml") +
                           "\nearth: {model: rotating, latitude_deg: 50, longitude_deg: 5}\n"
                           "source: {kind: truth_csv, file: truth.csv}\n");
  const FlightSpec spec = load_flight_file(flight);
  ASSERT_TRUE(spec.recorded);
  EXPECT_EQ(spec.rate_hz, 100.0);  // exactly: the file's rate, snapped to its whole number
  EXPECT_EQ(spec.duration_s, 1.0);
  const std::vector<TruthSample> back = read_back(spec);
  ASSERT_EQ(back.size(), sim.trajectory.samples.size());
  for (size_t k = 0; k < back.size(); ++k) expect_same_truth(back[k], sim.trajectory.samples[k]);
  EXPECT_NE(sim.trajectory.samples.back().gust_rates_body, Vec3::Zero());
  EXPECT_NE(sim.trajectory.samples.back().earth_rate_body, Vec3::Zero());
}

bool same_frame(const MeasurementFrame& a, const MeasurementFrame& b) {
  return a.t == b.t && a.flags == b.flags &&
         std::memcmp(a.value.data(), b.value.data(), sizeof(double) * a.value.size()) == 0;
}

// What makes a recorded truth a faithful input: the sensor suite on the truth read back gives the
// frames of the simulated flight, exactly (same run seed).
TEST_F(RecordedTruthTest, FramesOfTheTruthReadBackAreTheSimulatedFlightsFrames) {
  const Simulated sim = simulate_shipped("cruise-east.yaml", 3.0);
  write_truth_csv((dir_ / "truth.csv").string(), sim);
  const std::string flight = write(
      "recorded.yaml", "aircraft: " + test::source_path("scenarios/aircraft/b747.yaml") +
                           "\nearth: {model: rotating, latitude_deg: 50, longitude_deg: 5}\n"
                           "source: {kind: truth_csv, file: truth.csv}\n");
  const FlightSpec spec = load_flight_file(flight);
  const SensorSuiteSpec sensors;
  const SensorGeometry geometry = sensor_geometry(spec.aircraft);
  constexpr std::uint64_t kSeed = 20140601;
  SensorSuite on_simulated(sensors, geometry, sim.spec.rate_hz, kSeed);
  size_t k = 0, differing = 0, fresh_alpha = 0;
  // The recorded flight's frames as the commands get them.
  const auto err = run_frames(prepare_flight(spec), sensors, geometry, kSeed, FaultCase{},
                              [&](const MeasurementFrame& b) {
                                const MeasurementFrame& a = on_simulated.step(sim.trajectory.samples.at(k++));
                                differing += !same_frame(a, b);
                                fresh_alpha += a.fresh(Channel::alpha, 0);
                                return true;
                              });
  EXPECT_FALSE(err.has_value());
  EXPECT_EQ(k, sim.trajectory.samples.size());
  EXPECT_EQ(differing, 0u);
  EXPECT_GE(fresh_alpha, 47u);  // 16 Hz for 3 s: the frames carry real samples
}

// A flight-test style file: only the required quantities, in other units, starting at t = 1000 s
// in milliseconds. What the sensors need beyond it is derived with the simulator's own formulas.
struct MinimalFile {
  std::string header = "time_ms,ALT_ft,TAS_kt,AOA_deg,AOS_deg,ROLL_deg,PITCH_deg,HDG_deg,P_dps,Q_dps,"
                       "R_dps,NX_g,NY_g,NZ_g,VN_kt,VE_kt,VD_fpm,WN_kt,WE_kt,WD_kt";
  std::string map(bool ground_velocity) const {
    std::string m =
        "  time: {column: time_ms, unit: ms}\n"
        "  columns:\n"
        "    h: {column: ALT_ft, unit: ft}\n"
        "    V_tas: {column: TAS_kt, unit: kt}\n"
        "    alpha: {column: AOA_deg, unit: deg}\n"
        "    beta: {column: AOS_deg, unit: deg}\n"
        "    phi: {column: ROLL_deg, unit: deg}\n"
        "    theta: {column: PITCH_deg, unit: deg}\n"
        "    psi: {column: HDG_deg, unit: deg}\n"
        "    p: {column: P_dps, unit: deg/s}\n"
        "    q: {column: Q_dps, unit: deg/s}\n"
        "    r: {column: R_dps, unit: deg/s}\n"
        "    fx_cg: {column: NX_g, unit: g}\n"
        "    fy_cg: {column: NY_g, unit: g}\n"
        "    fz_cg: {column: NZ_g, unit: g}\n";
    return m + (ground_velocity ? "    vn: {column: VN_kt, unit: kt}\n"
                                  "    ve: {column: VE_kt, unit: kt}\n"
                                  "    vd: {column: VD_fpm, unit: ft/min}\n"
                                : "    wn: {column: WN_kt, unit: kt}\n"
                                  "    we: {column: WE_kt, unit: kt}\n"
                                  "    wd: {column: WD_kt, unit: kt}\n");
  }
};

std::string minimal_csv(const Trajectory& tr) {
  constexpr double kt = 1852.0 / 3600.0, ft = 0.3048, deg = 3.141592653589793 / 180.0, g = 9.80665;
  std::string csv = MinimalFile{}.header + "\n";
  for (const TruthSample& s : tr.samples) {
    const double v[] = {1e3 * (s.t + 1000.0), s.altitude_m / ft, s.tas_mps / kt, s.alpha / deg,
                        s.beta / deg, s.phi / deg, s.theta / deg, s.psi / deg,
                        s.omega_body[0] / deg, s.omega_body[1] / deg, s.omega_body[2] / deg,
                        s.f_cg_body[0] / g, s.f_cg_body[1] / g, s.f_cg_body[2] / g,
                        s.v_ned_mps[0] / kt, s.v_ned_mps[1] / kt, s.v_ned_mps[2] / (ft / 60.0),
                        s.wind_ned_mps[0] / kt, s.wind_ned_mps[1] / kt, s.wind_ned_mps[2] / kt};
    for (size_t i = 0; i < std::size(v); ++i) fmt::format_to(std::back_inserter(csv), "{}{}", i ? "," : "", v[i]);
    csv += "\n";
  }
  return csv;
}

double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

// The 747's pitch-up (5 000 ft, Mach 0.3, a 12 deg pull at 10 s, in a steady 10 m/s crosswind added
// here) with its pull and recovery in the 14 s read.
TEST_F(RecordedTruthTest, AMinimalFileInOtherUnitsGivesTheSensorsTheirTruth) {
  Simulated sim{load_flight_file(test::source_path("scenarios/flights/pitch-up.yaml")), {}};
  sim.spec.duration_s = 14.0;
  sim.spec.environment.wind.constant_ned_mps = Vec3(3.0, 10.0, 0.0);
  sim.trajectory = simulate(prepare_flight(sim.spec).setup);
  ASSERT_FALSE(sim.trajectory.error.has_value());
  const auto& truth = sim.trajectory.samples;
  write("minimal.csv", minimal_csv(sim.trajectory));
  const std::string aircraft = "aircraft: " + test::source_path("scenarios/aircraft/b747.yaml") + "\n";

  for (const bool ground_velocity : {true, false}) {
    SCOPED_TRACE(ground_velocity ? "ground velocity given, wind derived" : "wind given, ground velocity derived");
    const FlightSpec spec = load_flight_file(
        write("minimal.yaml", aircraft + "source:\n  kind: truth_csv\n  file: minimal.csv\n" +
                                  MinimalFile{}.map(ground_velocity)));
    EXPECT_EQ(spec.rate_hz, 100.0);
    EXPECT_NEAR(spec.duration_s, 14.0, 1e-9);
    const std::vector<TruthSample> back = read_back(spec);
    ASSERT_EQ(back.size(), truth.size());
    // The differentiator's error bound, dt^2/3 max|omega'''| (the one-sided ends; dt^2/6 inside),
    // with omega''' the second difference of the simulated omega_dot, and a factor 2 for the peaks
    // a second difference smooths.
    const double dt = 0.01;
    double omega_3 = 0.0;
    for (size_t k = 1; k + 1 < truth.size(); ++k)
      omega_3 = std::max(omega_3, ((truth[k + 1].omega_dot_body - 2.0 * truth[k].omega_dot_body +
                                    truth[k - 1].omega_dot_body) / (dt * dt)).cwiseAbs().maxCoeff());
    const double omega_dot_bound = 2.0 * dt * dt / 3.0 * omega_3;
    double omega_dot_err = 0.0, omega_dot_max = 0.0, f_iru_err = 0.0;
    for (size_t k = 0; k < truth.size(); ++k) {
      const TruthSample& a = back[k];
      const TruthSample& s = truth[k];
      SCOPED_TRACE(k);
      EXPECT_NEAR(a.t, s.t, 1e-9);  // from the file's first row
      // Read through a unit: to rounding.
      EXPECT_LE(relative(a.tas_mps, s.tas_mps), 1e-14);
      EXPECT_NEAR(a.alpha, s.alpha, 1e-15);
      EXPECT_LE((a.f_cg_body - s.f_cg_body).norm(), 1e-13);
      // Derived exactly (the same formulas): to rounding.
      EXPECT_LE(relative(a.p_static_Pa, s.p_static_Pa), 1e-12);
      EXPECT_LE(relative(a.T_static_K, s.T_static_K), 1e-12);
      EXPECT_LE(relative(a.p_total_Pa, s.p_total_Pa), 1e-12);
      EXPECT_LE(relative(a.T_total_K, s.T_total_K), 1e-12);
      EXPECT_LE(relative(a.mach, s.mach), 1e-12);
      EXPECT_LE(relative(a.cas_mps, s.cas_mps), 1e-12);
      EXPECT_LE(relative(a.rho_kgpm3, s.rho_kgpm3), 1e-12);
      EXPECT_LE(relative(a.dynamic_pressure_Pa, s.dynamic_pressure_Pa), 1e-12);
      EXPECT_LE((a.v_air_body_mps - s.v_air_body_mps).norm(), 1e-11);
      EXPECT_LE((a.wind_ned_mps - s.wind_ned_mps).norm(), 1e-10);
      EXPECT_LE((a.v_ned_mps - s.v_ned_mps).norm(), 1e-10);
      EXPECT_LE((a.v_body_mps - s.v_body_mps).norm(), 1e-10);
      EXPECT_EQ(a.pos_ned_m.z(), -a.altitude_m);
      EXPECT_EQ(a.gravity_mps2, sim.spec.environment.gravity_mps2);
      EXPECT_EQ(a.engine_count, 4);
      // Differentiated: within the differentiator's bound; the IRU's force carries its error.
      omega_dot_err = std::max(omega_dot_err, (a.omega_dot_body - s.omega_dot_body).cwiseAbs().maxCoeff());
      omega_dot_max = std::max(omega_dot_max, s.omega_dot_body.cwiseAbs().maxCoeff());
      f_iru_err = std::max(f_iru_err, (a.f_iru_body - s.f_iru_body).norm());
      // Neither in the file nor derivable: NaN, never a plausible zero.
      EXPECT_TRUE(std::isnan(a.surfaces.elevator) && std::isnan(a.thrust_N[0]) && std::isnan(a.alpha_dot) &&
                  std::isnan(a.pos_ned_m.x()) && std::isnan(a.v_air_dot_body.x()));
    }
    EXPECT_LE(omega_dot_err, omega_dot_bound);
    EXPECT_GT(omega_dot_max, 100.0 * omega_dot_err);  // the manoeuvre's angular acceleration shows
    const Vec3 iru_arm = Aircraft(sim.spec.aircraft).iru_arm();
    EXPECT_LE(f_iru_err, std::sqrt(3.0) * omega_dot_err * iru_arm.norm() + 1e-12);  // |dw x r|
    std::cerr << "omega_dot by central differences: max error " << omega_dot_err << " rad/s2 (bound "
              << omega_dot_bound << ", largest |omega_dot| " << omega_dot_max << ")\n";
  }
}

// ---------------------------------------------------------------------------------------------
// The truth of a flight, whatever its source.

using RunFlightTest = TempDir;

TEST_F(RunFlightTest, StreamsTheShippedRecordedCruise) {
  const FlightSpec spec = load_flight_file(test::source_path("scenarios/flights/recorded-cruise.yaml"));
  ASSERT_TRUE(spec.recorded);
  EXPECT_EQ(spec.rate_hz, 50.0);
  EXPECT_EQ(spec.duration_s, 10.0);
  EXPECT_FALSE(has_recorded_measurements(spec));
  SimulationStats stats;
  double t_last = -1.0;
  bool increasing = true;
  const auto err = run_flight(prepare_flight(spec), [&](const TruthSample& s) {
    increasing = increasing && s.t > t_last;
    t_last = s.t;
    return true;
  }, &stats);
  EXPECT_FALSE(err.has_value());
  EXPECT_EQ(stats.samples, 501);
  EXPECT_TRUE(increasing);
  EXPECT_EQ(t_last, 10.0);
}

// The shipped truth, read back and written again by fdibench's writer, is the same file byte for
// byte: reader and writer agree on every column and every digit. (When the truth CSV's columns
// change, regenerate the file: scenarios/recorded/README.md.)
TEST_F(RunFlightTest, TheShippedTruthWrittenAgainIsTheSameFile) {
  const FlightSpec spec = load_flight_file(test::source_path("scenarios/flights/recorded-cruise.yaml"));
  const PreparedFlight flight = prepare_flight(spec);
  std::ostringstream out;
  TruthCsvWriter writer(out, flight.aircraft->engine_count());
  run_flight(flight, [&](const TruthSample& s) {
    writer.write(s);
    return true;
  });
  std::ifstream in(test::source_path("scenarios/recorded/cruise-truth.csv"), std::ios::binary);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(out.str() == file) << "scenarios/recorded/cruise-truth.csv differs from its read-back: "
                                    "regenerate it (scenarios/recorded/README.md)";
}

TEST_F(RunFlightTest, AFlightWithRecordedMeasurementsHasNoTruth) {
  write("m.csv", "t,alpha_1\n0,0.1\n0.1,0.1\n");
  const std::string flight = write("m.yaml", "aircraft: " + test::source_path("scenarios/aircraft/rcam.yaml") +
                                                 "\nsource: {kind: measurements_csv, file: m.csv}\n");
  const FlightSpec spec = load_flight_file(flight);
  EXPECT_TRUE(has_recorded_measurements(spec));
  try {
    run_flight(prepare_flight(spec), [](const TruthSample&) { return true; });
    FAIL() << "a truth was streamed";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), flight + ":2:9: source: this flight's measurements are recorded "
                                              "(kind: measurements_csv): it has no truth; write its frames instead");
  }
}

// ---------------------------------------------------------------------------------------------
// Recorded measurements.

// AoA in degrees held on a 100 Hz bus (new sample when it changes), static pressure in hPa with
// gaps (empty: no new sample; NaN: lost), TAT in degC at its own 25 Hz.
constexpr const char* kMeasurementsCsv =
    "t,AOA1,PS1,TAT\n"
    "0.00,2.0,238.42,-30.0\n"
    "0.01,2.0,,-30.1\n"
    "0.02,2.5,NaN,-30.2\n"
    "0.03,2.5,,-30.3\n"
    "0.04,2.5,238.40,-30.4\n"
    "0.05,3.0,238.38,-30.5\n";
constexpr const char* kMeasurementsMap =
    "  columns:\n"
    "    alpha_1: {column: AOA1, unit: deg, fresh: on_change}\n"
    "    ps_1: {column: PS1, unit: hPa, gaps: true}\n"
    "    tt_1: {column: TAT, unit: degC, rate_hz: 25}\n";

class RecordedMeasurementsTest : public TempDir {
 protected:
  FlightSpec flight() const {
    write("m.csv", kMeasurementsCsv);
    return load_flight_file(write("m.yaml", "aircraft: " + test::source_path("scenarios/aircraft/rcam.yaml") +
                                                "\nsource:\n  kind: measurements_csv\n  file: m.csv\n" +
                                                kMeasurementsMap));
  }
};

TEST_F(RecordedMeasurementsTest, ValuesValidityAndFreshFlagsFollowTheMap) {
  const FlightSpec spec = flight();
  RecordedMeasurements m(spec.recorded);
  ASSERT_EQ(m.size(), 6);
  constexpr double deg = 3.141592653589793 / 180.0;
  const int a = signal_index(Channel::alpha, 0), ps = signal_index(Channel::ps, 0), tt = signal_index(Channel::tt, 0);
  struct Expected {
    double alpha_deg;
    std::uint8_t alpha_flags;
    double ps_Pa;  // NaN: lost
    std::uint8_t ps_flags;
    double tt_K;
    std::uint8_t tt_flags;
  };
  const double nan = std::nan("");
  const std::uint8_t fresh = kValid | kFresh, held = kValid, lost = kFresh;
  const Expected expected[] = {
      {2.0, fresh, 23842.0, fresh, 243.15, fresh},
      {2.0, held, 23842.0, held, 243.15, held},       // same AoA; empty Ps cell; TAT between samples
      {2.5, fresh, nan, lost, 243.15, held},          // the Ps sample is lost
      {2.5, held, nan, 0, 243.15, held},              // the lost sample is held: still invalid
      {2.5, held, 23840.0, fresh, 242.75, fresh},     // TAT's second sample (25 Hz: every 4th row)
      {3.0, fresh, 23838.0, fresh, 242.75, held},
  };
  MeasurementFrame f;
  for (int k = 0; k < 6; ++k) {
    SCOPED_TRACE(k);
    ASSERT_TRUE(m.next(f));
    EXPECT_NEAR(f.t, 0.01 * k, 1e-15);
    EXPECT_NEAR(f.value[a], expected[k].alpha_deg * deg, 1e-15);
    EXPECT_EQ(f.flags[a], expected[k].alpha_flags);
    if (std::isnan(expected[k].ps_Pa))
      EXPECT_TRUE(std::isnan(f.value[ps]));
    else
      EXPECT_NEAR(f.value[ps], expected[k].ps_Pa, 1e-9);
    EXPECT_EQ(f.flags[ps], expected[k].ps_flags);
    EXPECT_NEAR(f.value[tt], expected[k].tt_K, 1e-12);
    EXPECT_EQ(f.flags[tt], expected[k].tt_flags);
    // A signal the file does not have is invalid on every frame.
    EXPECT_TRUE(std::isnan(f(Channel::alpha, 1)));
    EXPECT_EQ(f.flags[signal_index(Channel::gps_h)], 0);
  }
  EXPECT_FALSE(m.next(f));
}

// Without a map, the columns named as the frames CSV's are read, in SI, NaN as a lost sample.
TEST_F(RecordedMeasurementsTest, TheDefaultMapReadsTheFramesCsvColumns) {
  write("frames.csv", "t,alpha_1,gps_h,unrelated\n0,0.1,100,x\n0.02,NaN,101,y\n0.04,0.12,,z\n");
  const FlightSpec spec = load_flight_file(
      write("f.yaml", "aircraft: " + test::source_path("scenarios/aircraft/rcam.yaml") +
                          "\nsource: {kind: measurements_csv, file: frames.csv}\n"));
  EXPECT_EQ(spec.rate_hz, 50.0);
  RecordedMeasurements m(spec.recorded);
  MeasurementFrame f[3];
  for (auto& frame : f) ASSERT_TRUE(m.next(frame));
  const int a = signal_index(Channel::alpha, 0), h = signal_index(Channel::gps_h);
  EXPECT_EQ(f[0].value[a], 0.1);
  EXPECT_EQ(f[0].flags[a], kValid | kFresh);
  EXPECT_TRUE(std::isnan(f[1].value[a]));
  EXPECT_EQ(f[1].flags[a], kFresh);  // lost
  EXPECT_EQ(f[2].value[a], 0.12);
  EXPECT_EQ(f[2].value[h], 101.0);   // empty: the last sample held
  EXPECT_EQ(f[2].flags[h], kValid);
}

// Faults are added on top of the recorded samples: each new sample goes through the injector, the
// faulty value is held between samples.
TEST_F(RecordedMeasurementsTest, FaultsActOnTheNewSamplesAndAreHeld) {
  const FlightSpec spec = flight();
  FaultSpec bias;
  bias.channel = Channel::alpha;
  bias.sensors = {true, false, false};
  bias.type = FaultType::bias;
  bias.amplitude = 0.01;
  bias.onset_s = 0.015;
  FaultCase fc;
  fc.name = "alpha-1-bias";
  fc.max_detection_time_s = 1.0;
  fc.faults = {bias};
  FaultInjector faults(fc, SensorSuiteSpec{}.ranges(), 7);
  RecordedMeasurements clean(spec.recorded), faulty(spec.recorded);
  MeasurementFrame a, b;
  const int alpha = signal_index(Channel::alpha, 0);
  int biased = 0;
  while (clean.next(a)) {
    ASSERT_TRUE(faulty.next(b, &faults));
    EXPECT_EQ(b.flags, a.flags);
    // Row 1 (t = 0.01) holds the sample of t = 0, before the onset; from row 2 on, every value
    // (new or held) is the biased one.
    const double expected = a.t < 0.015 ? a.value[alpha] : a.value[alpha] + 0.01;
    EXPECT_NEAR(b.value[alpha], expected, 1e-15) << a.t;
    biased += a.t > 0.015;
    for (int s = 0; s < kSignalCount; ++s) {
      if (s == alpha) continue;
      EXPECT_EQ(std::memcmp(&a.value[s], &b.value[s], sizeof(double)), 0) << signal_name(s);
    }
  }
  EXPECT_EQ(biased, 4);
  // run_frames, as the commands call it, seeds the faults with the run's fault seed and gives the
  // same frames.
  constexpr std::uint64_t kRunSeed = 11;
  FaultInjector seeded(fc, SensorSuiteSpec{}.ranges(), fault_seed(kRunSeed));
  RecordedMeasurements direct(spec.recorded);
  int frames = 0;
  const auto err = run_frames(prepare_flight(spec), SensorSuiteSpec{}, SensorGeometry{}, kRunSeed, fc,
                              [&](const MeasurementFrame& f) {
                                EXPECT_TRUE(direct.next(a, &seeded));
                                EXPECT_TRUE(same_frame(f, a)) << f.t;
                                ++frames;
                                return true;
                              });
  EXPECT_FALSE(err.has_value());
  EXPECT_EQ(frames, 6);
}

}  // namespace recorded_flight_test
}  // namespace fdi
