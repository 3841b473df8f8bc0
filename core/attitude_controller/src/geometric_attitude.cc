#include "quad/attitude_controller/geometric_attitude.h"

namespace quad {

Errors GeometricAttitudeParams::check() const {
  Errors e;
  check_spd(k_R, "k_R", e);
  check_spd(k_Omega, "k_Omega", e);
  if (!(inertia.allFinite() && inertia.minCoeff() > 0.0))
    e.push_back("inertia must be 3 finite numbers > 0");
  return e;
}

Vec3 vee(const Mat3& S) { return Vec3(S(2, 1), S(0, 2), S(1, 0)); }

GeometricErrors geometric_errors(const AttitudeInput& in) {
  const Mat3 R = rotation(in.Q_WB), R_d = rotation(in.Q_d);
  GeometricErrors g;
  g.dR = R.transpose() * R_d;
  g.e_R = 0.5 * vee(R_d.transpose() * R - g.dR);
  g.e_Omega = in.w_B - g.dR * in.w_d_B;
  return g;
}

AttitudeOutput GeometricAttitude::update(const AttitudeInput& in, double /*dt*/) const {
  const GeometricAttitudeParams& P = params_;
  const GeometricErrors g = geometric_errors(in);
  const Vec3& w = in.w_B;
  const Vec3 Jw = P.inertia.cwiseProduct(w);
  const Vec3 w_bar_d = g.dR * in.w_d_B;
  const Vec3 feedforward = w.cross(w_bar_d) - g.dR * in.w_d_dot_B;
  AttitudeOutput out;
  out.tau_B =
      -P.k_R * g.e_R - P.k_Omega * g.e_Omega + w.cross(Jw) - P.inertia.cwiseProduct(feedforward);
  out.theta_hat = P.inertia;
  out.dQ = in.Q_WB.inverse() * in.Q_d;
  out.xi = -g.e_Omega;
  return out;
}

}  // namespace quad
