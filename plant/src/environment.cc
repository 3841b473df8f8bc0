#include "quad/plant/environment.h"

#include <cmath>

namespace quad {
namespace {
constexpr double kTwoPi = 6.28318530717958647692;
}  // namespace

Vec3 Disturbance::at_time(double t) const {
  switch (shape) {
    case Shape::Constant:
      return value;
    case Shape::Step:
      return t >= at ? value : Vec3::Zero();
    case Shape::Sine:
      return value * std::sin(kTwoPi * frequency * t + phase);
  }
  return Vec3::Zero();
}

std::vector<std::string> EnvironmentParams::check() const {
  std::vector<std::string> errors;
  if (!wind.mean_W.allFinite()) errors.push_back("wind mean must be 3 finite numbers");
  if (wind.turbulence)
    for (const auto& e : wind.turbulence->check()) errors.push_back("turbulence " + e);
  for (const Gust& g : wind.gusts) {
    if (!(std::isfinite(g.start) && g.start >= 0.0))
      errors.push_back("a gust's start must be a finite time >= 0");
    if (!(std::isfinite(g.duration) && g.duration > 0.0))
      errors.push_back("a gust's duration must be a finite time > 0");
    if (!g.amplitude_W.allFinite()) errors.push_back("a gust's amplitude must be 3 finite numbers");
  }
  for (const Disturbance& d : disturbances) {
    if (!d.value.allFinite()) errors.push_back("a disturbance's value must be 3 finite numbers");
    if (d.shape == Disturbance::Shape::Step && !(std::isfinite(d.at) && d.at >= 0.0))
      errors.push_back("a step disturbance's time must be finite and >= 0");
    if (d.shape == Disturbance::Shape::Sine &&
        !(std::isfinite(d.frequency) && d.frequency > 0.0 && std::isfinite(d.phase)))
      errors.push_back("a sine disturbance needs a finite frequency > 0 and a finite phase");
  }
  return errors;
}

bool EnvironmentParams::any() const {
  return !wind.mean_W.isZero(0.0) || wind.turbulence || !wind.gusts.empty() ||
         !disturbances.empty();
}

Vec3 gust_wind(const Gust& g, double t) {
  if (t < g.start || t > g.start + g.duration) return Vec3::Zero();
  return 0.5 * (1.0 - std::cos(kTwoPi * (t - g.start) / g.duration)) * g.amplitude_W;
}

EnvironmentModel::EnvironmentModel(const EnvironmentParams& p, double dt, int vehicle_id)
    : p_(p), dt_(dt) {
  if (p_.wind.turbulence)
    turbulence_.emplace(*p_.wind.turbulence, dt, p_.seed, static_cast<std::uint32_t>(vehicle_id));
  const double along = std::hypot(p_.wind.mean_W.x(), p_.wind.mean_W.y());
  if (along > 0.0) {
    const double c = p_.wind.mean_W.x() / along, s = p_.wind.mean_W.y() / along;
    turbulence_axes_ << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  }
}

Environment EnvironmentModel::next() {
  const double t = static_cast<double>(n_) * dt_;
  ++n_;
  Environment e;
  e.wind_W = p_.wind.mean_W;
  if (turbulence_) e.wind_W += turbulence_axes_ * turbulence_->next();
  for (const Gust& g : p_.wind.gusts) e.wind_W += gust_wind(g, t);
  for (const Disturbance& d : p_.disturbances) {
    if (d.target == Disturbance::Target::Force)
      e.force_W += d.at_time(t);
    else
      e.torque_B += d.at_time(t);
  }
  return e;
}

}  // namespace quad
