// The adaptive attitude controller, eqs. (13)-(19) and (35).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <random>

#include "quad/attitude_controller/attitude_controller.h"
#include "quad/plant/rigid_body.h"

namespace quad {
namespace {

Vec3 random_vec(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-3.0, 3.0);
  return Vec3(U(rng), U(rng), U(rng));
}

TEST(Regressor, IdentityYThetaEqualsJWrDotPlusWrCrossJW) {
  // Row 1: w_r_dot_x th1 - w_y w_rz th2 + w_z w_ry th3 = (J w_r_dot + w_r x J w)_x, etc.
  std::mt19937 rng(11);
  for (int i = 0; i < 100; ++i) {
    const Vec3 w = random_vec(rng), w_r = random_vec(rng), w_r_dot = random_vec(rng);
    const Vec3 theta(0.01, 0.05, 0.07);
    const Vec3 expected = theta.cwiseProduct(w_r_dot) + w_r.cross(theta.cwiseProduct(w));
    EXPECT_LT((regressor(w, w_r, w_r_dot) * theta - expected).norm(), 1e-14);
    // It is not the other ordering, w x (J w_r), which docs/math.md warns about.
    const Vec3 other = theta.cwiseProduct(w_r_dot) + w.cross(theta.cwiseProduct(w_r));
    if ((expected - other).norm() > 1e-3) {
      EXPECT_GT((regressor(w, w_r, w_r_dot) * theta - other).norm(), 1e-6);
    }
  }
}

TEST(AttitudeErrors, QuaternionErrorIsRTransposeRd) {
  const Quat Q = from_axis_angle(Vec3(1, 2, 0.5), 0.9), Qd = from_axis_angle(Vec3(-1, 0, 2), 0.4);
  const AttitudeErrors e = attitude_errors({Q, Vec3::Zero(), Qd, Vec3::Zero(), Vec3::Zero()}, 2.0);
  EXPECT_LT((e.dR - rotation(Q).transpose() * rotation(Qd)).norm(), 1e-14);
  // Aligned: dQ = {1, 0}, xi = w_bar_d - w = 0 for w = w_d.
  const Vec3 w(0.3, -0.2, 0.1);
  const AttitudeErrors z = attitude_errors({Q, w, Q, w, Vec3::Zero()}, 2.0);
  EXPECT_NEAR(z.dQ.eta, 1.0, 1e-15);
  EXPECT_LT(z.xi.norm(), 1e-15);
}

// Smooth desired motion: Q_d(t) from a rotation about a turning axis, with analytic rates.
struct Desired {
  Quat Q_d;
  Vec3 w_d, w_d_dot;
};
Desired desired_at(double t) {
  // Body rate w_d(t) chosen analytically; Q_d obtained by integrating it finely.
  const auto w = [](double s) { return Vec3(0.5 * std::sin(s), 0.3 * std::cos(2 * s), 0.2); };
  const auto w_dot = [](double s) { return Vec3(0.5 * std::cos(s), -0.6 * std::sin(2 * s), 0.0); };
  Quat q = from_axis_angle(Vec3(0, 1, 0), 0.3);
  const int n = static_cast<int>(std::lround(t / 1e-4));
  for (int k = 0; k < n; ++k) {
    const Quat d = derivative_body_rate(q, w(k * 1e-4 + 0.5e-4));
    q = Quat{q.eta + 1e-4 * d.eta, q.eps + 1e-4 * d.eps}.normalized();
  }
  return {q, w(t), w_dot(t)};
}

TEST(AttitudeErrors, ReferenceAccelerationIsTheRateOfWr) {
  // w_r_dot = -w x w_bar_d + dR w_d_dot + k_eps d_eps_dot, with no w_dot needed; check against
  // the finite difference of w_r along a motion where the vehicle turns at its own rate.
  const auto w_of = [](double s) { return Vec3(-0.2, 0.4 * std::sin(s), 0.1 * s); };
  const auto Q_of = [&](double t) {
    Quat q = from_axis_angle(Vec3(1, 0, 0), 0.5);
    const int n = static_cast<int>(std::lround(t / 1e-4));
    for (int k = 0; k < n; ++k) {
      const Quat d = derivative_body_rate(q, w_of(k * 1e-4 + 0.5e-4));
      q = Quat{q.eta + 1e-4 * d.eta, q.eps + 1e-4 * d.eps}.normalized();
    }
    return q;
  };
  const auto errors_at = [&](double t) {
    const Desired d = desired_at(t);
    return attitude_errors({Q_of(t), w_of(t), d.Q_d, d.w_d, d.w_d_dot}, 2.0);
  };
  const double t = 0.5, h = 1e-2;
  const Vec3 fd = (errors_at(t + h).w_r - errors_at(t - h).w_r) / (2 * h);
  EXPECT_LT((errors_at(t).w_r_dot - fd).norm(), 2e-4);
}

TEST(AttitudeController, LyapunovFunctionOfEquation25DoesNotIncrease) {
  // V_a = 1/2 xi' J xi + 1/2 dtheta' Gamma^-1 dtheta + 2 k_eps (1 - d_eta) with
  // V_a_dot = -xi' K_xi xi - k_eps^2 |d_eps|^2 <= 0 (eq. 27). Sampled at 1e-4 s, V_a may only
  // rise by discretisation error; xi and d_eps go to 0 while theta_hat stays bounded.
  const RigidBodyParams plant_params;  // J = diag(0.01, 0.05, 0.05)
  const RigidBody plant(plant_params);
  const AttitudeParams P;
  AttitudeController ctrl(P);
  RigidBodyState x;
  x.Q_WB = from_axis_angle(Vec3(0, 1, 1), 0.8);
  const double dt = 1e-4;
  const Vec3 J = plant_params.inertia;
  double V_prev = 1e300, rise = 0.0, V0 = 0.0, xi0 = 0.0;
  Quat q_d = from_axis_angle(Vec3(0, 1, 0), 0.3);
  const auto w_d = [](double s) { return Vec3(0.5 * std::sin(s), 0.3 * std::cos(2 * s), 0.2); };
  const auto w_d_dot = [](double s) {
    return Vec3(0.5 * std::cos(s), -0.6 * std::sin(2 * s), 0.0);
  };
  AttitudeOutput out;
  for (int k = 0; k < 100000; ++k) {  // 10 s
    const double t = k * dt;
    out = ctrl.update({x.Q_WB, x.w_B, q_d, w_d(t), w_d_dot(t)}, dt);
    const Vec3 dtheta = J - out.theta_hat;
    const double V = 0.5 * out.xi.dot(J.cwiseProduct(out.xi)) +
                     0.5 * dtheta.dot(P.Gamma.inverse() * dtheta) + 2 * P.k_eps * (1 - out.dQ.eta);
    if (k == 0) {
      V0 = V;
      xi0 = out.xi.norm();
    }
    rise = std::max(rise, V - V_prev);
    V_prev = V;
    x = plant.step(x, {0.0, out.tau_B}, dt);
    const Quat d = derivative_body_rate(q_d, w_d(t + 0.5 * dt));
    q_d = Quat{q_d.eta + dt * d.eta, q_d.eps + dt * d.eps}.normalized();
  }
  std::printf("V_a(0) = %.4g, largest one-step rise %.3g, |xi| %.3g -> %.3g, |d_eps| %.3g\n", V0,
              rise, xi0, out.xi.norm(), out.dQ.eps.norm());
  EXPECT_LE(rise, 1e-9 * V0);
  // xi -> 0 only asymptotically (Barbalat): after 10 s it is under 5 % of its start.
  EXPECT_LT(out.xi.norm(), 0.05 * xi0);
  EXPECT_LT(out.dQ.eps.norm(), 1e-3);
  EXPECT_TRUE(out.theta_hat.allFinite());
  EXPECT_LT(out.theta_hat.norm(), 1.0);
}

TEST(AttitudeController, TorqueOfEquation18WithKnownParameters) {
  // At rest and aligned but for a small error about x: tau = K_xi xi + k_eps d_eps + Y theta_hat.
  const AttitudeParams P;
  AttitudeController ctrl(P, AttitudeState{Vec3(0.01, 0.05, 0.05)});
  const Quat Qd = from_axis_angle(Vec3::UnitX(), 0.2);  // d_eps = (sin 0.1, 0, 0)
  const AttitudeOutput out =
      ctrl.update({Quat{}, Vec3::Zero(), Qd, Vec3::Zero(), Vec3::Zero()}, 1e-3);
  // w = 0, w_d = 0: w_r = k_eps d_eps, xi = w_r, d_eps_dot = 0, w_r_dot = 0, so Y = 0 and
  // tau = 3 * 2 sin(0.1) + 2 sin(0.1) = 8 sin(0.1) about x.
  EXPECT_NEAR(out.tau_B.x(), 8 * std::sin(0.1), 1e-14);
  EXPECT_NEAR(out.tau_B.tail<2>().norm(), 0.0, 1e-15);
}

TEST(AttitudeParams, ChecksBounds) {
  AttitudeParams P;
  EXPECT_TRUE(P.check().empty());
  P.k_eps = -1.0;
  EXPECT_FALSE(P.check().empty());
  P = {};
  P.Gamma(2, 2) = 0.0;
  EXPECT_FALSE(P.check().empty());
}

}  // namespace
}  // namespace quad
