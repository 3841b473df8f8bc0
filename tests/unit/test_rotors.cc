// The rotors (plant/include/quad/plant/rotors.h, rotor_body.h): the X mixer's geometry, its
// inverse, the saturation order (roll and pitch kept, then thrust, yaw given up first), and a
// motor's first-order lag against the analytic solution, alone and carrying the body.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "quad/plant/plant_model.h"
#include "quad/plant/rotor_body.h"
#include "quad/plant/rotors.h"

namespace quad {
namespace {

RotorParams params() {
  RotorParams p;
  p.arm_length = 0.2;
  p.thrust_coefficient = 1e-5;  // hover of 1 kg at 4 x 2.45 N: w = 495 rad/s
  p.torque_coefficient = 2e-7;  // c = 0.02 m
  p.time_constant = 0.03;
  p.speed_min = 100.0;  // f_min = 0.1 N
  p.speed_max = 700.0;  // f_max = 4.9 N
  return p;
}

TEST(Rotors, ARotorsForceGivesTheWrenchOfItsPositionAndSpin) {
  const RotorParams p = params();
  const double a = 0.2 / std::sqrt(2.0), c = 0.02;
  // Rotor 1 at (+a, -a), counter-clockwise: tau_x = y f = -a f, tau_y = -x f = -a f, tau_z = -c f.
  const Wrench w1 = wrench_of_forces(p, Vec4(2.0, 0.0, 0.0, 0.0));
  EXPECT_DOUBLE_EQ(w1.thrust, 2.0);
  EXPECT_NEAR(w1.tau_B.x(), -a * 2.0, 1e-15);
  EXPECT_NEAR(w1.tau_B.y(), -a * 2.0, 1e-15);
  EXPECT_NEAR(w1.tau_B.z(), -c * 2.0, 1e-15);
  // Rotor 3 at (+a, +a), clockwise: tau_x = +a f, tau_y = -a f, tau_z = +c f.
  const Wrench w3 = wrench_of_forces(p, Vec4(0.0, 0.0, 1.0, 0.0));
  EXPECT_NEAR(w3.tau_B.x(), a, 1e-15);
  EXPECT_NEAR(w3.tau_B.y(), -a, 1e-15);
  EXPECT_NEAR(w3.tau_B.z(), c, 1e-15);
  // Rotor 2 at (-a, +a), counter-clockwise: tau_x = +a f, tau_y = +a f, tau_z = -c f.
  const Wrench w2 = wrench_of_forces(p, Vec4(0.0, 1.0, 0.0, 0.0));
  EXPECT_NEAR(w2.tau_B.x(), a, 1e-15);
  EXPECT_NEAR(w2.tau_B.y(), a, 1e-15);
  EXPECT_NEAR(w2.tau_B.z(), -c, 1e-15);
  // Rotor 4 at (-a, -a), clockwise: tau_x = -a f, tau_y = +a f, tau_z = +c f.
  const Wrench w4 = wrench_of_forces(p, Vec4(0.0, 0.0, 0.0, 1.0));
  EXPECT_NEAR(w4.tau_B.x(), -a, 1e-15);
  EXPECT_NEAR(w4.tau_B.y(), a, 1e-15);
  EXPECT_NEAR(w4.tau_B.z(), c, 1e-15);
}

TEST(Rotors, TheClosedFormInverseIsTheMixersInverse) {
  const RotorParams p = params();
  const Mat4 m = mixer_matrix(p);
  const Mat4 inverse = m.inverse();
  for (int k = 0; k < 4; ++k) {
    Vec4 e = Vec4::Zero();
    e[k] = 1.0;
    const Vec4 f = forces_of_wrench(p, {e[0], Vec3(e[1], e[2], e[3])});
    EXPECT_LT((f - inverse.col(k)).norm(), 1e-9 * inverse.col(k).norm()) << "column " << k;
  }
}

TEST(Rotors, AnUnsaturatedCommandRoundTripsExactlyEnough) {
  const RotorParams p = params();
  const Wrench cmd{9.8, Vec3(0.05, -0.08, 0.01)};
  const Allocation a = allocate(p, cmd);
  EXPECT_FALSE(a.saturated);
  const Wrench back = wrench_of_forces(p, a.forces);
  EXPECT_NEAR(back.thrust, cmd.thrust, 1e-12);
  EXPECT_LT((back.tau_B - cmd.tau_B).norm(), 1e-12);
}

TEST(Rotors, YawIsGivenUpFirstRollPitchAndThrustKept) {
  const RotorParams p = params();
  // Hover, a little roll, and far more yaw than the forces allow (c = 2 cm: 0.2 N m of yaw
  // needs +-2.5 N on each rotor about 2.45 N).
  const Wrench cmd{9.8, Vec3(0.05, 0.0, 0.2)};
  const Allocation a = allocate(p, cmd);
  EXPECT_TRUE(a.saturated);
  EXPECT_TRUE(a.yaw_reduced);
  EXPECT_FALSE(a.thrust_shifted);
  EXPECT_FALSE(a.roll_pitch_reduced);
  const Wrench got = wrench_of_forces(p, a.forces);
  EXPECT_NEAR(got.thrust, 9.8, 1e-12);
  EXPECT_NEAR(got.tau_B.x(), 0.05, 1e-12);
  EXPECT_NEAR(got.tau_B.y(), 0.0, 1e-12);
  EXPECT_GT(got.tau_B.z(), 0.0);
  EXPECT_LT(got.tau_B.z(), 0.2);
  EXPECT_GE(a.forces.minCoeff(), p.force_min() - 1e-12);
  EXPECT_LE(a.forces.maxCoeff(), p.force_max() + 1e-12);
  // As much yaw as fits: one rotor at a bound.
  EXPECT_TRUE(std::abs(a.forces.maxCoeff() - p.force_max()) < 1e-12 ||
              std::abs(a.forces.minCoeff() - p.force_min()) < 1e-12);
}

TEST(Rotors, ThrustIsShiftedWhenRollAndPitchAloneDoNotFitAtTheCommandedThrust) {
  const RotorParams p = params();
  // 4 x 4.9 N = 19.6 N at most; ask 19 N with a roll torque that needs +-0.5 N.
  const double a = 0.2 / std::sqrt(2.0);
  const Wrench cmd{19.0, Vec3(4.0 * a * 0.5, 0.0, 0.0)};
  const Allocation al = allocate(p, cmd);
  EXPECT_TRUE(al.thrust_shifted);
  EXPECT_FALSE(al.roll_pitch_reduced);
  const Wrench got = wrench_of_forces(p, al.forces);
  EXPECT_NEAR(got.tau_B.x(), cmd.tau_B.x(), 1e-12);            // roll kept whole
  EXPECT_NEAR(got.thrust, 4.0 * (p.force_max() - 0.5), 1e-9);  // the largest that fits
  EXPECT_NEAR(al.forces.maxCoeff(), p.force_max(), 1e-12);
}

TEST(Rotors, RollAndPitchAreScaledInTheirDirectionWhenTheirSpreadExceedsTheRange) {
  const RotorParams p = params();
  const Wrench cmd{9.8, Vec3(3.0, -1.5, 0.1)};  // far beyond +-4.8 N of spread
  const Allocation al = allocate(p, cmd);
  EXPECT_TRUE(al.roll_pitch_reduced);
  const Wrench got = wrench_of_forces(p, al.forces);
  EXPECT_NEAR(got.tau_B.y() / got.tau_B.x(), -0.5, 1e-12);  // the direction kept
  // The largest part that fits: pair (3, 4), spread by (tau_x - tau_y) / 4a, spans the whole
  // range; the other pair has room left, which the yaw uses to keep the commanded thrust.
  EXPECT_NEAR(std::abs(al.forces[2] - al.forces[3]), p.force_max() - p.force_min(), 1e-12);
  EXPECT_NEAR(got.thrust, 9.8, 1e-9);
  EXPECT_LT(got.tau_B.x(), 3.0);
  EXPECT_GE(al.forces.minCoeff(), p.force_min() - 1e-12);
  EXPECT_LE(al.forces.maxCoeff(), p.force_max() + 1e-12);
}

// Roll alone gives the forces +-tau_x / (4 a) (rows of M^-1), a spread of tau_x / (2 a): it
// fills the range 4.8 N at tau_x = 9.6 a = 1.3576 N m, the most roll these rotors can give.
double roll_limit() { return 2.0 * (4.9 - 0.1) * 0.2 / std::sqrt(2.0); }

TEST(Rotors, AtZeroThrustARollBeyondTheRangeGetsTheLargestRollThatFitsNotNone) {
  const RotorParams p = params();
  for (const double tau_x : {1.359, 2.0, 50.0}) {
    const Wrench got = wrench_of_forces(p, allocate(p, {0.0, Vec3(tau_x, 0.0, 0.0)}).forces);
    EXPECT_NEAR(got.tau_B.x(), roll_limit(), 1e-9) << "tau_x " << tau_x;
    EXPECT_NEAR(got.tau_B.y(), 0.0, 1e-12);
    EXPECT_NEAR(got.thrust, 10.0, 1e-9);
  }
  // Just inside the range the roll is delivered whole, the collective shifted up from 0.
  const Wrench inside = wrench_of_forces(p, allocate(p, {0.0, Vec3(1.356, 0.0, 0.0)}).forces);
  EXPECT_NEAR(inside.tau_B.x(), 1.356, 1e-12);
}

TEST(Rotors, TheThresholdGivesTheSameWrenchFromBothSides) {
  const RotorParams p = params();
  for (const double thrust : {0.0, 0.4, 10.0, 19.6, -3.0}) {
    const Wrench below = wrench_of_forces(
        p, allocate(p, {thrust, Vec3(roll_limit() * (1 - 1e-9), 0.0, 0.0)}).forces);
    const Wrench above = wrench_of_forces(
        p, allocate(p, {thrust, Vec3(roll_limit() * (1 + 1e-9), 0.0, 0.0)}).forces);
    EXPECT_NEAR(below.tau_B.x(), above.tau_B.x(), 1e-8) << "T " << thrust;
    EXPECT_NEAR(below.thrust, above.thrust, 1e-7) << "T " << thrust;
    EXPECT_NEAR(below.thrust, 10.0, 1e-7);  // a full spread leaves one collective: mid-range
  }
}

TEST(Rotors, ACollectiveOnEitherBoundKeepsRollWholeAndShiftsTheThrustInward) {
  const RotorParams p = params();
  const double tau_x = 0.5;  // +-0.88 N of spread: fits the range, not at a bound
  for (const double per_rotor : {p.force_min(), p.force_max()}) {
    const Allocation al = allocate(p, {4.0 * per_rotor, Vec3(tau_x, 0.0, 0.0)});
    const Wrench got = wrench_of_forces(p, al.forces);
    EXPECT_TRUE(al.thrust_shifted);
    EXPECT_FALSE(al.roll_pitch_reduced);
    EXPECT_NEAR(got.tau_B.x(), tau_x, 1e-12);
    // Shifted by the half-spread tau_x / (4 a), inward from the bound.
    const double half = tau_x / (4.0 * 0.2 / std::sqrt(2.0));
    const double inward = per_rotor == p.force_min() ? +half : -half;
    EXPECT_NEAR(got.thrust, 4.0 * (per_rotor + inward), 1e-9);
  }
}

TEST(Rotors, AnInvertedVehiclesNegativeThrustIsRaisedToTheLeastThatCarriesItsTorque) {
  // Upside down a controller may ask for T < 0; the rotors cannot pull, so the collective is
  // the least that carries the roll and pitch: the smallest force at f_min.
  const RotorParams p = params();
  const Vec3 tau(0.3, -0.2, 0.0);
  const Allocation al = allocate(p, {-5.0, tau});
  const Wrench got = wrench_of_forces(p, al.forces);
  EXPECT_NEAR(al.forces.minCoeff(), p.force_min(), 1e-12);
  EXPECT_LT((got.tau_B - tau).norm(), 1e-12);
}

TEST(Rotors, TheDeliveredWrenchIsContinuousInTheCommand) {
  // Along lines through the command space from inside the bounds to far outside, the wrench
  // delivered never jumps: |dW| <= L |dC| between commands 1e-4 apart, with L = 20 (the
  // collective's shift follows roll at 1 / a = 7 N per N m; a jump would give ~1e4).
  const RotorParams p = params();
  const double h = 1e-4;
  const std::vector<std::pair<Vec4, Vec4>> lines = {
      {Vec4(0.0, 0.0, 0.0, 0.0), Vec4(0.0, 1.0, 0.0, 0.0)},    // roll at T = 0
      {Vec4(9.8, 0.0, 0.0, 0.0), Vec4(0.0, 0.7, -0.6, 0.0)},   // roll and pitch at hover
      {Vec4(9.8, 0.2, 0.1, 0.0), Vec4(0.0, 0.0, 0.0, 0.05)},   // yaw beyond its room
      {Vec4(-5.0, 0.3, 0.3, 0.02), Vec4(8.0, 0.1, 0.0, 0.0)},  // thrust across both bounds
      {Vec4(19.0, 0.0, 0.0, 0.0), Vec4(0.5, 0.8, 0.8, 0.05)},  // all at once near full
  };
  for (const auto& [start, dir] : lines) {
    Vec4 previous;
    double worst = 0.0;
    for (int k = 0; k <= 40000; ++k) {
      const Vec4 c = start + (k * h) * dir;
      const Wrench w = wrench_of_forces(p, allocate(p, {c[0], Vec3(c[1], c[2], c[3])}).forces);
      const Vec4 now(w.thrust, w.tau_B.x(), w.tau_B.y(), w.tau_B.z());
      if (k > 0) worst = std::max(worst, (now - previous).norm() / (h * dir.norm()));
      previous = now;
    }
    EXPECT_LT(worst, 20.0) << "line from " << start.transpose() << " along " << dir.transpose();
  }
}

TEST(Rotors, SpeedsAndForcesAreInverse) {
  const RotorParams p = params();
  const Vec4 w(100.0, 300.0, 495.0, 700.0);
  EXPECT_LT((speeds_of_forces(p, forces_of_speeds(p, w)) - w).norm(), 1e-9);
}

// w(t) = w_cmd + (w0 - w_cmd) exp(-t / tau_m).
double analytic_speed(double w0, double cmd, double tau, double t) {
  return cmd + (w0 - cmd) * std::exp(-t / tau);
}

TEST(RotorBody, EachMotorFollowsTheFirstOrderLagToFourthOrder) {
  const RotorParams p = params();
  RigidBodyParams b;  // 1 kg
  const RotorBody vehicle(b, p);
  const Vec4 cmd(600.0, 550.0, 600.0, 550.0);
  const auto error_after = [&](double dt) {
    RotorBodyState x;
    x.speeds = Vec4::Constant(400.0);
    const int n = static_cast<int>(std::lround(0.06 / dt));
    for (int i = 0; i < n; ++i) x = vehicle.step(x, cmd, dt);
    return std::abs(x.speeds[0] - analytic_speed(400.0, 600.0, 0.03, 0.06));
  };
  const double e1 = error_after(0.004), e2 = error_after(0.002);
  EXPECT_LT(e1, 1e-3);              // of a 200 rad/s step (1.6e-4 by hand: h / tau_m = 0.13)
  EXPECT_NEAR(e1 / e2, 16.0, 2.0);  // RK4: the error falls 16-fold when dt halves (16.9)
}

TEST(RotorBody, LaggedRotorsLiftTheBodyAsTheirSquaredSpeedsSay) {
  const RotorParams p = params();
  RigidBodyParams b;
  b.mass = 1.0;
  b.gravity = 9.8;
  const RotorBody vehicle(b, p);
  const double w0 = std::sqrt(9.8 / 4.0 / p.thrust_coefficient);  // hover, 495 rad/s
  RotorBodyState x;
  x.speeds = Vec4::Constant(w0);
  const Vec4 cmd = Vec4::Constant(600.0);
  const double dt = 0.001;
  for (int i = 0; i < 100; ++i) x = vehicle.step(x, cmd, dt);
  // v_z(t) = int_0^t (4 k_f w(s)^2 / m - g) ds, by Simpson's rule on the analytic w.
  const int n = 2000;
  double integral = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double t = 0.1 * k / n;
    const double w = analytic_speed(w0, 600.0, 0.03, t);
    const double a = 4.0 * p.thrust_coefficient * w * w / b.mass - b.gravity;
    integral += (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0)) * a;
  }
  integral *= 0.1 / n / 3.0;
  EXPECT_NEAR(x.body.v_W.z(), integral, 1e-8);
  EXPECT_LT(x.body.w_B.norm(), 1e-12);  // equal speeds: no torque
  EXPECT_LT(x.body.v_W.head<2>().norm(), 1e-12);
}

TEST(Rotors, ParametersOutsideTheirBoundsAreNamed) {
  RotorParams p = params();
  p.time_constant = 0.0;
  p.speed_max = 50.0;
  const auto errors = p.check();
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_NE(errors[0].find("time_constant"), std::string::npos);
  EXPECT_NE(errors[1].find("speed_max"), std::string::npos);
}

TEST(PlantModel, WithoutRotorsItIsTheRigidBodyStepExactly) {
  RigidBodyParams b;
  const PlantModel model(b, std::nullopt);
  PlantModelState x;
  x.body.w_B = Vec3(0.3, -0.2, 0.1);
  const Wrench u{10.5, Vec3(0.01, 0.02, -0.03)};
  const PlantStep s = model.step(x, u, 0.001);
  const RigidBodyState ref = RigidBody(b).step(x.body, {u.thrust, u.tau_B}, 0.001);
  EXPECT_EQ(s.next.body.p_W, ref.p_W);  // bit for bit: the paper's plant is unchanged
  EXPECT_EQ(s.next.body.v_W, ref.v_W);
  EXPECT_EQ(s.next.body.w_B, ref.w_B);
  EXPECT_EQ(s.next.body.Q_WB.eps, ref.Q_WB.eps);
  EXPECT_EQ(s.applied.thrust, u.thrust);
  EXPECT_FALSE(s.saturated);
}

TEST(PlantModel, RotorsStartAtTheFirstCommandThenLag) {
  RigidBodyParams b;
  const PlantModel model(b, params());
  PlantModelState x;
  const Wrench hover{9.8, Vec3::Zero()};
  PlantStep s = model.step(x, hover, 0.001);
  EXPECT_TRUE(s.next.rotors_started);
  EXPECT_NEAR(s.applied.thrust, 9.8, 1e-9);  // started at the commanded speeds: no lag yet
  EXPECT_LT(s.next.body.v_W.norm(), 1e-9);
  // A step to 12 N: after one time constant the thrust has covered 1 - 1/e of the way in
  // speed, so T = 4 k_f w^2 with w = w_12 + (w_9.8 - w_12) / e.
  const double k_f = params().thrust_coefficient;
  const double w_hover = std::sqrt(9.8 / 4.0 / k_f), w_12 = std::sqrt(12.0 / 4.0 / k_f);
  for (int i = 0; i < 30; ++i) s = model.step(s.next, {12.0, Vec3::Zero()}, 0.001);
  const double w = w_12 + (w_hover - w_12) * std::exp(-1.0);
  EXPECT_NEAR(s.applied.thrust, 4.0 * k_f * w * w, 1e-6);
  EXPECT_LT(s.applied.thrust, 12.0);
}

}  // namespace
}  // namespace quad
