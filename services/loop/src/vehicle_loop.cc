#include "quad/loop/vehicle_loop.h"

#include <cmath>

namespace quad {

long Scenario::steps() const { return std::lround(duration / dt); }

long Scenario::control_steps(Mode mode) const { return std::lround(duration / control_dt(mode)); }

VehicleLoop::VehicleLoop(const VehicleConfig& config, double dt)
    : config_(config),
      dt_(dt),
      plant_(config.plant),
      x_(config.initial),
      observer_(config.observer, config.observer_initial),
      position_(config.position),
      attitude_(config.attitude, config.attitude_initial) {}

VehicleSample VehicleLoop::step() {
  VehicleSample s;
  s.step = k_;
  s.t = static_cast<double>(k_) * dt_;
  s.truth = x_;
  const Mat3 R_WB = rotation(x_.Q_WB);
  s.estimate = observer_.output(x_.p_W, R_WB);
  s.reference = evaluate(config_.trajectory, s.t);
  s.setpoint = position_.update({s.estimate, s.reference}, dt_);
  s.actuator = attitude_.update(
      {x_.Q_WB, x_.w_B, s.setpoint.Q_d, s.setpoint.w_d_B, s.setpoint.w_d_dot_B}, dt_);
  observer_.update(x_.p_W, R_WB, s.setpoint.thrust, dt_);
  x_ = plant_.step(x_, {s.setpoint.thrust, s.actuator.tau_B}, dt_);
  ++k_;
  return s;
}

}  // namespace quad
