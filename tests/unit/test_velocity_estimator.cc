// The velocity sources (quad/observer/velocity_estimator.h): the observer source is eq. (4)
// bit for bit and predicts without correction between position samples; the finite difference
// recovers a constant velocity through its low-pass at the rate the cutoff gives; the measured
// source passes the sensor through. And the observer's steady-state error covariance under
// white position noise (drawn by the sensor model) against the discrete Lyapunov equation of
// its error system.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "quad/observer/velocity_estimator.h"
#include "quad/plant/sensors.h"

namespace quad {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;

EstimatorInput at(const Vec3& p, bool fresh = true) {
  EstimatorInput in;
  in.p_W = p;
  in.position_fresh = fresh;
  return in;
}

TEST(VelocityEstimator, TheObserverSourceIsTheObserverBitForBit) {
  const ObserverParams params;
  const ObserverState start{Vec3(0.1, 0.0, 0.0), Vec3(0.0, 0.2, 0.0)};
  Observer reference(params, start);
  VelocityEstimator e({}, params, start);
  const Mat3 R = rotation(from_axis_angle(Vec3(1, 1, 0).normalized(), 0.2));
  for (int k = 0; k < 100; ++k) {
    const Vec3 p(0.01 * k, std::sin(0.1 * k), 1.0);
    EstimatorInput in = at(p);
    in.R_WB = R;
    const ObserverOutput a = reference.output(p, R), b = e.output(in);
    ASSERT_EQ(a.p_hat_dot_W, b.p_hat_dot_W);
    ASSERT_EQ(a.v_hat_dot_free_W, b.v_hat_dot_free_W);
    reference.update(p, R, 9.9, 0.001);
    e.update(in, 9.9, 0.001);
    ASSERT_EQ(reference.state().p_hat_W, e.state().p_hat_W);
    ASSERT_EQ(reference.state().v_hat_W, e.state().v_hat_W);
  }
}

TEST(VelocityEstimator, BetweenPositionSamplesTheObserverPredictsByItsModelAlone) {
  ObserverParams params;  // m = 1 kg, g = 9.8
  VelocityEstimator e({}, params, {Vec3(1, 2, 3), Vec3(0.5, 0, -0.5)});
  EstimatorInput stale = at(Vec3(100, 100, 100), false);  // a held, old sample: not used
  const ObserverOutput o = e.output(stale);
  EXPECT_EQ(o.p_tilde_W, Vec3::Zero());
  EXPECT_EQ(o.p_hat_dot_W, Vec3(0.5, 0, -0.5));
  // T = 12 N upright: v_hat_dot = (12 / 1) z - 9.8 z = 2.2 z.
  e.update(stale, 12.0, 0.01);
  EXPECT_NEAR((e.state().p_hat_W - Vec3(1.005, 2.0, 2.995)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((e.state().v_hat_W - Vec3(0.5, 0.0, -0.478)).norm(), 0.0, 1e-15);
}

TEST(VelocityEstimator, ASampleEveryNStepsJumpsByItsPeriodsCorrectionAndReportsTheModelsFlow) {
  // N = 5 steps of 2 ms, L1 = diag(10, 15, 16), L2 = diag(16, 36, 60), hover thrust upright
  // (the model's acceleration is 0), p_hat = v_hat = 0, a sample p = (0.1, 0, 0).
  const ObserverParams params;
  VelocityEstimator e({}, params, {}, 5);
  const ObserverOutput o = e.output(at(Vec3(0.1, 0, 0)));
  EXPECT_EQ(o.p_tilde_W, Vec3(0.1, 0, 0));  // reported to the monitor
  EXPECT_EQ(o.p_hat_dot_W, Vec3::Zero());   // the flow v_hat, without L1 p_tilde
  EXPECT_EQ(o.v_hat_dot_free_W, -9.8 * z0());
  // The jump: p_hat = N dt L1 p_tilde = 0.01 * 10 * 0.1 = 0.01, v_hat = 0.01 * 16 * 0.1 = 0.016.
  e.update(at(Vec3(0.1, 0, 0)), 9.8, 0.002);
  EXPECT_NEAR(e.state().p_hat_W.x(), 0.01, 1e-15);
  EXPECT_NEAR(e.state().v_hat_W.x(), 0.016, 1e-15);
  // The next step has no sample: p_hat += dt v_hat = 0.01 + 0.002 * 0.016.
  e.update(at(Vec3(0.1, 0, 0), false), 9.8, 0.002);
  EXPECT_NEAR(e.state().p_hat_W.x(), 0.010032, 1e-15);
  EXPECT_NEAR(e.state().v_hat_W.x(), 0.016, 1e-15);
}

TEST(VelocityEstimator, TheFiniteDifferenceFindsAConstantVelocityThroughItsLowPass) {
  // p = v0 t sampled every 5 steps of 2 ms (100 Hz under 500 Hz): each difference is v0
  // exactly; the filter starts at 0 and after n steps is (1 - (1 - a)^n) v0,
  // a = 1 - exp(-2 pi f_c dt) (the first difference arrives at step 5, so n counts from 5).
  VelocitySourceChoice fd{VelocitySource::FiniteDifference, 10.0};
  VelocityEstimator e(fd, {}, {});
  const Vec3 v0(1.0, -2.0, 0.5);
  const double dt = 0.002, a = 1.0 - std::exp(-kTwoPi * 10.0 * dt);
  Vec3 held = Vec3::Zero();
  for (long k = 0; k < 105; ++k) {
    if (k % 5 == 0) held = v0 * (dt * static_cast<double>(k));
    const EstimatorInput in = at(held, k % 5 == 0);
    const ObserverOutput o = e.output(in);
    EXPECT_EQ(o.p_hat_W, held);
    EXPECT_EQ(o.b3_W, Vec3::UnitZ());  // the thrust model's axis, R z0 (R = I here)
    e.update(in, 0.0, dt);
  }
  // Steps 5 .. 104 filtered v0: 100 updates.
  const Vec3 expected = (1.0 - std::pow(1.0 - a, 100.0)) * v0;
  EXPECT_NEAR((e.state().v_hat_W - expected).norm(), 0.0, 1e-12);
  EXPECT_NEAR((e.state().v_hat_W - v0).norm(), 0.0, 0.01);  // 1 - (1 - a)^100 = 0.99966
}

TEST(VelocityEstimator, TheMeasuredSourcePassesTheSensorAndTheThrustModelThrough) {
  VelocityEstimator e({VelocitySource::Measured, 10.0}, {}, {});
  EstimatorInput in = at(Vec3(1, 2, 3));
  in.v_W = Vec3(0.3, 0.2, 0.1);
  const ObserverOutput o = e.output(in);
  EXPECT_EQ(o.p_hat_W, in.p_W);
  EXPECT_EQ(o.v_hat_W, in.v_W);
  EXPECT_EQ(o.p_hat_dot_W, in.v_W);
  EXPECT_EQ(o.v_hat_dot_W(9.8, 1.0), Vec3::Zero());  // hover thrust upright: no acceleration
  e.update(in, 9.8, 0.001);
  EXPECT_EQ(e.state().v_hat_W, in.v_W);
}

TEST(VelocityEstimator, ObserverErrorCovarianceUnderPositionNoiseSolvesTheLyapunovEquation) {
  // A vehicle at rest at the origin, hover thrust upright (so (T/m) b3 - g z = 0), position
  // measured with white noise n ~ N(0, sigma^2). Per axis the error e = (p_hat - p, v_hat - v)
  // of the sampled observer follows
  //   e_{k+1} = A e_k + B n_k,  A = [1 - dt l1, dt; -dt l2, 1],  B = [dt l1; dt l2],
  // so its stationary covariance P solves P = A P A' + sigma^2 B B' (vec P = (I - A (x) A)^-1
  // vec(sigma^2 B B')). The observer under the sensor model's noise must match it.
  const double dt = 0.005;
  SensorParams sp;
  sp.position.sigma = Vec3(0.01, 0.01, 0.02);
  SensorModel sensors(sp, dt, 0);
  const ObserverParams params;  // L1 = diag(10, 15, 16), L2 = diag(16, 36, 60)
  VelocityEstimator e({}, params, {});
  const RigidBodyState rest;
  const long burn_in = 4000, n = 1000000;
  Eigen::Matrix<double, 6, 6> S = Eigen::Matrix<double, 6, 6>::Zero();
  for (long k = 0; k < burn_in + n; ++k) {
    const SensorReading r = sensors.sample(rest);
    const EstimatorInput in = at(r.x.p_W, (r.fresh & kFreshPosition) != 0);
    e.update(in, params.mass * params.gravity, dt);
    if (k < burn_in) continue;
    Eigen::Matrix<double, 6, 1> err;
    err << e.state().p_hat_W, e.state().v_hat_W;
    S += err * err.transpose();
  }
  S /= static_cast<double>(n);
  for (int axis = 0; axis < 3; ++axis) {
    const double l1 = params.L1(axis, axis), l2 = params.L2(axis, axis);
    const double s2 = sp.position.sigma[axis] * sp.position.sigma[axis];
    Eigen::Matrix2d A, Q;
    A << 1.0 - dt * l1, dt, -dt * l2, 1.0;
    const Eigen::Vector2d B(dt * l1, dt * l2);
    Q = s2 * B * B.transpose();
    Eigen::Matrix4d K = Eigen::Matrix4d::Identity();  // I - A (x) A
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        for (int r = 0; r < 2; ++r)
          for (int c = 0; c < 2; ++c) K(2 * i + r, 2 * j + c) -= A(i, j) * A(r, c);
    const Eigen::Vector4d vecP =
        K.partialPivLu().solve(Eigen::Map<const Eigen::Vector4d>(Q.data()));
    const Eigen::Matrix2d P = Eigen::Map<const Eigen::Matrix2d>(vecP.data());
    // Sample covariances of 1e6 correlated steps (the slowest error pole, -2 1/s on x, keeps a
    // correlation time of 0.5 s = 100 steps): about 2 % relative standard error; 8 % allowed.
    EXPECT_NEAR(S(axis, axis), P(0, 0), 0.08 * P(0, 0)) << "axis " << axis;
    EXPECT_NEAR(S(axis + 3, axis + 3), P(1, 1), 0.08 * P(1, 1)) << "axis " << axis;
    EXPECT_NEAR(S(axis, axis + 3), P(0, 1), 0.08 * std::sqrt(P(0, 0) * P(1, 1))) << "axis " << axis;
  }
}

}  // namespace
}  // namespace quad
