#include "fdi/estimators/kinematic_ekf.hpp"

#include <algorithm>

namespace fdi {

KinematicTransition kinematic_transition(const KinematicMatrix& F, double dt) {
  return ekf_transition<kKinematicStates>(F, dt, kTransitionOrder);
}

void KinematicEkf::reset(const KinematicState& x0, const KinematicMatrix& P0) {
  x_ = x0;
  P_ = P0;
  lin_ = KinematicLinearization{};
}

void KinematicEkf::predict(const KinematicInput& u, double dt, double g, KinematicIntegrator integrator,
                           const KinematicNoise& noise) {
  lin_ = kinematic_linearization(x_, u, g);  // eq. (13) at x(k-1|k-1)
  // eq. (10): the input is the zero-order hold of the measured u over the step.
  x_ = integrate_held_input(x_, lin_.xdot, dt, integrator,
                            [&](const KinematicState& x) { return kinematic_derivative(x, u, g); });
  const KinematicTransition tr = kinematic_transition(lin_.F, dt);
  const KinematicInputMatrix gamma = tr.phi_integral * lin_.G;  // eq. (15)
  KinematicMatrix Qd = gamma * noise.input_cov * gamma.transpose();  // eq. (14)
  Qd += tr.phi_integral * (noise.model_psd / dt).asDiagonal() * tr.phi_integral.transpose();
  P_ = tr.phi * P_ * tr.phi.transpose() + Qd;  // eq. (11)
  P_ = 0.5 * (P_ + P_.transpose());
}

void KinematicEkf::update(const KinematicRow& H, double innovation, double r) {
  ekf_scalar_update(x_, P_, H, innovation, r);
}

void KinematicEkf::limit_airspeed(double v_min) { x_[kin::kV] = std::max(x_[kin::kV], v_min); }

}  // namespace fdi
