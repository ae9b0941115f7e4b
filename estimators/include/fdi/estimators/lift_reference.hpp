#pragma once
// An angle-of-attack reference that a gust cannot fool: the lift equation of Alcalay et al. eq. (5),
//   -A_z = (qbar S / m) (C_L(alpha, M, q_hat) + b_L) / cos(alpha) - A_x tan(alpha),
// with the measured specific force at the CG (A_x, A_z), the dynamic pressure of the median static
// and total pressures, the nominal aircraft's lift model (AirdataLiftModel) and a slowly varying
// bias b_L for what that model misses (the run's own coefficients, the elevator, the thrust's
// normal component). A vertical gust moves alpha and the lift together; a vane fault moves only
// the vane. docs/wind-kinematic-aekf.md derives R.
#include "fdi/estimators/airdata_lift_model.hpp"
#include "fdi/estimators/kinematic_model.hpp"
#include "fdi/estimators/wind_kinematic_model.hpp"
#include "fdi/models/sensors/measurement_frame.hpp"
#include "fdi/models/sensors/sensor_error_budget.hpp"

namespace fdi {

struct LiftReferenceParams {
  bool enabled = true;
  // b_L, first-order Markov: its RMS in C_L (the nominal lift model against a dispersed aircraft,
  // trim elevator, thrust) and its time constant.
  double bias_sigma = 0.1;
  double bias_tau_s = 300.0;
  // In a manoeuvre the elevator moves, and the lift model (at the trim elevator) misses its lift:
  // to pitch at q_dot the tail's moment changes by I_yy q_dot, its lift by kappa I_yy q_dot /
  // (qbar S c) with kappa = |dC_L/d(delta_e)| / |dC_m/d(delta_e)| of the nominal model (c / l_t).
  // b_L may change that much within manoeuvre_time_s.
  double manoeuvre_time_s = 1.0;
  // The lift builds over about two chords of travel after a gust (Kuessner function), and a nose
  // vane meets the gust before the wing does: the lift lags the vane by (lag_chords c + x_vane) / V,
  // a model error for the part of the gust's spectrum above V / that length.
  double lag_chords = 2.0;
  double min_dynamic_pressure_Pa = 1000.0;  // below (taxi, a dead pitot): no reference

  bool is_valid(std::string* why) const;
};

// The measured side at one frame.
struct LiftMeasurement {
  bool present = false;   // a fresh fz sample with a usable dynamic pressure
  double z = 0.0;         // -A_z, m/s^2
  double a_x = 0.0;       // A_x at the CG, m/s^2
  double qbar_Pa = 0.0;   // dynamic pressure of the median probes (0: fixed-density model, from V)
  double mach = 0.0;
  double q_rate = 0.0;    // pitch rate, rad/s
  double configuration = 0.0;  // the flaps' position (MeasurementFrame::configuration)
  double var_z = 0.0;     // sensor part of R: the accelerometer noise, m^2/s^4
  double rel_var_qbar = 0.0;  // var(qbar) / qbar^2 from the pressure noise
};

struct LiftPrediction {
  double z_hat = 0.0;
  WindRow H = WindRow::Zero();
  double qbar_Pa = 0.0;  // the dynamic pressure used
};

class LiftReference {
 public:
  LiftReference() = default;
  LiftReference(const LiftReferenceParams& params, const AircraftParams& nominal, const SensorErrorBudget& budget);

  // The measured side of the frame (A_x, A_z already moved to the CG).
  LiftMeasurement measure(const MeasurementFrame& frame, double a_x, double a_z, double q_rate) const;
  // h(x) and its row at the state x.
  LiftPrediction predict(const WindState& x, const LiftMeasurement& m) const;
  // R of one sample: the sensors' part plus the lag model error for a vertical gust of RMS
  // sigma_w and scale length L_w (design turbulence at the current altitude).
  double variance(const WindState& x, const LiftMeasurement& m, const LiftPrediction& p, double sigma_w_mps,
                  double length_w_m) const;
  const LiftReferenceParams& params() const { return params_; }
  // The density (1/s) of b_L's random walk at the pitch acceleration q_dot and dynamic pressure
  // qbar: its steady part 2 sigma^2 / tau plus the manoeuvre's elevator lift (params).
  double bias_psd(double q_dot, double qbar_Pa) const;
  // kappa of the nominal model: the elevator's lift per unit of its pitching moment.
  double elevator_lift_per_moment() const { return elevator_lift_per_moment_; }

 private:
  LiftReferenceParams params_{};
  AirdataLiftModel model_;
  double lag_length_m_ = 0.0;
  double elevator_lift_per_moment_ = 0.0;
  double iyy_kgm2_ = 0.0;
  double var_fz_ = 0.0, var_ps_ = 0.0, var_pt_ = 0.0;
};

}  // namespace fdi
