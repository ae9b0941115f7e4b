// End to end: the fdibench binary as a user runs it. Exit codes (0 ok, 1 runtime failure,
// 2 usage or configuration error), what goes to stdout and stderr, and the files it writes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/cli_runner.hpp"
#include "numeric_csv.hpp"
#include "test_support.hpp"

namespace cli_test {

namespace fs = std::filesystem;
using fdi::test::CliResult;

// Each test gets its own folder under the system temporary directory, removed afterwards.
class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("fdibench-cli-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs fdibench with `args`; stdout through the pipe, stderr through a file in the test folder.
  CliResult run(const std::vector<std::string>& args) { return fdi::test::run_fdibench(args, dir_ / "stderr.txt"); }

  fs::path dir_;
};

const std::string kRcam = fdi::test::source_path("scenarios/aircraft/rcam.yaml");
const std::string kApproach = fdi::test::source_path("scenarios/flights/approach.yaml");

TEST_F(Cli, HelpListsTheSubcommands) {
  const CliResult r = run({"--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("Subcommands:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n  trim "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n  simulate "), std::string::npos) << r.out;
}

TEST_F(Cli, VersionIsPrinted) {
  const CliResult r = run({"--version"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "fdibench 0.1.0\n");
}

TEST_F(Cli, AMisspeltSubcommandGetsTheNearestOne) {
  const CliResult r = run({"simulat", "flight.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: unknown subcommand 'simulat'; did you mean 'simulate'? (fdibench --help lists them)\n");
}

// A command's help ends with its own notes, not with the program's examples.
TEST_F(Cli, ACommandsHelpIsItsOwn) {
  const CliResult list = run({"list", "--help"});
  EXPECT_EQ(list.exit_code, 0);
  EXPECT_EQ(list.out.find("Examples:"), std::string::npos) << list.out;
  const CliResult validate = run({"validate", "--help"});
  EXPECT_NE(validate.out.find("After the checks, validate estimates"), std::string::npos) << validate.out;
  EXPECT_EQ(validate.out.find("Examples:"), std::string::npos) << validate.out;
  EXPECT_NE(run({"--help"}).out.find("Examples:"), std::string::npos);
}

TEST_F(Cli, NoSubcommandIsAUsageError) {
  const CliResult r = run({});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("A subcommand is required"), std::string::npos) << r.err;
}

// The RCAM sea-level trim at 85 m/s, the reference point of the model's published trims.
TEST_F(Cli, TrimJsonAtSeaLevel) {
  const CliResult r =
      run({"trim", "--aircraft", kRcam, "--altitude-m", "0", "--tas-mps", "85", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("aircraft"), "rcam");
  const double alpha = j.at("state").at("alpha_rad").get<double>();
  EXPECT_NEAR(alpha, 0.0149573, 1e-4 * 0.0149573);
  const auto& throttle = j.at("controls").at("throttle");
  ASSERT_EQ(throttle.size(), 2u);
  for (const auto& t : throttle) EXPECT_NEAR(t.get<double>(), 0.0820834, 1e-4 * 0.0820834);
}

TEST_F(Cli, TrimTooSlowIsRefused) {
  const CliResult r = run({"trim", "--aircraft", kRcam, "--altitude-m", "0", "--tas-mps", "50"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no steady flight"), std::string::npos) << r.err;
}

TEST_F(Cli, TrimWithoutASpeedIsAUsageError) {
  const CliResult r = run({"trim", "--aircraft", kRcam, "--altitude-m", "0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("give the speed with --tas-mps or --mach"), std::string::npos) << r.err;
}

TEST_F(Cli, TrimOfABadAircraftFileNamesThePlace) {
  const std::string bad = fdi::test::data_path("bad/aircraft_negative_mass.yaml");
  const CliResult r = run({"trim", "--aircraft", bad, "--altitude-m", "0", "--tas-mps", "85"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: " + bad + ":3:10: mass_kg: expected a number > 0, found -120000\n");
  EXPECT_EQ(r.out, "");
}

TEST_F(Cli, SimulateApproachWritesTheTruthCsv) {
  const fs::path csv = dir_ / "truth.csv";
  const CliResult r = run({"simulate", kApproach, "--out", csv.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fdi::test::NumericCsv c = fdi::test::parse_numeric_csv(fdi::test::file_text(csv));
  const std::vector<std::string> leading = fdi::test::csv_fields(
      "t,x_n,y_e,h,u,v,w,V_tas,alpha,beta,phi,theta,psi,p,q,r,fx_cg,fy_cg,fz_cg,pdot,qdot,rdot,Ps,"
      "Pt,Ts,Tt,mach,cas,vn,ve,vd,wn,we,wd");
  ASSERT_GE(c.header.size(), leading.size());
  EXPECT_EQ(std::vector<std::string>(c.header.begin(), c.header.begin() + leading.size()), leading);
  // 120 s at 100 Hz, both ends included.
  ASSERT_EQ(c.rows.size(), 12001u);

  const auto& f = c.rows.front();
  ASSERT_EQ(f.size(), c.header.size());
  // Trimmed level flight: the specific force is gravity's reaction, -g cos(theta) along z.
  const double theta = f.at(c.column("theta"));
  const double fz = f.at(c.column("fz_cg"));
  EXPECT_NEAR(fz, -9.8, 0.02);
  EXPECT_NEAR(fz, -9.81 * std::cos(theta), 1e-6);
  EXPECT_EQ(f[0], 0.0);
  EXPECT_EQ(c.rows.back().at(0), 120.0);
}

// A bad flight file is refused before anything runs: exit 2, nothing written, and the message
// says where (file:line:column), which key and what was expected.
TEST_F(Cli, SimulateBadFlightWritesNothing) {
  const std::string bad = fdi::test::data_path("bad/flight_supersonic_mach.yaml");
  const fs::path csv = dir_ / "out" / "truth.csv";
  const CliResult r = run({"simulate", bad, "--out", csv.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(csv));
  EXPECT_FALSE(fs::exists(csv.parent_path()));
  EXPECT_EQ(r.err, "error: " + bad + ":3:34: initial.mach: expected a number in (0, 1), found 1.2\n");
}

TEST_F(Cli, SimulateMissingFlightIsAUsageError) {
  const fs::path csv = dir_ / "truth.csv";
  const CliResult r = run({"simulate", (dir_ / "no_such_flight.yaml").string(), "--out", csv.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(csv));
}

// The approach has no turbulence or dispersion: a seed is accepted, but the user is told it
// changes nothing.
TEST_F(Cli, SimulateSeedPrintsTheNote) {
  const fs::path csv = dir_ / "truth.csv";
  const CliResult r = run({"simulate", kApproach, "--out", csv.string(), "--seed", "42"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("note: this flight has no random element"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--seed has no effect on it"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(csv));
}

// The modes of the linearised Boeing 747 at CR-2144's cruise-low condition (20 000 ft, M 0.65):
// CR-2144 Table IX-5 gives the short period at 1.26 rad/s, zeta 0.473, the Dutch roll at 1.07 rad/s,
// zeta 0.0823.
TEST_F(Cli, TrimPrintsTheModesOfTheLinearisedModel) {
  const CliResult r = run({"trim", "--aircraft", fdi::test::source_path("scenarios/aircraft/b747.yaml"),
                           "--altitude-m", "6096", "--mach", "0.65", "--modes", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["modes"]["short_period"]["omega_n_radps"].get<double>() / 1.26, 1.0, 0.10);
  EXPECT_NEAR(j["modes"]["short_period"]["zeta"].get<double>() / 0.473, 1.0, 0.10);
  EXPECT_NEAR(j["modes"]["dutch_roll"]["omega_n_radps"].get<double>() / 1.07, 1.0, 0.10);
  EXPECT_NEAR(j["modes"]["dutch_roll"]["zeta"].get<double>() / 0.0823, 1.0, 0.10);
}

// The landing configuration (flaps 30, gear down) at CR-2144's FC 1 (sea level, M 0.198): Table IX-5
// gives the short period at 0.771 rad/s, zeta 0.616; a name the aircraft lacks is refused with the
// names it has.
TEST_F(Cli, TrimInAConfigurationAndRefusesAnUnknownOne) {
  const std::string b747 = fdi::test::source_path("scenarios/aircraft/b747.yaml");
  const CliResult r = run({"trim", "--aircraft", b747, "--altitude-m", "0", "--mach", "0.198", "--configuration",
                           "landing", "--modes", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("configuration"), "landing");
  EXPECT_NEAR(j["modes"]["short_period"]["omega_n_radps"].get<double>() / 0.771, 1.0, 0.10);
  EXPECT_NEAR(j["modes"]["short_period"]["zeta"].get<double>() / 0.616, 1.0, 0.10);
  const CliResult bad = run({"trim", "--aircraft", b747, "--altitude-m", "0", "--mach", "0.198", "--configuration",
                             "flaps_30"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err, "fdibench trim: --configuration flaps_30: expected one of clean, flaps_20, landing\n");
  // Clean at M 0.198 is below the clean model's stall: the trim says so.
  const CliResult slow = run({"trim", "--aircraft", b747, "--altitude-m", "0", "--mach", "0.198"});
  EXPECT_EQ(slow.exit_code, 2);
  EXPECT_NE(slow.err.find("too slow"), std::string::npos) << slow.err;
}

// A flight with turbulence is reproduced by its seed: the same seed gives the same CSV byte for
// byte, another seed another flight.
TEST_F(Cli, TurbulenceIsReproducedByItsSeed) {
  const fs::path flight = dir_ / "gusty.yaml";
  {
    std::ofstream f(flight);
    f << "aircraft: " << fdi::test::source_path("scenarios/aircraft/rcam.yaml") << "\n"
      << "initial: {altitude_m: 600, tas_mps: 80}\n"
      << "air: {turbulence: {intensity: moderate, seed: 1}}\n"
      << "duration_s: 5\n";
  }
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const fs::path a = dir_ / "a.csv", b = dir_ / "b.csv", c = dir_ / "c.csv";
  ASSERT_EQ(run({"simulate", flight.string(), "--out", a.string(), "--seed", "5"}).exit_code, 0);
  ASSERT_EQ(run({"simulate", flight.string(), "--out", b.string(), "--seed", "5"}).exit_code, 0);
  const CliResult rc = run({"simulate", flight.string(), "--out", c.string(), "--seed", "6"});
  ASSERT_EQ(rc.exit_code, 0) << rc.err;
  EXPECT_EQ(rc.err.find("no random element"), std::string::npos);  // the seed was used
  EXPECT_EQ(slurp(a), slurp(b));
  EXPECT_NE(slurp(a), slurp(c));
}

// A write that fails (here a full device) is a runtime failure, not a silently short CSV.
TEST_F(Cli, SimulateToAFullDiskFails) {
  ASSERT_TRUE(fs::exists("/dev/full"));  // Linux always has it
  const CliResult r = run({"simulate", kApproach, "--out", "/dev/full"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("error: writing /dev/full failed after "), std::string::npos) << r.err;
}

}  // namespace cli_test
