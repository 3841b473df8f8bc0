// The geometric attitude law on SO(3) (core/attitude_controller/include/quad/
// attitude_controller/geometric_attitude.h): its attitude error against the closed form
// -sin(a) n, its torque on the desired motion against Euler's equation, and the closed loop
// with the rigid body (plant/include/quad/plant/rigid_body.h) from far off, up to near the
// antipode.
#include <gtest/gtest.h>

#include <cmath>

#include "quad/attitude_controller/geometric_attitude.h"
#include "quad/plant/rigid_body.h"

namespace quad {
namespace {

constexpr double kPi = 3.14159265358979323846;

double angle_between(const Quat& a, const Quat& b) {
  const Quat d = a.inverse() * b;
  return 2.0 * std::atan2(d.eps.norm(), std::abs(d.eta));
}

TEST(GeometricAttitude, TheAttitudeErrorIsMinusSineOfTheAngleAboutTheAxis) {
  const Quat Q = from_axis_angle(Vec3(1.0, 2.0, -0.5).normalized(), 0.7);
  const Vec3 n = Vec3(-0.3, 0.4, 1.0).normalized();
  for (double a : {0.0, 0.3, 2.0, 3.0}) {
    AttitudeInput in;
    in.Q_WB = Q;
    in.Q_d = Q * from_axis_angle(n, a);  // R_d = R exp(a S(n))
    const GeometricErrors g = geometric_errors(in);
    EXPECT_LT((g.e_R + std::sin(a) * n).norm(), 1e-14) << "angle " << a;
  }
}

TEST(GeometricAttitude, OnTheDesiredMotionTheTorqueIsEulersEquation) {
  GeometricAttitudeParams p;
  p.inertia = Vec3(0.01, 0.05, 0.07);
  const GeometricAttitude law(p);
  AttitudeInput in;
  in.Q_WB = in.Q_d = from_axis_angle(Vec3(0.0, 1.0, 1.0).normalized(), 1.1);
  in.w_B = in.w_d_B = Vec3(0.4, -1.2, 2.0);
  in.w_d_dot_B = Vec3(0.5, 0.25, -1.0);
  const AttitudeOutput out = law.update(in, 0.001);
  // No error: tau = J w_dot + w x (J w), the torque that keeps the body on the motion.
  const Vec3 J = p.inertia;
  const Vec3 euler = J.cwiseProduct(in.w_d_dot_B) + in.w_B.cross(J.cwiseProduct(in.w_B));
  EXPECT_LT((out.tau_B - euler).norm(), 1e-15);
  EXPECT_LT(out.xi.norm(), 1e-15);
  EXPECT_EQ(out.theta_hat, J);  // the nominal inertia, reported where the paper's law has theta_hat
}

// Flies a rigid body of inertia J with the law (nominal inertia J too) after a desired
// attitude turning at a constant rate, from `start` radians off and at rest; returns the
// attitude error at each of the given times.
std::vector<double> fly(double start, const std::vector<double>& at) {
  RigidBodyParams b;
  b.gravity = 0.0;
  b.inertia = Vec3(0.01, 0.05, 0.05);
  const RigidBody body(b);
  GeometricAttitudeParams p;
  p.inertia = b.inertia;
  const GeometricAttitude law(p);
  const Quat Q0 = from_axis_angle(Vec3(0.0, 0.0, 1.0), 0.4);
  const Vec3 w_d(0.2, -0.1, 0.5);  // desired body frame [rad/s]
  const auto desired = [&](double t) {
    return Q0 * from_axis_angle(w_d.normalized(), w_d.norm() * t);
  };
  RigidBodyState x;
  x.Q_WB = desired(0.0) * from_axis_angle(Vec3(1.0, -1.0, 0.3).normalized(), start);
  const double dt = 0.001;
  std::vector<double> errors;
  std::size_t next = 0;
  for (long k = 0; next < at.size(); ++k) {
    const double t = static_cast<double>(k) * dt;
    AttitudeInput in{x.Q_WB, x.w_B, desired(t), w_d, Vec3::Zero()};
    if (t >= at[next] - 1e-12) {
      errors.push_back(angle_between(x.Q_WB, in.Q_d));
      ++next;
    }
    const AttitudeOutput out = law.update(in, dt);
    x = body.step(x, {0.0, out.tau_B}, dt);
  }
  return errors;
}

// exp(S(w) t), by the axis and angle of w t.
Mat3 expm(const Vec3& w, double t) {
  const double a = w.norm() * t;
  if (w.norm() == 0.0) return Mat3::Identity();
  return rotation(from_axis_angle(w.normalized(), a));
}

TEST(GeometricAttitude, AwayFromTheDesiredMotionTheRateErrorObeysTheClosedForm) {
  // With the law's J the true one, Lee et al.'s error dynamics are J e_Omega_dot = -k_R e_R
  // - k_Omega e_Omega, for any R != R_d, Omega != Omega_d and a changing Omega_d. e_Omega_dot
  // is taken here apart from the law: e_Omega(t) = Omega(t) - R(t)' R_d(t) Omega_d(t), with
  // R(t) = R exp(S(Omega) t), Omega(t) = Omega + Omega_dot t (Omega_dot from Euler's equation
  // with the law's torque), R_d(t) = R_d exp(S(Omega_d) t), Omega_d(t) = Omega_d + Omega_d_dot
  // t, differenced centrally (the even terms of R(t) cancel: an error of O(h^2)).
  GeometricAttitudeParams p;
  p.inertia = Vec3(0.012, 0.05, 0.07);
  p.k_R = Vec3(1.0, 4.0, 6.0).asDiagonal();
  p.k_Omega = Vec3(0.2, 0.7, 0.9).asDiagonal();
  const GeometricAttitude law(p);
  AttitudeInput in;
  in.Q_WB = from_axis_angle(Vec3(1.0, -2.0, 0.5).normalized(), 0.9);
  in.Q_d = from_axis_angle(Vec3(0.3, 1.0, -1.0).normalized(), 0.4);
  in.w_B = Vec3(0.7, -1.3, 2.1);
  in.w_d_B = Vec3(-0.4, 0.9, 0.5);
  in.w_d_dot_B = Vec3(1.5, -0.6, 2.2);
  const Vec3 M = law.update(in, 0.0).tau_B;
  const Vec3 J = p.inertia;
  const Vec3 w_dot = (M - in.w_B.cross(J.cwiseProduct(in.w_B))).cwiseQuotient(J);
  const Mat3 R = rotation(in.Q_WB), R_d = rotation(in.Q_d);
  const auto e_Omega = [&](double t) {
    const Mat3 R_t = R * expm(in.w_B, t), R_d_t = R_d * expm(in.w_d_B, t);
    return Vec3((in.w_B + w_dot * t) - R_t.transpose() * R_d_t * (in.w_d_B + in.w_d_dot_B * t));
  };
  const double h = 1e-5;
  const Vec3 e_dot = (e_Omega(h) - e_Omega(-h)) / (2.0 * h);
  const GeometricErrors g = geometric_errors(in);
  ASSERT_GT(g.e_R.norm(), 0.3);  // well away from the desired motion
  ASSERT_GT(g.e_Omega.norm(), 1.0);
  const Vec3 expected = -p.k_R * g.e_R - p.k_Omega * g.e_Omega;
  EXPECT_LT((J.cwiseProduct(e_dot) - expected).norm(), 1e-7)
      << "J e_dot " << J.cwiseProduct(e_dot).transpose() << ", closed form "
      << expected.transpose();
}

TEST(GeometricAttitude, TheClosedLoopConvergesFromFarOff) {
  const std::vector<double> e = fly(150.0 * kPi / 180.0, {0.0, 5.0, 15.0});
  EXPECT_NEAR(e[0], 150.0 * kPi / 180.0, 1e-9);
  EXPECT_LT(e[1], e[0] / 10.0);
  EXPECT_LT(e[2], 1e-4);
}

TEST(GeometricAttitude, ItConvergesEvenFromNearTheAntipode) {
  // e_R = -sin(a) n is small near a = pi: the law starts slowly there, yet gets away.
  const std::vector<double> e = fly(179.0 * kPi / 180.0, {0.0, 30.0});
  EXPECT_LT(e[1], 1e-3);
}

TEST(GeometricAttitude, ParamsAreChecked) {
  GeometricAttitudeParams p;
  EXPECT_TRUE(p.check().empty());
  p.k_R = -p.k_R;
  p.inertia.y() = 0.0;
  const Errors e = p.check();
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0], "k_R must be symmetric positive definite (finite)");
  EXPECT_EQ(e[1], "inertia must be 3 finite numbers > 0");
}

}  // namespace
}  // namespace quad
