#include "quad/plant/sensors.h"

#include <cmath>

namespace quad {
namespace {

// Steps per `seconds` at step dt, when it is a whole number (within rounding), else -1.
long whole_steps(double seconds, double dt) {
  const double n = seconds / dt;
  const double r = std::round(n);
  return std::abs(n - r) <= 1e-6 * std::max(1.0, r) ? static_cast<long>(r) : -1;
}

void check_channel(const SensorChannel& c, const std::string& name, double dt,
                   std::vector<std::string>& errors) {
  if (!(std::isfinite(c.rate_hz) && c.rate_hz >= 0.0))
    errors.push_back(name + " rate must be a finite number of Hz >= 0 (0: every control step)");
  else if (c.rate_hz > 0.0 && whole_steps(1.0 / c.rate_hz, dt) < 1)
    errors.push_back(name + " rate " + std::to_string(c.rate_hz) +
                     " Hz: its period must be a whole number of control steps of " +
                     std::to_string(dt) + " s");
  if (!(std::isfinite(c.latency) && c.latency >= 0.0))
    errors.push_back(name + " latency must be a finite time >= 0");
  else if (whole_steps(c.latency, dt) < 0)
    errors.push_back(name + " latency " + std::to_string(c.latency) +
                     " s must be a whole number of control steps of " + std::to_string(dt) + " s");
  if (!(c.sigma.allFinite() && (c.sigma.array() >= 0.0).all()))
    errors.push_back(name + " noise must be 3 finite numbers >= 0");
}

// exp(d / 2): the unit quaternion of the rotation vector d [rad].
Quat rotation_vector_quat(const Vec3& d) {
  const double angle = d.norm();
  if (angle < 1e-12) return Quat{1.0, 0.5 * d}.normalized();
  return from_axis_angle(d / angle, angle);
}

Vec4 pack(const Vec3& v) { return {v.x(), v.y(), v.z(), 0.0}; }
Vec4 pack(const Quat& q) { return {q.eta, q.eps.x(), q.eps.y(), q.eps.z()}; }
Vec3 vec(const Vec4& v) { return v.head<3>(); }
Quat quat(const Vec4& v) { return {v[0], v.tail<3>()}; }

}  // namespace

long period_steps(const SensorChannel& c, double dt) {
  return c.rate_hz > 0.0 ? whole_steps(1.0 / c.rate_hz, dt) : 1;
}

SensorReading ideal_reading(const RigidBodyState& x) {
  SensorReading r;
  r.x = x;
  r.x.v_W = Vec3::Zero();
  r.fresh = kFreshIdeal;
  return r;
}

std::vector<std::string> SensorParams::check(double dt) const {
  std::vector<std::string> errors;
  check_channel(position, "position sensor", dt, errors);
  check_channel(attitude, "attitude sensor", dt, errors);
  check_channel(gyro, "gyro", dt, errors);
  if (!(gyro.bias_walk.allFinite() && (gyro.bias_walk.array() >= 0.0).all()))
    errors.push_back("gyro bias_walk must be 3 finite numbers >= 0");
  if (!gyro.bias_initial.allFinite())
    errors.push_back("gyro bias_initial must be 3 finite numbers");
  if (velocity) check_channel(*velocity, "velocity sensor", dt, errors);
  return errors;
}

SensorModel::SensorModel(const SensorParams& p, double dt, int vehicle_id)
    : p_(p), dt_(dt), bias_(p.gyro.bias_initial) {
  // A stream of its own: the turbulence's seed sequence has three words, this one four.
  std::seed_seq seq{static_cast<std::uint32_t>(p.seed), static_cast<std::uint32_t>(p.seed >> 32),
                    static_cast<std::uint32_t>(vehicle_id), 0x5e4e5052u};
  rng_.seed(seq);
  const auto schedule = [dt](Channel& c, const SensorChannel& s) {
    c.every = period_steps(s, dt);
    c.latency = whole_steps(s.latency, dt);
  };
  schedule(position_, p_.position);
  schedule(attitude_, p_.attitude);
  schedule(rate_, p_.gyro);
  if (p_.velocity) schedule(velocity_, *p_.velocity);
}

Vec3 SensorModel::noise(const Vec3& sigma) {
  if (sigma.isZero(0.0)) return Vec3::Zero();
  Vec3 n;
  for (int i = 0; i < 3; ++i) n[i] = sigma[i] * normal_(rng_);
  return n;
}

Vec3 SensorModel::noisy(const Vec3& v, const Vec3& sigma) {
  return sigma.isZero(0.0) ? v : Vec3(v + noise(sigma));
}

bool SensorModel::advance(Channel& c, const Vec4& sampled, bool due) {
  if (due) c.in_flight.emplace_back(k_ + c.latency, sampled);
  bool fresh = false;
  while (!c.in_flight.empty() && c.in_flight.front().first <= k_) {
    c.held = c.in_flight.front().second;
    c.in_flight.pop_front();
    fresh = true;
  }
  return fresh;
}

SensorReading SensorModel::sample(const RigidBodyState& x) {
  if (k_ == 0) {  // before any delivery: the noise-free state of step 0
    position_.held = pack(x.p_W);
    attitude_.held = pack(x.Q_WB);
    rate_.held = pack(x.w_B);
    velocity_.held = pack(x.v_W);
  }
  const auto due = [this](const Channel& c) { return k_ % c.every == 0; };
  SensorReading r;
  r.fresh = 0;
  // The draws of a step, in this order: position, attitude, rate noise, velocity, bias walk.
  // A noise-free channel adds nothing (not even a zero: the reading is the state bit for bit).
  bool d = due(position_);
  if (advance(position_, d ? pack(noisy(x.p_W, p_.position.sigma)) : Vec4::Zero(), d))
    r.fresh |= kFreshPosition;
  d = due(attitude_);
  Quat q = x.Q_WB;
  if (d && !p_.attitude.sigma.isZero(0.0))
    q = (q * rotation_vector_quat(noise(p_.attitude.sigma))).normalized();
  if (advance(attitude_, pack(q), d)) r.fresh |= kFreshAttitude;
  d = due(rate_);
  Vec3 w = x.w_B;
  const bool biased = !(p_.gyro.bias_walk.isZero(0.0) && p_.gyro.bias_initial.isZero(0.0));
  if (d && biased) w += bias_;
  if (advance(rate_, d ? pack(noisy(w, p_.gyro.sigma)) : Vec4::Zero(), d)) r.fresh |= kFreshRate;
  if (p_.velocity) {
    d = due(velocity_);
    if (advance(velocity_, d ? pack(noisy(x.v_W, p_.velocity->sigma)) : Vec4::Zero(), d))
      r.fresh |= kFreshVelocity;
  }
  if (!p_.gyro.bias_walk.isZero(0.0)) bias_ += std::sqrt(dt_) * noise(p_.gyro.bias_walk);
  r.x.p_W = vec(position_.held);
  r.x.Q_WB = quat(attitude_.held);
  r.x.w_B = vec(rate_.held);
  r.x.v_W = p_.velocity ? vec(velocity_.held) : Vec3::Zero();
  ++k_;
  return r;
}

}  // namespace quad
