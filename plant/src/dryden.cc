#include "quad/plant/dryden.h"

#include <algorithm>
#include <cmath>

namespace quad {

std::vector<std::string> DrydenParams::check() const {
  std::vector<std::string> errors;
  for (int i = 0; i < 3; ++i) {
    if (!(std::isfinite(intensity[i]) && intensity[i] >= 0.0))
      errors.push_back("intensity must be 3 finite numbers >= 0");
    if (!(std::isfinite(length_scale[i]) && length_scale[i] > 0.0))
      errors.push_back("length_scale must be 3 finite numbers > 0");
  }
  if (!(std::isfinite(airspeed) && airspeed > 0.0))
    errors.push_back("airspeed must be a finite number > 0");
  return errors;
}

DrydenTurbulence::DrydenTurbulence(const DrydenParams& p, double dt, std::uint64_t seed,
                                   std::uint32_t stream) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    stream};
  rng_.seed(seq);
  const Vec3 T = p.time_scale();
  // u: A = -1/T, unit-intensity noise through sqrt(2/T) sigma: stationary variance sigma^2.
  a_u_ = std::exp(-dt / T[0]);
  s_u_ = p.intensity[0] * std::sqrt(1.0 - a_u_ * a_u_);
  x_u_ = p.intensity[0] * normal();
  for (int i = 0; i < 2; ++i) {
    // (1 + T s)^2 in controllable form: x1'' + (2/T) x1' + x1/T^2 = e (unit intensity);
    // P = diag(T^3/4, T/4); y = (K/T^2)(x1 + sqrt(3) T x2) has variance K^2/T, so K = sigma
    // sqrt(T). exp(A t) of the double pole -1/T: e^{-t/T} (I + (A + I/T) t).
    const double Ti = T[i + 1], sigma = p.intensity[i + 1];
    const Mat2 P = (Mat2() << Ti * Ti * Ti / 4.0, 0.0, 0.0, Ti / 4.0).finished();
    const Mat2 A = (Mat2() << 0.0, 1.0, -1.0 / (Ti * Ti), -2.0 / Ti).finished();
    phi_[i] = std::exp(-dt / Ti) * (Mat2::Identity() + (A + Mat2::Identity() / Ti) * dt);
    const Mat2 Q = P - phi_[i] * P * phi_[i].transpose();
    // Q is positive definite for dt > 0: its Cholesky factor (clamped at 0 against the
    // rounding of a tiny dt / T).
    const double l11 = std::sqrt(std::max(Q(0, 0), 0.0));
    const double l21 = l11 > 0.0 ? Q(1, 0) / l11 : 0.0;
    const double l22 = std::sqrt(std::max(Q(1, 1) - l21 * l21, 0.0));
    noise_[i] << l11, 0.0, l21, l22;
    c_[i] = (sigma * std::sqrt(Ti) / (Ti * Ti)) * Eigen::RowVector2d(1.0, std::sqrt(3.0) * Ti);
    const Vec2 e(normal(), normal());
    x_[i] = Vec2(std::sqrt(P(0, 0)) * e[0], std::sqrt(P(1, 1)) * e[1]);
  }
}

Vec3 DrydenTurbulence::next() {
  const Vec3 out(x_u_, c_[0] * x_[0], c_[1] * x_[1]);
  x_u_ = a_u_ * x_u_ + s_u_ * normal();
  for (int i = 0; i < 2; ++i) {
    const Vec2 e(normal(), normal());
    x_[i] = phi_[i] * x_[i] + noise_[i] * e;
  }
  return out;
}

}  // namespace quad
