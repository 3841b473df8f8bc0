// Luenberger observer of eq. (4), replacing the linear-velocity measurement:
//   p_hat_dot = v_hat + L1 p_tilde,
//   v_hat_dot = (T/m) R z0 - g z0 + L2 p_tilde,   p_tilde = p - p_hat.
// Sampled-data form: forward Euler over one step with the measurement and the applied thrust
// held (zero-order hold). It never sees v. A position sensor slower than the loop
// (quad/plant/sensors.h): a prediction by the model between samples, a jump at each.
//
// Inputs:     ObserverInput {p_W measured [m], R_WB measured, applied thrust T [N]}.
// Outputs:    ObserverOutput: the estimate used at this step and the parts of its derivative
//             that the position loop needs for u_dot (docs/math.md, "Position loop").
// State:      ObserverState {p_hat_W [m], v_hat_W [m/s]}.
// Parameters: ObserverParams {L1, L2 SPD, nominal mass m [kg], g [m/s^2]}.
// Pure math: Eigen and std only.
#pragma once

#include "quad/common/checks.h"
#include "quad/common/quaternion.h"

namespace quad {

struct ObserverParams {
  Mat3 L1 = Vec3(10, 15, 16).asDiagonal();  // [1/s], SPD
  Mat3 L2 = Vec3(16, 36, 60).asDiagonal();  // [1/s^2], SPD
  double mass = 1.0;                        // nominal mass [kg], > 0
  double gravity = 9.8;                     // [m/s^2]

  Errors check() const;
};

struct ObserverState {
  Vec3 p_hat_W = Vec3::Zero();  // [m]
  Vec3 v_hat_W = Vec3::Zero();  // [m/s]
};

// What the observer knows at step k before the thrust of step k is chosen.
struct ObserverOutput {
  Vec3 p_hat_W;           // estimate at t_k [m]
  Vec3 v_hat_W;           // estimate at t_k [m/s]
  Vec3 p_hat_dot_W;       // v_hat + L1 p_tilde [m/s]
  Vec3 v_hat_dot_free_W;  // -g z0 + L2 p_tilde: v_hat_dot without the thrust term [m/s^2]
  Vec3 b3_W;              // measured thrust axis R z0 (world frame)
  Vec3 p_tilde_W;         // innovation p - p_hat [m]

  // v_hat_dot once the thrust T [N] of this step is known: (T/m) b3 + v_hat_dot_free.
  Vec3 v_hat_dot_W(double thrust, double mass) const {
    return (thrust / mass) * b3_W + v_hat_dot_free_W;
  }
};

class Observer {
 public:
  explicit Observer(const ObserverParams& params, const ObserverState& initial = {})
      : params_(params), state_(initial) {}

  // Output at step k from the measurement of step k (state unchanged).
  ObserverOutput output(const Vec3& p_W, const Mat3& R_WB) const;

  // Advances the state from t_k to t_k + dt with the measurement of step k and the thrust T [N]
  // that was applied over the step.
  void update(const Vec3& p_W, const Mat3& R_WB, double thrust, double dt);

  // The same two without a new position sample: the model alone (p_tilde = 0).
  ObserverOutput predicted_output(const Mat3& R_WB) const;
  void predict(const Mat3& R_WB, double thrust, double dt);

  // A position sampled every N > 1 steps (the continuous-discrete form; docs/math.md,
  // "Sensors"): at a sample the state jumps by the correction the continuous observer would
  // integrate over the sample period N dt,
  //   p_hat += dt v_hat + N dt L1 p_tilde,   v_hat += dt ((T/m) b3 - g z0) + N dt L2 p_tilde,
  // and the output's derivatives are the model's flow (v_hat, -g z0): the jump is not a rate
  // for the position loop to differentiate. Between samples, predict().
  ObserverOutput sampled_output(const Vec3& p_W, const Mat3& R_WB) const;
  void correct_sampled(const Vec3& p_W, const Mat3& R_WB, double thrust, double dt, long N);

  const ObserverState& state() const { return state_; }
  const ObserverParams& params() const { return params_; }

 private:
  ObserverOutput with_innovation(const Vec3& p_tilde_W, const Mat3& R_WB) const;
  void advance(const ObserverOutput& o, double thrust, double dt);

  ObserverParams params_;
  ObserverState state_;
};

}  // namespace quad
