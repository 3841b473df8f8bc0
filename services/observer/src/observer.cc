#include "quad/observer/observer.h"

namespace quad {

Errors ObserverParams::check() const {
  Errors e;
  check_spd(L1, "L1", e);
  check_spd(L2, "L2", e);
  check_positive(mass, "mass", e);
  if (!(gravity >= 0.0 && gravity < 1e3)) e.push_back("gravity must be in [0, 1000)");
  return e;
}

ObserverOutput Observer::output(const Vec3& p_W, const Mat3& R_WB) const {
  ObserverOutput o;
  o.p_hat_W = state_.p_hat_W;
  o.v_hat_W = state_.v_hat_W;
  o.p_tilde_W = p_W - state_.p_hat_W;
  o.p_hat_dot_W = state_.v_hat_W + params_.L1 * o.p_tilde_W;
  o.v_hat_dot_free_W = params_.L2 * o.p_tilde_W - params_.gravity * z0();
  o.b3_W = R_WB * z0();
  return o;
}

void Observer::update(const Vec3& p_W, const Mat3& R_WB, double thrust, double dt) {
  const ObserverOutput o = output(p_W, R_WB);
  state_.p_hat_W += dt * o.p_hat_dot_W;
  state_.v_hat_W += dt * o.v_hat_dot_W(thrust, params_.mass);
}

}  // namespace quad
