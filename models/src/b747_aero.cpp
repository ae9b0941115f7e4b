#include "fdi/models/b747_aero.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fdi/models/configuration.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/validation.hpp"

namespace fdi {

bool B747FlightCondition::is_valid(std::string* why) const {
  const std::string n = "condition '" + name + "': ";
  if (!(mach > 0.0 && mach < 1.0)) return invalid(why, n + "Mach must lie in (0, 1)");
  if (!(cl_trim > 0.0)) return invalid(why, n + "the trim CL must be positive (the drag polar needs it)");
  if (!(cl_alpha > 0.0)) return invalid(why, n + "CL_alpha must be positive");
  if (!(cd_trim > 0.0) || !(cd_alpha > 0.0)) return invalid(why, n + "CD and CD_alpha must be positive");
  if (!(cd_min() > 0.0))
    return invalid(why, n + fmt::format("the induced-drag polar through CD = {} with CD_alpha = {} "
                                        "has a negative minimum drag {:.4f}",
                                        cd_trim, cd_alpha, cd_min()));
  if (!(alpha_break_rad > alpha_trim_rad))
    return invalid(why, n + "the lift break must lie above the trim alpha (the trim is on the straight line)");
  if (!(cl_max > cl_at_break()))
    return invalid(why, n + fmt::format("CL_max {} must exceed the lift at the break, {:.4f}", cl_max,
                                        cl_at_break()));
  return true;
}

bool B747Configuration::is_valid(std::string* why) const {
  const std::string n = "configuration '" + name + "': ";
  if (conditions.empty()) return invalid(why, n + "at least one flight condition is needed");
  std::string sub;
  for (size_t i = 0; i < conditions.size(); ++i) {
    if (!conditions[i].is_valid(&sub)) return invalid(why, n + sub);
    if (i > 0 && !(conditions[i].mach > conditions[i - 1].mach))
      return invalid(why, n + "flight conditions must be in increasing Mach order");
  }
  return true;
}

bool B747AeroParams::is_valid(std::string* why) const {
  if (!(wing_area_m2 > 0) || !(span_m > 0) || !(chord_m > 0))
    return invalid(why, "area, span and chord must be positive");
  if (configurations.empty()) return invalid(why, "at least one configuration is needed");
  if (!(configuration_travel_s > 0)) return invalid(why, "the configuration travel time must be > 0 s");
  std::string sub;
  for (const auto& k : configurations) {
    if (!k.is_valid(&sub)) return invalid(why, sub);
    for (const auto& c : k.conditions)
      if (!(alpha_min_rad < c.alpha_trim_rad)) return invalid(why, "alpha_min must lie below every trim alpha");
  }
  return true;
}

namespace {

// Stability-axis coefficients of one local model: CL, CD, CY, Cl_s, Cm, Cn_s.
struct Local {
  double cl = 0, cd = 0, cy = 0, croll = 0, cm = 0, cn = 0;
};

B747Aero::Blend mach_blend(const std::vector<B747FlightCondition>& c, double mach) {
  const int n = static_cast<int>(c.size());
  if (n == 1 || mach <= c.front().mach) return {0, 0.0};
  if (mach >= c.back().mach) return {n - 1, 0.0};
  int i = 0;
  while (mach >= c[static_cast<size_t>(i + 1)].mach) ++i;
  const double s = (mach - c[static_cast<size_t>(i)].mach) /
                   (c[static_cast<size_t>(i + 1)].mach - c[static_cast<size_t>(i)].mach);
  // Smoothstep: the weight's slope vanishes at both tabulated Mach numbers, so at a tabulated
  // condition every derivative of the model, the Mach derivatives included, is the tabulated one
  // (a linear weight would add the secant slope between the two conditions there), and the
  // coefficients are C1 in Mach for the integrator.
  return {i, s * s * (3.0 - 2.0 * s)};
}


// Static lift: the straight line to the break, then a parabola tangent to it that reaches CL_max
// with zero slope at the stall angle, then CL_max. C1 everywhere.
double bent_lift(const B747FlightCondition& c, double alpha) {
  const double a_b = c.alpha_break_rad;
  if (alpha <= a_b) return c.cl_trim + c.cl_alpha * (alpha - c.alpha_trim_rad);
  const double width = c.alpha_stall_rad() - a_b;
  const double d = std::min(alpha - a_b, width);
  return c.cl_at_break() + c.cl_alpha * d * (1.0 - 0.5 * d / width);
}

Local mix(const Local& a, const Local& b, double w) {
  const double v = 1.0 - w;
  return {v * a.cl + w * b.cl,       v * a.cd + w * b.cd, v * a.cy + w * b.cy,
          v * a.croll + w * b.croll, v * a.cm + w * b.cm, v * a.cn + w * b.cn};
}

Local evaluate(const B747FlightCondition& c, const AeroInput& in, double p_s, double r_s) {
  const SurfacePositions& u = in.surfaces;
  const double da = in.alpha - c.alpha_trim_rad;
  const double dm = in.mach - c.mach;
  Local l;
  l.cl = bent_lift(c, in.alpha) + c.cl_q * in.q_hat + c.cl_mach * dm + c.cl_elevator * u.elevator;
  // The polar uses the straight-line lift of alpha alone: CR-2144's X_delta_e equals
  // CL_delta_e sin(alpha_0), i.e. no elevator drag, and past the break the drag keeps rising.
  const double cl_lin = c.cl_trim + c.cl_alpha * da;
  l.cd = c.cd_min() + c.induced_drag_factor() * cl_lin * cl_lin + c.cd_mach * dm;
  l.cy = c.cy_beta * in.beta + c.cy_rudder * u.rudder;
  // The interface has no alpha-dot: Cm_alphadot is folded into Cm_q (alpha-dot ~ q in the short
  // period); see scenarios/aircraft/b747.yaml for its effect on the modes.
  l.cm = c.cm_trim + c.cm_alpha * da + c.cm_mach * dm + (c.cm_q + c.cm_alphadot) * in.q_hat +
         c.cm_elevator * u.elevator;
  l.croll = c.croll_beta * in.beta + c.croll_p * p_s + c.croll_r * r_s + c.croll_aileron * u.aileron +
            c.croll_rudder * u.rudder;
  l.cn = c.cn_beta * in.beta + c.cn_p * p_s + c.cn_r * r_s + c.cn_aileron * u.aileron +
         c.cn_rudder * u.rudder;
  return l;
}

// One configuration's coefficients: its conditions blended in Mach.
Local configuration_coefficients(const B747Configuration& k, const AeroInput& in, double p_s, double r_s) {
  const auto& conds = k.conditions;
  const B747Aero::Blend b = mach_blend(conds, in.mach);
  Local l = evaluate(conds[static_cast<size_t>(b.lower)], in, p_s, r_s);
  if (b.weight > 0.0) l = mix(l, evaluate(conds[static_cast<size_t>(b.lower + 1)], in, p_s, r_s), b.weight);
  return l;
}

}  // namespace

B747Aero::B747Aero(const B747AeroParams& p) : p_(p) {
  std::string why;
  if (!p_.is_valid(&why)) throw std::invalid_argument("b747 aerodynamics: " + why);
  ref_.area_m2 = p.wing_area_m2;
  ref_.span_m = p.span_m;
  ref_.chord_m = p.chord_m;
  ref_.moment_point_struct_m = p.moment_reference_struct_m;
  ref_.moment_transfer_sign = 1.0;  // the consistent transfer
  // Trim may use the whole lift curve of the condition that stalls latest (the approach); at a
  // cruise Mach a trim beyond that condition's CL_max simply has no solution.
  for (const auto& k : p_.configurations)
    for (const auto& c : k.conditions) alpha_max_ = std::max(alpha_max_, c.alpha_stall_rad());
}

B747Aero::Blend B747Aero::blend(double mach, int configuration) const {
  return mach_blend(p_.configurations[static_cast<size_t>(configuration)].conditions, mach);
}

AeroCoefficients B747Aero::coefficients(const AeroInput& in) const {
  const double ca = std::cos(in.alpha), sa = std::sin(in.alpha);
  // Body rates to stability axes at the current alpha.
  const double p_s = in.p_hat * ca + in.r_hat * sa;
  const double r_s = in.r_hat * ca - in.p_hat * sa;

  const ConfigurationBlend k = configuration_blend(in.configuration, configuration_count());
  const auto& ks = p_.configurations;
  Local l = configuration_coefficients(ks[static_cast<size_t>(k.lower)], in, p_s, r_s);
  if (k.weight > 0.0) l = mix(l, configuration_coefficients(ks[static_cast<size_t>(k.lower + 1)], in, p_s, r_s), k.weight);

  AeroCoefficients out;
  out.lift = l.cl;
  out.drag = l.cd;
  // Stability axes [-CD, CY, -CL] to body axes by alpha.
  out.force_body = Vec3(-l.cd * ca + l.cl * sa, l.cy, -l.cd * sa - l.cl * ca);
  out.moment_body = Vec3(l.croll * ca - l.cn * sa, l.cm, l.croll * sa + l.cn * ca);
  return out;
}

}  // namespace fdi
