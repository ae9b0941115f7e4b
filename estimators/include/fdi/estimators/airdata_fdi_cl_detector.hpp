#pragma once
// The EKF-based detection of Alcalay et al. section 3.1: |b_CL| against J_CL (confirmed, with a
// release hysteresis), and I_SL from b_CL's pseudo-derivative: a detection whose b_CL did not
// build up faster than J_SL within the last n tau_hp is slow (unidentifiable by the high-pass
// indicators). A class: the debounce, the pseudo-derivative, the time of the last fast slope and
// the verdict of the current detection persist between steps.
#include "fdi/estimators/airdata_fdi_thresholds.hpp"
#include "fdi/estimators/debounce.hpp"
#include "fdi/estimators/pseudo_derivative.hpp"

namespace fdi {

class AirdataFdiClDetector {
 public:
  AirdataFdiClDetector(const AirdataFdiClThresholdParams& cl, const AirdataFdiSlopeParams& slope);

  void reset();
  // One step: b_cl the estimate, j_cl and j_sl the thresholds, tau_hp_s the high-passes' time
  // constant; `frozen` while b_CL is not estimated. A frozen or missing b_CL carries no
  // information: no detection, hence no I_SL (a property of a detection); the slope keeps its
  // last value (b_CL's pseudo-derivative resumes from it).
  void update(double t, double b_cl, double j_cl, double j_sl, double tau_hp_s, bool frozen);

  bool detected() const { return detected_; }
  bool i_sl() const { return i_sl_; }
  double b_cl_slope() const { return slope_; }          // 1/s; NaN before the first estimate
  double t_first_detection() const { return t_first_detection_; }  // NaN: none yet

 private:
  AirdataFdiClThresholdParams cl_;
  AirdataFdiSlopeParams slope_params_;
  Debounce detection_;
  PseudoDerivative derivative_;
  double slope_;
  double t_fast_slope_;  // last time the slope towards larger |b_CL| exceeded J_SL (NaN: never)
  bool slow_ = false;    // the current (or last) detection built up slowly
  bool detected_ = false, i_sl_ = false;
  double t_first_detection_;
};

}  // namespace fdi
