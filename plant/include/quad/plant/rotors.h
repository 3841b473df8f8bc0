// Four rotors in X configuration and their motors (docs/math.md, "Rotors").
//
// Body frame x forward, y left, z up; a = l / sqrt(2) for the arm length l:
//   rotor 1 at (+a, -a) and rotor 2 at (-a, +a) spin counter-clockwise seen from above,
//   rotor 3 at (+a, +a) and rotor 4 at (-a, -a) clockwise.
// Rotor i pushes f_i = k_f w_i^2 along +z_B and reacts on the body about z_B with -k_m w_i^2
// (counter-clockwise) or +k_m w_i^2 (clockwise), so the wrench is (T, tau_x, tau_y, tau_z) = M f,
//   M = [  1   1   1   1 ]          rows: sum of thrusts,
//       [ -a  +a  +a  -a ]          tau_x = sum y_i f_i,
//       [ -a  +a  -a  +a ]          tau_y = sum -x_i f_i,
//       [ -c  -c  +c  +c ],  c = k_m / k_f.
// The rows are orthogonal, M M' = diag(4, 4 a^2, 4 a^2, 4 c^2), hence M^-1 = M' diag(...)^-1.
// Each motor is a first-order lag, w_dot_i = (w_cmd_i - w_i) / tau_m.
//
// Saturation (allocate): each force is bounded to [k_f w_min^2, k_f w_max^2]. The priority is
// roll and pitch, then the collective thrust, then yaw, for the reason PX4's control allocator
// gives for its desaturation: roll and pitch point the thrust where the position loop wants
// it (a vehicle without them cannot level, whatever its thrust), the collective comes next,
// and yaw costs only heading. (3) Roll and pitch are kept whole when they fit, else scaled
// along their commanded direction to the largest part that fits (never to none); (2) the
// collective is the nearest to the command for which they fit with some part of the yaw;
// (1) as much of the yaw as then fits. Each step is the solution of a one-dimensional bound
// (the X pattern of allocate's comment), so the delivered wrench is continuous in the command:
// it never jumps as the command crosses a bound.
//
// Units: l [m], k_f [N s^2/rad^2], k_m [N m s^2/rad^2], tau_m [s], w [rad/s], f [N].
// Pure math: Eigen and std only.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "quad/common/quaternion.h"

namespace quad {

using Vec4 = Eigen::Matrix<double, 4, 1>;
using Mat4 = Eigen::Matrix<double, 4, 4>;

struct RotorParams {
  double arm_length = 0.2;           // l [m], > 0
  double thrust_coefficient = 1e-5;  // k_f [N s^2/rad^2], > 0
  double torque_coefficient = 1e-7;  // k_m [N m s^2/rad^2], > 0
  double time_constant = 0.03;       // tau_m [s], > 0
  double speed_min = 0.0;            // w_min [rad/s], >= 0
  double speed_max = 1500.0;         // w_max [rad/s], > w_min

  // Violations of the bounds above, one message each (empty when valid).
  std::vector<std::string> check() const;
  double force_min() const { return thrust_coefficient * speed_min * speed_min; }
  double force_max() const { return thrust_coefficient * speed_max * speed_max; }
};

// A wrench as the rotors give it: total thrust along z_B [N] and the body torque [N m].
struct Wrench {
  double thrust = 0.0;
  Vec3 tau_B = Vec3::Zero();
};

// M of the header: rotor forces to (T, tau_x, tau_y, tau_z).
Mat4 mixer_matrix(const RotorParams& p);
Wrench wrench_of_forces(const RotorParams& p, const Vec4& forces);
// The same with M computed once (mixer_matrix(p)): the integrator's four stages per step.
Wrench wrench_of_forces(const Mat4& mixer, const Vec4& forces);
// M^-1 w, unbounded (forces may be negative).
Vec4 forces_of_wrench(const RotorParams& p, const Wrench& w);

struct Allocation {
  Vec4 forces = Vec4::Zero();       // within [force_min, force_max]
  bool saturated = false;           // the command was changed to fit
  bool yaw_reduced = false;         // step (1) of the header: less yaw than commanded
  bool thrust_shifted = false;      // step (2): another collective than commanded
  bool roll_pitch_reduced = false;  // step (3): roll and pitch scaled down
};

// The forces that give the command, or the nearest the bounds allow in the header's order.
Allocation allocate(const RotorParams& p, const Wrench& command);

// w = sqrt(f / k_f) (f >= 0), and back.
Vec4 speeds_of_forces(const RotorParams& p, const Vec4& forces);
Vec4 forces_of_speeds(const RotorParams& p, const Vec4& speeds);

// The motors' first-order lag: d/dt w.
inline Vec4 motor_rate(const RotorParams& p, const Vec4& speeds, const Vec4& speeds_cmd) {
  return (speeds_cmd - speeds) / p.time_constant;
}

}  // namespace quad
