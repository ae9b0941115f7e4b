#include "fdi/estimators/airdata_lift_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fdi/models/atmosphere.hpp"
#include "fdi/models/configuration.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {
namespace {

// Central-difference steps at construction: small against the curvature of the lift curve
// (the B747 parabola bends over degrees), large against rounding.
constexpr double kAlphaDiff = 1e-5;  // rad
constexpr double kQhatDiff = 1e-3;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double model_cl(const AeroModel& aero, double alpha, double mach, double q_hat, int configuration) {
  AeroInput in;
  in.configuration = configuration;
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
  n_config_ = aero.configuration_count();
  nodes_.resize(static_cast<size_t>(n_config_ * n_alpha_ * n_mach_));
  for (int k = 0; k < n_config_; ++k)
    for (int im = 0; im < n_mach_; ++im) {
      const double m = im * kMachStep;
      for (int ia = 0; ia < n_alpha_; ++ia) {
        const double a = (kAlphaMinDeg + ia * kAlphaStepDeg) * kDegToRad;
        Node& n = nodes_[static_cast<size_t>((k * n_mach_ + im) * n_alpha_ + ia)];
        n.cl = model_cl(aero, a, m, 0.0, k);
        n.cl_alpha =
            (model_cl(aero, a + kAlphaDiff, m, 0.0, k) - model_cl(aero, a - kAlphaDiff, m, 0.0, k)) / (2 * kAlphaDiff);
        n.cl_q = (model_cl(aero, a, m, kQhatDiff, k) - n.cl) / kQhatDiff;
      }
    }
  for (int k = 0; k < n_config_; ++k)
    high_lift_.push_back(zero_lift_alpha(kClassMach, k) < kHighLiftZeroLiftDeg * kDegToRad ? 1 : 0);
}

double AirdataLiftModel::zero_lift_alpha(double mach, double configuration) const {
  const LiftCoefficient c = lift(0.0, mach, 0.0, configuration);
  return c.dcl_dalpha > 0.0 ? -c.cl / c.dcl_dalpha : kNaN;
}

int AirdataLiftModel::high_lift_class(double configuration) const {
  if (high_lift_.empty()) return 0;
  const ConfigurationBlend b = configuration_blend(configuration, n_config_);
  const int lower = high_lift_[static_cast<size_t>(b.lower)];
  return b.weight > 0.0 ? std::max(lower, high_lift_[static_cast<size_t>(b.lower + 1)]) : lower;
}

LiftCoefficient AirdataLiftModel::lift(double alpha, double mach, double q_hat, double configuration) const {
  if (nodes_.empty()) return {};
  const ConfigurationBlend b = configuration_blend(configuration, n_config_);
  const LiftCoefficient lo = table_lift(b.lower, alpha, mach, q_hat);
  if (b.weight == 0.0) return lo;
  const LiftCoefficient hi = table_lift(b.lower + 1, alpha, mach, q_hat);
  const double w = b.weight, v = 1.0 - w;
  return {v * lo.cl + w * hi.cl, v * lo.dcl_dalpha + w * hi.dcl_dalpha, v * lo.dcl_dmach + w * hi.dcl_dmach,
          v * lo.dcl_dqhat + w * hi.dcl_dqhat};
}

LiftCoefficient AirdataLiftModel::table_lift(int config, double alpha, double mach, double q_hat) const {
  LiftCoefficient out;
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
      const Node& n = node(config, im + k, ia);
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
      const Node& n0 = node(config, im + k, ia);
      const Node& n1 = node(config, im + k, ia + 1);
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
