// Dispersible parameters of the flight: its initial point, mass properties and aerodynamic
// coefficients. They act before the flight is trimmed and simulated, once per flight sample.
#include <stdexcept>
#include <variant>

#include "fdi/models/atmosphere.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/recorded/recorded_flight.hpp"
#include "parameter_tables.hpp"

namespace fdi {
namespace {

// d(coefficient)/d(alpha) of a built aerodynamic model at its trim point (central difference):
// what the aircraft really flies with, whatever the model's own parameter names.
template <class Coefficient>
double built_alpha_derivative(const PreparedFlight& f, Coefficient coefficient) {
  AeroInput lo, hi;
  lo.tas = hi.tas = f.trim.tas_mps;
  lo.mach = hi.mach = f.trim.mach;
  const double h = 1e-4;
  lo.alpha = f.trim.alpha - h;
  hi.alpha = f.trim.alpha + h;
  return (coefficient(f.aircraft->aero().coefficients(hi)) - coefficient(f.aircraft->aero().coefficients(lo))) / (2 * h);
}
double built_lift_slope(const PreparedFlight& f) {
  return built_alpha_derivative(f, [](const AeroCoefficients& c) { return c.lift; });
}
double built_pitch_stiffness(const PreparedFlight& f) {
  return built_alpha_derivative(f, [](const AeroCoefficients& c) { return c.moment_body.y(); });
}

double mean_aero_chord(const AircraftParams& a) {
  return std::visit([](const auto& p) { return p.chord_m; }, a.aero);
}

// Scale factors compare the built (dispersed) model with the nominal one at the same
// aerodynamic input (the dispersed trim point); the coefficients are about the model's own moment
// reference, so a dispersed CG does not enter.
template <class F>
double scale_observed(const BuiltRun& b, F measure) {
  PreparedFlight nominal;
  nominal.trim = b.flight->trim;
  nominal.aircraft = std::make_unique<Aircraft>(b.nominal->flight.aircraft);
  return measure(*b.flight) / measure(nominal);
}

DispersibleParameter flight_parameter(std::string name, std::string unit, std::string description, Range range,
                                      std::function<void(RunInputs&, double)> apply,
                                      std::function<double(const BuiltRun&)> observe, std::string quantity = "") {
  return {std::move(name),  std::move(unit),    std::move(description), range,
          ParameterScope::flight, std::move(apply), flight_not_simulated, std::move(observe),
          std::move(quantity)};
}

}  // namespace

std::string flight_not_simulated(const RunInputs& r) {
  if (!r.flight.recorded) return "";
  return "flight " + r.flight.file + " is recorded (source: " +
         (r.flight.recorded->kind == RecordedKind::truth_csv ? "truth_csv" : "measurements_csv") +
         "): it is not simulated, so its flight point, mass and aerodynamics cannot be dispersed";
}

void add_flight_parameters(std::vector<DispersibleParameter>& t) {
  // Flight point: the trim condition the flight starts from.
  t.push_back(flight_parameter(
      "altitude_ft", "ft", "initial (trim) altitude", Range::closed(-1000, 65000),
      [](RunInputs& r, double v) { r.flight.initial.altitude_m = v * kFtToM; },
      [](const BuiltRun& b) { return b.flight->trim.truth.altitude_m / kFtToM; }, "initial altitude"));
  t.push_back(flight_parameter(
      "altitude_m", "m", "initial (trim) altitude", Range::closed(-300, 20000),
      [](RunInputs& r, double v) { r.flight.initial.altitude_m = v; },
      [](const BuiltRun& b) { return b.flight->trim.truth.altitude_m; }, "initial altitude"));
  t.push_back(flight_parameter(
      "mach", "-", "initial Mach number (replaces the flight's speed)", Range{0.0, 1.0, true, true},
      [](RunInputs& r, double v) {
        r.flight.initial.mach = v;
        r.flight.initial.tas_mps.reset();
      },
      [](const BuiltRun& b) { return b.flight->trim.mach; }, "initial speed"));
  t.push_back(flight_parameter(
      "tas_kt", "kt", "initial true airspeed (replaces the flight's speed)", Range{0.0, 780.0, true, false},
      [](RunInputs& r, double v) {
        r.flight.initial.tas_mps = v * kKtToMps;
        r.flight.initial.mach.reset();
      },
      [](const BuiltRun& b) { return b.flight->trim.tas_mps / kKtToMps; }, "initial speed"));
  t.push_back(flight_parameter(
      "tas_mps", "m/s", "initial true airspeed (replaces the flight's speed)", Range{0.0, 400.0, true, false},
      [](RunInputs& r, double v) {
        r.flight.initial.tas_mps = v;
        r.flight.initial.mach.reset();
      },
      [](const BuiltRun& b) { return b.flight->trim.tas_mps; }, "initial speed"));
  t.push_back(flight_parameter(
      "heading_deg", "deg", "initial heading", Range::closed(-360, 360),
      [](RunInputs& r, double v) { r.flight.initial.heading_rad = v * kDegToRad; },
      [](const BuiltRun& b) { return b.flight->trim.psi * kRadToDeg; }));
  t.push_back(flight_parameter(
      "delta_isa_K", "K", "ISA temperature offset", Range::closed(-60, 60),
      [](RunInputs& r, double v) { r.flight.environment.atmosphere.delta_isa_K = v; },
      [](const BuiltRun& b) {
        // The static temperature the trimmed aircraft flies in, against ISA.
        return b.flight->trim.truth.T_static_K - isa_temperature(b.flight->trim.truth.altitude_m);
      }));
  // Mass properties.
  t.push_back(flight_parameter(
      "mass_kg", "kg", "aircraft mass", Range::positive(),
      [](RunInputs& r, double v) { r.flight.aircraft.mass_kg = v; },
      [](const BuiltRun& b) { return b.flight->aircraft->mass(); }));
  t.push_back(flight_parameter(
      "xcg_pct_mac", "%MAC",
      "CG position aft of the leading edge of the mean aerodynamic chord (the structural frame's origin in "
      "both aircraft files), in % of the chord; moves the IRU and probe lever arms with it",
      Range::closed(-50, 150),
      [](RunInputs& r, double v) { r.flight.aircraft.cg_struct_m.x() = v / 100.0 * mean_aero_chord(r.flight.aircraft); },
      [](const BuiltRun& b) {
        // From the built aircraft's IRU lever arm (body x forward, structural x aft).
        const Aircraft& a = *b.flight->aircraft;
        const double cg_x = a.params().iru_struct_m.x() + a.iru_arm().x();
        return 100.0 * cg_x / mean_aero_chord(a.params());
      }));
  // Aerodynamic coefficients, as scale factors on the nominal model.
  t.push_back(flight_parameter(
      "cl_alpha_scale", "-", "scale on the lift-curve slope", Range::closed(0.5, 1.5),
      [](RunInputs& r, double v) {
        std::visit(
            [v](auto& p) {
              using P = std::decay_t<decltype(p)>;
              if constexpr (std::is_same_v<P, B747AeroParams>) {
                for (auto& k : p.configurations)
                  for (auto& c : k.conditions) c.cl_alpha *= v;
              } else {
                p.lift_slope *= v;
              }
            },
            r.flight.aircraft.aero);
      },
      [](const BuiltRun& b) { return scale_observed(b, built_lift_slope); }));
  DispersibleParameter cm = flight_parameter(
      "cm_alpha_scale", "-", "scale on the pitch stiffness Cm_alpha (b747 model)", Range::closed(0.3, 2.0),
      [](RunInputs& r, double v) {
        auto* p = std::get_if<B747AeroParams>(&r.flight.aircraft.aero);
        if (!p) throw std::invalid_argument("cm_alpha_scale applies to the b747 aerodynamic model only");
        for (auto& k : p->configurations)
          for (auto& c : k.conditions) c.cm_alpha *= v;
      },
      [](const BuiltRun& b) { return scale_observed(b, built_pitch_stiffness); });
  cm.inapplicable = [](const RunInputs& r) -> std::string {
    if (auto why = flight_not_simulated(r); !why.empty()) return why;
    if (!std::holds_alternative<B747AeroParams>(r.flight.aircraft.aero))
      return "cm_alpha_scale applies to the b747 aerodynamic model only (aircraft " + r.flight.aircraft_file + ")";
    return "";
  };
  t.push_back(std::move(cm));
}

}  // namespace fdi
