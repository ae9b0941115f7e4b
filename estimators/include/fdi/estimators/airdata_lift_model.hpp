#pragma once
// The air-data AEKF's own lift model: C_L(alpha, M, q_hat) of the NOMINAL aircraft, with analytic
// derivatives, for the n_z observation of Alcalay et al. eq. (5) and the Mach of eq. (9.3).
//
// Alcalay et al. replaces the aerodynamic look-up tables by a rational surrogate (KOALA/APRICOT) so that
// C_L and dC_L/dX are cheap and analytic on board. Here the "look-up tables" are the simulator's
// own aerodynamic model evaluated on the nominal AircraftParams (the aircraft file, never a run's
// dispersed coefficients: b_CL absorbs the difference, as on a real aircraft). It is tabulated once
// at construction on a grid of alpha x Mach, with the surfaces at their reference (trim) position
// and no sideslip:
//   - in alpha, cubic Hermite between nodes, with the model's slope at each node (central
//     differences): C1, exact on the straight and parabolic parts of the B747 curve, and its
//     derivative is the derivative of the interpolant, so the Jacobian is exact for the function
//     the filter uses;
//   - in Mach, linear between nodes 0.01 apart (the B747 model blends its flight conditions with
//     a smoothstep in Mach: the linear interpolation is within 2e-4 of it);
//   - the pitch-rate term as dC_L/dq_hat (q_hat = q c / (2V)) at each node, bilinear;
//   - one table per high-lift configuration of the model, blended by the flaps' position (known
//     on board, MeasurementFrame::configuration) with the model's own weight (configuration.hpp),
//     so the blend is the model's exactly.
// Outside the grid: linear in alpha with the end slope; Mach clamped. A per-step evaluation is a
// few multiplications instead of one or two evaluations of the full model and its finite
// differences; the table costs ~14 000 model evaluations (about a millisecond) at construction.
#include <optional>
#include <vector>

#include "fdi/models/aircraft.hpp"

namespace fdi {

struct LiftCoefficient {
  double cl = 0.0;
  double dcl_dalpha = 0.0;  // per rad
  double dcl_dmach = 0.0;
  double dcl_dqhat = 0.0;
};

class AirdataLiftModel {
 public:
  // Grid: alpha from -10 to +25 deg by 1 deg, Mach from 0 to 0.98 by 0.01.
  static constexpr double kAlphaMinDeg = -10.0, kAlphaMaxDeg = 25.0, kAlphaStepDeg = 1.0;
  static constexpr double kMachMax = 0.98, kMachStep = 0.01;

  AirdataLiftModel() = default;
  // Throws std::invalid_argument when the params are not a valid aircraft.
  explicit AirdataLiftModel(const AircraftParams& nominal);

  // configuration: the flaps' position (configuration.hpp).
  LiftCoefficient lift(double alpha_rad, double mach, double q_hat, double configuration) const;

  // The class of the configuration for the FDI's J_CL (0: clean, 1: high lift). The models'
  // configurations carry names, not a flap angle (RCAM's one is an approach configuration), so
  // the class is read from each configuration's lift curve at construction: slats and flaps shift
  // the zero-lift angle down, from -2 to -3 deg for a cambered clean transport wing to -5 deg and
  // below with flaps out (B747 at M 0.25: -5.5 deg with flaps 20, -8.7 deg flaps 30, -1.7 deg
  // clean; RCAM -11.5 deg). High lift: zero-lift angle below kHighLiftZeroLiftDeg at
  // kClassMach, the low speed the devices are made for (far from its data a configuration's
  // extrapolated Mach terms would blur it). While the flaps move, the higher class of the two.
  static constexpr double kHighLiftZeroLiftDeg = -4.5;
  static constexpr double kClassMach = 0.25;
  int high_lift_class(double configuration) const;
  // The zero-lift angle of the tabulated curve (-C_L(0) / C_L_alpha(0)), rad.
  double zero_lift_alpha(double mach, double configuration) const;
  int configuration_count() const { return n_config_; }

  // The nominal aircraft's constants the lift equation needs.
  double mass_kg() const { return mass_kg_; }
  double wing_area_m2() const { return area_m2_; }
  double chord_m() const { return chord_m_; }
  // A model defined with a constant density (RCAM) uses it for the dynamic pressure.
  const std::optional<double>& fixed_density_kgpm3() const { return fixed_density_; }

 private:
  struct Node {
    double cl = 0.0, cl_alpha = 0.0, cl_q = 0.0;
  };
  const Node& node(int config, int i_mach, int i_alpha) const {
    return nodes_[static_cast<size_t>((config * n_mach_ + i_mach) * n_alpha_ + i_alpha)];
  }
  // One configuration's table.
  LiftCoefficient table_lift(int config, double alpha_rad, double mach, double q_hat) const;

  int n_alpha_ = 0, n_mach_ = 0, n_config_ = 0;
  std::vector<Node> nodes_;
  std::vector<int> high_lift_;  // per configuration
  double mass_kg_ = 0.0, area_m2_ = 0.0, chord_m_ = 0.0;
  std::optional<double> fixed_density_;
};

}  // namespace fdi
