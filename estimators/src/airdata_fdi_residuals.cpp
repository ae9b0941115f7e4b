#include "fdi/estimators/airdata_fdi_residuals.hpp"

#include <algorithm>
#include <cmath>

#include "airdata_fdi_param_checks.hpp"
#include "fdi/models/constants.hpp"

namespace fdi {
namespace {
constexpr double kGbar = (kGammaAir - 1.0) / 2.0;
constexpr double kK = (kGammaAir - 1.0) / kGammaAir;  // (gamma - 1) / gamma
// eq. (9.3) divides by n_z - n_x tan(alpha): near zero g the lift equation says nothing.
constexpr double kMinNzEff = 0.1;
}  // namespace

double airdata_fdi_mach_squared_from_pressures(double pt, double ps) {
  return (std::pow(pt / ps, kK) - 1.0) / kGbar;
}

double airdata_fdi_mach_squared_from_temperature(double tt, double ts) { return (tt / ts - 1.0) / kGbar; }

double airdata_fdi_mach_squared_from_lift(double lift_scale_Pa, double alpha, double nz, double nx, double ps,
                                          double cl) {
  return lift_scale_Pa * std::cos(alpha) * (nz - nx * std::tan(alpha)) / (ps * cl);
}

AirdataMachResiduals airdata_fdi_residuals(const AirdataMachSquared& m2) {
  return {m2.p - m2.t, m2.p - m2.l, m2.t - m2.l};
}

bool AirdataFdiResidualParams::is_valid(std::string* why) const {
  namespace c = airdata_fdi_checks;
  return c::positive(why, "residuals.pressure_error_Pa", pressure_error_Pa) &&
         c::positive(why, "residuals.tt_error_K", tt_error_K) && c::non_negative(why, "residuals.ts_error_K", ts_error_K) &&
         c::positive(why, "residuals.lift_relative_error", lift_relative_error) &&
         c::non_negative(why, "residuals.nz_error", nz_error) && c::positive(why, "residuals.sigmas", sigmas) &&
         c::non_negative(why, "residuals.confirm_s", confirm_s);
}

AirdataMachResiduals airdata_fdi_residual_thresholds(double pt, double ps, double tt, double ts, double m2_ref,
                                                     double nz_eff, const AirdataFdiResidualParams& p) {
  // d(M_P^2)/dPt = (k/gbar) (Pt/Ps)^k / Pt, d(M_P^2)/dPs = -(k/gbar) (Pt/Ps)^k / Ps.
  const double g = kK / kGbar * std::pow(pt / ps, kK);
  const double s_p = g * p.pressure_error_Pa * std::hypot(1.0 / pt, 1.0 / ps);
  // d(M_T^2)/dTt = 1 / (gbar Ts), d(M_T^2)/dTs = -Tt / (gbar Ts^2).
  const double s_t = std::hypot(p.tt_error_K, tt / ts * p.ts_error_K) / (kGbar * ts);
  // M_L^2 is proportional to n_z_eff / C_L: relative errors add.
  const double s_l = std::abs(m2_ref) * std::hypot(p.lift_relative_error, p.nz_error / std::max(std::abs(nz_eff), kMinNzEff));
  return {p.sigmas * std::hypot(s_p, s_t), p.sigmas * std::hypot(s_p, s_l), p.sigmas * std::hypot(s_t, s_l)};
}

AirdataTable1Row airdata_fdi_table1(bool pt, bool pl, bool tl) {
  if (!pt && !pl && !tl) return AirdataTable1Row::none;
  if (pt && pl && !tl) return AirdataTable1Row::pt;
  if (pt && pl && tl) return AirdataTable1Row::ps;
  if (!pt && pl && tl) return AirdataTable1Row::alpha;
  if (pt && !pl && tl) return AirdataTable1Row::ps_or_tt;
  return AirdataTable1Row::no_match;
}

const char* airdata_table1_row_name(AirdataTable1Row row) {
  switch (row) {
    case AirdataTable1Row::none: return "none";
    case AirdataTable1Row::pt: return "pt";
    case AirdataTable1Row::ps: return "ps";
    case AirdataTable1Row::alpha: return "alpha";
    case AirdataTable1Row::ps_or_tt: return "ps_or_tt";
    case AirdataTable1Row::no_match: return "no_match";
  }
  return "?";
}

}  // namespace fdi
