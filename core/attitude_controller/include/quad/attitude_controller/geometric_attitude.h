// Geometric attitude control on SO(3) (Lee, Leok and McClamroch, "Geometric tracking control
// of a quadrotor UAV on SE(3)", CDC 2010, eq. (16)): the inner loop most multirotor stacks
// build on, beside the paper's adaptive quaternion law (attitude_controller.h). With R the
// measured attitude, R_d the desired one, Omega the body rate and Omega_d, Omega_d_dot the
// desired rate and its derivative in the desired body frame:
//   e_R     = 1/2 (R_d' R - R' R_d)^v                      attitude error (vee of a skew matrix)
//   e_Omega = Omega - R' R_d Omega_d                        rate error
//   M       = -k_R e_R - k_Omega e_Omega + Omega x (J Omega)
//             - J (S(Omega) R' R_d Omega_d - R' R_d Omega_d_dot)
// For an error of angle a about the unit axis n (R_d = R exp(a S(n))), e_R = -sin(a) n: the
// law turns the body towards R_d from anywhere but the antipode (almost global). J is the
// law's nominal inertia, fixed: the law does not adapt (the paper's estimates it).
//
// Inputs:     AttitudeInput {Q measured, w_B measured [rad/s]; Q_d, w_d_B, w_d_dot_B}.
// Outputs:    AttitudeOutput {tau_B [N m], theta_hat = the nominal diag(J) [kg m^2], dQ,
//             xi = -e_Omega [rad/s]}.
// State:      none.
// Parameters: GeometricAttitudeParams {k_R SPD [N m/rad], k_Omega SPD [N m s/rad],
//             inertia diag(J) [kg m^2]}.
// Pure math: Eigen and std only.
#pragma once

#include "quad/attitude_controller/attitude_controller.h"
#include "quad/common/checks.h"
#include "quad/common/quaternion.h"

namespace quad {

// The defaults suit the paper's vehicle: with its J, each axis's error closes like a second-order
// system of natural frequency 10 rad/s and damping 0.8 (k_R = J w_n^2, k_Omega = 2 zeta w_n J),
// some three times faster than the position loop.
struct GeometricAttitudeParams {
  Mat3 k_R = Vec3(1.0, 5.0, 5.0).asDiagonal();       // SPD [N m/rad]
  Mat3 k_Omega = Vec3(0.16, 0.8, 0.8).asDiagonal();  // SPD [N m s/rad]
  Vec3 inertia = Vec3(0.01, 0.05, 0.05);             // nominal diag(J) [kg m^2], each > 0

  Errors check() const;
};

// (S)^v: the vector of a skew-symmetric matrix, S(a)^v = a.
Vec3 vee(const Mat3& S);

// e_R and e_Omega of the header.
struct GeometricErrors {
  Vec3 e_R, e_Omega;
  Mat3 dR;  // R' R_d
};
GeometricErrors geometric_errors(const AttitudeInput& in);

class GeometricAttitude {
 public:
  explicit GeometricAttitude(const GeometricAttitudeParams& params) : params_(params) {}

  // Torque at t_k (the law has no state: dt is unused).
  AttitudeOutput update(const AttitudeInput& in, double dt) const;

  const GeometricAttitudeParams& params() const { return params_; }

 private:
  GeometricAttitudeParams params_;
};

}  // namespace quad
