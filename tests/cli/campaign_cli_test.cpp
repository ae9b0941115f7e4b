// `fdibench run`, interrupted as users interrupt it, and `fdibench replay`, end to end:
//  - SIGKILL after some batches were committed: --resume completes the campaign with the results
//    digest of a run never interrupted;
//  - SIGINT: the finished runs are committed, the exit code is 1, and --resume completes it;
//  - replay reruns one run exactly: its CSV is the stored history byte for byte, and the scores
//    and flags it shows are the stored ones;
//  - --force on what is not a results database removes nothing; failed runs come first in the
//    report and exit with 3 unless --max-failed allows them.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <cstdio>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include "cli_runner.hpp"
#include "numeric_csv.hpp"
#include "fdi/store/results_store.hpp"

namespace campaign_cli_test {

namespace fs = std::filesystem;
using fdi::test::CliResult;

constexpr int kSamples = 60;  // x 2 fault cases = 120 runs: batches of 32 commit at 32, 64, 96

class CampaignCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("fdibench-campaign-cli-" + std::string(info->name()) + "-" +
                                        std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // Short cruises (10 s, no turbulence), so that a campaign of 120 runs takes seconds.
    std::ofstream(dir_ / "short.yaml") << "aircraft: " << fdi::test::source_path("scenarios/aircraft/b747.yaml") << "\n"
                                       << "initial: {altitude_ft: 35000, mach: 0.8, heading_deg: 90, trim: level}\n"
                                       << "duration_s: 10\nrate_hz: 100\n"
                                       << "autopilot: {altitude_hold: true, speed_hold: true, heading_hold: true}\n";
    std::ofstream(dir_ / "estimators.yaml") << "estimators:\n  - {type: kinematic_aekf, name: aekf}\n"
                                            << "  - {type: triplex_voter, name: voter}\n";
    std::ofstream(dir_ / "fault.yaml") << "name: runaway\nmax_detection_time_s: 4\nfaults:\n"
                                       << "  - {channel: alpha, sensors: [1, 2], type: runaway, rate_deg_per_s: 3, onset_s: 5}\n";
    campaign_ = (dir_ / "c.yaml").string();
    std::ofstream(campaign_) << "seed: 11\nflights: [{name: cruise, file: short.yaml}]\n"
                             << "sensors: " << fdi::test::source_path("scenarios/sensors/default.yaml") << "\n"
                             << "estimators: estimators.yaml\n"
                             << "dispersions:\n  monte_carlo:\n    runs: " << kSamples << "\n"
                             << "    draw: {mass_kg: {uniform: [260000, 320000]}, alpha_noise_scale: {uniform: [0.5, 2]}}\n"
                             << "fault_cases: [{file: fault.yaml, name: runaway}, {name: fault-free}]\n"
                             << "histories: {per_fault_case: 1}\n";
  }
  void TearDown() override {
    if (!::testing::Test::HasFailure()) fs::remove_all(dir_);
  }

  CliResult run(const std::vector<std::string>& args) { return fdi::test::run_fdibench(args, dir_ / "stderr.txt"); }

  // Starts `fdibench ARGS` in the background (stdout and stderr to files); returns its pid.
  pid_t start(const std::vector<std::string>& args) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      const int out = ::open((dir_ / "bg.out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = ::open((dir_ / "bg.err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(out, 1);
      ::dup2(err, 2);
      std::vector<std::string> argv_s{fdi::test::fdibench_binary()};
      argv_s.insert(argv_s.end(), args.begin(), args.end());
      std::vector<char*> argv;
      for (auto& a : argv_s) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    return pid;
  }

  // Runs stored in `db` (0 while it is being created).
  static std::size_t stored(const std::string& db) {
    try {
      const fdi::ResultsStore s(db, fdi::ResultsStore::Mode::read);
      return s.stored_run_keys().size();
    } catch (const std::exception&) {
      return 0;
    }
  }

  // Waits until a batch is committed in `db` (the process still running), then sends `signal`.
  // Returns the runs stored when it was sent; 0 if the process ended first.
  static std::size_t signal_after_first_batch(pid_t pid, const std::string& db, int signal) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (std::chrono::steady_clock::now() < deadline) {
      if (::waitpid(pid, nullptr, WNOHANG) == pid) return 0;
      if (const std::size_t n = stored(db); n > 0) {
        ::kill(pid, signal);
        return n;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ::kill(pid, SIGKILL);
    return 0;
  }

  std::string digest(const std::string& db) const {
    return fdi::ResultsStore(db, fdi::ResultsStore::Mode::read).results_digest();
  }

  // The digest of the campaign run without interruption.
  std::string reference() {
    const std::string db = (dir_ / "reference.db").string();
    const CliResult r = run({"run", campaign_, "--db", db, "--threads", "1", "--quiet"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(stored(db), 2u * kSamples);
    return digest(db);
  }

  fs::path dir_;
  std::string campaign_;
};

TEST_F(CampaignCli, KilledThenResumedGivesTheResultsOfAnUninterruptedRun) {
  const std::string db = (dir_ / "killed.db").string();
  const pid_t pid = start({"run", campaign_, "--db", db, "--threads", "2", "--quiet"});
  ASSERT_GT(pid, 0);
  const std::size_t when_killed = signal_after_first_batch(pid, db, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_GT(when_killed, 0u) << "the campaign ended before a batch was seen committed";
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  // Whole batches only: a batch is one transaction.
  const std::size_t kept = stored(db);
  EXPECT_GE(kept, when_killed);
  EXPECT_LT(kept, 2u * kSamples);
  // Without --resume the database is refused, never overwritten.
  const CliResult refused = run({"run", campaign_, "--db", db, "--quiet"});
  EXPECT_EQ(refused.exit_code, 1) << refused.err;
  EXPECT_EQ(stored(db), kept);
  const CliResult resumed = run({"run", campaign_, "--db", db, "--resume", "--threads", "2", "--quiet"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find(fmt::format("done: {} runs ({} now, 0 failed)", 2 * kSamples, 2 * kSamples - kept)),
            std::string::npos)
      << resumed.err;
  EXPECT_EQ(digest(db), reference());
}

TEST_F(CampaignCli, InterruptedCommitsTheFinishedRunsAndExitsWithOne) {
  const std::string db = (dir_ / "interrupted.db").string();
  const pid_t pid = start({"run", campaign_, "--db", db, "--threads", "2", "--quiet"});
  ASSERT_GT(pid, 0);
  ASSERT_GT(signal_after_first_batch(pid, db, SIGINT), 0u) << "the campaign ended before a batch was seen committed";
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  // Every run finished before it stopped is stored: the count it prints is the database's.
  const std::size_t kept = stored(db);
  EXPECT_LT(kept, 2u * kSamples);
  const std::string err = fdi::test::file_text(dir_ / "bg.err");
  EXPECT_NE(err.find(fmt::format("interrupted: {} of {} runs stored in {}; complete them with --resume", kept,
                                 2 * kSamples, db)),
            std::string::npos)
      << err;
  EXPECT_EQ(fdi::test::file_text(dir_ / "bg.out"), "");  // no table for an unfinished campaign
  const CliResult resumed = run({"run", campaign_, "--db", db, "--resume", "--quiet"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(digest(db), reference());
}


// The score JSON writes NaN and infinities as "nan", "inf", "-inf".
double json_number(const nlohmann::json& j) { return j.is_string() ? std::stod(j.get<std::string>()) : j.get<double>(); }

TEST_F(CampaignCli, ReplayRerunsARunExactly) {
  const std::string db = (dir_ / "r.db").string();
  ASSERT_EQ(run({"run", campaign_, "--db", db, "--quiet"}).exit_code, 0);
  const fdi::ResultsStore store(db, fdi::ResultsStore::Mode::read);
  // A run whose history is stored (the first of its fault case), and one whose history is not.
  const auto with_history = store.run("cruise/mc000/runaway"), without = store.run("cruise/mc007/runaway");
  ASSERT_TRUE(with_history && without);
  ASSERT_FALSE(with_history->history_csv.empty());
  ASSERT_TRUE(without->history_csv.empty());

  const fs::path a = dir_ / "a.csv", b = dir_ / "out" / "b.csv";
  CliResult r = run({"replay", db, with_history->run_key, "--out", a.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("the replayed scores and history equal the stored ones"), std::string::npos) << r.err;
  EXPECT_EQ(fdi::test::file_text(a), with_history->history_csv);

  r = run({"replay", db, without->run_key, "--out", b.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("the replayed scores equal the stored ones"), std::string::npos) << r.err;
  const fdi::test::NumericCsv h = fdi::test::parse_numeric_csv(fdi::test::file_text(b));
  ASSERT_GT(h.rows.size(), 900u);
  // Truth, frames and every estimator's outputs, on every air-data channel: t, the truth of
  // V_tas, alpha, beta, CAS, Mach, Ps, Pt and Tt, their 3 x 8 sensors, then 8 channels x
  // (estimate, 3 scores, 3 flags) per estimator.
  ASSERT_EQ(h.header.size(), 1u + 8u + 24u + without->estimators.size() * 8u * 7u);
  for (const char* c : {"t", "truth_V_tas", "truth_alpha", "truth_beta", "truth_cas", "truth_mach", "truth_ps",
                        "truth_pt", "truth_tt", "vtas_1", "alpha_2", "beta_3", "cas_1", "mach_3", "ps_1", "pt_2", "tt_3"})
    EXPECT_GE(h.column(c), 0) << c;
  for (const auto& e : without->estimators)
    for (const char* c : {".V_tas_hat", ".alpha_hat", ".score_alpha_1", ".flag_alpha_1", ".score_beta_3", ".flag_V_tas_2",
                          ".cas_hat", ".mach_hat", ".score_ps_1", ".flag_pt_2", ".score_tt_3"})
      EXPECT_GE(h.column(e.estimator + c), 0) << e.estimator << c;
  // The truth's air data is the flight's, held by the autopilot: Mach 0.8 at 35 000 ft in the ISA
  // (218.81 K, 23 842 Pa: a = 296.54 m/s, impact pressure 12 500 Pa, CAS 139.89 m/s, by hand from
  // the ISA and the subsonic pitot formula).
  for (const auto& row : h.rows) {
    const double tas = row[h.column("truth_V_tas")], cas = row[h.column("truth_cas")], mach = row[h.column("truth_mach")];
    ASSERT_NEAR(mach, 0.8, 0.005) << "t = " << row[0];
    ASSERT_NEAR(cas, 139.89 * mach / 0.8, 0.5) << "t = " << row[0];  // CAS/M: 174.86 m/s within 0.1 here
    ASSERT_NEAR(tas / mach, 296.54, 0.1) << "t = " << row[0];
    // The probes' truth: Ps of 35 000 ft (the altitude hold keeps it within a few metres), Pt the
    // impact pressure above it, Tt = Ts (1 + 0.2 M^2).
    const double ps = row[h.column("truth_ps")], pt = row[h.column("truth_pt")], tt = row[h.column("truth_tt")];
    ASSERT_NEAR(ps, 23842.0, 150.0) << "t = " << row[0];
    ASSERT_NEAR(pt - ps, 12500.0 * (mach / 0.8) * (mach / 0.8), 250.0) << "t = " << row[0];
    ASSERT_NEAR(tt, 218.81 * (1.0 + 0.2 * mach * mach), 0.3) << "t = " << row[0];
    // Each ADIRU's CAS, Mach and probes are its own measurement of the same air (default sensor
    // errors: tens of pascals, tenths of a kelvin).
    for (int i = 1; i <= 3; ++i) {
      const std::string n = std::to_string(i);
      ASSERT_NEAR(row[h.column("cas_" + n)], cas, 2.0) << "t = " << row[0];
      ASSERT_NEAR(row[h.column("mach_" + n)], mach, 0.01) << "t = " << row[0];
      ASSERT_NEAR(row[h.column("ps_" + n)], ps, 200.0) << "t = " << row[0];
      ASSERT_NEAR(row[h.column("pt_" + n)], pt, 200.0) << "t = " << row[0];
      ASSERT_NEAR(row[h.column("tt_" + n)], tt, 2.0) << "t = " << row[0];
    }
  }
  // Its scores and flags are the stored ones, bit for bit: per monitored vane, the first flag is
  // at the stored t_first_flag_s and the largest score while it is healthy (before its onset) is
  // the stored healthy maximum (for an estimator that confirms on one sample, whose confirmed
  // score is its score: the AEKF).
  int checked = 0;
  for (const auto& e : without->estimators) {
    SCOPED_TRACE(e.estimator);
    const auto score = nlohmann::json::parse(e.score_json);
    const bool one_sample = score.at("confirm_samples") == 1;
    for (const auto& trace : score.at("sensors")) {
      const int signal = trace.at("signal").get<int>();
      if (signal < 0 || signal >= 3) continue;  // alpha_1..3 (Signal order)
      const std::string n = std::to_string(signal + 1);
      const int flag = h.column(e.estimator + ".flag_alpha_" + n), s = h.column(e.estimator + ".score_alpha_" + n);
      const double onset = json_number(trace.at("onset_s"));  // NaN: healthy all along
      double first_flag = std::nan(""), max_healthy = -INFINITY;
      for (const auto& row : h.rows) {
        if (std::isnan(first_flag) && row[flag] == 1) first_flag = row[0];
        if (!(row[0] >= onset) && !std::isnan(row[s])) max_healthy = std::max(max_healthy, row[s]);
      }
      const double stored_flag = json_number(trace.at("t_first_flag_s"));
      if (std::isnan(stored_flag)) {
        EXPECT_TRUE(std::isnan(first_flag)) << "alpha_" << n;
      } else {
        EXPECT_EQ(first_flag, stored_flag) << "alpha_" << n;
      }
      if (one_sample) {
        EXPECT_EQ(max_healthy, json_number(trace.at("max_healthy_score"))) << "alpha_" << n;
      }
      checked += one_sample;
      ++checked;
    }
  }
  EXPECT_GE(checked, 6);  // flags of 3 vanes x 2 estimators, maxima of the AEKF's 3
  // The runaway on vanes 1 and 2 was flagged by the AEKF, as stored.
  EXPECT_TRUE(without->estimators[0].detected);

  r = run({"replay", db, "cruise/mc999/runaway", "--out", a.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no run 'cruise/mc999/runaway' in this campaign"), std::string::npos) << r.err;
}

// validate estimates the cost by flying one sample 4 s and 8 s: on these 10 s cruises the
// database it announces is within a factor of 2 of the one the run writes (the sizes, not the
// times, are checked here: a time on a shared machine is not a result).
TEST_F(CampaignCli, ValidateEstimatesTheCostAndTheDatabase) {
  const CliResult v = run({"validate", campaign_});
  ASSERT_EQ(v.exit_code, 0) << v.err;
  EXPECT_NE(v.out.find(campaign_ + ": valid. 1 flights x 60 samples = 60 flight samples; 2 fault cases; 120 runs; "),
            std::string::npos)
      << v.out;
  EXPECT_NE(v.out.find("estimate (one sample of each flight flown 4 s and 8 s now, extrapolated;"), std::string::npos);
  EXPECT_NE(v.out.find(fmt::format(" on {} cores\n", std::thread::hardware_concurrency())), std::string::npos) << v.out;
  const auto at = v.out.find("  database   ");
  ASSERT_NE(at, std::string::npos) << v.out;
  double size = 0.0;
  char unit[8] = {};
  ASSERT_EQ(std::sscanf(v.out.c_str() + at, "  database   %lf %7s", &size, unit), 2) << v.out;
  const double estimated = size * (std::string(unit) == "kB" ? 1e3 : std::string(unit) == "MB" ? 1e6 : 1e9);

  const std::string db = (dir_ / "r.db").string();
  ASSERT_EQ(run({"run", campaign_, "--db", db, "--quiet"}).exit_code, 0);
  const double stored = static_cast<double>(fs::file_size(db));
  EXPECT_GT(estimated, 0.5 * stored) << "estimated " << estimated << " bytes, stored " << stored;
  EXPECT_LT(estimated, 2.0 * stored) << "estimated " << estimated << " bytes, stored " << stored;

  const CliResult counts_only = run({"validate", campaign_, "--no-estimate"});
  EXPECT_EQ(counts_only.exit_code, 0);
  EXPECT_EQ(counts_only.out.find("estimate"), std::string::npos) << counts_only.out;
}

TEST_F(CampaignCli, ForceNeverDeletesWhatIsNotAResultsDatabase) {
  // As a user tried it: --force on a CSV and on directories replaced or removed them.
  const fs::path csv = dir_ / "precious.csv";
  std::ofstream(csv) << "t,alpha\n0,1\n";
  fs::create_directories(dir_ / "results" / "old");
  const CliResult on_csv = run({"run", campaign_, "--db", csv.string(), "--force", "--quiet"});
  EXPECT_EQ(on_csv.exit_code, 1);
  EXPECT_NE(on_csv.err.find("is not an fdibench results database (the file is not SQLite): --force deletes only those; "
                            "nothing was removed"),
            std::string::npos)
      << on_csv.err;
  EXPECT_EQ(fdi::test::file_text(csv), "t,alpha\n0,1\n");
  const CliResult on_dir = run({"run", campaign_, "--db", (dir_ / "results").string(), "--force", "--quiet"});
  EXPECT_EQ(on_dir.exit_code, 1);
  EXPECT_NE(on_dir.err.find("is a directory, not a results database"), std::string::npos) << on_dir.err;
  EXPECT_TRUE(fs::is_directory(dir_ / "results" / "old"));
}

TEST_F(CampaignCli, FailedRunsComeFirstAndExitThree) {
  // As a user found it: a campaign whose dispersed Mach cannot be flown at FL350 printed "done" and
  // exited 0, its failures in the last column of the table.
  const std::string c = (dir_ / "failing.yaml").string();
  std::ofstream(c) << "seed: 5\nflights: [{name: cruise, file: short.yaml}]\n"
                   << "sensors: " << fdi::test::source_path("scenarios/sensors/default.yaml") << "\n"
                   << "estimators: estimators.yaml\n"
                   << "dispersions:\n  monte_carlo:\n    runs: 12\n    draw: {mach: {uniform: [0.05, 0.85]}}\n"
                   << "fault_cases: [{name: fault-free}]\n";
  const std::string db = (dir_ / "failing.db").string();
  const CliResult r = run({"run", c, "--db", db, "--quiet"});
  std::size_t failed = 0;
  fdi::ResultsStore(db, fdi::ResultsStore::Mode::read).for_each_run([&](const fdi::StoredRun& s) { failed += !s.ok; });
  ASSERT_GT(failed, 0u) << "the fixture should fail some runs: the low Mach numbers cannot be trimmed at FL350";
  ASSERT_LT(failed, 12u) << "and fly the others";
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const std::string head = fmt::format("## Failed runs: {} of 12 ({:.1f} %)\n", failed, 100.0 * failed / 12);
  EXPECT_EQ(r.out.substr(0, head.size()), head) << r.out;
  EXPECT_NE(r.out.find("cannot be trimmed: too slow: steady flight at … m/s"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find(fmt::format("error: {} of 12 runs failed", failed)), std::string::npos) << r.err;
  // A script that accepts some failures says how many; csv keeps one table, the reasons on stderr.
  const CliResult allowed = run({"run", c, "--db", db, "--resume", "--quiet", "--max-failed", "100", "--format", "csv"});
  EXPECT_EQ(allowed.exit_code, 0) << allowed.err;
  EXPECT_EQ(allowed.out.find("Failed runs"), std::string::npos);
  EXPECT_NE(allowed.err.find(fmt::format("failed runs: {} of 12", failed)), std::string::npos) << allowed.err;
  const CliResult report = run({"report", db});
  EXPECT_EQ(report.exit_code, 0);
  EXPECT_EQ(report.out.substr(0, head.size()), head);
}

// A simulation that diverges in flight (issue 20 §6: the RCAM in a steady 7 deg descent from
// -1000 ft leaves the atmosphere model's -1000 m) fails its own run, with the time and the reason;
// the campaign flies and stores its other run.
TEST_F(CampaignCli, ADivergedSimulationFailsItsRunNotTheCampaign) {
  std::ofstream(dir_ / "dive.yaml") << "aircraft: " << fdi::test::source_path("scenarios/aircraft/rcam.yaml") << "\n"
                                    << "initial: {altitude_ft: 3000, tas_mps: 80, gamma_deg: -7, heading_deg: 0, trim: level}\n"
                                    << "duration_s: 90\nrate_hz: 100\n";
  std::ofstream(dir_ / "voter.yaml") << "estimators:\n  - {type: triplex_voter, name: voter}\n";
  const std::string c = (dir_ / "dive-campaign.yaml").string();
  std::ofstream(c) << "seed: 3\nflights: [{name: dive, file: dive.yaml}]\n"
                   << "sensors: " << fdi::test::source_path("scenarios/sensors/default.yaml") << "\n"
                   << "estimators: voter.yaml\n"
                   << "dispersions:\n  parametric:\n    points: [{altitude_ft: 3000}, {altitude_ft: -1000}]\n"
                   << "fault_cases: [{name: fault-free}]\n";
  const std::string db = (dir_ / "dive.db").string();
  const CliResult r = run({"run", c, "--db", db, "--quiet"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const fdi::ResultsStore store(db, fdi::ResultsStore::Mode::read);
  const auto ok = store.run("dive/p000/fault-free");
  const auto failed = store.run("dive/p001/fault-free");
  ASSERT_TRUE(ok && failed) << "both runs are stored";
  EXPECT_TRUE(ok->ok) << ok->error;
  EXPECT_EQ(ok->estimators.size(), 1u);
  ASSERT_FALSE(failed->ok);
  double t = 0.0;
  ASSERT_EQ(std::sscanf(failed->error.c_str(), "simulation failed at t = %lf s: ", &t), 1) << failed->error;
  EXPECT_NE(failed->error.find(": altitude outside the atmosphere model (-1000 to 20000 m)"), std::string::npos);
  // The steady descent reaches -1000 m after (1000 - 304.8) m / (80 sin 7 deg) = 71.3 s; the
  // flight, not held on its path, drifts from it: within 10 %.
  const double steady = (1000.0 - 304.8) / (80.0 * std::sin(7.0 * M_PI / 180.0));
  EXPECT_NEAR(t, steady, 0.1 * steady);
}

TEST_F(CampaignCli, AFullDiskStopsWithItsCauseAndResumeCompletes) {
  // The disk fills as a file-size limit (ulimit -f, in /bin/sh's 512-byte blocks): the portable
  // way to fill it in a test without mounting a small file system (which needs privileges). 3.3 MB
  // takes the first batches of this campaign and its two histories, not all of them.
  const std::string db = (dir_ / "full.db").string();
  std::string cmd = "ulimit -f 6500 && exec " + fdi::test::shell_quote(fdi::test::fdibench_binary());
  for (const std::string a : {"run", campaign_.c_str(), "--db", db.c_str(), "--threads", "1", "--quiet"})
    cmd += ' ' + fdi::test::shell_quote(a);
  const CliResult full = fdi::test::run_shell(cmd, dir_ / "full.err");
  EXPECT_EQ(full.exit_code, 1) << full.err;
  EXPECT_NE(full.err.find("error: " + db + ": cannot write the results database: the disk is full, a file-size limit "
                          "(ulimit -f) was reached, or the device failed"),
            std::string::npos)
      << full.err;
  const std::size_t kept = stored(db);  // the database still opens, with whole batches only
  EXPECT_GT(kept, 0u);
  EXPECT_LT(kept, 2u * kSamples);
  EXPECT_EQ(kept % 32, 0u);
  const CliResult resumed = run({"run", campaign_, "--db", db, "--resume", "--threads", "2", "--quiet"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(digest(db), reference());
}

TEST_F(CampaignCli, ReplayFromAnotherDirectoryAndAfterAFileChanged) {
  // As a user found it: a campaign run with a relative path failed to replay from another
  // directory ("cannot open the file"), and after one file changed the replay said only that
  // "(or a file it names) has changed".
  const std::string quoted = fdi::test::shell_quote(fdi::test::fdibench_binary());
  const auto in = [&](const fs::path& where, const std::string& args) {
    return fdi::test::run_shell("cd " + fdi::test::shell_quote(where.string()) + " && " + quoted + " " + args,
                                dir_ / "shell.err");
  };
  ASSERT_EQ(in(dir_, "run c.yaml --db r.db --quiet").exit_code, 0);
  const std::string db = (dir_ / "r.db").string();
  const std::string out = (dir_ / "replayed.csv").string();
  std::ofstream(dir_ / "fault.yaml", std::ios::app) << "# edited after the campaign ran\n";
  const std::string args = fdi::test::shell_quote(db) + " cruise/mc000/runaway --out " + fdi::test::shell_quote(out);
  const CliResult stored = in(fs::temp_directory_path(), "replay " + args);
  ASSERT_EQ(stored.exit_code, 0) << stored.err;
  EXPECT_NE(stored.err.find("the replayed scores and history equal the stored ones"), std::string::npos) << stored.err;
  const CliResult disk = in(dir_, "replay " + args + " --from-disk");
  EXPECT_EQ(disk.exit_code, 1);
  EXPECT_NE(disk.err.find("error: a file of the campaign has changed since " + db + " was written: fault.yaml\n"),
            std::string::npos)
      << disk.err;
  // Stored texts that do not give the stored hash (here the hash altered): no file to name, so
  // the replay says what that means instead of an empty list.
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, "UPDATE campaign SET value = '0000000000000000' WHERE key = 'hash'", nullptr, nullptr,
                         nullptr),
            SQLITE_OK);
  sqlite3_close(raw);
  const CliResult altered = in(dir_, "replay " + args);
  EXPECT_EQ(altered.exit_code, 1);
  EXPECT_NE(altered.err.find("error: " + db + "'s stored files do not give its campaign's hash"), std::string::npos)
      << altered.err;
}

}  // namespace campaign_cli_test
