// The sensors (quad/plant/sensors.h): ideal channels report the state bit for bit; each channel
// keeps its own rate and latency; the noise has the stated standard deviations; the gyro bias
// walks with sigma_b sqrt(dt) per step; the same seed gives the same readings.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "quad/plant/sensors.h"

namespace quad {
namespace {

RigidBodyState state_at(long k) {
  RigidBodyState x;
  x.p_W = Vec3(static_cast<double>(k), 2.0, -1.0);
  x.v_W = Vec3(0.5, static_cast<double>(k), 0.0);
  x.Q_WB = from_axis_angle(Vec3::UnitZ(), 0.01 * static_cast<double>(k));
  x.w_B = Vec3(0.0, 0.0, 0.1 * static_cast<double>(k));
  return x;
}

// Sample mean and standard deviation of column `axis` of `xs`.
std::pair<double, double> mean_std(const std::vector<Vec3>& xs, int axis) {
  double s = 0.0, s2 = 0.0;
  for (const Vec3& x : xs) s += x[axis];
  const double n = static_cast<double>(xs.size()), mean = s / n;
  for (const Vec3& x : xs) s2 += (x[axis] - mean) * (x[axis] - mean);
  return {mean, std::sqrt(s2 / (n - 1.0))};
}

TEST(Sensors, IdealChannelsReportTheStateBitForBitAndAlwaysFresh) {
  SensorParams p;
  ASSERT_TRUE(p.ideal());
  SensorModel m(p, 0.002, 3);
  for (long k = 0; k < 10; ++k) {
    const RigidBodyState x = state_at(k);
    const SensorReading r = m.sample(x);
    EXPECT_EQ(r.fresh, kFreshIdeal);
    EXPECT_EQ(r.x.p_W, x.p_W);
    EXPECT_EQ(r.x.Q_WB.eta, x.Q_WB.eta);
    EXPECT_EQ(r.x.Q_WB.eps, x.Q_WB.eps);
    EXPECT_EQ(r.x.w_B, x.w_B);
    EXPECT_EQ(r.x.v_W, Vec3::Zero());  // no velocity sensor: v is never reported
  }
  const SensorReading ideal = ideal_reading(state_at(4));
  EXPECT_EQ(ideal.x.p_W, state_at(4).p_W);
  EXPECT_EQ(ideal.x.v_W, Vec3::Zero());
}

TEST(Sensors, APositionAt100HzWithTwoStepsOfLatencyUnderA500HzLoop) {
  // dt = 2 ms: a 100 Hz sensor samples every 5 steps (k = 0, 5, 10, ...), a latency of 4 ms
  // delivers each 2 steps later (k = 2, 7, 12, ...); in between the last one is held.
  SensorParams p;
  p.position.rate_hz = 100.0;
  p.position.latency = 0.004;
  ASSERT_TRUE(p.check(0.002).empty());
  SensorModel m(p, 0.002, 0);
  for (long k = 0; k <= 20; ++k) {
    const SensorReading r = m.sample(state_at(k));
    const bool delivered = k >= 2 && (k - 2) % 5 == 0;
    EXPECT_EQ((r.fresh & kFreshPosition) != 0, delivered) << "step " << k;
    // Before the first delivery: step 0's position; then the last sample delivered.
    const long sampled_at = k < 2 ? 0 : ((k - 2) / 5) * 5;
    EXPECT_EQ(r.x.p_W.x(), static_cast<double>(sampled_at)) << "step " << k;
    // The attitude and the rate stay at every step, without latency.
    EXPECT_NE(r.fresh & kFreshAttitude, 0u);
    EXPECT_EQ(r.x.w_B.z(), 0.1 * static_cast<double>(k));
  }
}

TEST(Sensors, TheAttitudeAndTheRateKeepTheirOwnRatesAndLatencies) {
  // dt = 1 ms: the attitude at 250 Hz (every 4 steps), 3 ms late, delivered at k = 3, 7, ...;
  // the gyro at 500 Hz (every 2 steps), 1 ms late, delivered at k = 1, 3, 5, ...
  SensorParams p;
  p.attitude.rate_hz = 250.0;
  p.attitude.latency = 0.003;
  p.gyro.rate_hz = 500.0;
  p.gyro.latency = 0.001;
  ASSERT_TRUE(p.check(0.001).empty());
  SensorModel m(p, 0.001, 0);
  for (long k = 0; k <= 20; ++k) {
    const SensorReading r = m.sample(state_at(k));
    EXPECT_EQ((r.fresh & kFreshAttitude) != 0, k >= 3 && (k - 3) % 4 == 0) << "step " << k;
    EXPECT_EQ((r.fresh & kFreshRate) != 0, k >= 1 && (k - 1) % 2 == 0) << "step " << k;
    const long attitude_at = k < 3 ? 0 : ((k - 3) / 4) * 4;
    const long rate_at = k < 1 ? 0 : ((k - 1) / 2) * 2;
    const Quat q = state_at(attitude_at).Q_WB;
    EXPECT_NEAR(r.x.Q_WB.eps.z(), q.eps.z(), 1e-15) << "step " << k;
    EXPECT_NEAR(r.x.w_B.z(), 0.1 * static_cast<double>(rate_at), 1e-15) << "step " << k;
    EXPECT_EQ(r.x.p_W, state_at(k).p_W);  // the position channel is ideal: this step's
  }
}

TEST(Sensors, TheGyrosWhiteNoiseHasItsStandardDeviationPerSample) {
  // sigma is per sample (not a density): the same sigma at any rate; the spectrum's level
  // then scales with the sample period (deploy/scenarios/README.md, "Sensors").
  SensorParams p;
  p.gyro.sigma = Vec3(0.005, 0.01, 0.02);  // [rad/s]
  SensorModel m(p, 0.002, 2);
  const RigidBodyState still;
  std::vector<Vec3> w;
  const int n = 40000;
  for (int i = 0; i < n; ++i) w.push_back(m.sample(still).x.w_B);
  for (int a = 0; a < 3; ++a) {
    const auto [mean, sd] = mean_std(w, a);
    EXPECT_NEAR(mean, 0.0, 4.0 * p.gyro.sigma[a] / std::sqrt(n));
    EXPECT_NEAR(sd, p.gyro.sigma[a], 0.03 * p.gyro.sigma[a]);
  }
  // Independent samples: the one-step correlation is within 4 / sqrt(n) of 0.
  double c = 0.0, v = 0.0;
  for (int i = 1; i < n; ++i) c += w[i].x() * w[i - 1].x();
  for (int i = 0; i < n; ++i) v += w[i].x() * w[i].x();
  EXPECT_NEAR(c / v, 0.0, 4.0 / std::sqrt(n));
}

TEST(Sensors, PositionAndVelocityNoiseHaveTheirStandardDeviations) {
  SensorParams p;
  p.position.sigma = Vec3(0.001, 0.002, 0.004);
  p.velocity = SensorChannel{};
  p.velocity->sigma = Vec3(0.05, 0.05, 0.1);
  SensorModel m(p, 0.001, 1);
  const RigidBodyState x = state_at(7);
  std::vector<Vec3> dp, dv;
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    const SensorReading r = m.sample(x);
    EXPECT_NE(r.fresh & kFreshVelocity, 0u);
    dp.push_back(r.x.p_W - x.p_W);
    dv.push_back(r.x.v_W - x.v_W);
  }
  // Mean within 4 sigma / sqrt(n); the sample standard deviation within 3 % (its own
  // relative standard error is 1 / sqrt(2 n) = 0.35 %).
  for (int a = 0; a < 3; ++a) {
    const auto [mp, sp] = mean_std(dp, a);
    EXPECT_NEAR(mp, 0.0, 4.0 * p.position.sigma[a] / std::sqrt(n));
    EXPECT_NEAR(sp, p.position.sigma[a], 0.03 * p.position.sigma[a]);
    const auto [mv, sv] = mean_std(dv, a);
    EXPECT_NEAR(mv, 0.0, 4.0 * p.velocity->sigma[a] / std::sqrt(n));
    EXPECT_NEAR(sv, p.velocity->sigma[a], 0.03 * p.velocity->sigma[a]);
  }
}

TEST(Sensors, AttitudeNoiseIsASmallRandomRotationOfTheStatedSize) {
  SensorParams p;
  p.attitude.sigma = Vec3(0.002, 0.004, 0.008);  // [rad]
  SensorModel m(p, 0.001, 2);
  const RigidBodyState x = state_at(30);
  std::vector<Vec3> angles;
  for (int i = 0; i < 40000; ++i) {
    const Quat q = m.sample(x).x.Q_WB;
    EXPECT_NEAR(q.norm(), 1.0, 1e-12);
    // Q_m = Q (x) exp(d/2): the body-frame rotation vector of Q^-1 Q_m is d (2 eps for small
    // angles; the cubic term is below 1e-7 here).
    const Quat e = x.Q_WB.inverse() * q;
    angles.push_back(2.0 * (e.eta < 0 ? -e.eps : e.eps));
  }
  for (int a = 0; a < 3; ++a) {
    const auto [mean, sd] = mean_std(angles, a);
    EXPECT_NEAR(mean, 0.0, 4.0 * p.attitude.sigma[a] / 200.0);
    EXPECT_NEAR(sd, p.attitude.sigma[a], 0.03 * p.attitude.sigma[a]);
  }
}

TEST(Sensors, TheGyroBiasStartsWhereToldAndWalksWithSigmaTimesTheRootOfDt) {
  SensorParams p;
  p.gyro.bias_initial = Vec3(0.01, -0.02, 0.0);
  p.gyro.bias_walk = Vec3(0.01, 0.01, 0.02);  // [rad/s/sqrt(s)]
  const double dt = 0.002;
  SensorModel m(p, dt, 5);
  RigidBodyState still;  // w = 0: the reading is the bias
  std::vector<Vec3> steps;
  Vec3 last = m.sample(still).x.w_B;
  EXPECT_EQ(last, p.gyro.bias_initial);  // b_0, no white noise configured
  for (int i = 0; i < 40000; ++i) {
    const Vec3 w = m.sample(still).x.w_B;
    steps.push_back(w - last);
    last = w;
  }
  // Each step's increment: sigma_b sqrt(dt) = 0.01 * 0.0447 = 4.47e-4 rad/s on x and y.
  for (int a = 0; a < 3; ++a) {
    const auto [mean, sd] = mean_std(steps, a);
    const double expected = p.gyro.bias_walk[a] * std::sqrt(dt);
    EXPECT_NEAR(mean, 0.0, 4.0 * expected / 200.0);
    EXPECT_NEAR(sd, expected, 0.03 * expected);
  }
}

TEST(Sensors, TheSameSeedAndVehicleGiveTheSameReadingsAnotherGivesOthers) {
  SensorParams p;
  p.position.sigma = Vec3::Constant(0.01);
  p.gyro.sigma = Vec3::Constant(0.01);
  p.gyro.bias_walk = Vec3::Constant(0.001);
  const auto readings = [](SensorParams q, int vehicle) {
    SensorModel m(q, 0.001, vehicle);
    std::vector<double> out;
    for (long k = 0; k < 50; ++k) {
      const SensorReading r = m.sample(state_at(k));
      out.push_back(r.x.p_W.x());
      out.push_back(r.x.w_B.y());
    }
    return out;
  };
  EXPECT_EQ(readings(p, 4), readings(p, 4));
  EXPECT_NE(readings(p, 4), readings(p, 5));
  SensorParams other = p;
  other.seed = 2;
  EXPECT_NE(readings(p, 4), readings(other, 4));
}

TEST(Sensors, RatesAndLatenciesMustBeWholeNumbersOfControlSteps) {
  SensorParams p;
  p.position.rate_hz = 300.0;  // 3.33 ms: not a whole number of 2 ms steps
  p.gyro.latency = 0.003;      // 1.5 steps
  p.attitude.sigma = Vec3(0.01, -0.01, 0.0);
  const std::vector<std::string> e = p.check(0.002);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_NE(e[0].find("position sensor rate"), std::string::npos) << e[0];
  EXPECT_NE(e[1].find("attitude sensor noise"), std::string::npos) << e[1];
  EXPECT_NE(e[2].find("gyro latency"), std::string::npos) << e[2];
  p.position.rate_hz = 250.0;  // 4 ms = 2 steps
  p.gyro.latency = 0.004;
  p.attitude.sigma = Vec3::Zero();
  EXPECT_TRUE(p.check(0.002).empty());
  p.position.rate_hz = 1000.0;  // faster than the loop: a period under one step
  EXPECT_EQ(p.check(0.002).size(), 1u);
}

}  // namespace
}  // namespace quad
