#include "quad/loop/vehicle_loop.h"

#include <cmath>

namespace quad {

bool has_surroundings(const VehicleConfig& v) {
  return v.environment.any() || !v.plant.drag.isZero(0.0);
}

EstimatorInput estimator_input(const SensorReading& m) {
  return {m.x.p_W, rotation(m.x.Q_WB), m.x.v_W, (m.fresh & kFreshPosition) != 0,
          (m.fresh & kFreshVelocity) != 0};
}

long Scenario::steps() const { return std::lround(duration / dt); }

long Scenario::control_steps(Mode mode) const { return std::lround(duration / control_dt(mode)); }

VehicleLoop::VehicleLoop(const VehicleConfig& config, double dt)
    : config_(config),
      dt_(dt),
      plant_(config.plant, config.rotors),
      x_{config.initial},
      estimator_(config.velocity, config.observer, config.observer_initial,
                 period_steps(config.sensors.position, dt)),
      position_(config.position),
      attitude_(make_attitude_law(config.attitude_law, config.attitude, config.attitude_initial)) {
  if (has_surroundings(config)) environment_.emplace(config.environment, dt, config.id);
  if (!config.sensors.ideal()) sensors_.emplace(config.sensors, dt, config.id);
}

VehicleSample VehicleLoop::step() {
  VehicleSample s;
  s.step = k_;
  s.t = static_cast<double>(k_) * dt_;
  const RigidBodyState& x = x_.body;
  s.truth = x;
  if (environment_) env_ = environment_->next();
  s.plant = {x_.rotor_speeds, applied_, env_.wind_W};
  s.measurement = sensors_ ? sensors_->sample(x) : ideal_reading(x);
  const SensorReading& m = s.measurement;
  const EstimatorInput in = estimator_input(m);
  s.estimate = estimator_.output(in);
  s.reference = evaluate(config_.trajectory, s.t);
  s.setpoint = position_.update({s.estimate, s.reference}, dt_);
  s.actuator = attitude_->update(
      {m.x.Q_WB, m.x.w_B, s.setpoint.Q_d, s.setpoint.w_d_B, s.setpoint.w_d_dot_B}, dt_);
  estimator_.update(in, s.setpoint.thrust, dt_);
  const PlantStep next =
      plant_.step(x_, {s.setpoint.thrust, s.actuator.tau_B}, dt_, environment_ ? &env_ : nullptr);
  x_ = next.next;
  applied_ = next.applied;
  saturated_ += next.saturated ? 1 : 0;
  ++k_;
  return s;
}

}  // namespace quad
