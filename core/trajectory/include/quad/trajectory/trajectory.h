// Reference trajectories p_d(t) with analytic derivatives up to jerk (the position loop needs
// v_d, a_d for eq. (10) and the jerk for u_dot in the desired angular velocity).
//
// Kinds (all in the world frame, t in [s]):
//   hover:        p_d = centre
//   circle:       p_d = centre + (rx cos(w t + phase), ry sin(w t + phase), az cos(wz t + z_phase))
//   figure_eight: p_d = centre + (rx sin(w t + phase), ry sin(2 (w t + phase)), az cos(wz t +
//   z_phase))
// with w = 2 pi / period, wz = 2 pi / z_period. The paper's eq. (36) is the circle with
// centre (0, 0, 2), rx = ry = 3, period 40, az = 0.5, z_period 10 (see paper_trajectory()).
// The centre and phase are the per-vehicle offsets that let a fleet fly side by side.
// Pure math: Eigen and std only.
#pragma once

#include "quad/common/checks.h"
#include "quad/common/quaternion.h"

namespace quad {

enum class TrajectoryKind { Hover, Circle, FigureEight };

struct TrajectorySpec {
  TrajectoryKind kind = TrajectoryKind::Hover;
  Vec3 centre_W = Vec3::Zero();  // [m]
  double radius_x = 0.0;         // [m], >= 0
  double radius_y = 0.0;         // [m], >= 0
  double period = 1.0;           // horizontal period [s], > 0
  double phase = 0.0;            // horizontal phase [rad]
  double z_amplitude = 0.0;      // vertical oscillation amplitude [m], >= 0
  double z_period = 1.0;         // vertical period [s], > 0
  double z_phase = 0.0;          // vertical phase [rad]

  Errors check() const;
};

// Eq. (36) of the paper.
TrajectorySpec paper_trajectory();

struct TrajectorySample {
  Vec3 p_W = Vec3::Zero();  // [m]
  Vec3 v_W = Vec3::Zero();  // [m/s]
  Vec3 a_W = Vec3::Zero();  // [m/s^2]
  Vec3 j_W = Vec3::Zero();  // [m/s^3]
};

TrajectorySample evaluate(const TrajectorySpec& spec, double t);

const char* to_string(TrajectoryKind kind);

}  // namespace quad
