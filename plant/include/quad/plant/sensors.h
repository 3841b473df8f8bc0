// What the vehicle's sensors report of its state (docs/math.md, "Sensors"): the plant takes the
// true state x_k at each control step k and publishes this reading, never the state itself.
//
// Each channel (position, attitude, body rate, and the optional velocity sensor) samples the
// state every `period_steps` control steps (k = 0, N, 2N, ...; N = 1 / (rate dt)) and delivers
// the sample `latency_steps` steps later (L = latency / dt); between deliveries the last one is
// held and the channel is not fresh. Before its first delivery a channel holds the noise-free
// state of step 0 (what a vehicle on its pad would report), not fresh.
//   position  p_m = p + n,              n ~ N(0, diag(sigma^2))        [m]
//   attitude  Q_m = Q (x) exp(d / 2),   d ~ N(0, diag(sigma^2))        [rad], a body-frame
//             rotation vector: a small random rotation, so Q_m stays a unit quaternion
//   rate      w_m = w + b_k + n,        n ~ N(0, diag(sigma^2))        [rad/s]
//             b_{k+1} = b_k + sigma_b sqrt(dt) xi,  xi ~ N(0, I): a random walk of intensity
//             sigma_b [rad/s/sqrt(s)] from b_0 = bias_initial, advanced every control step
//   velocity  v_m = v + n,              n ~ N(0, diag(sigma^2))        [m/s]
// Seeded: one generator per vehicle from the scenario's seed and the vehicle id, independent
// of the turbulence's; the draws of a step come in a fixed order, so a run repeats exactly.
// With every channel ideal (the default: every step, no latency, no noise, no bias) the
// reading is the state, bit for bit, and always fresh (the paper's measurement).
// Pure math: Eigen, std and Boost.Random's normal distribution (gaussian.h).
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "quad/plant/gaussian.h"
#include "quad/plant/rigid_body.h"
#include "quad/plant/rotors.h"  // Vec4

namespace quad {

// Which channels delivered a new sample at a step (SensorReading::fresh).
enum SensorChannelBit : std::uint32_t {
  kFreshPosition = 1u << 0,
  kFreshAttitude = 1u << 1,
  kFreshRate = 1u << 2,
  kFreshVelocity = 1u << 3,
};
constexpr std::uint32_t kFreshIdeal = kFreshPosition | kFreshAttitude | kFreshRate;

struct SensorChannel {
  double rate_hz = 0.0;       // samples per second; 0: every control step
  double latency = 0.0;       // [s], >= 0, a whole number of control steps
  // White noise per axis, >= 0 (units of the channel): the standard deviation of each sample,
  // not a density, so the noise's spectral level (sigma^2 times the sample period) falls as
  // the rate rises; a datasheet's density N [unit/sqrt(Hz)] is sigma = N sqrt(rate).
  Vec3 sigma = Vec3::Zero();
  bool ideal() const { return rate_hz == 0.0 && latency == 0.0 && sigma.isZero(0.0); }
};

struct GyroParams : SensorChannel {
  Vec3 bias_walk = Vec3::Zero();     // sigma_b [rad/s/sqrt(s)], >= 0
  Vec3 bias_initial = Vec3::Zero();  // b_0 [rad/s]
  bool ideal() const {
    return SensorChannel::ideal() && bias_walk.isZero(0.0) && bias_initial.isZero(0.0);
  }
};

struct SensorParams {
  SensorChannel position;
  SensorChannel attitude;
  GyroParams gyro;
  std::optional<SensorChannel> velocity;  // none: v is not measured (the paper)
  std::uint64_t seed = 1;                 // the scenario's seed

  // Every channel ideal and no velocity sensor: the reading is the state.
  bool ideal() const { return position.ideal() && attitude.ideal() && gyro.ideal() && !velocity; }
  // Violations of the bounds above at control step `dt` [s], one message each naming the
  // channel (empty when valid): a rate must make its period a whole number (>= 1) of steps,
  // a latency a whole number (>= 0) of steps.
  std::vector<std::string> check(double dt) const;
};

struct SensorReading {
  RigidBodyState x;  // measured p, Q, w; v from the velocity sensor (0 without one)
  std::uint32_t fresh = kFreshIdeal;  // SensorChannelBit: channels with a new sample
};

// A channel's sampling period in control steps of dt (1 for every step); `c` must pass check.
long period_steps(const SensorChannel& c, double dt);

// The reading of ideal sensors: the state without v, always fresh.
SensorReading ideal_reading(const RigidBodyState& x);

// One vehicle's sensors, step after step.
class SensorModel {
 public:
  // `dt` [s]: the control step; `p` must pass check(dt).
  SensorModel(const SensorParams& p, double dt, int vehicle_id);

  // The reading at control step k = steps() from the true state x_k; the model is then at
  // k + 1. Call once per step, in step order.
  SensorReading sample(const RigidBodyState& x);
  long steps() const { return k_; }
  const Vec3& gyro_bias() const { return bias_; }  // b_k of the coming step [rad/s]

 private:
  // One channel's schedule and pipeline of samples in flight.
  struct Channel {
    long every = 1, latency = 0;
    std::deque<std::pair<long, Vec4>> in_flight;  // (deliver at step, value)
    Vec4 held = Vec4::Zero();
  };
  Vec3 noise(const Vec3& sigma);
  Vec3 noisy(const Vec3& v, const Vec3& sigma);  // v + noise, or v itself when noise-free
  // Takes the channel's sample of step k (if one is due) and delivers the one due at k.
  bool advance(Channel& c, const Vec4& sampled, bool due);

  SensorParams p_;
  double dt_;
  long k_ = 0;
  Engine rng_;
  StandardNormal normal_;
  Vec3 bias_;
  Channel position_, attitude_, rate_, velocity_;
};

}  // namespace quad
