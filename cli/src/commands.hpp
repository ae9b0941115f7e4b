#pragma once
// The fdibench subcommands. Each registers its options on the CLI11 app and returns the exit
// code when run: 0 success, 1 runtime failure, 2 usage or configuration error, 3 a campaign that
// finished with more failed runs than --max-failed allows.
#include <CLI/CLI.hpp>
#include <functional>

namespace fdi::cli {

using Command = std::function<int()>;

Command add_trim_command(CLI::App& app);
Command add_simulate_command(CLI::App& app);
Command add_estimate_command(CLI::App& app);
Command add_list_command(CLI::App& app);
Command add_merge_command(CLI::App& app);
Command add_run_command(CLI::App& app);
Command add_validate_command(CLI::App& app);
Command add_report_command(CLI::App& app);
Command add_replay_command(CLI::App& app);
Command add_tune_command(CLI::App& app);
Command add_plot_command(CLI::App& app);

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitRunsFailed = 3;

// The run seed of fdibench simulate and estimate without --seed: one, so that the two fly the same.
inline constexpr unsigned long long kDefaultSeed = 1;

}  // namespace fdi::cli
