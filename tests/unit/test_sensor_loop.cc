// The paper's vehicle under a 500 Hz loop with realistic sensors (quad/plant/sensors.h), each
// velocity source closed (quad/observer/velocity_estimator.h): a 100 Hz position sensor with
// millimetre noise and a latency works with the observer predicting in between; the finite
// difference and the measured velocity also fly it; and a seeded run repeats exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "quad/loop/vehicle_loop.h"
#include "quad/monitor/metrics.h"
#include "quad/scenario/scenario_loader.h"

namespace quad {
namespace {

constexpr double kDt = 0.002;  // 500 Hz
constexpr double kDuration = 20.0;

VehicleConfig paper_vehicle() {
  return load_scenario(QUAD_SOURCE_DIR "/deploy/scenarios/paper.yaml").vehicles[0];
}

// Mocap-like: position at 100 Hz, 1 mm, one step late; attitude and gyro at the loop rate.
SensorParams realistic_sensors() {
  SensorParams p;
  p.position.rate_hz = 100.0;
  p.position.latency = kDt;
  p.position.sigma = Vec3::Constant(0.001);
  p.attitude.sigma = Vec3::Constant(0.001);
  p.gyro.sigma = Vec3::Constant(0.005);
  p.gyro.bias_walk = Vec3::Constant(0.0005);
  return p;
}

struct Errors {
  double rms_p = 0.0;      // RMS |p_d - p| over the last 5 s [m]
  double rms_p_obs = 0.0;  // RMS |p - p_hat| [m]
  double rms_v_obs = 0.0;  // RMS |v - v_hat| [m/s]
  RigidBodyState last;
};

Errors fly(const VehicleConfig& v) {
  VehicleLoop loop(v, kDt);
  Errors e;
  long n = 0;
  for (long k = 0; k <= std::lround(kDuration / kDt); ++k) {
    const VehicleSample s = loop.step();
    e.last = s.truth;
    if (s.t < kDuration - 5.0) continue;
    const SampleErrors se = errors(s);
    e.rms_p += se.err_p * se.err_p;
    e.rms_p_obs += se.err_p_obs * se.err_p_obs;
    e.rms_v_obs += se.err_v_obs * se.err_v_obs;
    ++n;
  }
  for (double* x : {&e.rms_p, &e.rms_p_obs, &e.rms_v_obs}) *x = std::sqrt(*x / n);
  return e;
}

TEST(SensorLoop, A100HzPositionUnderA500HzLoopTracksWithTheObserverPredictingInBetween) {
  VehicleConfig v = paper_vehicle();
  const Errors ideal = fly(v);
  v.sensors = realistic_sensors();
  const Errors real = fly(v);
  // Ideal sensors at 500 Hz: errors of order dt (2e-4 m). With the sensors: a few millimetres,
  // the position noise's scale (sigma 1 mm), not the 3.5 m of the start.
  EXPECT_LT(ideal.rms_p, 1e-3);
  EXPECT_LT(real.rms_p, 0.01);
  EXPECT_LT(real.rms_p_obs, 0.005);
  EXPECT_LT(real.rms_v_obs, 0.05);
  EXPECT_GT(real.rms_p_obs, ideal.rms_p_obs);  // the noise costs something
  std::printf("RMS |dp| ideal %.2e m, sensors %.2e m; observer %.2e m, %.2e m/s\n", ideal.rms_p,
              real.rms_p, real.rms_p_obs, real.rms_v_obs);
}

TEST(SensorLoop, TheFiniteDifferenceAndTheMeasuredVelocityAlsoFlyIt) {
  VehicleConfig v = paper_vehicle();
  v.sensors = realistic_sensors();
  v.sensors.velocity = SensorChannel{100.0, 0.0, Vec3::Constant(0.02)};
  v.velocity = {VelocitySource::FiniteDifference, 10.0};
  const Errors fd = fly(v);
  v.velocity = {VelocitySource::Measured, 10.0};
  const Errors measured = fly(v);
  EXPECT_LT(fd.rms_p, 0.05);
  EXPECT_LT(measured.rms_p, 0.05);
  std::printf("RMS |dp| finite difference %.2e m (v error %.2e m/s), measured %.2e m (%.2e)\n",
              fd.rms_p, fd.rms_v_obs, measured.rms_p, measured.rms_v_obs);
}

TEST(SensorLoop, TheSameSeedFliesTheSameBitsAnotherSeedOthers) {
  VehicleConfig v = paper_vehicle();
  v.sensors = realistic_sensors();
  const Errors a = fly(v), b = fly(v);
  EXPECT_EQ(a.last.p_W, b.last.p_W);
  EXPECT_EQ(a.last.w_B, b.last.w_B);
  v.sensors.seed = 77;
  EXPECT_NE(fly(v).last.p_W, a.last.p_W);
}

}  // namespace
}  // namespace quad
