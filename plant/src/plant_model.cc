#include "quad/plant/plant_model.h"

namespace quad {

PlantStep PlantModel::step(const PlantModelState& x, const Wrench& command, double dt,
                           const Environment* env) const {
  PlantStep out;
  if (!rotors_) {
    out.next.body = body_.step(x.body, {command.thrust, command.tau_B}, dt, env);
    out.applied = command;
    return out;
  }
  const Allocation a = allocate(*rotors_, command);
  const Vec4 speeds_cmd = speeds_of_forces(*rotors_, a.forces);
  RotorBodyState r{x.body, x.rotors_started ? x.rotor_speeds : speeds_cmd};
  r = rotor_body_->step(r, speeds_cmd, dt, env);
  out.next.body = r.body;
  out.next.rotor_speeds = r.speeds;
  out.next.rotors_started = true;
  out.applied = rotor_body_->applied(r.speeds);
  out.saturated = a.saturated;
  return out;
}

}  // namespace quad
