#include "quad/common/quaternion.h"

#include <cmath>

namespace quad {

double Quat::norm() const { return std::sqrt(eta * eta + eps.squaredNorm()); }

Quat Quat::normalized() const {
  const double n = norm();
  return {eta / n, eps / n};
}

Mat3 skew(const Vec3& a) {
  Mat3 S;
  S << 0.0, -a.z(), a.y(),  //
      a.z(), 0.0, -a.x(),   //
      -a.y(), a.x(), 0.0;
  return S;
}

Quat operator*(const Quat& a, const Quat& b) {
  return {a.eta * b.eta - a.eps.dot(b.eps), a.eta * b.eps + b.eta * a.eps + a.eps.cross(b.eps)};
}

Mat3 rotation(const Quat& q) {
  return (2.0 * q.eta * q.eta - 1.0) * Mat3::Identity() + 2.0 * q.eps * q.eps.transpose() +
         2.0 * q.eta * skew(q.eps);
}

Quat derivative_body_rate(const Quat& q, const Vec3& w_B) {
  return {-0.5 * q.eps.dot(w_B), 0.5 * (q.eta * w_B + q.eps.cross(w_B))};
}

Quat from_axis_angle(const Vec3& axis, double angle) {
  return {std::cos(0.5 * angle), std::sin(0.5 * angle) * axis.normalized()};
}

Quat from_rotation(const Mat3& R) {
  // Pick the largest of 4 eta^2, 4 eps_i^2 for numerical stability.
  const double tr = R.trace();
  Quat q;
  if (tr >= R(0, 0) && tr >= R(1, 1) && tr >= R(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + tr);  // 4 eta
    q.eta = 0.25 * s;
    q.eps = Vec3(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1)) / s;
  } else if (R(0, 0) >= R(1, 1) && R(0, 0) >= R(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + R(0, 0) - R(1, 1) - R(2, 2));  // 4 eps_x
    q.eta = (R(2, 1) - R(1, 2)) / s;
    q.eps = Vec3(0.25 * s, (R(0, 1) + R(1, 0)) / s, (R(0, 2) + R(2, 0)) / s);
  } else if (R(1, 1) >= R(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + R(1, 1) - R(0, 0) - R(2, 2));  // 4 eps_y
    q.eta = (R(0, 2) - R(2, 0)) / s;
    q.eps = Vec3((R(0, 1) + R(1, 0)) / s, 0.25 * s, (R(1, 2) + R(2, 1)) / s);
  } else {
    const double s = 2.0 * std::sqrt(1.0 + R(2, 2) - R(0, 0) - R(1, 1));  // 4 eps_z
    q.eta = (R(1, 0) - R(0, 1)) / s;
    q.eps = Vec3((R(0, 2) + R(2, 0)) / s, (R(1, 2) + R(2, 1)) / s, 0.25 * s);
  }
  if (q.eta < 0.0) q = {-q.eta, -q.eps};
  return q;
}

}  // namespace quad
