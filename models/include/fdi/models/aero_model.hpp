#pragma once
// The aerodynamic-model interface: coefficients from the air-relative state, the
// non-dimensional rates and the control-surface positions. The rigid body turns them into forces
// and moments; a second model is one new class, the rigid body is untouched.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fdi/models/linear_algebra.hpp"

namespace fdi {

// Control-surface positions (rad), as the actuators deliver them.
struct SurfacePositions {
  double elevator = 0.0;  // pitch control (RCAM: the trimmable horizontal stabilizer, delta_T)
  double aileron = 0.0;
  double rudder = 0.0;
};

struct AeroInput {
  double alpha = 0.0;   // angle of attack, rad
  double beta = 0.0;    // sideslip, rad
  double tas = 0.0;     // true airspeed, m/s
  double mach = 0.0;
  // Rates made non-dimensional with the model's reference lengths:
  // p_hat = p b / (2V), q_hat = q c / (2V), r_hat = r b / (2V).
  double p_hat = 0.0, q_hat = 0.0, r_hat = 0.0;
  SurfacePositions surfaces;
  // The high-lift configuration's position (configuration.hpp): 0 the model's first
  // configuration, 1 its second, ...; between two, their blend. A model with one ignores it.
  double configuration = 0.0;
};

struct AeroCoefficients {
  Vec3 force_body = Vec3::Zero();   // CX, CY, CZ (body axes, FRD)
  Vec3 moment_body = Vec3::Zero();  // Cl, Cm, Cn about the model's moment reference point
  double lift = 0.0;                // CL, for reports and trim diagnostics
  double drag = 0.0;                // CD
};

// How a model's coefficients are made dimensional and where its moments act.
struct AeroReference {
  double area_m2 = 0.0;
  double span_m = 0.0;   // length for Cl, Cn and for p_hat, r_hat
  double chord_m = 0.0;  // length for Cm and for q_hat
  Vec3 moment_point_struct_m = Vec3::Zero();  // structural frame (x aft, y right, z up)
  // +1: M_cg = M_ref + r_(cg->ref) x F, the consistent transfer. -1 reverses the lever arm, which
  // is what the public RCAM ports do and what their published trims assume
  // (docs/aircraft-models.md, "Equations").
  double moment_transfer_sign = 1.0;
  // Some models (RCAM) are defined with a constant density; empty means the local ISA density.
  std::optional<double> fixed_density_kgpm3;
};

class AeroModel {
 public:
  virtual ~AeroModel() = default;
  virtual AeroCoefficients coefficients(const AeroInput& in) const = 0;
  virtual const AeroReference& reference() const = 0;
  // The angle-of-attack range over which the model's data hold; trim refuses to leave it.
  virtual double alpha_max() const = 0;
  virtual double alpha_min() const = 0;
  // The high-lift configurations the model tabulates, by increasing flap (configuration.hpp),
  // and the time its flaps take from one to the next.
  virtual int configuration_count() const { return 1; }
  virtual std::string configuration_name(int) const { return "as modelled"; }
  virtual double configuration_travel_s() const { return 1.0; }
  // The crew's minimum calibrated airspeed in a configuration (0: none), by which a flight may
  // choose its configuration at the start (configuration_for_speed).
  virtual double configuration_min_cas_mps(int) const { return 0.0; }
};

// The names of a model's configurations, by setting (the index is the setting): what a flight
// file's lever and `fdibench trim --configuration` are given.
inline std::vector<std::string> configuration_names(const AeroModel& aero) {
  std::vector<std::string> names;
  for (int i = 0; i < aero.configuration_count(); ++i) names.push_back(aero.configuration_name(i));
  return names;
}

}  // namespace fdi
