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

namespace {

// The largest s in [0, 1] with lo <= base + s d <= hi in every component (base within).
double largest_fit(const Vec4& base, const Vec4& d, double lo, double hi) {
  double s = 1.0;
  for (int i = 0; i < 4; ++i) {
    if (d[i] > 0.0) s = std::min(s, (hi - base[i]) / d[i]);
    if (d[i] < 0.0) s = std::min(s, (lo - base[i]) / d[i]);
  }
  return std::max(0.0, s);
}

bool within(const Vec4& f, double lo, double hi) {
  return f.minCoeff() >= lo && f.maxCoeff() <= hi;
}

}  // namespace

Allocation allocate(const RotorParams& p, const Wrench& command) {
  const double lo = p.force_min(), hi = p.force_max();
  Allocation out;
  out.forces = forces_of_wrench(p, command);
  if (within(out.forces, lo, hi)) return out;
  out.saturated = true;
  const Vec4 yaw = forces_of_wrench(p, {0.0, Vec3(0.0, 0.0, command.tau_B.z())});
  Vec4 base = out.forces - yaw;  // thrust, roll and pitch
  if (!within(base, lo, hi)) {
    const double spread = base.maxCoeff() - base.minCoeff();
    if (spread <= hi - lo) {
      // (2) the smallest collective shift that fits roll and pitch.
      const double shift = base.minCoeff() < lo ? lo - base.minCoeff() : hi - base.maxCoeff();
      base.array() += shift;
      out.thrust_shifted = true;
    } else {
      // (3) roll and pitch scaled around the collective thrust, clamped to the bounds.
      const double collective = std::clamp(command.thrust / 4.0, lo, hi);
      const Vec4 mean = Vec4::Constant(collective);
      const Vec4 roll_pitch = base - Vec4::Constant(base.mean());
      base = mean + largest_fit(mean, roll_pitch, lo, hi) * roll_pitch;
      out.roll_pitch_reduced = true;
      out.yaw_reduced = command.tau_B.z() != 0.0;
      out.forces = base.cwiseMax(lo).cwiseMin(hi);
      return out;
    }
  }
  // (1) as much of the yaw torque as fits.
  const double s = largest_fit(base, yaw, lo, hi);
  out.yaw_reduced = s < 1.0;
  out.forces = (base + s * yaw).cwiseMax(lo).cwiseMin(hi);  // rounding only
  return out;
}

Vec4 speeds_of_forces(const RotorParams& p, const Vec4& forces) {
  return (forces.cwiseMax(0.0) / p.thrust_coefficient).cwiseSqrt();
}

Vec4 forces_of_speeds(const RotorParams& p, const Vec4& speeds) {
  return p.thrust_coefficient * speeds.cwiseProduct(speeds);
}

}  // namespace quad
