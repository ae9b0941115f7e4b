#pragma once
// The tuning of the FDI logic of Van Eykeren & Chu (eqs. 20-24: window, threshold, fusion) and of
// the filter under it, for kinematic_aekf and the estimators that share its logic
// (wind_kinematic_aekf).
#include <string>

#include "fdi/estimators/kinematic_filter_params.hpp"
#include "fdi/estimators/sensor_monitor.hpp"

namespace fdi {

// How the three sensors of a channel enter the filter (the paper is not explicit).
enum class FusionMode {
  fused_measurement,      // (a) alpha_c of eq. (24) as one measurement, variance R / sum(1/S*)
  separate_measurements,  // (b) each sensor a measurement with R_i scaled by S*_i
};

struct KinematicAekfParams {
  KinematicFilterParams filter;
  int window_samples = 100;  // N of eq. (20), in fresh samples of each sensor
  // T (threshold on S), M (confirm_samples), re-admission (readmit, recovery_threshold,
  // recovery_hold_samples): the detection and isolation logic, shared with every estimator.
  MonitorParams monitor;
  FusionMode fusion = FusionMode::fused_measurement;
  bool exclude_flagged = true;  // a flagged sensor leaves the fusion until re-admitted
  double s_floor = 1.0;         // S* = max(S, s_floor) in eq. (24) and in the R scaling
  // Eq. (23) subtracts the CURRENT H P H^T from the window's mean nu^2 (false: the paper). While P
  // shrinks from P0, or grows in a manoeuvre, the window's early nu^2 belong to another P: true
  // takes S = mean over the window of (nu^2 - H P H^T) / R, each sample against its own prior.
  bool windowed_covariance = false;
  // Beyond the paper: when every admitted sensor of a channel (two at least) scores above T at
  // once, the model is wrong, not all of them: no sensor is flagged, the channel reports a model
  // failure (ChannelEstimate::model_failure) until every one of them is below T again.
  bool model_failure_check = false;

  bool is_valid(std::string* why) const;
};

}  // namespace fdi
