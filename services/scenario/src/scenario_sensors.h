// The vehicle's sensors and velocity source (the loader's internals; quad/plant/sensors.h,
// quad/observer/velocity_estimator.h).
#pragma once

#include "field.h"
#include "quad/observer/velocity_estimator.h"
#include "quad/plant/sensors.h"

namespace quad::scenario_detail {

// `sensors`: {position?, attitude?, gyro?, velocity?}, each {rate? [Hz], latency? [s], noise?
// (sigma: one number or 3)}; the gyro also {bias_walk?, bias_initial?}. `seed`: the scenario's.
SensorParams parse_sensors(const Field& sensors, std::uint64_t seed);

// The channels' rates and latencies against the control step `dt` of `mode` ("lock-step dt"
// or "realtime.control_dt"): a failure names the vehicle's `sensors` key.
void check_sensor_timing(const Field& sensors, const SensorParams& p, double dt, const char* mode);

// `velocity_source`: a source's name, or {type: finite_difference, cutoff_hz?}; `measured`
// needs `sensors.velocity`.
VelocitySourceChoice parse_velocity_source(const Field& f, const SensorParams& sensors);

}  // namespace quad::scenario_detail
