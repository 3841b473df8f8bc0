#include "quad/plant/rotor_body.h"

namespace quad {

RotorBodyState RotorBody::step(const RotorBodyState& x, const Vec4& speeds_cmd, double dt,
                               const Environment* env) const {
  const auto input = [&](const Vec4& speeds) {
    const Wrench w = applied(speeds);
    return RigidBodyInput{w.thrust, w.tau_B};
  };
  const RigidBodyRate k1 = body_.rate(x.body, input(x.speeds), env);
  const Vec4 s1 = motor_rate(rotors_, x.speeds, speeds_cmd);
  const Vec4 w2 = x.speeds + 0.5 * dt * s1;
  const RigidBodyRate k2 = body_.rate(advanced(x.body, k1, 0.5 * dt), input(w2), env);
  const Vec4 s2 = motor_rate(rotors_, w2, speeds_cmd);
  const Vec4 w3 = x.speeds + 0.5 * dt * s2;
  const RigidBodyRate k3 = body_.rate(advanced(x.body, k2, 0.5 * dt), input(w3), env);
  const Vec4 s3 = motor_rate(rotors_, w3, speeds_cmd);
  const Vec4 w4 = x.speeds + dt * s3;
  const RigidBodyRate k4 = body_.rate(advanced(x.body, k3, dt), input(w4), env);
  const Vec4 s4 = motor_rate(rotors_, w4, speeds_cmd);
  RotorBodyState y;
  y.body = advanced(x.body, rk4_sum(k1, k2, k3, k4), dt / 6.0);
  y.body.Q_WB = y.body.Q_WB.normalized();
  y.speeds = x.speeds + (dt / 6.0) * (s1 + 2.0 * s2 + 2.0 * s3 + s4);
  return y;
}

}  // namespace quad
