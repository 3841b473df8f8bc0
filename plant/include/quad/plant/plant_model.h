// What the plant integrates for one vehicle, per step: the rigid body under the commanded
// wrench held over the step (the paper's ideal actuator), or, when the vehicle has rotors
// (rotors.h), the command mixed into rotor forces within their bounds, the speeds that give
// them as the motors' commands, and the body and the lagging motors integrated together
// (rotor_body.h). The rotors start at the speeds of the first command. The surroundings of the
// step (environment.h: wind, with the body's drag, and external forces and torques), when
// given, are held over it.
//
// State:      PlantModelState {body, rotor speeds [rad/s], whether the rotors started}.
// Input:      the commanded wrench (T [N], tau_B [N m]) held over the step; optionally the
//             step's Environment.
// Output:     PlantStep {the new state, the wrench applied at the step's end, saturated}.
// Parameters: RigidBodyParams, and RotorParams when the vehicle has rotors.
// Pure math: Eigen and std only.
#pragma once

#include <optional>

#include "quad/plant/rigid_body.h"
#include "quad/plant/rotor_body.h"
#include "quad/plant/rotors.h"

namespace quad {

struct PlantModelState {
  RigidBodyState body;
  Vec4 rotor_speeds = Vec4::Zero();  // with rotors only
  bool rotors_started = false;
};

// What truth carries beyond the body's state at a step's start t_k: the rotor speeds (0 without
// rotors, and before the first command), the wrench acting on the body (the rotors' at those
// speeds; for the ideal actuator the command held over the step before; 0 at step 0) and the
// wind held over the coming step (environment.h; 0 in still air).
struct PlantTruth {
  Vec4 rotor_speeds = Vec4::Zero();  // [rad/s]
  Wrench applied;                    // T [N], tau_B [N m]
  Vec3 wind_W = Vec3::Zero();        // [m/s]
};

struct PlantStep {
  PlantModelState next;
  Wrench applied;          // the command (ideal), or the rotors' wrench at the step's end
  bool saturated = false;  // the command did not fit the rotor bounds (rotors.h, allocate)
};

class PlantModel {
 public:
  PlantModel(const RigidBodyParams& body, const std::optional<RotorParams>& rotors)
      : body_(body), rotors_(rotors) {
    if (rotors_) rotor_body_.emplace(body, *rotors_);
  }

  bool has_rotors() const { return rotors_.has_value(); }
  const RigidBodyParams& body_params() const { return body_.params(); }

  PlantStep step(const PlantModelState& x, const Wrench& command, double dt,
                 const Environment* env = nullptr) const;

 private:
  RigidBody body_;
  std::optional<RotorParams> rotors_;
  std::optional<RotorBody> rotor_body_;
};

}  // namespace quad
