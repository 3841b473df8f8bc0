#include "quad/position_controller/position_controller.h"

#include <algorithm>
#include <cmath>

namespace quad {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTiny = 1e-9;

// Desired thrust direction n and its rate, with the tilt limit applied when on.
struct Direction {
  Vec3 n, n_dot;
  bool tilt_limited = false;
  bool singular = false;
};

Direction direction(const Vec3& f, const Vec3& f_dot, double tilt_max) {
  Direction d;
  const double f_norm = f.norm();
  const Vec3 h(f.x(), f.y(), 0.0);  // horizontal part
  const double rho = h.norm();
  if (tilt_max > 0.0 && std::atan2(rho, f.z()) > tilt_max) {
    d.tilt_limited = true;
    if (rho < kTiny) {  // straight down: stay level
      d.n = z0();
      d.n_dot.setZero();
      return d;
    }
    const Vec3 h_unit = h / rho;
    const Vec3 h_dot(f_dot.x(), f_dot.y(), 0.0);
    d.n = std::sin(tilt_max) * h_unit + std::cos(tilt_max) * z0();
    d.n_dot = std::sin(tilt_max) * (h_dot - h_unit * h_unit.dot(h_dot)) / rho;
    return d;
  }
  if (f_norm < kTiny) {  // no thrust wanted: any attitude; keep level
    d.singular = true;
    d.n = z0();
    d.n_dot.setZero();
    return d;
  }
  d.n = f / f_norm;
  d.n_dot = (Mat3::Identity() - d.n * d.n.transpose()) * f_dot / f_norm;
  return d;
}

}  // namespace

Vec3 dirty_derivative(DirtyDerivativeState& state, const Vec3& x, double tau, double dt) {
  if (!state.started) {
    state.z = x;
    state.started = true;
  }
  const Vec3 y = (x - state.z) / tau;
  state.z += (1.0 - std::exp(-dt / tau)) * (x - state.z);
  return y;
}

Errors PositionParams::check() const {
  Errors e;
  check_spd(K1, "K1", e);
  check_spd(K2, "K2", e);
  check_positive(mass, "mass", e);
  check_positive(lambda, "lambda", e);
  if (!(gravity >= 0.0 && gravity < 1e3)) e.push_back("gravity must be in [0, 1000)");
  if (!(std::isfinite(limits.tilt_max) && limits.tilt_max >= 0.0 && limits.tilt_max < kPi))
    e.push_back("tilt_max must be in [0, 180) degrees (0 = off)");
  if (!(std::isfinite(limits.thrust_min) && limits.thrust_min >= 0.0))
    e.push_back("thrust_min must be finite and >= 0");
  if (!(std::isfinite(limits.thrust_max) && limits.thrust_max >= 0.0))
    e.push_back("thrust_max must be finite and >= 0 (0 = off)");
  if (limits.thrust_max > 0.0 && limits.thrust_max <= limits.thrust_min)
    e.push_back("thrust_max must be greater than thrust_min");
  return e;
}

AttitudeFromDirection attitude_from_direction(const Vec3& n, const Vec3& n_dot) {
  AttitudeFromDirection a;
  const double one_plus_nz = 1.0 + n.z();
  if (one_plus_nz < kTiny) {  // n = -z0: a half turn about x; rate undefined, report 0
    a.Q_d = {0.0, Vec3::UnitX()};
    a.Q_d_dot = {0.0, Vec3::Zero()};
    a.w_d_B.setZero();
    return a;
  }
  const double eta = std::sqrt(0.5 * one_plus_nz);
  const Vec3 eps = Vec3(-n.y(), n.x(), 0.0) / (2.0 * eta);
  const double eta_dot = n_dot.z() / (4.0 * eta);
  const Vec3 eps_dot = Vec3(-n_dot.y(), n_dot.x(), 0.0) / (2.0 * eta) - eps * (eta_dot / eta);
  a.Q_d = {eta, eps};
  a.Q_d_dot = {eta_dot, eps_dot};
  a.w_d_B = 2.0 * (-eta_dot * eps + (eta * Mat3::Identity() - skew(eps)) * eps_dot);
  return a;
}

PositionOutput PositionController::update(const PositionInput& in, double dt) {
  const PositionParams& P = params_;
  const ObserverOutput& est = in.estimate;
  const TrajectorySample& ref = in.reference;
  PositionOutput out;

  out.u_W = ref.a_W + P.K1 * (ref.p_W - est.p_hat_W) + P.K2 * (ref.v_W - est.v_hat_W);
  const Vec3 f = out.u_W + P.gravity * z0();

  // Thrust first (it does not depend on u_dot), so that v_hat_dot uses the applied thrust.
  Direction dir_thrust = direction(f, Vec3::Zero(), P.limits.tilt_max);
  double thrust =
      dir_thrust.tilt_limited ? P.mass * std::max(f.dot(dir_thrust.n), 0.0) : P.mass * f.norm();
  if (P.limits.thrust_max > 0.0 || P.limits.thrust_min > 0.0) {
    const double hi = P.limits.thrust_max > 0.0 ? P.limits.thrust_max : thrust;
    const double clamped =
        std::clamp(thrust, P.limits.thrust_min, std::max(hi, P.limits.thrust_min));
    out.thrust_limited = clamped != thrust;
    thrust = clamped;
  }
  out.thrust = thrust;

  const Vec3 u_dot = ref.j_W + P.K1 * (ref.v_W - est.p_hat_dot_W) +
                     P.K2 * (ref.a_W - est.v_hat_dot_W(thrust, P.mass));
  const Direction dir = direction(f, u_dot, P.limits.tilt_max);
  out.tilt_limited = dir.tilt_limited;
  const AttitudeFromDirection att = attitude_from_direction(dir.n, dir.n_dot);
  out.singular = dir.singular || (1.0 + dir.n.z() < kTiny);
  out.Q_d = att.Q_d;
  out.w_d_B = att.w_d_B;

  out.w_d_dot_B = dirty_derivative(state_.w_d_filter, out.w_d_B, P.filter_time_constant(), dt);
  return out;
}

}  // namespace quad
