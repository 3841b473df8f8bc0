// The plant's failsafe (quad/plant/failsafe.h), flown on the plant itself: it levels a tilted,
// spinning vehicle and holds its altitude, then descends at the set rate to the ground plane.
#include <gtest/gtest.h>

#include <cmath>

#include "quad/plant/failsafe.h"

namespace quad {
namespace {

constexpr double kPi = 3.14159265358979323846;

double tilt_deg(const RigidBodyState& x) {
  const double c = (rotation(x.Q_WB) * z0()).dot(z0());
  return std::acos(std::min(1.0, std::max(-1.0, c))) * 180.0 / kPi;
}

struct Flight {
  RigidBodyState end;
  double min_z = 1e9;       // lowest altitude on the way [m]
  double min_lift = 1e9;    // least vertical thrust component T b3.z [N]
  double max_thrust = 0.0;  // [N]
};

// Flies the failsafe in phase p for `seconds` with 1 ms steps.
Flight fly_watched(RigidBodyState x, FailsafePhase p, double seconds) {
  const FailsafeConfig c;
  const RigidBodyParams body;  // the paper's vehicle: 1 kg, J = diag(0.01, 0.05, 0.05)
  const RigidBody plant(body);
  Flight f;
  for (int i = 0; i < static_cast<int>(seconds * 1000); ++i) {
    const RigidBodyInput u = failsafe_command(c, body, x, p);
    f.min_lift = std::min(f.min_lift, u.thrust * (rotation(x.Q_WB) * z0()).z());
    f.max_thrust = std::max(f.max_thrust, u.thrust);
    x = plant.step(x, u, 0.001);
    f.min_z = std::min(f.min_z, x.p_W.z());
  }
  f.end = x;
  return f;
}

RigidBodyState fly(RigidBodyState x, FailsafePhase p, double seconds) {
  return fly_watched(x, p, seconds).end;
}

// Levels from a start 10 m up and checks the end: level, still, holding an altitude.
Flight level_from(const RigidBodyState& start) {
  const Flight f = fly_watched(start, FailsafePhase::Level, 5.0);
  EXPECT_LT(tilt_deg(f.end), 0.5);
  EXPECT_LT(f.end.w_B.norm(), 0.01);
  EXPECT_LT(std::abs(f.end.v_W.z()), 0.05);
  // Never pushed down: no thrust while b3 points below the horizon.
  EXPECT_GE(f.min_lift, 0.0);
  return f;
}

}  // namespace

TEST(Failsafe, PhasesFollowTheCommandsAge) {
  const FailsafeConfig c;  // 0.25 s timeout, 1 s level
  EXPECT_EQ(failsafe_phase(c, 0.2), FailsafePhase::Off);
  EXPECT_EQ(failsafe_phase(c, 0.25), FailsafePhase::Level);
  EXPECT_EQ(failsafe_phase(c, 1.24), FailsafePhase::Level);
  EXPECT_EQ(failsafe_phase(c, 1.25), FailsafePhase::Descend);
  EXPECT_TRUE(c.check().empty());
  FailsafeConfig bad;
  bad.descent_rate = 0.0;
  EXPECT_EQ(bad.check().size(), 1u);
}

TEST(Failsafe, LevelsATiltedSpinningVehicleAndHoldsItsAltitude) {
  RigidBodyState x;
  x.p_W = Vec3(0, 0, 2);
  x.Q_WB = from_axis_angle(Vec3(1, 1, 0).normalized(), 30.0 * kPi / 180.0);
  x.w_B = Vec3(0.5, -0.3, 0.2);
  ASSERT_NEAR(tilt_deg(x), 30.0, 1e-9);
  // kp 16, kd 8: a critically damped 4 rad/s mode; 2 s is 8 time constants.
  const RigidBodyState y = fly(x, FailsafePhase::Level, 2.0);
  EXPECT_LT(tilt_deg(y), 0.5);
  EXPECT_LT(y.w_B.norm(), 0.01);
  EXPECT_LT(std::abs(y.v_W.z()), 0.05);
  EXPECT_LT(std::abs(y.p_W.z() - 2.0), 0.3);
}

TEST(Failsafe, ThrustScaleCompensatesTiltThenFadesToZeroAtTheHorizon) {
  EXPECT_DOUBLE_EQ(thrust_scale(1.0), 1.0);
  EXPECT_DOUBLE_EQ(thrust_scale(0.8), 1.25);  // 1 / 0.8
  EXPECT_DOUBLE_EQ(thrust_scale(0.5), 2.0);   // both branches: 1 / 0.5 = 4 * 0.5
  EXPECT_DOUBLE_EQ(thrust_scale(0.25), 1.0);  // 4 * 0.25
  EXPECT_DOUBLE_EQ(thrust_scale(0.0), 0.0);   // horizontal thrust axis
  EXPECT_DOUBLE_EQ(thrust_scale(-0.7), 0.0);  // below the horizon
}

TEST(Failsafe, LevelsFrom120DegreesWithoutThrustingDown) {
  RigidBodyState x;
  x.p_W = Vec3(0, 0, 10);
  x.Q_WB = from_axis_angle(Vec3(1, -2, 0).normalized(), 120.0 * kPi / 180.0);
  ASSERT_NEAR(tilt_deg(x), 120.0, 1e-9);
  const Flight f = level_from(x);
  // b3.z starts at cos 120 = -0.5: no thrust until the axis passes the horizon, so it drops
  // for about 0.3 s; the altitude loss stays within a few metres.
  EXPECT_GT(f.min_z, 7.0);
  EXPECT_LE(f.max_thrust, 2.0 * (9.8 + 2.0 * 10.0));  // 1 / b3.z capped at 2, kv |vz| < 10
}

TEST(Failsafe, LevelsFromExactlyUpsideDownAboutTheBodyXAxis) {
  RigidBodyState x;
  x.p_W = Vec3(0, 0, 10);
  x.Q_WB = from_axis_angle(Vec3(0, 1, 0), kPi);  // b3 = -z0: b3 x z0 = 0, no axis from it
  ASSERT_NEAR(tilt_deg(x), 180.0, 1e-6);
  const RigidBodyInput u =
      failsafe_command(FailsafeConfig{}, RigidBodyParams{}, x, FailsafePhase::Level);
  EXPECT_EQ(u.thrust, 0.0);
  EXPECT_GT(u.tau_B.x(), 0.0);  // J_x kp pi about body x
  EXPECT_NEAR(u.tau_B.x(), 0.01 * 16.0 * kPi, 1e-9);
  const Flight f = level_from(x);
  EXPECT_GT(f.min_z, 5.0);
}

TEST(Failsafe, LevelsATumblingVehicle) {
  RigidBodyState x;
  x.p_W = Vec3(0, 0, 10);
  x.Q_WB = from_axis_angle(Vec3(1, 1, 1).normalized(), 150.0 * kPi / 180.0);
  x.w_B = Vec3(8.0, -6.0, 5.0);  // rad/s: about 1.8 turns per second
  const Flight f = level_from(x);
  EXPECT_GT(f.min_z, 3.0);
}

TEST(Failsafe, DescendsAtTheSetRateAndStopsAtTheGround) {
  RigidBodyState x;
  x.p_W = Vec3(0, 0, 3);
  RigidBodyState y = fly(x, FailsafePhase::Descend, 3.0);
  EXPECT_NEAR(y.v_W.z(), -0.5, 0.05);  // well above the ground: the set 0.5 m/s
  y = fly(y, FailsafePhase::Descend, 12.0);
  EXPECT_GT(y.p_W.z(), -0.05);  // never through the ground plane
  EXPECT_LT(y.p_W.z(), 0.1);
  EXPECT_LT(std::abs(y.v_W.z()), 0.05);
}

}  // namespace quad
