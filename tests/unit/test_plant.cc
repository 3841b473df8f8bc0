// The rigid-body plant, eqs. (1)-(2), against analytic solutions and conservation laws.
#include <gtest/gtest.h>

#include <cmath>

#include "quad/plant/crash.h"
#include "quad/plant/rigid_body.h"

namespace quad {
namespace {

TEST(RigidBody, HoverThrustHoldsPosition) {
  // T = m g along z0 with a level attitude: v_dot = (T/m) z0 - g z0 = 0.
  RigidBodyParams P;
  P.mass = 1.3;
  const RigidBody body(P);
  RigidBodyState x;
  x.p_W = Vec3(1, 2, 3);
  for (int k = 0; k < 1000; ++k) x = body.step(x, {P.mass * P.gravity, Vec3::Zero()}, 1e-3);
  EXPECT_LT((x.p_W - Vec3(1, 2, 3)).norm(), 1e-12);
  EXPECT_LT(x.v_W.norm(), 1e-12);
}

TEST(RigidBody, FreeFallMatchesHalfGTSquared) {
  // T = 0: z(t) = z0 + vz t - g t^2 / 2; RK4 is exact for a quadratic.
  const RigidBody body(RigidBodyParams{});
  RigidBodyState x;
  x.v_W = Vec3(1.0, 0.0, 2.0);
  for (int k = 0; k < 1000; ++k) x = body.step(x, {}, 1e-3);
  EXPECT_NEAR(x.p_W.z(), 2.0 * 1.0 - 0.5 * 9.8 * 1.0, 1e-12);
  EXPECT_NEAR(x.p_W.x(), 1.0, 1e-12);
  EXPECT_NEAR(x.v_W.z(), 2.0 - 9.8, 1e-12);
}

TEST(RigidBody, ThrustAlongTiltedBodyAxisAcceleratesSideways) {
  // Tilted 30 deg about body x: R z0 = (0, -sin 30, cos 30); T = 2 m g gives
  // v_dot = 2 g (0, -0.5, 0.866) - g z0 after one step from rest (w = 0, attitude constant).
  const RigidBody body(RigidBodyParams{});
  RigidBodyState x;
  x.Q_WB = from_axis_angle(Vec3::UnitX(), M_PI / 6);
  const double dt = 1e-3;
  x = body.step(x, {2.0 * 9.8, Vec3::Zero()}, dt);
  EXPECT_NEAR(x.v_W.y() / dt, -9.8, 1e-9);
  EXPECT_NEAR(x.v_W.z() / dt, 2.0 * 9.8 * std::cos(M_PI / 6) - 9.8, 1e-9);
}

TEST(RigidBody, TorqueFreeTumbleConservesEnergyAndWorldAngularMomentum) {
  // J w_dot = -w x J w: kinetic energy w'Jw/2 and R J w (world frame) are constant.
  const RigidBody body(RigidBodyParams{});
  const Vec3 J = body.params().inertia;
  RigidBodyState x;
  x.w_B = Vec3(2.0, 0.3, -1.0);  // near the intermediate axis: a lively tumble
  const double E0 = 0.5 * x.w_B.dot(J.cwiseProduct(x.w_B));
  const Vec3 H0 = rotation(x.Q_WB) * J.cwiseProduct(x.w_B);
  for (int k = 0; k < 5000; ++k) x = body.step(x, {}, 1e-3);
  EXPECT_NEAR(0.5 * x.w_B.dot(J.cwiseProduct(x.w_B)), E0, 1e-9 * E0);
  EXPECT_LT((rotation(x.Q_WB) * J.cwiseProduct(x.w_B) - H0).norm(), 1e-8);
  EXPECT_NEAR(x.Q_WB.norm(), 1.0, 1e-15);
}

TEST(RigidBody, ConstantTorqueSpinsUpLinearly) {
  // About a principal axis from rest: w_z(t) = tau_z t / J_zz.
  const RigidBody body(RigidBodyParams{});
  RigidBodyState x;
  for (int k = 0; k < 100; ++k) x = body.step(x, {0.0, Vec3(0, 0, 0.01)}, 1e-3);
  EXPECT_NEAR(x.w_B.z(), 0.01 * 0.1 / 0.05, 1e-12);
}

// RK4 is fourth order: the global error at a fixed time falls 2^4 = 16 times when dt halves.
// A body that spins about all three axes while thrusting, so that the translation depends on
// the attitude in every stage; the reference is the same integrator at dt / 64.
TEST(RigidBody, FourthOrderConvergenceForARotatingThrustingBody) {
  const RigidBody body(RigidBodyParams{});
  RigidBodyState x0;
  x0.w_B = Vec3(3.0, -2.0, 1.5);
  const RigidBodyInput u{12.0, Vec3(0.02, -0.01, 0.03)};
  const auto fly = [&](double dt) {
    RigidBodyState x = x0;
    for (int k = 0; k < static_cast<int>(std::lround(1.0 / dt)); ++k) x = body.step(x, u, dt);
    return x;
  };
  const RigidBodyState ref = fly(0.04 / 64);
  const auto error = [&](double dt) {
    const RigidBodyState x = fly(dt);
    return (x.p_W - ref.p_W).norm() + (x.v_W - ref.v_W).norm();
  };
  const double e1 = error(0.04), e2 = error(0.02), e3 = error(0.01);
  EXPECT_NEAR(e1 / e2, 16.0, 3.0) << e1 << " " << e2;
  EXPECT_NEAR(e2 / e3, 16.0, 3.0) << e2 << " " << e3;
}

TEST(RigidBodyParams, RejectsNonPositiveMassAndInertia) {
  RigidBodyParams P;
  EXPECT_TRUE(P.check().empty());
  P.mass = 0.0;
  EXPECT_FALSE(P.check().empty());
  P = {};
  P.inertia.y() = -1.0;
  EXPECT_FALSE(P.check().empty());
}

}  // namespace
}  // namespace quad

namespace quad {
namespace {

// quad/plant/crash.h: a state beyond any flight is a crash, with its reason.
TEST(Crash, AStateBeyondAnyFlightIsACrashWithItsReason) {
  RigidBodyState x;
  x.p_W = Vec3(3.0, 0.0, 2.0);
  x.v_W = Vec3(0.5, 0.0, 0.0);
  x.w_B = Vec3(0.1, 0.0, 0.0);
  EXPECT_EQ(crash_reason(x), "");
  RigidBodyState spin = x;
  spin.w_B = Vec3(3e4, 0.0, 4e4);  // |w| = 5e4 rad/s
  EXPECT_EQ(crash_reason(spin), "body rate 5e+04 rad/s beyond 1e+03");
  RigidBodyState away = x;
  away.p_W = Vec3(0.0, 2e6, 0.0);
  EXPECT_EQ(crash_reason(away), "position 2e+06 m beyond 1e+06");
  RigidBodyState fast = x;
  fast.v_W = Vec3(0.0, 0.0, -1500.0);
  EXPECT_EQ(crash_reason(fast), "speed 1.5e+03 m/s beyond 1e+03");
  RigidBodyState nan = x;
  nan.Q_WB.eta = std::nan("");
  EXPECT_EQ(crash_reason(nan), "a state that is not finite");
}

// A torque far beyond any actuator spins the body past the bound within a step: the plant
// would carry it to infinity (a 1e6 N m torque on J = 0.01 kg m^2: 1e8 rad/s^2, so 1e5 rad/s
// after 1 ms), which the crash check catches at once.
TEST(Crash, AWildTorqueIsCaughtInTheFirstStep) {
  const RigidBody body{RigidBodyParams{}};
  const RigidBodyState x =
      body.step(RigidBodyState{}, RigidBodyInput{9.8, Vec3(1e6, 0.0, 0.0)}, 1e-3);
  EXPECT_NE(crash_reason(x), "");
}

}  // namespace
}  // namespace quad
