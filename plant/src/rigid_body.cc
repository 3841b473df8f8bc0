#include "quad/plant/rigid_body.h"

#include <cmath>

namespace quad {

std::vector<std::string> RigidBodyParams::check() const {
  std::vector<std::string> errors;
  if (!(std::isfinite(mass) && mass > 0.0)) errors.push_back("mass must be a finite number > 0");
  for (int i = 0; i < 3; ++i) {
    if (!(std::isfinite(inertia[i]) && inertia[i] > 0.0))
      errors.push_back("inertia must be 3 finite numbers > 0");
  }
  if (!(std::isfinite(gravity) && gravity >= 0.0))
    errors.push_back("gravity must be a finite number >= 0");
  if (!(drag.allFinite() && drag.minCoeff() >= 0.0))
    errors.push_back("drag must be 3 finite numbers >= 0");
  return errors;
}

RigidBodyRate RigidBody::rate(const RigidBodyState& x, const RigidBodyInput& u,
                              const Environment* env) const {
  const Vec3& J = params_.inertia;
  const Vec3 Jw = J.cwiseProduct(x.w_B);
  RigidBodyRate r;
  r.p_dot = x.v_W;
  // The stages of step() carry a quaternion off the unit sphere by O(dt^2); the thrust
  // direction is taken from its normalised value (a rotation), not from the raw one.
  const Mat3 R_WB = rotation(x.Q_WB.normalized());
  const Vec3 b3_W = R_WB * z0();
  r.v_dot = (u.thrust / params_.mass) * b3_W - params_.gravity * z0();
  r.Q_dot = derivative_body_rate(x.Q_WB, x.w_B);
  r.w_dot = (u.tau_B - x.w_B.cross(Jw)).cwiseQuotient(J);
  if (env) {
    const Vec3 air_B = R_WB.transpose() * (x.v_W - env->wind_W);
    const Vec3 drag_W = -(R_WB * params_.drag.cwiseProduct(air_B));
    r.v_dot += (drag_W + env->force_W) / params_.mass;
    r.w_dot += env->torque_B.cwiseQuotient(J);
  }
  return r;
}

RigidBodyState advanced(const RigidBodyState& x, const RigidBodyRate& r, double h) {
  RigidBodyState y;
  y.p_W = x.p_W + h * r.p_dot;
  y.v_W = x.v_W + h * r.v_dot;
  y.Q_WB = {x.Q_WB.eta + h * r.Q_dot.eta, x.Q_WB.eps + h * r.Q_dot.eps};
  y.w_B = x.w_B + h * r.w_dot;
  return y;
}

RigidBodyRate rk4_sum(const RigidBodyRate& k1, const RigidBodyRate& k2, const RigidBodyRate& k3,
                      const RigidBodyRate& k4) {
  RigidBodyRate sum;
  sum.p_dot = k1.p_dot + 2.0 * k2.p_dot + 2.0 * k3.p_dot + k4.p_dot;
  sum.v_dot = k1.v_dot + 2.0 * k2.v_dot + 2.0 * k3.v_dot + k4.v_dot;
  sum.Q_dot = {k1.Q_dot.eta + 2.0 * k2.Q_dot.eta + 2.0 * k3.Q_dot.eta + k4.Q_dot.eta,
               k1.Q_dot.eps + 2.0 * k2.Q_dot.eps + 2.0 * k3.Q_dot.eps + k4.Q_dot.eps};
  sum.w_dot = k1.w_dot + 2.0 * k2.w_dot + 2.0 * k3.w_dot + k4.w_dot;
  return sum;
}

RigidBodyState RigidBody::step(const RigidBodyState& x, const RigidBodyInput& u, double dt,
                               const Environment* env) const {
  const RigidBodyRate k1 = rate(x, u, env);
  const RigidBodyRate k2 = rate(advanced(x, k1, 0.5 * dt), u, env);
  const RigidBodyRate k3 = rate(advanced(x, k2, 0.5 * dt), u, env);
  const RigidBodyRate k4 = rate(advanced(x, k3, dt), u, env);
  RigidBodyState y = advanced(x, rk4_sum(k1, k2, k3, k4), dt / 6.0);
  y.Q_WB = y.Q_WB.normalized();
  return y;
}

}  // namespace quad
