#include "quad/plant/failsafe.h"

#include <algorithm>
#include <cmath>

namespace quad {

std::vector<std::string> FailsafeConfig::check() const {
  std::vector<std::string> e;
  const auto pos = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!pos(timeout_s)) e.push_back("failsafe timeout must be > 0 s");
  if (!(std::isfinite(level_s) && level_s >= 0.0))
    e.push_back("failsafe level time must be >= 0 s");
  if (!pos(descent_rate)) e.push_back("failsafe descent rate must be > 0 m/s");
  if (!pos(kp) || !pos(kd) || !pos(kv)) e.push_back("failsafe gains must be > 0");
  return e;
}

const char* to_string(FailsafePhase p) {
  switch (p) {
    case FailsafePhase::Off:
      return "off";
    case FailsafePhase::Level:
      return "level";
    case FailsafePhase::Descend:
      return "descend";
  }
  return "?";
}

FailsafePhase failsafe_phase(const FailsafeConfig& c, double age_s) {
  if (age_s < c.timeout_s) return FailsafePhase::Off;
  return age_s < c.timeout_s + c.level_s ? FailsafePhase::Level : FailsafePhase::Descend;
}

RigidBodyInput failsafe_command(const FailsafeConfig& c, const RigidBodyParams& body,
                                const RigidBodyState& x, FailsafePhase p) {
  const Mat3 R_WB = rotation(x.Q_WB);
  const Vec3 b3_W = R_WB * z0();
  // Turn b3 onto z0: about b3 x z0, by the angle between them (atan2 of the cross product's
  // norm, the sine, and the dot product: linear for small tilts, and it still turns beyond
  // 90 deg). Exactly upside down the cross product vanishes: turn about the body x axis.
  const Vec3 axis_W = b3_W.cross(z0());
  const double s = axis_W.norm();
  const double angle = std::atan2(s, b3_W.dot(z0()));
  Vec3 a_B = Vec3::Zero();
  if (s > 1e-9)
    a_B = R_WB.transpose() * axis_W * (angle / s);
  else if (b3_W.z() < 0.0)
    a_B = Vec3(angle, 0.0, 0.0);
  RigidBodyInput u;
  u.tau_B = body.inertia.cwiseProduct(c.kp * a_B - c.kd * x.w_B);
  double vz_d = 0.0;
  if (p == FailsafePhase::Descend && x.p_W.z() > 0.0)
    // Slower near the ground: vz_d = -z kv / 4 makes z'' + kv z' + kv^2/4 z = 0, critically
    // damped, so it settles onto z = 0 without passing through.
    vz_d = -std::min(c.descent_rate, 0.25 * c.kv * x.p_W.z());
  const double az = c.kv * (vz_d - x.v_W.z());
  u.thrust = std::max(0.0, body.mass * (body.gravity + az)) * thrust_scale(b3_W.z());
  return u;
}

double tilt_deg(const Quat& Q_WB) {
  const double c = std::clamp((rotation(Q_WB) * z0()).z(), -1.0, 1.0);
  return std::acos(c) * 180.0 / 3.14159265358979323846;
}

double thrust_scale(double b3_z) {
  if (b3_z >= 0.5) return 1.0 / b3_z;
  return b3_z > 0.0 ? 4.0 * b3_z : 0.0;
}

}  // namespace quad
