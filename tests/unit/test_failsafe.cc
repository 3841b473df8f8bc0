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

// Flies the failsafe in phase p for `seconds` with 1 ms steps.
RigidBodyState fly(RigidBodyState x, FailsafePhase p, double seconds) {
  const FailsafeConfig c;
  const RigidBodyParams body;  // the paper's vehicle: 1 kg, J = diag(0.01, 0.05, 0.05)
  const RigidBody plant(body);
  for (int i = 0; i < static_cast<int>(seconds * 1000); ++i)
    x = plant.step(x, failsafe_command(c, body, x, p), 0.001);
  return x;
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
