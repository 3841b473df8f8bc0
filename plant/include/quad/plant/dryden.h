// Dryden turbulence (the form of MIL-F-8785C, which MIL-HDBK-1797 repeats): three independent
// stationary Gaussian processes, the gust velocities u (along the mean wind), v (across it)
// and w (vertical), of standard deviations sigma_i and time scales T_i = L_i / V, with
// L_i the length scales and V the airspeed that carries the frozen turbulence past the vehicle.
// Their spectra are those of white noise through
//   H_u(s) = sigma_u sqrt(2 T_u) / (1 + T_u s),
//   H_v(s) = sigma_v sqrt(T_v) (1 + sqrt(3) T_v s) / (1 + T_v s)^2     (and w alike),
// (the specification's constants, sqrt(2 L/(pi V)) and sqrt(L/(pi V)), are these for a
// spectrum normalised over frequency in rad/s with the 1/pi in the noise), so that each
// component's variance is sigma_i^2 and its autocorrelation
//   R_u(tau) = sigma_u^2 exp(-tau / T_u),   R_v(tau) = sigma_v^2 exp(-tau / T_v) (1 - tau / (2
//   T_v)).
//
// Discretised exactly at the sample period dt: the filter state x (one for u, two for v and
// w) obeys x_{n+1} = Phi x_n + e_n with Phi = exp(A dt) and e_n ~ N(0, P - Phi P Phi'), P the
// stationary covariance, so the samples have the continuous process's statistics at every
// dt (no discretisation error) and start stationary (x_0 ~ N(0, P)). Seeded: the same seed
// and stream give the same sequence (std::mt19937_64 and the draws of gaussian.h).
//
// Units: sigma [m/s], L [m], V [m/s], dt [s].
// Pure math: Eigen, std and Boost.Random's normal distribution (gaussian.h).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "quad/common/quaternion.h"
#include "quad/plant/gaussian.h"

namespace quad {

struct DrydenParams {
  Vec3 intensity = Vec3::Zero();                 // sigma_u, sigma_v, sigma_w [m/s], each >= 0
  Vec3 length_scale = Vec3(200.0, 200.0, 50.0);  // L_u, L_v, L_w [m], each > 0
  double airspeed = 5.0;                         // V [m/s], > 0

  // Violations of the bounds above, one message each (empty when valid).
  std::vector<std::string> check() const;
  Vec3 time_scale() const { return length_scale / airspeed; }  // T_i [s]
};

class DrydenTurbulence {
 public:
  // `seed` and `stream` (a vehicle's id) seed the generator together (std::seed_seq), so
  // neighbouring seeds or streams give unrelated sequences.
  DrydenTurbulence(const DrydenParams& p, double dt, std::uint64_t seed, std::uint32_t stream);

  // The gust velocity at the current sample [m/s: u, v, w], then one sample on. The
  // environment (environment.h) turns u and v into the mean wind's direction.
  Vec3 next();

 private:
  using Vec2 = Eigen::Vector2d;
  using Mat2 = Eigen::Matrix2d;
  double normal() { return gauss_(rng_); }

  Engine rng_;
  StandardNormal gauss_;
  // u: x_{n+1} = a x_n + s e_n, the output x itself.
  double a_u_ = 0.0, s_u_ = 0.0, x_u_ = 0.0;
  // v and w (index 0 and 1): the two-state filters, their noise factors and output rows.
  Mat2 phi_[2], noise_[2];
  Eigen::RowVector2d c_[2];
  Vec2 x_[2];
};

}  // namespace quad
