// fdibench: Monte Carlo benchmark campaigns for air-data sensor fault detection and isolation.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <csignal>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "fdi/parsing/config_error.hpp"
#include "fdi/parsing/yaml_decoder.hpp"
#include "fdi/store/results_store.hpp"
#include "version.hpp"
#include "fdi/models/trim.hpp"

namespace {

// A first word that names no subcommand, with the nearest one ("simulat": did you mean
// 'simulate'?); CLI11 itself says only "A subcommand is required".
std::optional<std::string> unknown_subcommand(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return std::nullopt;
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) names.push_back(sub->get_name());
  if (std::find(names.begin(), names.end(), argv[1]) != names.end()) return std::nullopt;
  return "unknown subcommand '" + std::string(argv[1]) + "'" + fdi::did_you_mean(argv[1], names, "subcommands") +
         " (fdibench --help lists them)";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace fdi::cli;
  // Past a file-size limit (ulimit -f) a write then fails with EFBIG, which the results store
  // reports as an error naming the database, instead of SIGXFSZ killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"fdibench " FDI_VERSION
               " - air-data sensor FDI benchmark: 6-DOF flights (SUNDIALS), sensor faults, "
               "estimators, Monte Carlo campaigns.\nExit codes: 0 success, 1 runtime failure, 2 "
               "usage or configuration error, 3 a campaign done with failed runs (run --max-failed)."};
  app.set_version_flag("--version", "fdibench " FDI_VERSION);
  app.require_subcommand(1);
  const Command trim = add_trim_command(app);
  const Command simulate = add_simulate_command(app);
  const Command estimate = add_estimate_command(app);
  const Command list = add_list_command(app);
  const Command merge = add_merge_command(app);
  const Command run = add_run_command(app);
  const Command validate = add_validate_command(app);
  const Command report = add_report_command(app);
  const Command replay = add_replay_command(app);
  const Command tune = add_tune_command(app);
  const Command plot = add_plot_command(app);
  // After the subcommands: CLI11 hands a subcommand its parent's footer when it is added, and
  // these examples are the program's, not each command's (a command's help ends with its own).
  app.footer(
      "Examples:\n"
      "  fdibench trim --aircraft scenarios/aircraft/rcam.yaml --altitude-m 0 --tas-mps 85\n"
      "  fdibench simulate scenarios/flights/approach.yaml --out out/approach-truth.csv\n"
      "  fdibench estimate scenarios/flights/cruise.yaml --sensors scenarios/sensors/default.yaml\n"
      "      --faults scenarios/faults/van-eykeren-chu-case-3.yaml --estimators scenarios/estimators/default.yaml\n"
      "      --out out/case-3.csv\n"
      "Run 'fdibench SUBCOMMAND --help' for the options of each; README.md documents the files.");
  if (const auto unknown = unknown_subcommand(app, argc, argv)) {
    std::cerr << "error: " << *unknown << '\n';
    return kExitUsage;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitUsage;
  }
  try {
    if (app.got_subcommand("trim")) return trim();
    if (app.got_subcommand("simulate")) return simulate();
    if (app.got_subcommand("estimate")) return estimate();
    if (app.got_subcommand("list")) return list();
    if (app.got_subcommand("merge")) return merge();
    if (app.got_subcommand("run")) return run();
    if (app.got_subcommand("validate")) return validate();
    if (app.got_subcommand("report")) return report();
    if (app.got_subcommand("replay")) return replay();
    if (app.got_subcommand("tune")) return tune();
    if (app.got_subcommand("plot")) return plot();
  } catch (const fdi::StoreError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitFailure;
  } catch (const fdi::ConfigError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitUsage;
  } catch (const fdi::TrimError& e) {
    std::cerr << "error: trim: " << e.what() << '\n';
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitFailure;
  }
  return kExitUsage;
}
