#include "fdi/estimators/airdata_lift_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fdi/models/atmosphere.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {
namespace {

// Central-difference steps at construction: small against the curvature of the lift curve
// (the B747 parabola bends over degrees), large against rounding.
constexpr double kAlphaDiff = 1e-5;  // rad
constexpr double kQhatDiff = 1e-3;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double model_cl(const AeroModel& aero, double alpha, double mach, double q_hat) {
  AeroInput in;
  in.alpha = alpha;
  in.mach = mach;
  in.tas = mach * speed_of_sound(kIsaT0);  // unused by the lift of both models; a plausible value
  in.q_hat = q_hat;
  return aero.coefficients(in).lift;
}

}  // namespace

AirdataLiftModel::AirdataLiftModel(const AircraftParams& nominal) {
  const Aircraft aircraft(nominal);  // validates
  const AeroModel& aero = aircraft.aero();
  mass_kg_ = nominal.mass_kg;
  area_m2_ = aero.reference().area_m2;
  chord_m_ = aero.reference().chord_m;
  fixed_density_ = aero.reference().fixed_density_kgpm3;
  n_alpha_ = static_cast<int>(std::lround((kAlphaMaxDeg - kAlphaMinDeg) / kAlphaStepDeg)) + 1;
  n_mach_ = static_cast<int>(std::lround(kMachMax / kMachStep)) + 1;
  nodes_.resize(static_cast<size_t>(n_alpha_ * n_mach_));
  for (int im = 0; im < n_mach_; ++im) {
    const double m = im * kMachStep;
    for (int ia = 0; ia < n_alpha_; ++ia) {
      const double a = (kAlphaMinDeg + ia * kAlphaStepDeg) * kDegToRad;
      Node& n = nodes_[static_cast<size_t>(im * n_alpha_ + ia)];
      n.cl = model_cl(aero, a, m, 0.0);
      n.cl_alpha = (model_cl(aero, a + kAlphaDiff, m, 0.0) - model_cl(aero, a - kAlphaDiff, m, 0.0)) / (2 * kAlphaDiff);
      n.cl_q = (model_cl(aero, a, m, kQhatDiff) - n.cl) / kQhatDiff;
    }
  }
}

double AirdataLiftModel::zero_lift_alpha(double mach) const {
  const LiftCoefficient c = lift(0.0, mach, 0.0);
  return c.dcl_dalpha > 0.0 ? -c.cl / c.dcl_dalpha : kNaN;
}

int AirdataLiftModel::configuration(double mach) const {
  return zero_lift_alpha(mach) < kHighLiftZeroLiftDeg * kDegToRad ? 1 : 0;
}

LiftCoefficient AirdataLiftModel::lift(double alpha, double mach, double q_hat) const {
  LiftCoefficient out;
  if (nodes_.empty()) return out;
  // Mach row and weight (clamped: the derivative in Mach is zero outside the grid).
  const double sm = std::clamp(mach, 0.0, kMachMax) / kMachStep;
  const int im = std::min(static_cast<int>(sm), n_mach_ - 2);
  const double wm = sm - im;
  const bool mach_inside = mach > 0.0 && mach < kMachMax;

  const double h = kAlphaStepDeg * kDegToRad;
  const double a0 = kAlphaMinDeg * kDegToRad;
  const double sa = (alpha - a0) / h;
  double cl[2], dcl[2], clq[2], dclq[2];
  if (sa <= 0.0 || sa >= n_alpha_ - 1) {
    // Linear beyond the grid with the end node's slope.
    const int ia = sa <= 0.0 ? 0 : n_alpha_ - 1;
    const double da = alpha - (a0 + ia * h);
    for (int k = 0; k < 2; ++k) {
      const Node& n = node(im + k, ia);
      cl[k] = n.cl + n.cl_alpha * da;
      dcl[k] = n.cl_alpha;
      clq[k] = n.cl_q;
      dclq[k] = 0.0;
    }
  } else {
    const int ia = std::min(static_cast<int>(sa), n_alpha_ - 2);
    const double t = sa - ia, t2 = t * t, t3 = t2 * t;
    // Cubic Hermite basis and its derivative in t.
    const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
    const double d00 = 6 * t2 - 6 * t, d10 = 3 * t2 - 4 * t + 1, d01 = -6 * t2 + 6 * t, d11 = 3 * t2 - 2 * t;
    for (int k = 0; k < 2; ++k) {
      const Node& n0 = node(im + k, ia);
      const Node& n1 = node(im + k, ia + 1);
      cl[k] = h00 * n0.cl + h10 * h * n0.cl_alpha + h01 * n1.cl + h11 * h * n1.cl_alpha;
      dcl[k] = (d00 * n0.cl + d10 * h * n0.cl_alpha + d01 * n1.cl + d11 * h * n1.cl_alpha) / h;
      clq[k] = (1.0 - t) * n0.cl_q + t * n1.cl_q;
      dclq[k] = (n1.cl_q - n0.cl_q) / h;
    }
  }
  const double cl0 = (1.0 - wm) * cl[0] + wm * cl[1];
  const double clq0 = (1.0 - wm) * clq[0] + wm * clq[1];
  out.cl = cl0 + clq0 * q_hat;
  // The derivatives of the interpolant itself, the q_hat term included.
  out.dcl_dalpha = (1.0 - wm) * (dcl[0] + dclq[0] * q_hat) + wm * (dcl[1] + dclq[1] * q_hat);
  out.dcl_dmach = mach_inside ? ((cl[1] - cl[0]) + (clq[1] - clq[0]) * q_hat) / kMachStep : 0.0;
  out.dcl_dqhat = clq0;
  return out;
}

}  // namespace fdi
