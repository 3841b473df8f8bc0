// Unit quaternions and rotations with the conventions of docs/math.md, stated once here:
//   Q = {eta, eps}, scalar first; Hamilton product
//   Q1 (x) Q2 = {eta1 eta2 - eps1'eps2, eta1 eps2 + eta2 eps1 + eps1 x eps2},
//   so R(Q1 (x) Q2) = R(Q1) R(Q2);
//   R(eta, eps) = (2 eta^2 - 1) I + 2 eps eps' + 2 eta S(eps) maps body-frame vectors to world;
//   Q^-1 = {eta, -eps} (the paper prints {1, -eps}: a typo);
//   omega is the body-frame angular velocity (gyro): R_dot = R S(omega), and
//   eta_dot = -1/2 eps' omega,  eps_dot = 1/2 (eta I + S(eps)) omega   (erratum of eq. 3).
// Pure math: Eigen and std only.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace quad {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// World "up" axis z0; gravity is -g z0.
inline Vec3 z0() { return Vec3::UnitZ(); }

struct Quat {
  double eta = 1.0;         // scalar part
  Vec3 eps = Vec3::Zero();  // vector part

  static Quat identity() { return {}; }
  double norm() const;
  Quat normalized() const;
  Quat inverse() const { return {eta, -eps}; }
};

// S(a) b = a x b.
Mat3 skew(const Vec3& a);

// Hamilton product, R(a (x) b) = R(a) R(b).
Quat operator*(const Quat& a, const Quat& b);

// Rotation matrix R(Q): body to world.
Mat3 rotation(const Quat& q);

// Rate of change of Q for a body-frame angular velocity w_B [rad/s].
Quat derivative_body_rate(const Quat& q, const Vec3& w_B);

// Unit quaternion of a rotation of `angle` [rad] about unit `axis` (the axis is the same in both
// frames).
Quat from_axis_angle(const Vec3& axis, double angle);

// Quaternion of a rotation matrix (Shepperd's method), with eta >= 0.
Quat from_rotation(const Mat3& R);

}  // namespace quad
