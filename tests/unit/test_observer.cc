// The Luenberger observer of eq. (4): its error obeys the linear system of eqs. (5)-(6),
//   p~_dot = -L1 p~ + v~,  v~_dot = -L2 p~,
// whatever the vehicle does, because the thrust term of (4) cancels the plant's.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "quad/observer/observer.h"
#include "quad/plant/rigid_body.h"

namespace quad {
namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

Mat6 error_system(const ObserverParams& P) {
  Mat6 A = Mat6::Zero();
  A.topLeftCorner<3, 3>() = -P.L1;
  A.topRightCorner<3, 3>() = Mat3::Identity();
  A.bottomLeftCorner<3, 3>() = -P.L2;
  return A;
}

Vec6 error_of(const RigidBodyState& x, const ObserverState& o) {
  Vec6 e;
  e << x.p_W - o.p_hat_W, x.v_W - o.v_hat_W;
  return e;
}

// Flies the plant with a time-varying thrust and torque (it climbs, tilts and turns) and runs
// the observer on its measurements; returns the worst |e_k - expm(A t_k) e_0| / |e_0|.
double worst_deviation_from_linear_error_system(double dt, double duration) {
  const ObserverParams P;  // Table 1: L1 = diag(10, 15, 16), L2 = diag(16, 36, 60)
  const RigidBody plant(RigidBodyParams{});
  RigidBodyState x;
  x.p_W = Vec3(2.5, 2.5, 0.0);
  x.v_W = Vec3(0.3, -0.2, 0.1);
  Observer obs(P, ObserverState{Vec3::Zero(), Vec3::Zero()});
  const Vec6 e0 = error_of(x, obs.state());
  const Mat6 A = error_system(P);
  double worst = 0.0;
  const long steps = std::lround(duration / dt);
  for (long k = 0; k <= steps; ++k) {
    const double t = k * dt;
    const Vec6 expected = (A * t).exp() * e0;
    worst = std::max(worst, (error_of(x, obs.state()) - expected).norm() / e0.norm());
    const double T = 9.8 + 2.0 * std::sin(3.0 * t);
    const Vec3 tau(0.01 * std::sin(2.0 * t), 0.02 * std::cos(t), 0.005);
    obs.update(x.p_W, rotation(x.Q_WB), T, dt);
    x = plant.step(x, {T, tau}, dt);
  }
  return worst;
}

TEST(Observer, ErrorFollowsLinearSystemOfEquations5And6) {
  // Euler sampling error is O(dt): at dt = 1e-4 the trajectory stays within 1 % of e0 of
  // the continuous solution; a wrong sign or a swapped gain moves it by far more.
  EXPECT_LT(worst_deviation_from_linear_error_system(1e-4, 2.0), 0.01);
}

TEST(Observer, SamplingErrorShrinksWithTheStep) {
  // First order: a 10x smaller step gives a roughly 10x smaller deviation.
  const double coarse = worst_deviation_from_linear_error_system(1e-3, 1.0);
  const double fine = worst_deviation_from_linear_error_system(1e-4, 1.0);
  EXPECT_GT(coarse / fine, 5.0);
  EXPECT_LT(coarse / fine, 20.0);
}

TEST(Observer, ExactDiscreteRecursionAtHover) {
  // Level hover, T = m g: the plant stays put; observer errors obey e_{k+1} = (I + dt A) e_k
  // exactly (Euler), since the thrust terms cancel and the plant does not move.
  const ObserverParams P;
  const RigidBody plant(RigidBodyParams{});
  RigidBodyState x;
  x.p_W = Vec3(1, 2, 3);
  Observer obs(P, ObserverState{Vec3(0.5, 1.0, 4.0), Vec3(0.1, 0.0, -0.3)});
  const double dt = 1e-3;
  const Mat6 Phi = Mat6::Identity() + dt * error_system(P);
  Vec6 e = error_of(x, obs.state());
  for (int k = 0; k < 500; ++k) {
    obs.update(x.p_W, rotation(x.Q_WB), 9.8, dt);
    x = plant.step(x, {9.8, Vec3::Zero()}, dt);
    e = Phi * e;
    ASSERT_LT((error_of(x, obs.state()) - e).norm(), 1e-12) << "step " << k;
  }
}

TEST(Observer, OutputCarriesTheDerivativeTermsOfEquation4) {
  // p_hat_dot = v_hat + L1 p~,  v_hat_dot = (T/m) R z0 - g z0 + L2 p~.
  const ObserverParams P;
  Observer obs(P, ObserverState{Vec3(1, 0, 0), Vec3(0, 1, 0)});
  const Vec3 p(1.5, -1.0, 2.0);  // p~ = (0.5, -1, 2)
  const Mat3 R = rotation(from_axis_angle(Vec3::UnitY(), 0.3));
  const ObserverOutput o = obs.output(p, R);
  EXPECT_LT((o.p_hat_dot_W - Vec3(0 + 10 * 0.5, 1 + 15 * -1.0, 0 + 16 * 2.0)).norm(), 1e-14);
  const Vec3 expected_v_dot =
      (12.0 / 1.0) * R * z0() - 9.8 * z0() + Vec3(16 * 0.5, 36 * -1.0, 60 * 2.0);
  EXPECT_LT((o.v_hat_dot_W(12.0, 1.0) - expected_v_dot).norm(), 1e-13);
}

TEST(ObserverParams, RejectsGainsThatAreNotPositiveDefinite) {
  ObserverParams P;
  EXPECT_TRUE(P.check().empty());
  P.L1(1, 1) = -1.0;
  EXPECT_FALSE(P.check().empty());
  P = {};
  P.L2(0, 1) = 5.0;  // not symmetric
  EXPECT_FALSE(P.check().empty());
}

}  // namespace
}  // namespace quad
