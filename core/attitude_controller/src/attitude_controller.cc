#include "quad/attitude_controller/attitude_controller.h"

namespace quad {

Errors AttitudeParams::check() const {
  Errors e;
  check_spd(K_xi, "K_xi", e);
  check_positive(k_eps, "k_eps", e);
  check_spd(Gamma, "Gamma", e);
  return e;
}

Mat3 regressor(const Vec3& w, const Vec3& w_r, const Vec3& w_r_dot) {
  Mat3 Y;
  Y << w_r_dot.x(), -w.y() * w_r.z(), w.z() * w_r.y(),  //
      w.x() * w_r.z(), w_r_dot.y(), -w.z() * w_r.x(),   //
      -w.x() * w_r.y(), w.y() * w_r.x(), w_r_dot.z();
  return Y;
}

AttitudeErrors attitude_errors(const AttitudeInput& in, double k_eps) {
  AttitudeErrors e;
  e.dQ = in.Q_WB.inverse() * in.Q_d;
  e.dR = rotation(e.dQ);
  const Vec3& d_eps = e.dQ.eps;
  e.w_bar_d = e.dR * in.w_d_B;
  e.dw = e.w_bar_d - in.w_B;
  e.w_r = e.w_bar_d + k_eps * d_eps;
  e.xi = e.w_r - in.w_B;
  const Vec3 d_eps_dot = 0.5 * (e.dQ.eta * e.dw - d_eps.cross(e.dw));
  e.w_r_dot = -in.w_B.cross(e.w_bar_d) + e.dR * in.w_d_dot_B + k_eps * d_eps_dot;
  return e;
}

AttitudeOutput AttitudeController::update(const AttitudeInput& in, double dt) {
  const AttitudeParams& P = params_;
  const AttitudeErrors e = attitude_errors(in, P.k_eps);
  const Mat3 Y = regressor(in.w_B, e.w_r, e.w_r_dot);
  AttitudeOutput out;
  out.dQ = e.dQ;
  out.xi = e.xi;
  out.theta_hat = state_.theta_hat;
  out.tau_B = Y * state_.theta_hat + P.K_xi * e.xi + P.k_eps * e.dQ.eps;
  state_.theta_hat += dt * (P.Gamma * (Y.transpose() * e.xi));
  return out;
}

}  // namespace quad
