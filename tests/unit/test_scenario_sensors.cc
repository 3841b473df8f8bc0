// A vehicle's `sensors` and `velocity_source` (services/scenario/src/scenario_sensors.cc): ideal
// sensors and the observer by default; each channel's rate, latency and noise read as given;
// and one clear error for each kind of mistake, naming the file, the line and the key.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "quad/scenario/scenario_loader.h"
#include "scenario_text.h"

namespace quad {
namespace {

// One vehicle; `extra` goes into it (lines from 14 on). Lock-step dt 1 ms, real time 2 ms.
std::string scenario(const std::string& extra, const std::string& defaults = "") {
  return std::string("dt: 0.001\nduration: 1.0\nseed: 9\nrealtime: {control_dt: 0.002}\n") +
         testing::kPaperVehicleDefaults + defaults +
         "vehicles:\n"
         "  - id: 0\n" +
         extra;
}

std::string error_of(const std::string& text) {
  return testing::scenario_error(text, "sensors.yaml");
}

TEST(ScenarioSensors, SensorsAreIdealAndTheObserverIsTheVelocitySourceByDefault) {
  const Scenario s = parse_scenario(scenario(""), "sensors.yaml");
  EXPECT_TRUE(s.vehicles[0].sensors.ideal());
  EXPECT_EQ(s.vehicles[0].velocity.source, VelocitySource::Observer);
}

TEST(ScenarioSensors, EachChannelReadsItsRateLatencyAndNoise) {
  const Scenario s = parse_scenario(
      scenario("    sensors:\n"
               "      position: {rate: 100, latency: 0.004, noise: 0.001}\n"
               "      attitude: {noise: [0.001, 0.002, 0.003]}\n"
               "      gyro: {noise: 0.01, bias_walk: 0.002, bias_initial: [0.01, 0, 0]}\n"
               "      velocity: {rate: 50, noise: 0.05}\n"
               "    velocity_source: measured\n"),
      "sensors.yaml");
  const SensorParams& p = s.vehicles[0].sensors;
  EXPECT_EQ(p.position.rate_hz, 100.0);
  EXPECT_EQ(p.position.latency, 0.004);
  EXPECT_EQ(p.position.sigma, Vec3::Constant(0.001));
  EXPECT_EQ(p.attitude.sigma, Vec3(0.001, 0.002, 0.003));
  EXPECT_EQ(p.gyro.sigma, Vec3::Constant(0.01));
  EXPECT_EQ(p.gyro.bias_walk, Vec3::Constant(0.002));
  EXPECT_EQ(p.gyro.bias_initial, Vec3(0.01, 0, 0));
  ASSERT_TRUE(p.velocity.has_value());
  EXPECT_EQ(p.velocity->rate_hz, 50.0);
  EXPECT_EQ(p.seed, 9u);  // the scenario's seed
  EXPECT_EQ(s.vehicles[0].velocity.source, VelocitySource::Measured);
}

TEST(ScenarioSensors, AFiniteDifferenceTakesItsCutoffAndVehiclesOverlayTheDefaults) {
  const Scenario s =
      parse_scenario(scenario("    sensors: {position: {noise: 0.002}}\n"
                              "    velocity_source: {type: finite_difference, cutoff_hz: 15}\n",
                              "  sensors: {position: {rate: 100}}\n"),
                     "sensors.yaml");
  const VehicleConfig& v = s.vehicles[0];
  EXPECT_EQ(v.velocity.source, VelocitySource::FiniteDifference);
  EXPECT_EQ(v.velocity.cutoff_hz, 15.0);
  EXPECT_EQ(v.sensors.position.rate_hz, 100.0);  // from vehicle_defaults
  EXPECT_EQ(v.sensors.position.sigma, Vec3::Constant(0.002));
}

TEST(ScenarioSensors, EachMistakeNamesTheFileTheLineAndTheKey) {
  // (the vehicle's lines, the message after "sensors.yaml:14: vehicles[0].")
  const std::pair<const char*, const char*> cases[] = {
      // A 300 Hz position is 3.33 lock-step steps of 1 ms.
      {"    sensors: {position: {rate: 300}}\n",
       "sensors: position sensor rate 300.000000 Hz: its period must be a whole number of "
       "control steps of 0.001000 s (lock-step: dt)"},
      // 3 ms is a whole number of 1 ms lock-step steps, not of the 2 ms real-time period.
      {"    sensors: {gyro: {latency: 0.003}}\n",
       "sensors: gyro latency 0.003000 s must be a whole number of control steps of 0.002000 s "
       "(real time: control_dt)"},
      {"    sensors: {position: {noise: -1}}\n",
       "sensors.position.noise: must be >= 0 (a standard deviation per axis)"},
      {"    sensors: {lidar: {rate: 10}}\n",
       "sensors.lidar: unknown key (allowed: attitude, gyro, position, velocity)"},
      {"    velocity_source: measured\n",
       "velocity_source: 'measured' needs a velocity sensor (sensors.velocity)"},
      {"    velocity_source: kalman\n",
       "velocity_source: must be 'observer', 'finite_difference' or 'measured', got 'kalman'"},
      {"    velocity_source: {type: observer, cutoff_hz: 5}\n",
       "velocity_source.cutoff_hz: only finite_difference has a cutoff"},
  };
  for (const auto& [vehicle, message] : cases)
    EXPECT_EQ(error_of(scenario(vehicle)), std::string("sensors.yaml:14: vehicles[0].") + message);
}

}  // namespace
}  // namespace quad
