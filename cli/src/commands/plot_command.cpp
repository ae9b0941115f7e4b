// fdibench plot history|dtp|tuning|estimation: the figures of analysis/plots/*.py (matplotlib,
// PNG by default), fed with what fdibench writes: a replayed run's CSV, the per-run outcomes of a
// database, the tuning sweep, the estimation-error table (Alcalay et al. Figs. 6-7). The scripts and
// their interpreter are found as fdi/plots/plot_scripts.hpp says.
#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "fdi/analysis/estimation_table.hpp"
#include "fdi/analysis/outcomes_csv.hpp"
#include "fdi/analysis/tuning.hpp"
#include "fdi/analysis/tuning_writers.hpp"
#include "commands.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/plots/plot_scripts.hpp"
#include "fdi/store/report.hpp"
#include "fdi/store/score_json.hpp"
#include "fdi/store/tuning_runs.hpp"

namespace fdi::cli {
namespace {

namespace fs = std::filesystem;

// A plot that cannot be made (no interpreter, no script, unknown run): the message is printed.
struct PlotError {
  std::string message;
  int exit_code = kExitFailure;
};

// Runs analysis/plots/SCRIPT (plot_scripts.hpp) and turns its status into the command's exit code.
int run_script(const std::string& script, const std::vector<std::string>& args) {
  int rc = 0;
  try {
    rc = run_plot_script(script, args);
  } catch (const PlotScriptError& e) {
    throw PlotError{e.what()};
  }
  return rc == 0 ? kExitOk : rc == 2 ? kExitUsage : kExitFailure;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  if (!f) throw PlotError{"cannot write " + path.string()};
}

// A scratch file for what the command hands to a script, removed when it goes out of scope.
struct ScratchFile {
  fs::path path;
  explicit ScratchFile(const std::string& suffix)
      : path(fs::temp_directory_path() / fmt::format("fdibench-plot-{}{}", ::getpid(), suffix)) {}
  ~ScratchFile() {
    std::error_code ec;
    fs::remove(path, ec);
  }
};

std::string default_out(const std::string& input, const std::string& suffix) {
  fs::path p(input);
  return (p.parent_path() / (p.stem().string() + suffix)).string();
}

struct HistoryOptions {
  std::string csv, estimator, channel = "alpha", fused, db, run, title, out;
  std::optional<double> threshold;
};

int plot_history(const HistoryOptions& o) {
  std::vector<std::string> args = {o.csv, "--channel", o.channel, "--out", o.out.empty() ? default_out(o.csv, ".png") : o.out};
  if (!o.estimator.empty()) args.insert(args.end(), {"--estimator", o.estimator});
  // Eq. (24)'s fused value needs S factors: the kinematic channels' scores; Alcalay et al.'s air-data
  // channels are scored otherwise.
  const bool kinematic = o.channel == "alpha" || o.channel == "beta" || o.channel == "V_tas";
  args.insert(args.end(), {"--fused", o.fused.empty() ? (kinematic ? "eq24" : "none") : o.fused});
  if (o.threshold) args.insert(args.end(), {"--threshold", fmt::format("{}", *o.threshold)});
  std::string title = o.title;
  if (!o.db.empty()) {
    const ResultsStore store(o.db, ResultsStore::Mode::read);
    const auto run = store.run(o.run);
    if (!run) throw PlotError{fmt::format("no run '{}' in {} (fdibench list {} --runs)", o.run, o.db, o.db), kExitUsage};
    const StoredScore* chosen = nullptr;
    for (const StoredScore& s : run->estimators)
      if (!chosen && (o.estimator.empty() || s.estimator == o.estimator)) chosen = &s;
    if (chosen) {
      const RunScore score = stored_score(o.db, *run, *chosen);
      if (std::isfinite(score.t_onset_s))
        args.insert(args.end(), {"--onset", fmt::format("{}", score.t_onset_s), "--t-max", fmt::format("{}", score.t_max_s)});
      if (o.estimator.empty()) args.insert(args.end(), {"--estimator", chosen->estimator});
    }
    if (title.empty()) title = fmt::format("{} ({})", o.run, run->fault_case);
  }
  if (!title.empty()) args.insert(args.end(), {"--title", title});
  return run_script("run_history.py", args);
}

struct EstimationOptions {
  std::string db, estimator, json, out;
  std::vector<double> lambdas = {5.0, 1.0};  // lambda_CAS (kt), lambda_alpha (deg)
  bool by_fault_case = false;
};

// The table of `fdibench report DB --estimation-errors` (the same function, the same JSON), then
// estimation_errors.py on it.
int plot_estimation(const EstimationOptions& o) {
  EstimationTableParams p;
  p.lambda_cas_mps = o.lambdas[0] * kKtToMps;
  p.lambda_alpha_rad = o.lambdas[1] * kDegToRad;
  p.by_fault_case = o.by_fault_case;
  std::string why;
  if (!p.is_valid(&why)) throw PlotError{"--lambdas: " + why, kExitUsage};
  const ResultsStore store(o.db, ResultsStore::Mode::read);
  std::vector<EstimationRow> rows = estimation_table(estimation_records(store), p);
  if (!o.estimator.empty()) {
    std::erase_if(rows, [&](const EstimationRow& r) { return !selects_estimator(o.estimator, r.estimator); });
    if (rows.empty()) throw PlotError{fmt::format("no fault run of estimator '{}' in {}", o.estimator, o.db), kExitUsage};
  }
  if (rows.empty()) throw PlotError{fmt::format("{} has no fault run to draw", o.db)};
  ScratchFile scratch(".json");
  const fs::path json = o.json.empty() ? scratch.path : fs::path(o.json);
  write_text(json, estimation_table_json(rows, p));
  std::vector<std::string> args = {json.string(), "--out", o.out.empty() ? default_out(o.db, "-estimation.png") : o.out,
                                   "--title",
                                   fmt::format("{}: largest errors after the onset (lambda_CAS = {:g} kt, "
                                               "lambda_alpha = {:g} deg)",
                                               fs::path(o.db).filename().string(), o.lambdas[0], o.lambdas[1])};
  if (o.by_fault_case) args.push_back("--by-fault-case");
  return run_script("estimation_errors.py", args);
}

}  // namespace

Command add_plot_command(CLI::App& app) {
  struct Opt {
    HistoryOptions history;
    std::string dtp_db, dtp_estimator, dtp_csv, dtp_out;
    std::string tuning_input, tuning_out;
    TuneRequest tuning;
    EstimationOptions estimation;
  };
  auto o = std::make_shared<Opt>();
  CLI::App* plot = app.add_subcommand("plot", "Draw a figure with analysis/plots/*.py (python3 + matplotlib): history, dtp, tuning or estimation");
  plot->require_subcommand(1);
  plot->footer(
      "Examples:\n"
      "  fdibench replay out/van-eykeren-chu-table2.db cruise/mc000/case-2 --out out/case-2.csv\n"
      "  fdibench plot history out/case-2.csv --estimator aekf --threshold 10 --db out/van-eykeren-chu-table2.db --run cruise/mc000/case-2\n"
      "  fdibench plot dtp out/van-eykeren-chu-table2.db --out out/dtp.png\n"
      "  fdibench plot tuning out/van-eykeren-chu-table2.db --estimator aekf --out out/tuning.png\n"
      "  fdibench plot estimation out/alcalay-isolated-faults.db --lambdas 5 1 --out out/errors.png\n"
      "The interpreter is FDIBENCH_PYTHON, else python3 or /usr/bin/python3, whichever has matplotlib;\n"
      "the scripts are found in FDIBENCH_PLOTS_DIR, ../share/fdibench/plots beside fdibench, or the source tree.");

  CLI::App* h = plot->add_subcommand(
      "history", "One run against time, as Van Eykeren & Chu Figs. 3-9: the three sensors, fused value, estimate, truth; the scores and T");
  h->add_option("csv", o->history.csv, "Time history CSV (fdibench replay DB RUN --out FILE)")->required()->check(CLI::ExistingFile);
  h->add_option("--estimator", o->history.estimator, "Estimator whose columns to draw (default: the first in the CSV)");
  h->add_option("--channel", o->history.channel, "alpha, beta, V_tas, or Alcalay et al.'s cas, mach, ps, pt, tt (default alpha)")
      ->check(CLI::IsMember({"alpha", "beta", "V_tas", "cas", "mach", "ps", "pt", "tt"}));
  h->add_option("--fused", o->history.fused,
                "eq24: draw Van Eykeren & Chu eq. (24)'s fused value, rebuilt from the scores; none (default for cas, mach, ps, pt, tt)")
      ->check(CLI::IsMember({"eq24", "none"}));
  h->add_option("--threshold", o->history.threshold, "The estimator's threshold T, drawn with the scores");
  auto* db = h->add_option("--db", o->history.db, "The run's database: its fault onset and allowed detection time are drawn")
                 ->check(CLI::ExistingFile);
  h->add_option("--run", o->history.run, "The run's key in --db")->needs(db);
  db->needs(h->get_option("--run"));
  h->add_option("--title", o->history.title, "Figure title (default: the run key with --db, else the CSV's name)");
  h->add_option("--out", o->history.out, "Image to write (default: the CSV's name with .png; .pdf, .svg also work)");

  CLI::App* d = plot->add_subcommand("dtp", "DTP distribution per fault case, one panel per estimator, from a database");
  d->add_option("db", o->dtp_db, "Results database")->required()->check(CLI::ExistingFile);
  d->add_option("--estimator", o->dtp_estimator, "Only this estimator (all its variants) or variant");
  d->add_option("--csv", o->dtp_csv, "Also keep the per-run outcomes the figure is drawn from, as CSV");
  d->add_option("--out", o->dtp_out, "Image to write (default: DB's name with -dtp.png)");

  CLI::App* t = plot->add_subcommand("tuning", "Detection, false alarms and DTP mean against T, one curve per window N");
  t->add_option("input", o->tuning_input, "Results database, or the JSON of fdibench tune --format json (*.json)")
      ->required()->check(CLI::ExistingFile);
  t->add_option("--estimator", o->tuning.estimator, "As fdibench tune --estimator (with a JSON: an estimator of it)");
  t->add_option("--thresholds", o->tuning.thresholds, "As fdibench tune --thresholds (with a database)");
  t->add_option("--out", o->tuning_out, "Image to write (default: the input's name with -tuning.png)");

  CLI::App* e = plot->add_subcommand(
      "estimation", "Largest CAS and AoA estimation errors by Mach over lambda_CAS, lambda_alpha (Alcalay et al. Figs. 6-7)");
  e->add_option("db", o->estimation.db, "Results database")->required()->check(CLI::ExistingFile);
  e->add_option("--lambdas", o->estimation.lambdas,
                "LAMBDA_CAS_KT LAMBDA_ALPHA_DEG, the target errors (default 5 1: docs/alcalay-results.md's choices)")
      ->expected(2);
  e->add_option("--estimator", o->estimation.estimator, "Only this estimator (all its variants) or variant");
  e->add_flag("--by-fault-case", o->estimation.by_fault_case, "One curve per estimator and fault case");
  e->add_option("--json", o->estimation.json,
                "Also keep the table the figure is drawn from (as fdibench report --estimation-errors --format json)");
  e->add_option("--out", o->estimation.out, "Image to write (default: DB's name with -estimation.png)");

  return [o, h, d, t, e]() -> int {
    try {
      if (h->parsed()) return plot_history(o->history);
      if (e->parsed()) return plot_estimation(o->estimation);
      if (d->parsed()) {
        const ResultsStore store(o->dtp_db, ResultsStore::Mode::read);
        ScratchFile scratch(".csv");
        const fs::path csv = o->dtp_csv.empty() ? scratch.path : fs::path(o->dtp_csv);
        write_text(csv, outcomes_csv(analysis_records(store), o->dtp_estimator));
        return run_script("dtp_distribution.py",
                          {csv.string(), "--out", o->dtp_out.empty() ? default_out(o->dtp_db, "-dtp.png") : o->dtp_out});
      }
      if (t->parsed()) {
        const std::string out = o->tuning_out.empty() ? default_out(o->tuning_input, "-tuning.png") : o->tuning_out;
        if (fs::path(o->tuning_input).extension() == ".json") {
          std::vector<std::string> args = {o->tuning_input, "--out", out};
          if (!o->tuning.estimator.empty()) args.insert(args.end(), {"--estimator", o->tuning.estimator});
          return run_script("tuning_curves.py", args);
        }
        const ResultsStore store(o->tuning_input, ResultsStore::Mode::read);
        std::vector<EstimatorTuning> tunings;
        try {
          tunings = tune_store(store, o->tuning);
        } catch (const TuneError& e) {
          throw PlotError{e.what(), kExitUsage};
        }
        ScratchFile scratch(".json");
        write_text(scratch.path, tuning_json(tunings));
        return run_script("tuning_curves.py", {scratch.path.string(), "--out", out});
      }
    } catch (const PlotError& e) {
      std::cerr << "error: " << e.message << '\n';
      return e.exit_code;
    }
    return kExitUsage;
  };
}

}  // namespace fdi::cli
