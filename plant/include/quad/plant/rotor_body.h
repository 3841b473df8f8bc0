// The rigid body of rigid_body.h driven by four lagged rotors (rotors.h): one RK4 step
// integrates the body and the rotor speeds together, the speed commands held over the step
// (zero-order hold, as the wrench is for the ideal actuator). At every stage the body feels the
// wrench of that stage's rotor speeds, M k_f w^2.
//
// State:      RotorBodyState {body (rigid_body.h), speeds w [rad/s]}.
// Input:      the rotor speed commands w_cmd [rad/s] (from allocate() and speeds_of_forces()).
// Parameters: RigidBodyParams, RotorParams.
// Pure math: Eigen and std only.
#pragma once

#include "quad/plant/rigid_body.h"
#include "quad/plant/rotors.h"

namespace quad {

struct RotorBodyState {
  RigidBodyState body;
  Vec4 speeds = Vec4::Zero();
};

class RotorBody {
 public:
  RotorBody(const RigidBodyParams& body, const RotorParams& rotors)
      : body_(body), rotors_(rotors), mixer_(mixer_matrix(rotors)) {}

  const RotorParams& rotors() const { return rotors_; }

  // The wrench the rotors apply at these speeds.
  Wrench applied(const Vec4& speeds) const {
    return wrench_of_forces(mixer_, forces_of_speeds(rotors_, speeds));
  }

  // One RK4 step of length dt [s] with the speed commands (and the surroundings, if given)
  // held; Q renormalised at the end.
  RotorBodyState step(const RotorBodyState& x, const Vec4& speeds_cmd, double dt,
                      const Environment* env = nullptr) const;

 private:
  RigidBody body_;
  RotorParams rotors_;
  Mat4 mixer_;  // M of rotors.h
};

}  // namespace quad
