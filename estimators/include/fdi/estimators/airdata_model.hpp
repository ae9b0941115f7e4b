#pragma once
// The air-data model of Alcalay et al. section 2 (Alcalay et al.): state X = [W_x0, W_y0, W_z0, b_CL,
// dISA, z_C] (eq. 2), trusted inputs Z (Euler angles, body rates, n_x, z_G, ground velocity), and
// the observation functions h(X, Z) of eq. (5) with their analytic Jacobians dh/dX:
//   alpha, beta      from the air-relative body velocity of eq. (6), at the CG or at a vane;
//   n_z              the lift equation with the estimator's own C_L model (airdata_lift_model.hpp);
//   Ps               ISA with dISA and z_C, eqs. (3)-(4);
//   Pt, Tt           from the Mach number of eq. (7);
//   CAS              eq. (8);  TAS and Mach, eq. (7).
// Pure functions: every observation shares one AirdataPoint (the air-relative state and the
// atmosphere at X, Z, with their gradients), evaluated once per step.
//
// Conventions: NED earth axes, FRD body axes. The wind is the air mass's velocity over the ground,
// so the air-relative velocity is V_g - W (eq. 6). Load factors are the specific force at the CG
// over g with n_x = f_x / g and n_z = -f_z / g (positive up for level flight).
#include <Eigen/Core>

#include "fdi/estimators/airdata_lift_model.hpp"
#include "fdi/models/linear_algebra.hpp"

namespace fdi {

using AirdataState = Eigen::Matrix<double, 6, 1>;
using AirdataRow = Eigen::Matrix<double, 1, 6>;
using AirdataMatrix = Eigen::Matrix<double, 6, 6>;

namespace airdata {
inline constexpr int kWindN = 0, kWindE = 1, kWindD = 2, kBcl = 3, kDeltaIsa = 4, kZc = 5;
inline constexpr int kStates = 6;
}  // namespace airdata

// Z of eq. (1): what the filter takes as exact at one step.
struct AirdataTrustedInputs {
  Mat3 c_bn = Mat3::Identity();       // R(theta, phi, psi) of eq. (6): NED to body
  Vec3 v_ground_ned = Vec3::Zero();   // V_x0, V_y0, V_z0
  Vec3 omega_body = Vec3::Zero();     // p, q, r (vane local flow; q in C_L)
  double n_x = 0.0;                   // longitudinal load factor at the CG
  double z_g_m = 0.0;                 // geopotential altitude
  double configuration = 0.0;         // the flaps' position (the C_L model's configuration)
};

// The air-relative state and the atmosphere at (X, Z), with the gradients every observation
// needs. Gradients are rows over X.
struct AirdataPoint {
  Vec3 v_air_body = Vec3::Zero();     // (u, v, w) of eq. (6)
  Mat3 dv_dwind = Mat3::Zero();       // d(u, v, w)/d(W_x0, W_y0, W_z0) = -R
  double tas_mps = 0.0;               // |(u, v, w)|
  AirdataRow dtas = AirdataRow::Zero();
  double ts_K = 0.0;                  // static temperature, eq. (3)
  double mach = 0.0;                  // eq. (7)
  AirdataRow dmach = AirdataRow::Zero();
  double zp_m = 0.0;                  // pressure altitude, eq. (4)
  double ps_Pa = 0.0;                 // eq. (3)
  AirdataRow dps = AirdataRow::Zero();
  double alpha = 0.0;                 // at the CG, eq. (5)
  AirdataRow dalpha = AirdataRow::Zero();
};

// A scalar observation h and its row dh/dX.
struct AirdataObservation {
  double value = 0.0;
  AirdataRow H = AirdataRow::Zero();
};

// Pressure altitude of eq. (4) and its derivatives. Below the tropopause it is eq. (4) as printed;
// above, the isothermal-layer factor applies to the height above z_TP only (the simulator's
// `pressure_altitude`, models/atmosphere.hpp): eq. (4) as printed jumps there by hundreds of
// metres when dISA != 0, which a filter would read as a step on every Ps probe.
struct PressureAltitude {
  double zp_m = 0.0;
  double dzp_ddisa = 0.0;  // m/K
  double dzp_dzc = -1.0;
};
PressureAltitude airdata_pressure_altitude(double z_g_m, double delta_isa_K, double z_c_m);

// Everything at (X, Z). V = |V_g - W| should be well above zero (the angles divide by it).
AirdataPoint airdata_point(const AirdataState& x, const AirdataTrustedInputs& z);

// alpha = atan(w/u) at the CG, eq. (5).
AirdataObservation alpha_observation(const AirdataPoint& p);
// The angle a vane at `arm_body_m` from the CG senses in the local flow v + omega x r
// (local_flow.hpp, the sensor suite's own formula); the CG's for a zero arm.
AirdataObservation alpha_vane_observation(const AirdataPoint& p, const Vec3& omega_body, const Vec3& arm_body_m);
AirdataObservation beta_vane_observation(const AirdataPoint& p, const Vec3& omega_body, const Vec3& arm_body_m);
// Ps, eqs. (3)-(4).
AirdataObservation static_pressure_observation(const AirdataPoint& p);
// Pt = Ps (1 + gbar M^2)^(gamma/(gamma-1)), eq. (5).
AirdataObservation total_pressure_observation(const AirdataPoint& p);
// Tt = Ts (1 + r gbar M^2), eq. (5) with the probe's recovery factor r (1 in the paper).
AirdataObservation total_temperature_observation(const AirdataPoint& p, double recovery_factor);
AirdataObservation mach_observation(const AirdataPoint& p);
AirdataObservation tas_observation(const AirdataPoint& p);
// CAS of eq. (8) from the Pt and Ps of the model.
AirdataObservation cas_observation(const AirdataPoint& p);

// n_z through the lift equation with C_L = C_L(alpha, M, q_hat) + b_CL (eq. 5). The paper prints
// n_z = gamma S Ps M^2 (C_L + b_CL) / (2 m g cos(alpha)) + n_x tan(alpha); resolving the specific
// force of lift L, drag D and thrust T along the lift direction (sin a, 0, -cos a) in FRD body axes
// gives n_z cos(a) + n_x sin(a) = (L + T_lift) / (m g), i.e. MINUS n_x tan(alpha) with n_x = f_x/g
// (the test against the 6-DOF truth pins the sign); T_lift, unknown to the filter, is absorbed by
// b_CL with the other model errors. The dynamic pressure is gamma/2 Ps M^2, or 1/2 rho V^2 for a
// model defined with a constant density (RCAM).
AirdataObservation load_factor_observation(const AirdataPoint& p, const AirdataState& x,
                                           const AirdataTrustedInputs& z, const AirdataLiftModel& lift,
                                           double gravity_mps2);

// The dynamic pressure the lift equation uses, and its gradient.
struct DynamicPressure {
  double q_Pa = 0.0;
  AirdataRow dq = AirdataRow::Zero();
};
DynamicPressure airdata_dynamic_pressure(const AirdataPoint& p, const AirdataLiftModel& lift);

}  // namespace fdi
