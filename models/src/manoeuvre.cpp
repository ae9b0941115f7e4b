#include "fdi/models/manoeuvre.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "fdi/models/validation.hpp"

namespace fdi {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Limits of what the manoeuvres ask for: beyond them no transport flies steadily.
constexpr double kMaxAlphaRad = 30.0 * kDegToRad;
constexpr double kMaxLoadFactor = 4.0;
constexpr double kMaxBetaRad = 30.0 * kDegToRad;
constexpr double kMaxBankRad = 60.0 * kDegToRad;
constexpr double kMaxTurnRateRadps = 10.0 * kDegToRad;
constexpr double kMaxPathAngleRad = 30.0 * kDegToRad;
constexpr double kMaxVerticalSpeedMps = 100.0;

bool common_is_valid(double start_s, double hold_s, const std::optional<double>& transition_s,
                     std::string* why) {
  if (!(start_s >= 0)) return invalid(why, "start must be >= 0 s");
  if (!(hold_s >= 0)) return invalid(why, "hold must be >= 0 s");
  if (transition_s && !(*transition_s > 0)) return invalid(why, "transition must be > 0 s");
  return true;
}

}  // namespace

double blend(double t, double a, double b) {
  const double u = std::clamp((t - a) / (b - a), 0.0, 1.0);
  return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

double blend_rate(double t, double a, double b) {
  if (!(t > a && t < b)) return 0.0;
  const double u = (t - a) / (b - a), v = 1.0 - u;
  return 30.0 * u * u * v * v / (b - a);
}

double blend_acceleration(double t, double a, double b) {
  if (!(t > a && t < b)) return 0.0;
  const double u = (t - a) / (b - a);
  return 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / ((b - a) * (b - a));
}

namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
// C++20 deduces this by itself, but clang before 17 (the fuzz build's clang-14) needs the guide.
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace

bool PitchUp::is_valid(std::string* why) const {
  if (!common_is_valid(start_s, hold_s, transition_s, why)) return false;
  if (target_alpha_rad.has_value() == target_load_factor.has_value())
    return invalid(why, "give exactly one of a target alpha and a target load factor");
  if (target_alpha_rad && !(*target_alpha_rad > 0 && *target_alpha_rad <= kMaxAlphaRad))
    return invalid(why, "target alpha must lie in (0, 30] deg");
  if (target_load_factor && !(*target_load_factor > 0 && *target_load_factor <= kMaxLoadFactor))
    return invalid(why, "target load factor must lie in (0, 4]");
  if (recovery_s && !(*recovery_s > 0)) return invalid(why, "recovery must be > 0 s");
  return true;
}

bool Sideslip::is_valid(std::string* why) const {
  if (!common_is_valid(start_s, hold_s, transition_s, why)) return false;
  if (!(target_beta_rad != 0 && std::abs(target_beta_rad) <= kMaxBetaRad))
    return invalid(why, "target beta must be non-zero and within +-30 deg");
  return true;
}

bool Turn::is_valid(std::string* why) const {
  if (!common_is_valid(start_s, hold_s, transition_s, why)) return false;
  if (bank_rad.has_value() == turn_rate_radps.has_value())
    return invalid(why, "give exactly one of a bank and a turn rate");
  if (bank_rad && !(*bank_rad != 0 && std::abs(*bank_rad) < kMaxBankRad))
    return invalid(why, "bank must be non-zero and within +-60 deg");
  if (turn_rate_radps && !(*turn_rate_radps != 0 && std::abs(*turn_rate_radps) <= kMaxTurnRateRadps))
    return invalid(why, "turn rate must be non-zero and within +-10 deg/s");
  return true;
}

bool BankToBank::is_valid(std::string* why) const {
  if (!common_is_valid(start_s, 0.0, transition_s, why)) return false;
  if (!(bank_rad != 0 && std::abs(bank_rad) < kMaxBankRad))
    return invalid(why, "bank must be non-zero and within +-60 deg");
  if (!(period_s > 0)) return invalid(why, "period must be > 0 s");
  if (!(cycles >= 1)) return invalid(why, "cycles must be >= 1");
  return true;
}

bool Climb::is_valid(std::string* why) const {
  if (!common_is_valid(start_s, 0.0, transition_s, why)) return false;
  if (gamma_rad.has_value() + vertical_speed_mps.has_value() + throttle.has_value() != 1)
    return invalid(why, "give exactly one of a path angle, a vertical speed and a throttle");
  if (throttle && !(*throttle > 0)) return invalid(why, "throttle must be > 0");
  if (speeds && !speeds->is_valid(why)) return false;
  if (gamma_rad && !(*gamma_rad != 0 && std::abs(*gamma_rad) < kMaxPathAngleRad))
    return invalid(why, "path angle must be non-zero and within +-30 deg");
  if (vertical_speed_mps &&
      !(*vertical_speed_mps != 0 && std::abs(*vertical_speed_mps) <= kMaxVerticalSpeedMps))
    return invalid(why, "vertical speed must be non-zero and within +-100 m/s");
  if (!(target_altitude_m >= -1000.0 && target_altitude_m <= 20000.0))
    return invalid(why, "target altitude must lie in [-1000, 20000] m");
  return true;
}

const char* manoeuvre_name(const Manoeuvre& m) {
  return std::visit(Overloaded{[](const PitchUp&) { return "pitch_up"; },
                               [](const Sideslip&) { return "sideslip"; },
                               [](const Turn&) { return "turn"; },
                               [](const BankToBank&) { return "bank_to_bank"; },
                               [](const Climb&) { return "climb"; }},
                    m);
}

double manoeuvre_start(const Manoeuvre& m) {
  return std::visit([](const auto& x) { return x.start_s; }, m);
}

ManoeuvreAxis manoeuvre_axis(const Manoeuvre& m) {
  return std::visit(Overloaded{[](const PitchUp&) { return ManoeuvreAxis::pitch; },
                               [](const Sideslip&) { return ManoeuvreAxis::lateral; },
                               [](const Turn&) { return ManoeuvreAxis::lateral; },
                               [](const BankToBank&) { return ManoeuvreAxis::lateral; },
                               [](const Climb&) { return ManoeuvreAxis::path; }},
                    m);
}

double manoeuvre_transition(const Manoeuvre& m, const AutopilotParams& ap) {
  return std::visit(
      Overloaded{[&](const PitchUp& x) { return x.transition_s.value_or(ap.pitch_transition_s); },
                 [&](const Sideslip& x) { return x.transition_s.value_or(ap.yaw_transition_s); },
                 [&](const Turn& x) { return x.transition_s.value_or(ap.roll_transition_s); },
                 [&](const BankToBank& x) { return x.transition_s.value_or(ap.roll_transition_s); },
                 [&](const Climb& x) { return x.transition_s.value_or(ap.climb_transition_s); }},
      m);
}

bool manoeuvre_is_valid(const Manoeuvre& m, const AutopilotParams& ap, std::string* why) {
  if (!std::visit([&](const auto& x) { return x.is_valid(why); }, m)) return false;
  if (const auto* b = std::get_if<BankToBank>(&m)) {
    const double tr = manoeuvre_transition(m, ap);
    // Entry, reversal and exit ramps at one roll rate: a reversal (2 transitions) must fit in a
    // half period, between the levels.
    if (!(4.0 * tr <= b->period_s))
      return invalid(why, fmt::format("the period ({:g} s) must be at least 4 transitions ({:g} s)",
                                      b->period_s, 4.0 * tr));
  }
  return true;
}

double ManoeuvreWindow::weight(double t) const {
  if (!(t > start)) return 0.0;
  const double in = blend(t, start, entry_end);
  if (!(t > exit_start)) return in;
  return std::min(in, 1.0 - blend(t, exit_start, end));
}

double ManoeuvreWindow::weight_rate(double t) const {
  return blend_rate(t, start, entry_end) - blend_rate(t, exit_start, end);
}

double ManoeuvreWindow::weight_acceleration(double t) const {
  return blend_acceleration(t, start, entry_end) - blend_acceleration(t, exit_start, end);
}

ManoeuvreWindow manoeuvre_window(const Manoeuvre& m, const AutopilotParams& ap) {
  const double tr = manoeuvre_transition(m, ap);
  return std::visit(
      Overloaded{
          [&](const PitchUp& x) {
            const double rec = x.recovery_s.value_or(tr);
            const double hold_end = x.start_s + tr + x.hold_s;
            return ManoeuvreWindow{x.start_s, x.start_s + tr, hold_end, hold_end + rec};
          },
          [&](const Sideslip& x) {
            const double hold_end = x.start_s + tr + x.hold_s;
            return ManoeuvreWindow{x.start_s, x.start_s + tr, hold_end, hold_end + tr};
          },
          [&](const Turn& x) {
            const double hold_end = x.start_s + tr + x.hold_s;
            return ManoeuvreWindow{x.start_s, x.start_s + tr, hold_end, hold_end + tr};
          },
          [&](const BankToBank& x) {
            const double end = x.start_s + x.cycles * x.period_s;
            return ManoeuvreWindow{x.start_s, x.start_s + tr, end - tr, end};
          },
          [&](const Climb& x) {
            return ManoeuvreWindow{x.start_s, x.start_s + tr, kInfinity, kInfinity};
          }},
      m);
}

namespace {
// The reversals of a bank-to-bank: reversal i (1 .. 2 cycles - 1) at start + i half periods, from
// (-1)^(i-1) to (-1)^i, each a blend (or its rate, or its acceleration: `f`).
template <class F>
double sum_of_reversals(const BankToBank& m, double tr, double t, F f) {
  const double half = 0.5 * m.period_s;
  double sum = 0.0;
  for (int i = 1; i < 2 * m.cycles; ++i) {
    const double centre = m.start_s + i * half;
    sum += ((i % 2 == 1) ? -2.0 : 2.0) * f(t, centre - tr, centre + tr);
  }
  return sum;
}
}  // namespace

double bank_to_bank_command(const BankToBank& m, double tr, double t) {
  return m.bank_rad * (1.0 + sum_of_reversals(m, tr, t, blend));
}

double bank_to_bank_rate(const BankToBank& m, double tr, double t) {
  return m.bank_rad * sum_of_reversals(m, tr, t, blend_rate);
}

double bank_to_bank_acceleration(const BankToBank& m, double tr, double t) {
  return m.bank_rad * sum_of_reversals(m, tr, t, blend_acceleration);
}

std::vector<double> manoeuvre_breakpoints(const Manoeuvre& m, const AutopilotParams& ap,
                                          double t0, double t1) {
  const ManoeuvreWindow w = manoeuvre_window(m, ap);
  std::vector<double> b{w.start, w.entry_end, w.exit_start, w.end};
  if (const auto* x = std::get_if<BankToBank>(&m)) {
    const double tr = manoeuvre_transition(m, ap);
    for (int i = 1; i < 2 * x->cycles; ++i) {
      const double centre = x->start_s + i * 0.5 * x->period_s;
      b.push_back(centre - tr);
      b.push_back(centre + tr);
    }
  }
  std::erase_if(b, [&](double x) { return !(x > t0 && x < t1); });
  std::sort(b.begin(), b.end());
  b.erase(std::unique(b.begin(), b.end(), [](double x, double y) { return std::abs(x - y) < 1e-12; }),
          b.end());
  return b;
}

std::optional<ManoeuvreOverlap> find_manoeuvre_overlap(const std::vector<Manoeuvre>& ms,
                                                       const AutopilotParams& ap) {
  for (size_t j = 0; j < ms.size(); ++j)
    for (size_t i = 0; i < ms.size(); ++i) {
      if (i == j || manoeuvre_axis(ms[i]) != manoeuvre_axis(ms[j])) continue;
      const ManoeuvreWindow wi = manoeuvre_window(ms[i], ap), wj = manoeuvre_window(ms[j], ap);
      // A climb holds the path axis for good but blends only during its transition: only the
      // transitions of two climbs may not overlap.
      const double busy_until = manoeuvre_axis(ms[i]) == ManoeuvreAxis::path ? wi.entry_end : wi.end;
      const bool j_starts_inside = wj.start >= wi.start && wj.start < busy_until;
      // Equal starts: the one listed later is the offender.
      if (j_starts_inside && (wj.start > wi.start || j > i))
        return ManoeuvreOverlap{i, j, busy_until};
    }
  return std::nullopt;
}

}  // namespace fdi
