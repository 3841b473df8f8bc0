// Adaptive attitude (inner-loop) controller, eqs. (13)-(19) and (35) of the paper:
//   dQ = Q^-1 (x) Q_d,  dR = R' R_d,  w_bar_d = dR w_d,  dw = w_bar_d - w       (13)-(14)
//   w_r = w_bar_d + k_eps d_eps,  xi = w_r - w                                  (15)-(16)
//   d_eps_dot = 1/2 (d_eta I - S(d_eps)) dw        (correct as printed: dR turns from the left)
//   w_r_dot = -w x w_bar_d + dR w_d_dot + k_eps d_eps_dot                      (no w_dot needed)
//   tau = Y(w, w_r, w_r_dot) theta_hat + K_xi xi + k_eps d_eps                  (18)
//   theta_hat_dot = Gamma Y' xi                                                 (19)
// with J = diag(theta) and Y theta = J w_r_dot + w_r x (J w) (regressor of eq. 35).
// Sampled-data form: tau from theta_hat(t_k); theta_hat advanced by forward Euler.
//
// Inputs:     AttitudeInput {Q measured, w_B measured [rad/s]; Q_d, w_d_B, w_d_dot_B}.
// Outputs:    AttitudeOutput {tau_B [N m], theta_hat used [kg m^2], dQ, xi}.
// State:      AttitudeState {theta_hat [kg m^2]}.
// Parameters: AttitudeParams {K_xi SPD [N m s/rad], k_eps > 0, Gamma SPD}.
// Pure math: Eigen and std only.
#pragma once

#include "quad/common/checks.h"
#include "quad/common/quaternion.h"

namespace quad {

struct AttitudeParams {
  Mat3 K_xi = Vec3(3, 3, 3).asDiagonal();            // SPD
  double k_eps = 2.0;                                // > 0
  Mat3 Gamma = Vec3(0.02, 0.02, 0.01).asDiagonal();  // adaptation gain, SPD

  Errors check() const;
};

struct AttitudeState {
  Vec3 theta_hat = Vec3::Zero();  // estimate of diag(J) [kg m^2]
};

struct AttitudeInput {
  Quat Q_WB;                      // measured attitude
  Vec3 w_B = Vec3::Zero();        // measured body rate [rad/s]
  Quat Q_d;                       // desired attitude
  Vec3 w_d_B = Vec3::Zero();      // desired rate, desired body frame [rad/s]
  Vec3 w_d_dot_B = Vec3::Zero();  // its derivative [rad/s^2]
};

struct AttitudeOutput {
  Vec3 tau_B = Vec3::Zero();      // torque [N m]
  Vec3 theta_hat = Vec3::Zero();  // estimate used for tau at this step [kg m^2]
  Quat dQ;                        // attitude error Q^-1 (x) Q_d
  Vec3 xi = Vec3::Zero();         // w_r - w [rad/s]
};

// The error signals of eqs. (13)-(16) and the reference acceleration, for one input.
struct AttitudeErrors {
  Quat dQ;       // Q^-1 (x) Q_d
  Mat3 dR;       // R' R_d = R(dQ)
  Vec3 w_bar_d;  // dR w_d [rad/s]
  Vec3 dw;       // w_bar_d - w [rad/s]
  Vec3 w_r;      // w_bar_d + k_eps d_eps [rad/s]
  Vec3 xi;       // w_r - w [rad/s]
  Vec3 w_r_dot;  // -w x w_bar_d + dR w_d_dot + k_eps d_eps_dot [rad/s^2]
};
AttitudeErrors attitude_errors(const AttitudeInput& in, double k_eps);

// Regressor of eq. (35): Y(w, w_r, w_r_dot) theta = J w_r_dot + w_r x (J w) for J = diag(theta).
Mat3 regressor(const Vec3& w, const Vec3& w_r, const Vec3& w_r_dot);

class AttitudeController {
 public:
  explicit AttitudeController(const AttitudeParams& params, const AttitudeState& initial = {})
      : params_(params), state_(initial) {}

  // Torque at t_k; advances theta_hat to t_k + dt.
  AttitudeOutput update(const AttitudeInput& in, double dt);

  const AttitudeState& state() const { return state_; }
  const AttitudeParams& params() const { return params_; }

 private:
  AttitudeParams params_;
  AttitudeState state_;
};

}  // namespace quad
