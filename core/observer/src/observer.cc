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

ObserverOutput Observer::with_innovation(const Vec3& p_tilde_W, const Mat3& R_WB) const {
  ObserverOutput o;
  o.p_hat_W = state_.p_hat_W;
  o.v_hat_W = state_.v_hat_W;
  o.p_tilde_W = p_tilde_W;
  o.p_hat_dot_W = state_.v_hat_W + params_.L1 * o.p_tilde_W;
  o.v_hat_dot_free_W = params_.L2 * o.p_tilde_W - params_.gravity * z0();
  o.b3_W = R_WB * z0();
  return o;
}

ObserverOutput Observer::output(const Vec3& p_W, const Mat3& R_WB) const {
  return with_innovation(p_W - state_.p_hat_W, R_WB);
}

ObserverOutput Observer::predicted_output(const Mat3& R_WB) const {
  return with_innovation(Vec3::Zero(), R_WB);
}

void Observer::advance(const ObserverOutput& o, double thrust, double dt) {
  state_.p_hat_W += dt * o.p_hat_dot_W;
  state_.v_hat_W += dt * o.v_hat_dot_W(thrust, params_.mass);
}

void Observer::update(const Vec3& p_W, const Mat3& R_WB, double thrust, double dt) {
  advance(output(p_W, R_WB), thrust, dt);
}

void Observer::predict(const Mat3& R_WB, double thrust, double dt) {
  advance(predicted_output(R_WB), thrust, dt);
}

ObserverOutput Observer::sampled_output(const Vec3& p_W, const Mat3& R_WB) const {
  ObserverOutput o = predicted_output(R_WB);
  o.p_tilde_W = p_W - state_.p_hat_W;
  return o;
}

void Observer::correct_sampled(const Vec3& p_W, const Mat3& R_WB, double thrust, double dt,
                               long N) {
  const Vec3 p_tilde = p_W - state_.p_hat_W;
  const double period = static_cast<double>(N) * dt;
  advance(predicted_output(R_WB), thrust, dt);
  state_.p_hat_W += period * (params_.L1 * p_tilde);
  state_.v_hat_W += period * (params_.L2 * p_tilde);
}

}  // namespace quad
