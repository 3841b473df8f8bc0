// The plant's failsafe (real time): what a vehicle's own autopilot does when its actuator
// commands go stale. After `timeout_s` without a fresh command it levels the vehicle at hover
// thrust, holding its altitude, for `level_s`; then it descends at `descent_rate` down to the
// ground plane z = 0 and holds there (the plant has no ground contact). A fresh command ends
// it at once. The law uses the plant's own state (as an onboard autopilot would use its IMU
// and altimeter): torque J (kp a_B - kd w_B) with a_B the body-frame axis that turns the
// thrust axis b3 onto z0 (about the body x axis when exactly upside down); thrust
// m (g + kv (vz_d - vz)) times thrust_scale(b3.z): 1 / b3.z while b3 is within 60 deg of
// z0, then falling linearly to 0 at the horizon, and 0 below it (thrust there would push the
// vehicle down or sideways; it levels on torque alone and the thrust returns on the way).
//
// Inputs:     the state, the age of the last fresh command [s].
// Outputs:    FailsafeOutput {phase, command}.
// Parameters: FailsafeConfig (below, validated by check()).
// Pure math: Eigen and std only.
#pragma once

#include <string>
#include <vector>

#include "quad/plant/rigid_body.h"

namespace quad {

struct FailsafeConfig {
  // Command age that starts it [s], > 0: longer than the loop writers' liveliness lease
  // (0.1 s) plus a period, so that a hot standby takes over before the failsafe does.
  double timeout_s = 0.25;
  double level_s = 1.0;       // levelled at hover before descending [s], >= 0
  double descent_rate = 0.5;  // [m/s], > 0
  double kp = 16.0;           // attitude stiffness [1/s^2] (4 rad/s, critically damped)
  double kd = 8.0;            // attitude damping [1/s]
  double kv = 2.0;            // vertical-speed gain [1/s]
  std::vector<std::string> check() const;
};

enum class FailsafePhase { Off, Level, Descend };
const char* to_string(FailsafePhase p);

struct FailsafeOutput {
  FailsafePhase phase = FailsafePhase::Off;
  RigidBodyInput command;  // meaningful when phase != Off
};

// The angle between the body's z axis b3 and the world's z0 [deg]: 0 level, 180 upside down.
double tilt_deg(const Quat& Q_WB);

// The phase for a command `age_s` old.
FailsafePhase failsafe_phase(const FailsafeConfig& c, double age_s);
// The failsafe's command for state x in phase p (p != Off).
RigidBodyInput failsafe_command(const FailsafeConfig& c, const RigidBodyParams& body,
                                const RigidBodyState& x, FailsafePhase p);
// The thrust's factor for a thrust axis whose vertical component is b3_z: 1 / b3_z for
// b3_z >= 0.5 (the tilt compensated), 4 b3_z below (continuous at 0.5, 0 at the horizon),
// 0 for b3_z <= 0.
double thrust_scale(double b3_z);

}  // namespace quad
