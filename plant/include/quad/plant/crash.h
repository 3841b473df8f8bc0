// A state no flight reaches: a number not finite, or beyond bounds far past any quadrotor
// (position 1e6 m, speed 1e3 m/s, body rate 1e3 rad/s). A vehicle whose loop diverged (its
// controllers starved past their delay margin, a wild command) gets there within a few steps
// and then to infinity; the plant stops integrating it instead ("crashed") and holds its last
// plausible state, so that no NaN reaches the loop or the recording.
// Pure: Eigen and std only.
#pragma once

#include <string>

#include "quad/plant/rigid_body.h"

namespace quad {

struct CrashBounds {
  double max_position = 1e6;  // |p| [m]
  double max_speed = 1e3;     // |v| [m/s]
  double max_rate = 1e3;      // |w| [rad/s]
};

// Why `x` is a crash ("body rate 3.1e+04 rad/s beyond 1e+03"), or "" when it is not.
std::string crash_reason(const RigidBodyState& x, const CrashBounds& b = {});

}  // namespace quad
