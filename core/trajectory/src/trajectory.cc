#include "quad/trajectory/trajectory.h"

#include <cmath>

namespace quad {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

// Value and first three derivatives of A cos(w t + phi).
struct Harmonic {
  double f, d1, d2, d3;
};

Harmonic cosine(double A, double w, double t, double phi) {
  const double c = std::cos(w * t + phi), s = std::sin(w * t + phi);
  return {A * c, -A * w * s, -A * w * w * c, A * w * w * w * s};
}

Harmonic sine(double A, double w, double t, double phi) {
  const double c = std::cos(w * t + phi), s = std::sin(w * t + phi);
  return {A * s, A * w * c, -A * w * w * s, -A * w * w * w * c};
}

void put(TrajectorySample& out, int axis, const Harmonic& h) {
  out.p_W[axis] += h.f;
  out.v_W[axis] += h.d1;
  out.a_W[axis] += h.d2;
  out.j_W[axis] += h.d3;
}

}  // namespace

Errors TrajectorySpec::check() const {
  // Bounds that keep every derivative up to the jerk finite (a mission sample is network
  // input; fuzzing found a 1e300 m radius that made the jerk infinite): positions within
  // 1e6 m, radii and amplitude within 1e4 m, periods at least 0.01 s (jerk <= 1e4 (2 pi /
  // 0.01)^3 ~ 2.5e12 m/s^3), phases within 1e6 rad.
  Errors e;
  const auto within = [](double x, double lo, double hi) {
    return std::isfinite(x) && x >= lo && x <= hi;
  };
  if (!(centre_W.allFinite() && centre_W.cwiseAbs().maxCoeff() <= 1e6))
    e.push_back("centre must be 3 finite numbers within 1e6 m");
  if (!(within(radius_x, 0.0, 1e4) && within(radius_y, 0.0, 1e4)))
    e.push_back("radius must be finite, >= 0 and <= 1e4 m");
  if (!within(period, 0.01, 1e9)) e.push_back("period must be in [0.01, 1e9] s");
  if (!within(z_period, 0.01, 1e9)) e.push_back("z_period must be in [0.01, 1e9] s");
  if (!within(z_amplitude, 0.0, 1e4)) e.push_back("z_amplitude must be finite, >= 0 and <= 1e4 m");
  if (!within(phase, -1e6, 1e6) || !within(z_phase, -1e6, 1e6))
    e.push_back("phase must be finite, within 1e6 rad");
  return e;
}

TrajectorySpec paper_trajectory() {
  TrajectorySpec s;
  s.kind = TrajectoryKind::Circle;
  s.centre_W = Vec3(0.0, 0.0, 2.0);
  s.radius_x = s.radius_y = 3.0;
  s.period = 40.0;
  s.z_amplitude = 0.5;
  s.z_period = 10.0;
  return s;
}

TrajectorySample evaluate(const TrajectorySpec& s, double t) {
  TrajectorySample out{s.centre_W, Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  if (s.kind == TrajectoryKind::Hover) return out;
  const double w = kTwoPi / s.period;
  if (s.kind == TrajectoryKind::Circle) {
    put(out, 0, cosine(s.radius_x, w, t, s.phase));
    put(out, 1, sine(s.radius_y, w, t, s.phase));
  } else {
    put(out, 0, sine(s.radius_x, w, t, s.phase));
    put(out, 1, sine(s.radius_y, 2.0 * w, t, 2.0 * s.phase));
  }
  if (s.z_amplitude > 0.0) put(out, 2, cosine(s.z_amplitude, kTwoPi / s.z_period, t, s.z_phase));
  return out;
}

const char* to_string(TrajectoryKind kind) {
  switch (kind) {
    case TrajectoryKind::Hover:
      return "hover";
    case TrajectoryKind::Circle:
      return "circle";
    case TrajectoryKind::FigureEight:
      return "figure_eight";
  }
  return "?";
}

}  // namespace quad
