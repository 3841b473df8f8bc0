// What the surroundings do to one vehicle (docs/math.md, "Wind and disturbances"): the wind and
// external forces and torques, evaluated at the start of each plant step and held over it, as
// the command is. The plant applies them; the controllers and the observer never see them.
//
// Wind (world frame) = mean + Dryden turbulence (dryden.h) + the sum of (1 - cos) gusts, a gust
//   of amplitude A from t0 for a duration d being A (1 - cos(2 pi (t - t0) / d)) / 2 on
//   [t0, t0 + d] (peak A at its middle) and 0 outside.
// Drag (RigidBodyParams::drag, rigid_body.h) acts on the velocity relative to this wind.
// Disturbances, each a force (world frame, N) or a torque (body frame, N m):
//   constant  value;   step  value from time `at` on;   sine  value sin(2 pi f t + phase).
// Seeded: the vehicle's turbulence comes from the scenario's seed and the vehicle id, so a
// run repeats exactly and vehicles are independent.
//
// Units: t [s], velocities [m/s], forces [N], torques [N m], f [Hz], phase [rad].
// Pure math: Eigen and std only.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "quad/common/quaternion.h"
#include "quad/plant/dryden.h"

namespace quad {

struct Gust {
  double start = 0.0;     // t0 [s], >= 0
  double duration = 1.0;  // d [s], > 0
  Vec3 amplitude_W = Vec3::Zero();
};

struct WindParams {
  Vec3 mean_W = Vec3::Zero();
  std::optional<DrydenParams> turbulence;
  std::vector<Gust> gusts;
};

struct Disturbance {
  enum class Target { Force, Torque };
  enum class Shape { Constant, Step, Sine };
  Target target = Target::Force;
  Shape shape = Shape::Constant;
  Vec3 value = Vec3::Zero();  // the force or torque (a sine's amplitude)
  double at = 0.0;            // step: from this time [s], >= 0
  double frequency = 0.0;     // sine [Hz], > 0
  double phase = 0.0;         // sine [rad]

  Vec3 at_time(double t) const;
};

struct EnvironmentParams {
  WindParams wind;
  std::vector<Disturbance> disturbances;
  std::uint64_t seed = 1;  // the scenario's seed

  // Violations of the bounds above, one message each (empty when valid).
  std::vector<std::string> check() const;
  // Anything at all: a vehicle without wind or disturbances integrates as the paper's.
  bool any() const;
};

// The surroundings over one step.
struct Environment {
  Vec3 wind_W = Vec3::Zero();    // air velocity [m/s]
  Vec3 force_W = Vec3::Zero();   // external force [N]
  Vec3 torque_B = Vec3::Zero();  // external torque [N m]
};

// A gust's wind at time t (the header's formula).
Vec3 gust_wind(const Gust& g, double t);

// One vehicle's surroundings, step after step.
class EnvironmentModel {
 public:
  // `dt` [s]: the step (the turbulence is discretised at it); the turbulence is seeded with
  // p.seed and `vehicle_id`.
  EnvironmentModel(const EnvironmentParams& p, double dt, int vehicle_id);

  // The environment of step n = steps() (t = n dt), then n + 1.
  Environment next();
  long steps() const { return n_; }

 private:
  EnvironmentParams p_;
  double dt_;
  long n_ = 0;
  std::optional<DrydenTurbulence> turbulence_;
  // The turbulence's axes in the world frame: u along the mean wind's horizontal direction, v
  // across it, w vertical (MIL-F-8785C); x_W, y_W, z_W when the mean wind is vertical or 0.
  Mat3 turbulence_axes_ = Mat3::Identity();
};

}  // namespace quad
