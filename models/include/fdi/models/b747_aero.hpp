#pragma once
// Boeing 747-100 aerodynamics from the NASA CR-2144 stability and control derivatives (Heffley &
// Jewell 1972, Section IX), cross-checked against Etkin & Reid, Caughey and Roskam
// (docs/b747-data.md). The data are small-perturbation sets about tabulated trimmed flight
// conditions; this model makes them nonlinear in three ways:
//  - each condition is a local model: tabulated trim value + derivative x (x - x_trim), with the
//    lift and drag in stability axes at the current alpha, rotated to body axes; the rolling and
//    yawing moments are evaluated in stability axes at the current alpha (their derivatives are
//    stability-axis data) and rotated back;
//  - the local models of one high-lift configuration are blended in Mach with a C1 weight
//    (smoothstep) between neighbouring conditions; outside the tabulated range the end condition
//    applies alone (its derivatives held, its Mach terms extrapolating linearly);
//  - the configurations (clean, flaps 20, flaps 30 with the gear down) are an input
//    (AeroInput::configuration, configuration.hpp): between two, their coefficients blend;
//  - the lift bends smoothly (C1) from its linear curve at a break angle to CL_max, and the drag is
//    an induced-drag polar that reproduces the tabulated CD and CD_alpha at the trim.
// Elevator, aileron and rudder are deflections from the tabulated trim (the stabiliser is held at
// its trim setting). Sign of the aileron: positive is right aileron trailing edge down (Etkin,
// RCAM), the opposite of CR-2144's printed sign.
#include <string>
#include <vector>

#include "fdi/models/aero_model.hpp"

namespace fdi {

// One tabulated flight condition: trim values and stability-axis derivatives, per rad, with the
// rates made non-dimensional as in AeroInput (p b/2V, q c/2V, r b/2V).
struct B747FlightCondition {
  std::string name;
  double mach = 0.5;             // the Mach number of the tabulated condition (schedule variable)
  double alpha_trim_rad = 0.0;   // trim angle of attack of the fuselage reference line
  // Lift.
  double cl_trim = 0.5, cl_alpha = 5.0, cl_q = 0.0, cl_mach = 0.0, cl_elevator = 0.0;
  double cl_max = 1.0;           // the maximum of the lift curve
  double alpha_break_rad = 0.2;  // where the lift curve leaves its straight line
  // Drag: CD = CD_min + k CL_lin^2 + CD_M (M - M_trim), k and CD_min from cd_trim and cd_alpha.
  double cd_trim = 0.05, cd_alpha = 0.3, cd_mach = 0.0;
  // Pitching moment about the moment reference point.
  double cm_trim = 0.0, cm_alpha = -1.0, cm_q = -20.0, cm_alphadot = 0.0, cm_mach = 0.0;
  double cm_elevator = -1.0;
  // Side force, rolling and yawing moment (stability axes at the trim alpha).
  double cy_beta = 0.0, cy_rudder = 0.0;
  double croll_beta = 0.0, croll_p = 0.0, croll_r = 0.0, croll_aileron = 0.0, croll_rudder = 0.0;
  double cn_beta = 0.0, cn_p = 0.0, cn_r = 0.0, cn_aileron = 0.0, cn_rudder = 0.0;

  // The quantities the model derives from the data above.
  double induced_drag_factor() const { return cd_alpha / (2.0 * cl_alpha * cl_trim); }  // k
  double cd_min() const { return cd_trim - induced_drag_factor() * cl_trim * cl_trim; }
  double cl_at_break() const { return cl_trim + cl_alpha * (alpha_break_rad - alpha_trim_rad); }
  double alpha_stall_rad() const { return alpha_break_rad + 2.0 * (cl_max - cl_at_break()) / cl_alpha; }

  bool is_valid(std::string* why) const;
};

// One high-lift configuration: its flight conditions, blended in Mach.
struct B747Configuration {
  std::string name;
  std::vector<B747FlightCondition> conditions;  // in increasing Mach order
  // The crew's minimum speed in it (a manoeuvre margin above the stall), CAS; 0: none.
  double min_cas_mps = 0.0;

  bool is_valid(std::string* why) const;
};

struct B747AeroParams {
  // CR-2144 Table IX-3 / Fig IX-2: S = 5500 ft^2, b = 195.68 ft, c-bar = 27.31 ft.
  double wing_area_m2 = 510.967;
  double span_m = 59.6433;
  double chord_m = 8.32409;
  // Where the data's moments act (CR-2144: the CG at 0.25 c-bar), structural frame.
  Vec3 moment_reference_struct_m = Vec3::Zero();
  double alpha_min_rad = -0.0873;  // trim refuses to go below (alpha_max: the highest stall angle)
  // By increasing flap (configuration.hpp): the first is the clean aircraft.
  std::vector<B747Configuration> configurations;
  double configuration_travel_s = 20.0;  // the flaps' travel from one configuration to the next

  bool is_valid(std::string* why) const;
};

class B747Aero final : public AeroModel {
 public:
  explicit B747Aero(const B747AeroParams& p);  // throws std::invalid_argument if !is_valid
  AeroCoefficients coefficients(const AeroInput& in) const override;
  const AeroReference& reference() const override { return ref_; }
  double alpha_max() const override { return alpha_max_; }
  double alpha_min() const override { return p_.alpha_min_rad; }
  int configuration_count() const override { return static_cast<int>(p_.configurations.size()); }
  std::string configuration_name(int i) const override { return p_.configurations[static_cast<size_t>(i)].name; }
  double configuration_travel_s() const override { return p_.configuration_travel_s; }
  double configuration_min_cas_mps(int i) const override { return p_.configurations[static_cast<size_t>(i)].min_cas_mps; }

  // The blend weight of condition i+1 against condition i of a configuration at a Mach number,
  // and the index i; exposed for tests of the schedule.
  struct Blend {
    int lower = 0;
    double weight = 0.0;  // 0: condition `lower` alone; 1: condition `lower + 1` alone
  };
  Blend blend(double mach, int configuration = 0) const;

 private:
  B747AeroParams p_;
  AeroReference ref_;
  double alpha_max_ = 0.0;
};

}  // namespace fdi
