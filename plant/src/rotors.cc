#include "quad/plant/rotors.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace quad {

std::vector<std::string> RotorParams::check() const {
  std::vector<std::string> errors;
  const auto positive = [&](double v, const char* what) {
    if (!(std::isfinite(v) && v > 0.0))
      errors.push_back(std::string(what) + " must be a finite number > 0");
  };
  positive(arm_length, "arm_length");
  positive(thrust_coefficient, "thrust_coefficient");
  positive(torque_coefficient, "torque_coefficient");
  positive(time_constant, "time_constant");
  if (!(std::isfinite(speed_min) && speed_min >= 0.0))
    errors.push_back("speed_min must be a finite number >= 0");
  if (!(std::isfinite(speed_max) && speed_max > speed_min))
    errors.push_back("speed_max must be a finite number > speed_min");
  return errors;
}

Mat4 mixer_matrix(const RotorParams& p) {
  const double a = p.arm_length / std::sqrt(2.0);
  const double c = p.torque_coefficient / p.thrust_coefficient;
  Mat4 m;
  m << 1.0, 1.0, 1.0, 1.0,  //
      -a, +a, +a, -a,       //
      -a, +a, -a, +a,       //
      -c, -c, +c, +c;
  return m;
}

Wrench wrench_of_forces(const Mat4& mixer, const Vec4& forces) {
  const Vec4 w = mixer * forces;
  return {w[0], Vec3(w[1], w[2], w[3])};
}

Wrench wrench_of_forces(const RotorParams& p, const Vec4& forces) {
  return wrench_of_forces(mixer_matrix(p), forces);
}

Vec4 forces_of_wrench(const RotorParams& p, const Wrench& w) {
  const double a = p.arm_length / std::sqrt(2.0);
  const double c = p.torque_coefficient / p.thrust_coefficient;
  const Vec4 scaled(w.thrust / 4.0, w.tau_B.x() / (4.0 * a * a), w.tau_B.y() / (4.0 * a * a),
                    w.tau_B.z() / (4.0 * c * c));
  return mixer_matrix(p).transpose() * scaled;
}

Allocation allocate(const RotorParams& p, const Wrench& command) {
  Allocation out;
  out.forces = forces_of_wrench(p, command);
  const double lo = p.force_min(), hi = p.force_max();
  if (out.forces.minCoeff() >= lo && out.forces.maxCoeff() <= hi) return out;
  out.saturated = true;
  // In the X mixer's rows (forces_of_wrench) the forces are
  //   f1 = c - u - y,  f2 = c + u - y,  f3 = c + v + y,  f4 = c - v + y,
  // c = T / 4, u = (tau_x + tau_y) / 4a, v = (tau_x - tau_y) / 4a, y = tau_z / 4c_m: two pairs
  // of rotors, each spread by roll and pitch about its own centre, the centres moved apart by
  // yaw. With m and H the middle and half of [lo, hi], x = c - m, z the yaw delivered, and
  // roll/pitch scaled by r, the bounds are |x - z| <= H - r|u| and |x + z| <= H - r|v|.
  const double a = p.arm_length / std::sqrt(2.0);
  const double cm = p.torque_coefficient / p.thrust_coefficient;
  const double u = (command.tau_B.x() + command.tau_B.y()) / (4.0 * a);
  const double v = (command.tau_B.x() - command.tau_B.y()) / (4.0 * a);
  const double y = command.tau_B.z() / (4.0 * cm);
  const double m = 0.5 * (lo + hi), H = 0.5 * (hi - lo);
  // (3) Roll and pitch: whole if both pairs' spreads fit, else scaled along their direction
  // until the wider pair spans the range. Yaw and collective cannot widen that room.
  const double widest = std::max(std::abs(u), std::abs(v));
  const double r = widest > H ? H / widest : 1.0;
  out.roll_pitch_reduced = r < 1.0;
  const double Hu = std::max(0.0, H - r * std::abs(u)), Hv = std::max(0.0, H - r * std::abs(v));
  // (2) The collective nearest the command for which some yaw z between 0 and y fits: x lies
  // within [max(z - Hu, -z - Hv), min(z + Hu, Hv - z)] for that z, so the collectives
  // reachable span from the lowest of the first to the highest of the second over z.
  const double z_lo = std::min(0.0, y), z_hi = std::max(0.0, y);
  const double z_up = std::clamp(0.5 * (Hv - Hu), z_lo, z_hi);
  const double z_down = std::clamp(0.5 * (Hu - Hv), z_lo, z_hi);
  const double x_hi = std::min(z_up + Hu, Hv - z_up);
  const double x_lo = std::max(z_down - Hu, -z_down - Hv);
  const double x0 = command.thrust / 4.0 - m;
  const double x = std::clamp(x0, x_lo, std::max(x_lo, x_hi));
  out.thrust_shifted = x != x0;
  // (1) As much of the yaw as fits with that collective.
  const double z =
      std::clamp(y, std::max({x - Hu, -x - Hv, z_lo}),
                 std::max(std::max({x - Hu, -x - Hv, z_lo}), std::min({x + Hu, Hv - x, z_hi})));
  out.yaw_reduced = z != y;
  const double c = m + x;
  out.forces = Vec4(c - r * u - z, c + r * u - z, c + r * v + z, c - r * v + z);
  out.forces = out.forces.cwiseMax(lo).cwiseMin(hi);  // rounding only
  return out;
}

Vec4 speeds_of_forces(const RotorParams& p, const Vec4& forces) {
  return (forces.cwiseMax(0.0) / p.thrust_coefficient).cwiseSqrt();
}

Vec4 forces_of_speeds(const RotorParams& p, const Vec4& speeds) {
  return p.thrust_coefficient * speeds.cwiseProduct(speeds);
}

}  // namespace quad
