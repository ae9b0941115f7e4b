#pragma once
// Scores one run of one estimator, step by step, from its EstimatorOutput and the run's truth
// (docs/analysis.md, "Scoring rules"). The verdict comes from the estimator's own flags; beside it
// the scorer keeps, per sensor, the confirmed scores' maxima and record points from which
// threshold_sweep.hpp recomputes the verdict for any other threshold. Everything is sized at
// construction: step() never allocates.
#include <array>
#include <string>

#include "fdi/analysis/confirmed_score.hpp"
#include "fdi/analysis/fault_truth.hpp"
#include "fdi/analysis/run_score.hpp"
#include "fdi/analysis/running_max_records.hpp"

namespace fdi {

// The true value of each channel at a step (estimate error = estimate - truth); NaN: no truth.
using ChannelValues = std::array<double, kChannelCount>;

struct RunScorerParams {
  // M of the estimator's SensorMonitor: the sweep data are exact for any T at this M.
  int confirm_samples = 1;
  // Bounds of the record lists (running_max_records.hpp); docs/analysis.md gives the counts
  // measured on typical score histories and the effect of hitting a bound.
  int max_healthy_records = 256;
  int max_fault_records = 1024;
  double fault_record_horizon_tmax = 3.0;  // fault records kept up to onset + this x t_max

  bool is_valid(std::string* why) const;
};

class RunScorer {
 public:
  // `truth`: the injected faults; the scorer adds their effects (signal_effects.hpp). Throws
  // std::invalid_argument when the truth or the parameters are not valid.
  explicit RunScorer(const FaultTruth& truth, const RunScorerParams& params = {});

  // One estimator step, in time order, with the truth at the same time.
  void step(const EstimatorOutput& output, const ChannelValues& truth);

  RunScore finish() const;

 private:
  // One monitored sensor, in a slot given at its first appearance.
  struct SensorState {
    int signal = -1;
    bool faulty = false;
    double onset_s = kNaN;
    ConfirmedScore confirmed;
    RunningMaxRecords healthy;
    double max_healthy_to_deadline = SensorScoreTrace::kNone;
    double max_after_onset_to_deadline = SensorScoreTrace::kNone;
    double t_first_after_onset_s = kNaN;
    double t_first_flag_s = kNaN;
    SensorEvents events;
  };
  struct ErrorAccumulator {
    long samples = 0;
    double sum_squares = 0.0;
    double max_abs = 0.0;
    void add(double error);
    ErrorStats stats() const;
  };

  SensorState* slot_for(int signal);
  void score_sensor(double t, const SensorStatus& status);
  void score_estimate(double t, const ChannelEstimate& estimate, const ChannelValues& truth);

  RunScorerParams params_;
  RunContext context_;
  std::array<double, kSignalCount> onset_s_{};
  double isolation_deadline_s_ = kNaN;

  // Slots for the sensors an output can hold, in the order first seen; the after-onset records
  // by signal, sized for the faulty signals only.
  std::array<SensorState, kMaxMonitoredSensors> slots_{};
  int slots_used_ = 0;
  std::array<int, kSignalCount> slot_of_signal_{};  // -1: not seen yet
  long untracked_statuses_ = 0;                     // statuses with no slot: left unscored
  std::array<RunningMaxRecords, kSignalCount> after_onset_{};

  std::array<ErrorAccumulator, kChannelCount> error_whole_{};
  std::array<ErrorAccumulator, kChannelCount> error_after_onset_{};
  std::array<int, kChannelCount> channel_order_{};
  int channels_seen_ = 0;
  std::array<bool, kChannelCount> channel_seen_{};

  double t_start_s_ = kNaN;
  double t_model_failure_s_ = kNaN;  // the first step an estimate reported its model failed
  double t_end_s_ = kNaN;
  long steps_ = 0;
};

}  // namespace fdi
