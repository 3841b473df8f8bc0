// Rigid-body quadrotor plant, eqs. (1)-(2) of the paper:
//   p_dot = v,  v_dot = (T/m) R z0 - g z0,  R_dot = R S(w_B),  J w_B_dot = tau_B - w_B x (J w_B),
// with the attitude carried as a unit quaternion (body-frame kinematics, docs/math.md erratum of
// eq. 3) and integrated by fixed-step RK4 under a zero-order-hold input; the quaternion is
// renormalised after every step.
// With surroundings (environment.h), held over the step like the input, the translational and
// rotational accelerations gain
//   v_dot += (-R D R' (v - v_wind) + F_W) / m,   w_dot += J^-1 tau_ext_B,
// with D = diag(drag) the linear drag in the body frame; without them the equations are the
// paper's, computed exactly as before.
//
// Inputs:     Input {thrust T [N], torque tau_B [N m]} held over one step; optionally the
//             Environment {v_wind_W [m/s], F_W [N], tau_ext_B [N m]}.
// State:      State {p_W [m], v_W [m/s], Q_WB, w_B [rad/s]}.
// Parameters: RigidBodyParams {mass [kg], inertia diag [kg m^2], gravity [m/s^2],
//             drag diag D [N s/m]}.
// Pure math: Eigen and std only.
#pragma once

#include <string>
#include <vector>

#include "quad/common/quaternion.h"
#include "quad/plant/environment.h"

namespace quad {

struct RigidBodyParams {
  double mass = 1.0;               // [kg], > 0
  Vec3 inertia{0.01, 0.05, 0.05};  // diag(J) [kg m^2], each > 0
  double gravity = 9.8;            // [m/s^2], >= 0
  Vec3 drag = Vec3::Zero();        // diag(D) in the body frame [N s/m], each >= 0

  // Violations of the bounds above, one message each (empty when valid).
  std::vector<std::string> check() const;
};

struct RigidBodyState {
  Vec3 p_W = Vec3::Zero();  // position of the centre of mass, world frame [m]
  Vec3 v_W = Vec3::Zero();  // velocity, world frame [m/s]
  Quat Q_WB;                // attitude, body to world
  Vec3 w_B = Vec3::Zero();  // angular velocity, body frame [rad/s]
};

struct RigidBodyInput {
  double thrust = 0.0;        // total thrust T along body z [N]
  Vec3 tau_B = Vec3::Zero();  // torque, body frame [N m]
};

// Time derivative of the state (quaternion derivative in place of Q).
struct RigidBodyRate {
  Vec3 p_dot, v_dot;
  Quat Q_dot;
  Vec3 w_dot;
};

// x + h r (the quaternion not renormalised): an RK4 stage, or the step with h = dt / 6 and the
// weighted sum of the stages.
RigidBodyState advanced(const RigidBodyState& x, const RigidBodyRate& r, double h);
// k1 + 2 k2 + 2 k3 + k4.
RigidBodyRate rk4_sum(const RigidBodyRate& k1, const RigidBodyRate& k2, const RigidBodyRate& k3,
                      const RigidBodyRate& k4);

class RigidBody {
 public:
  explicit RigidBody(const RigidBodyParams& params) : params_(params) {}

  const RigidBodyParams& params() const { return params_; }

  // Right-hand side of eqs. (1)-(2) for the body-frame quaternion kinematics, with the
  // surroundings' terms of the header when `env` is given.
  RigidBodyRate rate(const RigidBodyState& x, const RigidBodyInput& u,
                     const Environment* env = nullptr) const;

  // One RK4 step of length dt [s] with u (and env) held; Q renormalised at the end.
  RigidBodyState step(const RigidBodyState& x, const RigidBodyInput& u, double dt,
                      const Environment* env = nullptr) const;

 private:
  RigidBodyParams params_;
};

}  // namespace quad
