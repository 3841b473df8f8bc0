// Position (outer-loop) controller, eqs. (7)-(11) of the paper, with the errata of docs/math.md:
//   u = a_d + K1 (p_d - p_hat) + K2 (v_d - v_hat)                       (10)
//   f = u + g z0,  T = m |f|                                             (8)
//   n = f/|f|,  eta_d = sqrt((1 + n_z)/2),  eps_d = (-n_y, n_x, 0)/(2 eta_d)   (9)
//   u_dot = j_d + K1 (v_d - p_hat_dot) + K2 (a_d - v_hat_dot),  n_dot = (I - n n') u_dot / |f|
//   w_d = 2 (-eta_d_dot eps_d + (eta_d I - S(eps_d)) eps_d_dot)   (body frame; erratum of eq. 11)
//   w_d_dot: dirty derivative of w_d, either reading of the paper's filter (see FilterReading).
// Optional limits (off by default, as in the paper): a tilt limit on n and thrust bounds.
// Near n_z = -1 (u = (0, 0, -g)) with the tilt limit off, the output stays finite and is flagged.
//
// Inputs:     PositionInput {observer output at t_k, reference sample at t_k}.
// Outputs:    PositionOutput {T [N], Q_d, w_d_B [rad/s], w_d_dot_B [rad/s^2], u_W, flags}.
// State:      PositionState {filter state of w_d [rad/s], started}.
// Parameters: PositionParams {K1, K2 SPD; nominal m [kg], g; lambda [1/s or s]; limits}.
// Pure math: Eigen and std only.
#pragma once

#include "quad/common/checks.h"
#include "quad/common/quaternion.h"
#include "quad/observer/observer.h"
#include "quad/trajectory/trajectory.h"

namespace quad {

// How to read the paper's "w_d_dot = s/(lambda s + 1) w_d with lambda the cutoff frequency":
//   Cutoff:       lambda s/(s + lambda), lambda in [rad/s] (time constant 1/lambda; default)
//   TimeConstant: s/(lambda s + 1), lambda in [s]
enum class FilterReading { Cutoff, TimeConstant };

struct PositionLimits {
  double tilt_max = 0.0;    // max angle of n from z0 [rad], in (0, pi); 0 = off
  double thrust_min = 0.0;  // [N], >= 0
  double thrust_max = 0.0;  // [N], > thrust_min; 0 = off
};

struct PositionParams {
  Mat3 K1 = Vec3(4, 3, 15).asDiagonal();   // [1/s^2], SPD
  Mat3 K2 = Vec3(5, 3.5, 8).asDiagonal();  // [1/s], SPD
  double mass = 1.0;                       // nominal mass [kg], > 0
  double gravity = 9.8;                    // [m/s^2]
  double lambda = 5.0;                     // filter parameter, > 0 (unit by reading)
  FilterReading reading = FilterReading::Cutoff;
  PositionLimits limits;

  // Time constant of the w_d filter [s].
  double filter_time_constant() const {
    return reading == FilterReading::Cutoff ? 1.0 / lambda : lambda;
  }
  Errors check() const;
};

struct PositionInput {
  ObserverOutput estimate;
  TrajectorySample reference;
};

struct PositionOutput {
  double thrust = 0.0;            // T [N], as applied (after the thrust bounds)
  Quat Q_d;                       // desired attitude, body to world
  Vec3 w_d_B = Vec3::Zero();      // desired angular velocity, desired body frame [rad/s]
  Vec3 w_d_dot_B = Vec3::Zero();  // its filtered derivative [rad/s^2]
  Vec3 u_W = Vec3::Zero();        // auxiliary input of eq. (10) [m/s^2]
  bool tilt_limited = false;      // the tilt limit cut n
  bool thrust_limited = false;    // a thrust bound cut T
  bool singular = false;          // |f| ~ 0 or n_z ~ -1 with no tilt limit: Q_d chosen, w_d = 0
};

// First-order dirty derivative y = s/(tau s + 1) x, discretised exactly for x held over a step:
//   y_k = (x_k - z_k)/tau,  z_{k+1} = z_k + (1 - exp(-dt/tau)) (x_k - z_k),
// with z_0 = x_0 so that the first derivative is 0 (docs/math.md).
struct DirtyDerivativeState {
  Vec3 z = Vec3::Zero();  // low-pass state (unit of x)
  bool started = false;   // z set to x on the first update
};
Vec3 dirty_derivative(DirtyDerivativeState& state, const Vec3& x, double tau, double dt);

struct PositionState {
  DirtyDerivativeState w_d_filter;  // of w_d [rad/s]
};

// Desired attitude and its rate from a desired thrust direction: eq. (9) and the derivative
// chain of docs/math.md. Exposed for tests (analytic Q_d(t) checks).
struct AttitudeFromDirection {
  Quat Q_d;
  Quat Q_d_dot;
  Vec3 w_d_B;
};
AttitudeFromDirection attitude_from_direction(const Vec3& n, const Vec3& n_dot);

class PositionController {
 public:
  explicit PositionController(const PositionParams& params, const PositionState& initial = {})
      : params_(params), state_(initial) {}

  // Output at t_k; advances the filter state to t_k + dt.
  PositionOutput update(const PositionInput& in, double dt);

  const PositionState& state() const { return state_; }
  const PositionParams& params() const { return params_; }

 private:
  PositionParams params_;
  PositionState state_;
};

}  // namespace quad
