#pragma once
// Threshold tuning from stored scores, without rerunning (`fdibench tune`).
// For each variant of one estimator (its window N, or any other list-valued key) and each
// threshold T of a grid: the verdict every stored run would have had at T (threshold_sweep.hpp),
// tabulated per fault case by the report's own rules (aggregate.hpp) and pooled over the cases:
// detection %, false-alarm %, DTP mean and max. Then the recommended (variant, T): the smallest
// pooled DTP mean with 100 % detection and no false alarm, with its margin to the nearest false
// alarm. docs/analysis.md, "Tuning", states the rules, the choices and when the sweep is exact.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fdi/analysis/aggregate.hpp"
#include "fdi/analysis/run_score.hpp"

namespace fdi {

// One stored run of one estimator variant.
struct TuningRun {
  std::string run_key;
  std::string fault_case;
  std::string variant;  // the estimator's name in the campaign: "aekf", "aekf[window=50]"
  bool failed = false;  // the run failed: `score` is not used
  RunScore score;
};

// The verdicts at one threshold, pooled over every fault case of one variant.
struct TuningPoint {
  double threshold = kNaN;
  int runs = 0;        // scored runs, fault and fault-free (failed runs are counted apart)
  int fault_runs = 0;  // scored runs of the fault cases
  int detected = 0;    // timely detections (neither missed nor late), as the report counts them
  double detection_pct = kNaN;    // of fault_runs; NaN without fault runs
  int missed = 0, late = 0;
  // False alarms in Van Eykeren & Chu's sense: a flag in a fault-free run, or before the onset of a fault
  // run. What the recommendation requires to be none.
  int false_alarm_runs = 0;
  double false_alarm_pct = kNaN;  // of runs
  // Fault runs whose only false alarms are healthy sensors flagged at or after the onset (a wrong
  // isolation). The report's "False alarms" column counts both kinds: its sum over the fault
  // cases is false_alarm_runs + flagged_healthy_after_onset.
  int flagged_healthy_after_onset = 0;
  // Over the detected fault runs of every case (late ones included, exact outcomes only): the
  // mean of all those runs, not the mean of the per-case means.
  int dtp_count = 0;
  double dtp_mean = kNaN, dtp_max = kNaN;
  int inexact = 0;  // outcomes whose times are lower bounds (left out of the DTP)
};

// The point of `outcomes[i]`, the verdict on runs[i] at `threshold` (a sweep's, or the stored one
// of a run scored at that threshold), and the per-case rows (aggregate.hpp) it sums, in table
// order: fault cases by name, the fault-free sets last.
TuningPoint tuning_point(double threshold, std::span<const TuningRun> runs, std::span<const RunOutcome> outcomes,
                         std::vector<TableRow>* rows = nullptr);

// The largest score of a sensor in a fault-free run or before the onset of a fault run: at any T
// at or above it there is no false alarm (a flag needs score > T).
struct HealthyPeak {
  double score = SensorScoreTrace::kNone;
  std::string run_key;
  int signal = -1;
};

struct VariantSweep {
  std::string variant;
  double window = kNaN;  // N of "window=N" in the variant's name; NaN when it has none
  HealthyPeak healthy_peak;
  // The smallest, over the fault runs, of the largest score of a faulty sensor: above it at least
  // one run is missed. NaN without fault runs.
  double detection_edge = kNaN;
  std::vector<TuningPoint> points;  // one per threshold, in the order of the grid
};

struct TuningChoice {
  std::size_t variant = 0;  // index in EstimatorTuning::variants
  std::size_t point = 0;    // index in its points
  double margin = kNaN;     // T - the variant's largest healthy score
  std::vector<TableRow> rows;  // the per-case table at that (variant, T)
};

struct EstimatorTuning {
  std::string estimator;
  std::vector<VariantSweep> variants;   // in the order first stored
  std::optional<TuningChoice> recommended;  // none when no point has 100 % detection and no false alarm
};

// The estimator's part of a name: "aekf" for "aekf[window=50]".
std::string estimator_base_name(const std::string& variant);
// True when `request` is empty, is `name` or is the estimator `name` is a variant of: how the
// plots, the outcome CSV and tune pick an estimator ("aekf" selects every aekf[...] variant,
// "aekf[window=50]" that one).
bool selects_estimator(const std::string& request, const std::string& name);

// `runs` holds the runs of every variant of `estimator`, in any order.
EstimatorTuning tune_estimator(const std::string& estimator, std::span<const TuningRun> runs,
                               std::span<const double> thresholds);

// True when some stored run of these carries a health score to sweep.
bool has_health_scores(std::span<const TuningRun> runs);

// The grid when none is given: the 1-2-5 series (..., 0.5, 1, 2, 5, 10, ...) from half the
// smallest to twice the largest of the variants' healthy peaks and detection edges, so that it
// brackets where the false alarms stop and where the missed detections start.
std::vector<double> default_thresholds(std::span<const TuningRun> runs);

}  // namespace fdi
