#include "fdi/estimators/airdata_model.hpp"

#include <algorithm>
#include <cmath>

#include "fdi/models/air_data.hpp"
#include "fdi/models/atmosphere.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/sensors/local_flow.hpp"

namespace fdi {
namespace {

using namespace airdata;
using Row3 = Eigen::RowVector3d;

constexpr double kGbar = (kGammaAir - 1.0) / 2.0;       // gamma-bar of Alcalay et al. eq. (5)
constexpr double kPtExp = kGammaAir / (kGammaAir - 1.0);  // 3.5

// d alpha / d(u, v, w) of alpha = atan2(w, u).
Row3 dalpha_dv(const Vec3& v) {
  const double uw2 = v.x() * v.x() + v.z() * v.z();
  return Row3(-v.z() / uw2, 0.0, v.x() / uw2);
}

// d beta / d(u, v, w) of beta = asin(v / |V|).
Row3 dbeta_dv(const Vec3& v) {
  const double v2 = v.squaredNorm();
  const double uw = std::sqrt(v.x() * v.x() + v.z() * v.z());
  Row3 d = -v.y() * v.transpose();
  d.y() += v2;
  return d / (v2 * uw);
}

}  // namespace

PressureAltitude airdata_pressure_altitude(double h, double disa, double zc) {
  // Alcalay et al. eq. (4): z_P = z_G / (1 + dISA / T_0) - z_C below the tropopause.
  const double k0 = 1.0 / (1.0 + disa / kIsaT0);
  if (h <= kIsaTropopause) return {h * k0 - zc, -h * k0 * k0 / kIsaT0, -1.0};
  // Above it the factor 1 / (1 + dISA / T_TP) of the isothermal layer acts on the height above z_TP.
  const double k1 = 1.0 / (1.0 + disa / kIsaTTropopause);
  return {kIsaTropopause * k0 + (h - kIsaTropopause) * k1 - zc,
          -(kIsaTropopause * k0 * k0 / kIsaT0 + (h - kIsaTropopause) * k1 * k1 / kIsaTTropopause), -1.0};
}

AirdataPoint airdata_point(const AirdataState& x, const AirdataTrustedInputs& z) {
  AirdataPoint p;
  // Alcalay et al. eq. (6): (u, v, w) = R(theta, phi, psi) (V_g - W).
  p.dv_dwind = -z.c_bn;
  p.v_air_body = z.c_bn * (z.v_ground_ned - x.head<3>());
  const Vec3& v = p.v_air_body;
  p.tas_mps = v.norm();
  p.dtas.head<3>() = (v.transpose() * p.dv_dwind) / p.tas_mps;
  // eq. (3): Ts = T_ISA(z_G) + dISA.
  p.ts_K = isa_temperature(z.z_g_m) + x[kDeltaIsa];
  const double a = speed_of_sound(p.ts_K);
  // eq. (7): M = V / sqrt(gamma R Ts).
  p.mach = p.tas_mps / a;
  p.dmach = p.dtas / a;
  p.dmach[kDeltaIsa] = -0.5 * p.mach / p.ts_K;
  // eqs. (3)-(4): Ps = F(z_P(z_G, dISA, z_C)); dPs/dz_P = -Ps g / (R T_ISA(z_P)) (hydrostatic ISA).
  const PressureAltitude zp = airdata_pressure_altitude(z.z_g_m, x[kDeltaIsa], x[kZc]);
  p.zp_m = zp.zp_m;
  p.ps_Pa = isa_pressure(zp.zp_m);
  const double dps_dzp = -p.ps_Pa * kStandardGravity / (kGasConstantAir * isa_temperature(zp.zp_m));
  p.dps[kDeltaIsa] = dps_dzp * zp.dzp_ddisa;
  p.dps[kZc] = dps_dzp * zp.dzp_dzc;
  // eq. (5): alpha = atan(w / u).
  p.alpha = std::atan2(v.z(), v.x());
  p.dalpha.head<3>() = dalpha_dv(v) * p.dv_dwind;
  return p;
}

AirdataObservation alpha_observation(const AirdataPoint& p) { return {p.alpha, p.dalpha}; }

AirdataObservation alpha_vane_observation(const AirdataPoint& p, const Vec3& omega, const Vec3& arm) {
  const Vec3 vl = local_air_velocity(p.v_air_body, omega, arm);
  AirdataObservation o;
  o.value = local_alpha(vl);
  o.H.head<3>() = dalpha_dv(vl) * p.dv_dwind;
  return o;
}

AirdataObservation beta_vane_observation(const AirdataPoint& p, const Vec3& omega, const Vec3& arm) {
  const Vec3 vl = local_air_velocity(p.v_air_body, omega, arm);
  AirdataObservation o;
  o.value = local_beta(vl);  // eq. (5): beta = atan(v / sqrt(u^2 + w^2)) = asin(v / V)
  o.H.head<3>() = dbeta_dv(vl) * p.dv_dwind;
  return o;
}

AirdataObservation static_pressure_observation(const AirdataPoint& p) { return {p.ps_Pa, p.dps}; }

AirdataObservation total_pressure_observation(const AirdataPoint& p) {
  // eq. (5): Pt = Ps (1 + gbar M^2)^3.5; dPt/dM = Pt 2 gbar M 3.5 / (1 + gbar M^2).
  const double f = 1.0 + kGbar * p.mach * p.mach;
  const double pt = total_pressure(p.ps_Pa, p.mach);
  return {pt, (pt / p.ps_Pa) * p.dps + (pt * 2.0 * kGbar * kPtExp * p.mach / f) * p.dmach};
}

AirdataObservation total_temperature_observation(const AirdataPoint& p, double r) {
  // eq. (5) with the probe's recovery factor: Tt = Ts (1 + r gbar M^2).
  const double f = 1.0 + r * kGbar * p.mach * p.mach;
  AirdataObservation o;
  o.value = p.ts_K * f;
  o.H = (2.0 * r * kGbar * p.mach * p.ts_K) * p.dmach;
  o.H[kDeltaIsa] += f;
  return o;
}

AirdataObservation mach_observation(const AirdataPoint& p) { return {p.mach, p.dmach}; }
AirdataObservation tas_observation(const AirdataPoint& p) { return {p.tas_mps, p.dtas}; }

AirdataObservation cas_observation(const AirdataPoint& p) {
  const AirdataObservation pt = total_pressure_observation(p);
  const double qc = pt.value - p.ps_Pa;
  AirdataObservation o;
  o.value = cas_from_pressures(pt.value, p.ps_Pa);  // eq. (8)
  // dV_c/dq_c of eq. (8): V_c = a0 sqrt(y / gbar), y = (1 + q_c/P0)^(1/3.5) - 1.
  const double base = 1.0 + qc / kIsaP0;
  const double y = std::pow(base, 1.0 / kPtExp) - 1.0;
  if (!(y > 0.0)) return o;
  const double a0 = speed_of_sound(kIsaT0);
  const double dcas_dy = 0.5 * a0 / std::sqrt(y * kGbar);
  const double dy_dqc = std::pow(base, 1.0 / kPtExp - 1.0) / (kPtExp * kIsaP0);
  o.H = (dcas_dy * dy_dqc) * (pt.H - p.dps);
  return o;
}

DynamicPressure airdata_dynamic_pressure(const AirdataPoint& p, const AirdataLiftModel& lift) {
  DynamicPressure d;
  if (const auto& rho = lift.fixed_density_kgpm3()) {
    d.q_Pa = 0.5 * *rho * p.tas_mps * p.tas_mps;
    d.dq = (*rho * p.tas_mps) * p.dtas;
    return d;
  }
  // q = rho V^2 / 2 = gamma/2 Ps M^2 (Alcalay et al. eq. (5)).
  d.q_Pa = 0.5 * kGammaAir * p.ps_Pa * p.mach * p.mach;
  d.dq = (0.5 * kGammaAir) * (p.mach * p.mach * p.dps + (2.0 * p.ps_Pa * p.mach) * p.dmach);
  return d;
}

AirdataObservation load_factor_observation(const AirdataPoint& p, const AirdataState& x,
                                           const AirdataTrustedInputs& z, const AirdataLiftModel& lift, double g) {
  // C_L(alpha, M, q_hat) + b_CL, q_hat = q c / (2 V).
  const double q_hat = z.omega_body.y() * lift.chord_m() / (2.0 * p.tas_mps);
  const AirdataRow dqhat = (-q_hat / p.tas_mps) * p.dtas;
  const LiftCoefficient cl = lift.lift(p.alpha, p.mach, q_hat, z.configuration);
  const double c = cl.cl + x[kBcl];
  AirdataRow dc = cl.dcl_dalpha * p.dalpha + cl.dcl_dmach * p.dmach + cl.dcl_dqhat * dqhat;
  dc[kBcl] += 1.0;
  const DynamicPressure q = airdata_dynamic_pressure(p, lift);
  // eq. (5), sign of the n_x term from the force balance along the lift direction (header).
  const double k = lift.wing_area_m2() / (lift.mass_kg() * g);
  const double ca = std::cos(p.alpha), sa = std::sin(p.alpha);
  AirdataObservation o;
  o.value = k * q.q_Pa * c / ca - z.n_x * sa / ca;
  o.H = (k / ca) * (c * q.dq + q.q_Pa * dc) + ((k * q.q_Pa * c * sa - z.n_x) / (ca * ca)) * p.dalpha;
  return o;
}

}  // namespace fdi
