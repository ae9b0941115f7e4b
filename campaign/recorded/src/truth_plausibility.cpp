#include "fdi/recorded/truth_plausibility.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "fdi/models/constants.hpp"

namespace fdi {
namespace {

constexpr double kMaxWindMps = 120.0;
constexpr double kMaxIncidenceDeg = 8.0;     // |alpha - (theta - gamma)|, wings level
constexpr double kWingsLevelRad = 10.0 * kDegToRad;

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

const std::vector<double>* column(const RecordedFlight& rec, const char* key) {
  const int i = rec.find(key);
  return i < 0 ? nullptr : &rec.columns[static_cast<std::size_t>(i)].value;
}

// The CSV column a key was read from (its name in the user's file).
std::string csv_name(const RecordedFlight& rec, const char* key) {
  const int i = rec.find(key);
  return i < 0 || rec.columns[static_cast<std::size_t>(i)].column.empty() ? key
                                                                           : rec.columns[static_cast<std::size_t>(i)].column;
}

std::optional<PlausibilityProblem> specific_force_problem(const RecordedFlight& rec, double g) {
  const auto &fx = *column(rec, "fx_cg"), &fy = *column(rec, "fy_cg"), &fz = *column(rec, "fz_cg");
  const auto &phi = *column(rec, "phi"), &theta = *column(rec, "theta");
  std::vector<double> along(fx.size());
  for (std::size_t k = 0; k < fx.size(); ++k) {
    const double gx = -std::sin(theta[k]), gy = std::sin(phi[k]) * std::cos(theta[k]),
                 gz = std::cos(phi[k]) * std::cos(theta[k]);
    along[k] = (fx[k] * gx + fy[k] * gy + fz[k] * gz) / g;
  }
  const double m = median(along);
  if (m > -1.5 && m < -0.6) return std::nullopt;
  std::string cause;
  if (m > 0.6 && m < 1.5) {
    cause = "+1 g is the load factor's sign: the specific force is the acceleration minus gravity, about -1 g "
            "along gravity, so fz_cg = -n_z g in level flight (negate the column)";
  } else if (std::abs(m + 1.0 / 9.80665) < 0.05) {
    cause = "a specific force in g read as m/s2 (give the column unit: g)";
  } else if (std::abs(m + 1.0 / 0.3048) < 0.8) {
    cause = "a specific force in ft/s2 read as m/s2 (give the column unit: ft/s2)";
  } else {
    cause = "check the sign and the unit of fx_cg, fy_cg, fz_cg (body axes: x forward, y right, z down)";
  }
  return PlausibilityProblem{
      csv_name(rec, "fz_cg"),
      fmt::format("the specific force along gravity, f . g_hat (body axes, from phi and theta), has a median of "
                  "{:+.3g} g over the file; in any flight it is about -1 g ([-1.5, -0.6] g accepted): {}",
                  m, cause)};
}

std::optional<PlausibilityProblem> ground_speed_problem(const RecordedFlight& rec) {
  const auto *vn = column(rec, "vn"), *ve = column(rec, "ve"), *vd = column(rec, "vd");
  const auto& v = *column(rec, "V_tas");
  std::vector<double> diff(v.size()), ratio(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    const double ground = std::sqrt((*vn)[k] * (*vn)[k] + (*ve)[k] * (*ve)[k] + (*vd)[k] * (*vd)[k]);
    diff[k] = std::abs(v[k] - ground);
    ratio[k] = ground > 1.0 ? v[k] / ground : std::nan("");
  }
  const double d = median(diff);
  if (d <= kMaxWindMps) return std::nullopt;
  const double r = median(ratio);
  const std::string cause = std::abs(r - 1.0 / kKtToMps) < 0.3 ? "V_tas in kt read as m/s (give the column unit: kt)"
                            : std::abs(r - 1.0 / 0.3048) < 0.5 ? "V_tas in ft/s read as m/s (give the column unit: ft/s)"
                                                               : "check the units of V_tas and of vn, ve, vd";
  return PlausibilityProblem{
      csv_name(rec, "V_tas"),
      fmt::format("V_tas differs from the ground speed |(vn, ve, vd)| by a median of {:.1f} m/s (V_tas / ground "
                  "speed {:.2f}); no wind is stronger than {:g} m/s: {}",
                  d, r, kMaxWindMps, cause)};
}

std::optional<PlausibilityProblem> incidence_problem(const RecordedFlight& rec) {
  const auto &vn = *column(rec, "vn"), &ve = *column(rec, "ve"), &vd = *column(rec, "vd");
  const auto &alpha = *column(rec, "alpha"), &theta = *column(rec, "theta"), &phi = *column(rec, "phi");
  std::vector<double> d;
  for (std::size_t k = 0; k < alpha.size(); ++k) {
    if (std::abs(phi[k]) >= kWingsLevelRad) continue;
    const double gamma = std::atan2(-vd[k], std::hypot(vn[k], ve[k]));
    d.push_back(alpha[k] - (theta[k] - gamma));
  }
  const double m = median(d) * kRadToDeg;
  if (d.empty() || std::abs(m) <= kMaxIncidenceDeg) return std::nullopt;
  const double a = median(std::vector<double>(alpha)) * kRadToDeg;
  const std::string cause = std::abs(a) > 30.0 ? "alpha in degrees read as radians (give the column unit: deg)"
                                               : "check the sign and the unit of alpha and theta, and vd's sign (down)";
  return PlausibilityProblem{
      csv_name(rec, "alpha"),
      fmt::format("alpha differs from theta - gamma (gamma the flight-path angle of vn, ve, vd) by a median of {:+.1f} "
                  "deg on the wings-level rows, more than the {:g} deg a vertical wind explains (median alpha {:.1f} "
                  "deg): {}",
                  m, kMaxIncidenceDeg, a, cause)};
}

}  // namespace

std::optional<PlausibilityProblem> truth_plausibility_problem(const RecordedFlight& rec, double gravity_mps2) {
  if (auto p = specific_force_problem(rec, gravity_mps2)) return p;
  if (!column(rec, "vn") || !column(rec, "ve") || !column(rec, "vd")) return std::nullopt;
  if (auto p = ground_speed_problem(rec)) return p;
  return incidence_problem(rec);
}

}  // namespace fdi
