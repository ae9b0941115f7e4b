#include "fdi/estimators/airdata_fdi_cl_detector.hpp"

#include <cmath>
#include <limits>

namespace fdi {
namespace {
constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
}  // namespace

AirdataFdiClDetector::AirdataFdiClDetector(const AirdataFdiClThresholdParams& cl, const AirdataFdiSlopeParams& slope)
    : cl_(cl), slope_params_(slope), detection_(cl.confirm_s, 0.0), derivative_(slope.derivative_time_constant_s) {
  reset();
}

void AirdataFdiClDetector::reset() {
  detection_.reset();
  derivative_.reset();
  slope_ = kNone;
  t_fast_slope_ = kNone;
  slow_ = false;
  detected_ = i_sl_ = false;
  t_first_detection_ = kNone;
}

void AirdataFdiClDetector::update(double t, double b_cl, double j_cl, double j_sl, double tau_hp_s, bool frozen) {
  if (!std::isfinite(b_cl) || !std::isfinite(j_cl) || frozen) {
    detection_.update(t, false);
    detected_ = i_sl_ = false;  // I_SL qualifies a detection: none, none slow
    return;
  }
  slope_ = derivative_.update(t, b_cl);
  if (slope_ * (b_cl > 0.0 ? 1.0 : -1.0) > j_sl) t_fast_slope_ = t;
  // Hysteresis: a detection lasts until |b_CL| falls below release_fraction J_CL.
  const double level = detection_.active() ? cl_.release_fraction * j_cl : j_cl;
  const bool was_detected = detected_;
  detected_ = detection_.update(t, std::abs(b_cl) > level);
  if (detected_ && !was_detected) {
    const double window = slope_params_.slow_build_up_time_constants * tau_hp_s;
    slow_ = !(t - t_fast_slope_ <= window);  // NaN (never fast) counts as slow
    if (!std::isfinite(t_first_detection_)) t_first_detection_ = t;
  }
  i_sl_ = detected_ && slow_;
}

}  // namespace fdi
