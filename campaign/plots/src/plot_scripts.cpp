#include "fdi/plots/plot_scripts.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>

extern char** environ;

namespace fdi {
namespace {

namespace fs = std::filesystem;

// Runs argv[0] (looked up in PATH) and waits; nullopt when it cannot be started.
std::optional<int> run_program(const std::vector<std::string>& args, bool quiet) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  }
  std::cout.flush();
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return std::nullopt;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return std::nullopt;
  if (!WIFEXITED(status)) return 127;
  return WEXITSTATUS(status);
}

std::vector<fs::path> script_dirs() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("FDIBENCH_PLOTS_DIR"); env && *env) dirs.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path().parent_path() / "share" / "fdibench" / "plots");
  // The source tree, baked in at build time: __FILE__ is campaign/plots/src/plot_scripts.cpp,
  // absolute or relative to the build tree's top, where the compiler runs (fdibench is
  // BUILD/cli/fdibench).
  fs::path source(__FILE__);
  if (source.is_relative() && !ec) source = exe.parent_path().parent_path() / source;
  dirs.push_back((source.parent_path() / ".." / ".." / ".." / "analysis" / "plots").lexically_normal());
  return dirs;
}

fs::path find_script(const std::string& name) {
  std::string tried;
  for (const fs::path& d : script_dirs()) {
    if (fs::exists(d / name)) return d / name;
    tried += (tried.empty() ? "" : ", ") + d.string();
  }
  throw PlotScriptError(fmt::format(
      "plot script {} not found in {} (FDIBENCH_PLOTS_DIR names the folder analysis/plots)", name, tried));
}

std::string python_with_matplotlib() {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("FDIBENCH_PYTHON"); env && *env) {
    candidates.emplace_back(env);
  } else {
    candidates = {"python3", "/usr/bin/python3"};
  }
  std::string found_without;  // interpreters that run but lack matplotlib
  for (const std::string& py : candidates) {
    const auto rc = run_program({py, "-c", "import matplotlib"}, true);
    if (rc && *rc == 0) return py;
    if (rc) found_without += (found_without.empty() ? "" : ", ") + py;
  }
  if (found_without.empty())
    throw PlotScriptError(fmt::format("no python3 found (tried {}); the plots need python3 with matplotlib: `make deps` "
                                      "installs python3-matplotlib, FDIBENCH_PYTHON names another interpreter",
                                      fmt::join(candidates, ", ")));
  throw PlotScriptError(fmt::format("matplotlib is not installed for {}; `make deps` installs python3-matplotlib, "
                                    "FDIBENCH_PYTHON names another interpreter",
                                    found_without));
}

}  // namespace

int run_plot_script(const std::string& script, const std::vector<std::string>& args) {
  // -B: no __pycache__ beside the scripts (the source tree).
  std::vector<std::string> argv = {python_with_matplotlib(), "-B", find_script(script).string()};
  argv.insert(argv.end(), args.begin(), args.end());
  const auto rc = run_program(argv, false);
  if (!rc) throw PlotScriptError("cannot start " + argv[0]);
  return *rc;
}

}  // namespace fdi
