#pragma once
// The one interface every FDI estimator implements: causal, one MeasurementFrame at a time, no
// truth, no allocation in step(). Its output is a status record per monitored sensor, as PX4
// EKF2's aid-source status: scoring and tuning read only this record, never the filter's internals
// (docs/design-notes.md: "Estimators see frames only", "A status record per sensor").
#include <array>
#include <cmath>
#include <limits>
#include <string_view>

#include "fdi/models/sensors/measurement_frame.hpp"

namespace fdi {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One monitored sensor (a Signal, e.g. alpha_2) at the current step.
struct SensorStatus {
  int signal = -1;                   // signal_index(channel, sensor)
  double innovation = kNaN;          // measurement minus prediction (NaN when not computed)
  double innovation_variance = kNaN; // its theoretical variance
  double score = kNaN;               // health score: larger is worse (S for the AEKF, Van Eykeren & Chu eq. (23))
  double threshold = kNaN;           // the score above which this estimator flags (its tuning)
  bool fault = false;                // flagged now (after confirmation / before recovery)
  double t_first_fault = kNaN;       // first time it was flagged in this run
  bool used = false;                 // this sample contributed to the estimate at this step
};

// The consolidated value of one channel (alpha_c of Van Eykeren & Chu eq. (24), ...).
struct ChannelEstimate {
  Channel channel = Channel::alpha;
  double value = kNaN;
  double variance = kNaN;
  // False when there is no consolidated value at this step (every source of it lost, or none
  // finite): value and variance are then NaN, and a reader must not use them. A valid estimate
  // has a finite value; its variance is finite and non-negative, or NaN where the estimator has
  // none (a voter's channel without a noise budget).
  bool valid = false;
  bool virtual_sensor = false;  // every sensor of the channel is excluded or lost: its model alone
  // Every admitted sensor of the channel disagrees with the estimator's model at once: the model
  // is wrong (a manoeuvre it does not know), no sensor is flagged for it.
  bool model_failure = false;

  // Publishes `v` with its variance: valid exactly when v is finite (every estimator publishes
  // through this, so that none can hand out a NaN as a value).
  void publish(double v, double var) {
    valid = std::isfinite(v);
    value = valid ? v : kNaN;
    variance = valid && (std::isnan(var) || (std::isfinite(var) && var >= 0.0)) ? var : kNaN;
  }
};

inline constexpr int kMaxMonitoredSensors = 12;
inline constexpr int kMaxChannelEstimates = 8;

struct EstimatorOutput {
  double t = 0.0;
  int sensor_count = 0;
  std::array<SensorStatus, kMaxMonitoredSensors> sensors{};
  int estimate_count = 0;
  std::array<ChannelEstimate, kMaxChannelEstimates> estimates{};
  long skipped_measurements = 0;  // non-finite or invalid values refused so far in this run

  const SensorStatus* status(int signal) const {
    for (int i = 0; i < sensor_count; ++i) {
      if (sensors[i].signal == signal) return &sensors[i];
    }
    return nullptr;
  }
  const ChannelEstimate* estimate(Channel c) const {
    for (int i = 0; i < estimate_count; ++i) {
      if (estimates[i].channel == c) return &estimates[i];
    }
    return nullptr;
  }
};

class Estimator {
 public:
  virtual ~Estimator() = default;
  virtual std::string_view type() const = 0;  // its registry name ("kinematic_aekf", ...)
  // Starts a run at the first frame (initial state from it); clears every flag and window.
  virtual void reset(const MeasurementFrame& first) = 0;
  // Processes the next frame (time strictly increasing). Allocation-free.
  virtual const EstimatorOutput& step(const MeasurementFrame& frame) = 0;
  // M of its sensor monitors (SensorMonitor::confirm_samples): how many consecutive scores above
  // the threshold raise a flag. Scoring needs it to sweep thresholds exactly.
  virtual int confirm_samples() const { return 1; }
};

}  // namespace fdi
