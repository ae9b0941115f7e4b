#pragma once
// The EKF of Van Eykeren & Chu section 3.1 on the kinematic relations: prediction eqs. (10)-(15) and the
// scalar measurement update eqs. (16)-(18) in Joseph form. Fixed-size, allocation-free. It knows
// nothing of sensors: the caller gives it inputs, noise and measurements.
#include "fdi/estimators/ekf_math.hpp"
#include "fdi/estimators/kinematic_filter_params.hpp"
#include "fdi/estimators/kinematic_model.hpp"

namespace fdi {

using KinematicInputCovariance = Eigen::Matrix<double, 6, 6>;

// The noise of one prediction step.
struct KinematicNoise {
  // Q of eq. (14): covariance of the input error w, held constant over the step (the measured
  // input is a zero-order hold), SI^2.
  KinematicInputCovariance input_cov = KinematicInputCovariance::Zero();
  // White noise on x_dot for what the relations neglect (docs/kinematic-aekf.md), SI^2 / s.
  KinematicState model_psd = KinematicState::Zero();
};

// Phi = exp(F dt) (eq. 12) and its integral over the step, int_0^dt exp(F s) ds (the Gamma of
// eq. 15 is phi_integral * G), by the Taylor series: psi = sum_{n <= kTransitionOrder}
// (F dt)^n / (n + 1)! (phi_integral = psi dt) and Phi = I + F dt psi (one order higher). With a the
// infinity norm of F dt in the state scaled by diag(V, 1, 1, 1, 1) (~1e-3 at 100 Hz), both
// truncation errors are below a^4 / 5! / (1 - a / 6) (scaled; times dt for the integral): < 1e-12
// at 100 Hz in a pull-up (a ~ 3e-3; tested).
inline constexpr int kTransitionOrder = 3;
using KinematicTransition = EkfTransition<kKinematicStates>;
KinematicTransition kinematic_transition(const KinematicMatrix& F, double dt);

// x(k) from x(k-1) over dt with the input held (eq. 10), RK2 or RK4; k1 = f(x(k-1)), f the
// derivative at a state (the input inside it).
template <class State, class Derivative>
State integrate_held_input(const State& x, const State& k1, double dt, KinematicIntegrator integrator, Derivative f) {
  if (integrator == KinematicIntegrator::rk2) return x + dt * f(State(x + 0.5 * dt * k1));
  const State k2 = f(State(x + 0.5 * dt * k1));
  const State k3 = f(State(x + 0.5 * dt * k2));
  const State k4 = f(State(x + dt * k3));
  return x + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

class KinematicEkf {
 public:
  void reset(const KinematicState& x0, const KinematicMatrix& P0);

  // eq. (10) with the input held over dt (RK2 or RK4), eq. (11) with Phi of eq. (12) and
  // Q_d = Gamma Q Gamma^T of eqs. (14)-(15) plus the model-error term
  // (int Phi ds) (q_model / dt) (int Phi ds)^T, the same zero-order-hold form. F and G at
  // x(k-1|k-1) as eq. (13) says.
  void predict(const KinematicInput& u, double dt, double g, KinematicIntegrator integrator,
               const KinematicNoise& noise);

  // eqs. (16)-(18) for one scalar measurement with row H, innovation nu and variance r; P in
  // Joseph form, then symmetrised.
  void update(const KinematicRow& H, double innovation, double r);

  // Keeps V above v_min (eqs. 6-7 divide by it) after an update pushed it there.
  void limit_airspeed(double v_min);

  const KinematicState& x() const { return x_; }
  const KinematicMatrix& P() const { return P_; }
  // x_dot, F and G of the last prediction (at x(k-1|k-1), the current input).
  const KinematicLinearization& linearization() const { return lin_; }

 private:
  KinematicState x_ = KinematicState::Zero();
  KinematicMatrix P_ = KinematicMatrix::Identity();
  KinematicLinearization lin_{};
};

}  // namespace fdi
