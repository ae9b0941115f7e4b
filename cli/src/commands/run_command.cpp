// fdibench run / validate / report / replay: a campaign from its file to its tables.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "fdi/analysis/table_writers.hpp"
#include "fdi/runner/campaign_estimate.hpp"
#include "fdi/runner/campaign_runner.hpp"
#include "commands.hpp"
#include "fdi/runner/loaded_campaign.hpp"
#include "fdi/runner/replay.hpp"
#include "fdi/config/parameters.hpp"
#include "fdi/store/report.hpp"
#include "fdi/store/utc_time.hpp"
#include "version.hpp"
#include "fdi/models/constants.hpp"

namespace fdi::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_sigint(int) {
  g_stop.store(true);
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C kills at once
}

struct RunOptions {
  std::string campaign;
  std::string db;
  int threads = 0;
  bool resume = false, force = false, dry_run = false, quiet = false;
  std::string shard;
  std::string format = "md";
  double max_failed_pct = 0.0;
};

// "K/N" with 1 <= K <= N.
bool parse_shard(const std::string& s, int& k, int& n) {
  const auto slash = s.find('/');
  if (slash == std::string::npos) return false;
  try {
    std::size_t a = 0, b = 0;
    k = std::stoi(s.substr(0, slash), &a);
    n = std::stoi(s.substr(slash + 1), &b);
    return a == slash && b == s.size() - slash - 1 && n >= 1 && k >= 1 && k <= n;
  } catch (const std::exception&) {
    return false;
  }
}

std::string default_db(const LoadedCampaign& c, const std::string& shard) {
  std::string name = c.spec.name;
  if (!shard.empty()) name += "-shard-" + shard.substr(0, shard.find('/')) + "-of-" + shard.substr(shard.find('/') + 1);
  return "out/" + name + ".db";
}

CampaignMeta meta_of(const LoadedCampaign& c, const std::string& shard) {
  CampaignMeta m;
  m.campaign_file = c.spec.file;
  m.campaign_text = c.resolved_text;
  m.hash = campaign_hash(c.resolved_text);
  m.seed = c.spec.seed;
  m.version = FDI_VERSION;
  m.shard = shard;
  m.files = c.files;
  return m;
}

// The detection tables of `store`, its failed runs first: a section of the Markdown document, and
// on standard error for csv, latex and json, which stay one table each for the programs that read
// them.
std::string tables_with_failures(const ResultsStore& store, const FailureSummary& failures, bool by_flight,
                                 TableFormat format) {
  std::string tables = write_table(report_rows(store, by_flight), format);
  if (format == TableFormat::markdown) return failure_summary_markdown(failures) + tables;
  std::cerr << failure_summary_text(failures);
  return tables;
}

std::string parameters_help() {
  std::string s = "Dispersible parameters (docs/campaign-format.md):\n";
  for (const auto& p : dispersible_parameters()) s += fmt::format("  {:<26} {:<5} {}\n", p.name, p.unit, p.description);
  return s;
}

}  // namespace

Command add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand("run", "Run a campaign: every flight sample x fault case x estimator, stored in a results database");
  sub->add_option("campaign", o->campaign, "Campaign file (scenarios/campaigns/*.yaml; docs/campaign-format.md)")
      ->required()->check(CLI::ExistingFile);
  sub->add_option("--db", o->db, "Results database (default: out/NAME.db, NAME the campaign's name)");
  sub->add_option("--threads", o->threads, "Worker threads (default: every core); results do not depend on it")
      ->check(CLI::NonNegativeNumber);
  auto* resume = sub->add_flag("--resume", o->resume,
                               "Complete the campaign stored in --db (after an interruption); a finished one is reported again");
  sub->add_flag("--force", o->force, "Delete an existing --db and start again (only an fdibench results database: another file or a directory is refused, and kept)")->excludes(resume);
  sub->add_option("--shard", o->shard, "Run shard K of N (K/N) of the flight samples into its own database; fdibench merge joins them");
  sub->add_flag("--dry-run", o->dry_run, "Write the resolved run table as CSV on standard output and run nothing");
  sub->add_option("--format", o->format, "Table printed at the end: md, csv, latex or json")
      ->check(CLI::IsMember({"md", "csv", "latex", "json"}));
  sub->add_flag("--quiet", o->quiet, "No progress output");
  sub->add_option("--max-failed", o->max_failed_pct,
                  "PCT: the most failed runs, in percent of the campaign's, that still exit 0 (default 0: any failed "
                  "run exits 3)")
      ->check(CLI::Range(0.0, 100.0));
  sub->footer(
      "A flight sample is simulated once and shared by its fault cases; every estimator sees the same\n"
      "frames. Runs are committed in batches as they finish: Ctrl-C stops after committing them, and\n"
      "--resume completes the campaign with the same results as an uninterrupted run (same for\n"
      "--threads and --shard). An existing database is never overwritten without --force, and one of\n"
      "another campaign (other hash) is never resumed. A failed run (a flight that cannot be trimmed, a\n"
      "simulation that leaves the atmosphere) is stored with its reason and the campaign goes on; the\n"
      "report puts the failed runs first, their reasons grouped.\n"
      "Exit: 0 done, 1 interrupted or failed to store, 2 bad campaign or options, 3 done but more runs\n"
      "failed than --max-failed allows (any, by default).\n\n" +
      parameters_help() +
      "\nExamples:\n"
      "  fdibench run scenarios/campaigns/van-eykeren-chu-table2.yaml\n"
      "  fdibench run scenarios/campaigns/van-eykeren-chu-table2.yaml --dry-run > runs.csv\n"
      "  fdibench run C.yaml --shard 1/2 --db s1.db & fdibench run C.yaml --shard 2/2 --db s2.db; fdibench merge all.db s1.db s2.db");
  return [o]() -> int {
    int k = 1, n = 1;
    if (!o->shard.empty() && !parse_shard(o->shard, k, n)) {
      std::cerr << "error: --shard expects K/N with 1 <= K <= N, got '" << o->shard << "'\n";
      return kExitUsage;
    }
    const LoadedCampaign campaign = load_campaign(o->campaign);
    RunTable table = build_run_table(campaign.spec);
    if (n > 1) table = shard_of(table, k, n);
    if (o->dry_run) {
      write_run_table_csv(campaign.spec, table, std::cout);
      return kExitOk;
    }
    const std::string db = o->db.empty() ? default_db(campaign, o->shard) : o->db;
    const std::filesystem::path dbp(db);
    if (dbp.has_parent_path()) std::filesystem::create_directories(dbp.parent_path());
    const ResultsStore::Mode mode = o->force ? ResultsStore::Mode::force : o->resume ? ResultsStore::Mode::resume
                                                                                        : ResultsStore::Mode::create;
    ResultsStore store(db, mode, meta_of(campaign, n > 1 ? o->shard : ""));
    if (const auto finished = store.finished_at())
      std::cerr << fmt::format("note: {} holds this campaign, finished {}; its table follows (--force starts afresh)\n",
                               db, *finished);
    std::cerr << fmt::format("campaign {}: {} flight samples, {} runs, {} estimators -> {}\n", campaign.spec.name,
                             table.samples.size(), table.runs.size(), campaign.estimators.size(), db);
    RunnerOptions ro;
    ro.threads = o->threads;
    ro.stop = &g_stop;
    ro.progress = o->quiet ? nullptr : &std::cerr;
    ro.terminal = isatty(STDERR_FILENO);
    g_stop.store(false);
    std::signal(SIGINT, on_sigint);
    const CampaignSummary s = run_campaign(campaign, table, store, ro);
    std::signal(SIGINT, SIG_DFL);
    table = RunTable{};  // the report reads the database only: the peak memory is one or the other
    if (s.interrupted) {
      std::cerr << fmt::format("interrupted: {} of {} runs stored in {}; complete them with --resume\n",
                               s.stored_before + s.ran, s.runs, db);
      return kExitFailure;
    }
    if (!store.finished_at()) store.mark_finished(utc_now());
    std::cerr << fmt::format("done: {} runs ({} now, {} failed) in {:.1f} s\n", s.runs, s.ran, s.failed, s.wall_s);
    const FailureSummary failures = failure_summary(store);
    std::cout << tables_with_failures(store, failures, false, *table_format_from_name(o->format));
    if (failures.failed_pct() > o->max_failed_pct) {
      std::cerr << fmt::format("error: {} of {} runs failed ({:.1f} %), more than --max-failed {} % allows: exit {}\n",
                               failures.failed, failures.runs, failures.failed_pct(), o->max_failed_pct,
                               kExitRunsFailed);
      return kExitRunsFailed;
    }
    return kExitOk;
  };
}

Command add_validate_command(CLI::App& app) {
  struct Opt {
    std::string file;
    bool no_estimate = false;
  };
  auto o = std::make_shared<Opt>();
  CLI::App* sub = app.add_subcommand("validate", "Check a campaign file and every file it names, without running anything");
  sub->add_option("campaign", o->file, "Campaign file")->required()->check(CLI::ExistingFile);
  sub->add_flag("--no-estimate", o->no_estimate, "Check and count only: do not fly the probes that estimate the cost");
  sub->footer(
      "After the checks, validate estimates what the campaign will cost on this machine: it flies one\n"
      "sample of each flight for 4 s and 8 s (a recorded flight whole), extrapolates its CPU time and\n"
      "stored bytes to the flight's duration and the campaign's samples, and prints the CPU time, the\n"
      "wall time on this machine's cores and the database's size, with a warning when the wall time is\n"
      "over an hour or the database over a gigabyte.");
  return [o]() -> int {
    const LoadedCampaign c = load_campaign(o->file);
    const RunTable t = build_run_table(c.spec);
    std::cout << fmt::format("{}: valid. {} flights x {} samples = {} flight samples; {} fault cases; {} runs; "
                             "{} estimators; hash {}\n",
                             o->file, c.spec.flights.size(), c.spec.samples_per_flight(), t.samples.size(),
                             c.fault_cases.size(), t.runs.size(), c.estimators.size(), campaign_hash(c.resolved_text));
    if (!o->no_estimate) {
      const CampaignEstimate e = estimate_campaign(c, t, static_cast<int>(std::thread::hardware_concurrency()));
      std::cout << estimate_text(e);
    }
    return kExitOk;
  };
}

Command add_report_command(CLI::App& app) {
  struct Opt {
    std::string db, format = "md", out;
    std::vector<double> estimation_lambdas;  // lambda_CAS (kt), lambda_alpha (deg)
    bool by_fault_case = false;
    std::string by;  // "flight": the rows split by flight
  };
  auto o = std::make_shared<Opt>();
  CLI::App* sub = app.add_subcommand("report", "Print the detection / DTP / false-alarm tables of a results database");
  sub->add_option("db", o->db, "Results database")->required();
  sub->add_option("--format", o->format, "md (Van Eykeren & Chu Table 2 columns first), csv, latex or json")
      ->check(CLI::IsMember({"md", "csv", "latex", "json"}));
  sub->add_option("--out", o->out, "Write the table to this file instead of standard output");
  sub->add_option("--estimation-errors", o->estimation_lambdas,
                  "LAMBDA_CAS_KT LAMBDA_ALPHA_DEG: instead, the largest CAS and AoA estimation errors of the "
                  "fault runs per flight, Mach bin and estimator, over these target errors (Alcalay et al. Figs. 6-7; "
                  "md or json)")
      ->expected(2);
  sub->add_flag("--by-fault-case", o->by_fault_case, "With --estimation-errors: one row per fault case too");
  sub->add_option("--by", o->by,
                  "flight: one block of rows per flight (fault case x estimator on that flight alone), in every "
                  "format: a table averaged over the flights of an envelope hides a failure in one phase of flight")
      ->check(CLI::IsMember({"flight"}));
  sub->footer("Computed from the database only. docs/analysis.md defines every column.");
  return [o]() -> int {
    const ResultsStore store(o->db, ResultsStore::Mode::read);
    std::string table;
    if (!o->by.empty() && !o->estimation_lambdas.empty()) {
      std::cerr << "error: --by flight splits the detection tables; the --estimation-errors rows are per flight already\n";
      return kExitUsage;
    }
    if (!o->estimation_lambdas.empty()) {
      EstimationTableParams p;
      p.lambda_cas_mps = o->estimation_lambdas[0] * kKtToMps;
      p.lambda_alpha_rad = o->estimation_lambdas[1] * kDegToRad;
      p.by_fault_case = o->by_fault_case;
      std::string why;
      if (!p.is_valid(&why) || (o->format != "md" && o->format != "json")) {
        std::cerr << "error: --estimation-errors: " << (why.empty() ? "the table is written as md or json" : why) << '\n';
        return kExitUsage;
      }
      const auto rows = estimation_table(estimation_records(store), p);
      table = o->format == "json" ? estimation_table_json(rows, p) : estimation_table_markdown(rows, p);
    } else {
      table = tables_with_failures(store, failure_summary(store), o->by == "flight", *table_format_from_name(o->format));
    }
    if (o->out.empty()) {
      std::cout << table;
    } else {
      std::ofstream f(o->out);
      f << table;
      if (!f) {
        std::cerr << "error: cannot write " << o->out << '\n';
        return kExitFailure;
      }
    }
    if (!store.finished_at()) std::cerr << "note: the campaign is not finished (fdibench run --resume completes it)\n";
    return kExitOk;
  };
}

Command add_replay_command(CLI::App& app) {
  struct Opt {
    std::string db, run, out;
    bool from_disk = false;
  };
  auto o = std::make_shared<Opt>();
  CLI::App* sub = app.add_subcommand("replay", "Rerun one stored run exactly and write its time history as CSV");
  sub->add_option("db", o->db, "Results database")->required();
  sub->add_option("run", o->run, "Run key (fdibench list DB --runs)")->required();
  sub->add_option("--out", o->out, "Output CSV: t, truth, the three sensors of V_tas, alpha, beta, every estimator's columns")
      ->required();
  sub->add_flag("--from-disk", o->from_disk,
                "Read the campaign's files from the disk, not from the texts stored in the database: refused, "
                "naming each file that changed, unless they are the stored ones");
  sub->footer(
      "The campaign is read from the texts of its files that the database stored when it ran, so a\n"
      "replay works from any directory and after the files changed on disk (--from-disk checks them\n"
      "instead; a database written before fdibench stored the texts replays from the disk, whose\n"
      "files must be unchanged). The replayed scores (and the history, when the campaign stored this\n"
      "run's) are compared with the stored ones bit for bit: exit 1 if they differ (the CSV is\n"
      "written all the same).");
  return [o]() -> int {
    const ResultsStore store(o->db, ResultsStore::Mode::read);
    const Replay replay = replay_run(store, o->run, o->from_disk ? ReplayFiles::disk : ReplayFiles::stored);
    if (!o->from_disk && !replay.from_stored_files)
      std::cerr << "note: " << o->db << " stores no file texts (written by an older fdibench): replaying from the disk\n";
    if (replay.status == Replay::Status::campaign_changed && replay.changed_files.empty()) {
      // The same texts, another hash: the campaign is read as a different set of files or text.
      std::cerr << fmt::format("error: {}'s stored files do not give its campaign's hash: this fdibench reads a "
                               "campaign differently from the one that wrote it (fdibench {}); replay with that version\n",
                               o->db, store.meta().version);
      return kExitFailure;
    }
    if (replay.status == Replay::Status::campaign_changed) {
      std::cerr << fmt::format("error: {} changed since {} was written: {}\n",
                               replay.changed_files.size() == 1 ? "a file of the campaign has" : "files of the campaign have",
                               o->db, fmt::join(replay.changed_files, ", "));
      if (!store.meta().files.empty())
        std::cerr << "the replay without --from-disk flies the run from the texts stored in the database\n";
      return kExitFailure;
    }
    if (replay.status == Replay::Status::no_such_run) {
      std::cerr << "error: no run '" << o->run << "' in this campaign (fdibench list " << o->db << " --runs)\n";
      return kExitUsage;
    }
    const StoredRun& r = replay.run;
    if (!r.ok) {
      std::cerr << "error: the run failed: " << r.error << '\n';
      return kExitFailure;
    }
    const auto stored = store.run(o->run);
    const std::string differs = stored ? replay_difference(*stored, r) : "";
    const std::filesystem::path p(o->out);
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
    std::ofstream f(o->out);
    f << r.history_csv;
    if (!f) {
      std::cerr << "error: cannot write " << o->out << '\n';
      return kExitFailure;
    }
    std::cerr << "wrote " << o->out << '\n';
    if (!stored) {
      std::cerr << "note: " << o->run << " is not stored in " << o->db << " yet (fdibench run --resume): nothing to compare\n";
    } else if (!differs.empty()) {
      std::cerr << fmt::format("error: the replayed {} differs from the one stored in {}: fdibench or its build changed "
                               "since the campaign ran\n",
                               differs, o->db);
      return kExitFailure;
    } else {
      std::cerr << (stored->history_csv.empty() ? "the replayed scores equal the stored ones\n"
                                                : "the replayed scores and history equal the stored ones\n");
    }
    return kExitOk;
  };
}

}  // namespace fdi::cli
