#pragma once
// The figures' scripts (analysis/plots/*.py) and the interpreter that runs them. The scripts are
// found through FDIBENCH_PLOTS_DIR, beside the executable (../share/fdibench/plots, an installed
// layout) or in the source tree this room was compiled from; the interpreter is FDIBENCH_PYTHON,
// else the first of python3 (PATH) and /usr/bin/python3 that imports matplotlib.
#include <stdexcept>
#include <string>
#include <vector>

namespace fdi {

// A script that cannot be run: no interpreter with matplotlib, no script, nothing started.
class PlotScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Runs analysis/plots/SCRIPT with `args` and waits: its exit status (127 when it did not exit).
// Throws PlotScriptError.
int run_plot_script(const std::string& script, const std::vector<std::string>& args);

}  // namespace fdi
