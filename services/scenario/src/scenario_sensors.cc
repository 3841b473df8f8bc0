#include "scenario_sensors.h"

namespace quad::scenario_detail {
namespace {

// One number for every axis, or 3; each >= 0.
Vec3 sigma(const Field& f) {
  const Vec3 s = f.node().IsScalar() ? Vec3::Constant(f.number()) : f.vec3();
  if (!(s.minCoeff() >= 0.0)) f.fail("must be >= 0 (a standard deviation per axis)");
  return s;
}

void parse_channel(const Field& f, SensorChannel& c) {
  if (f.has("rate")) {
    c.rate_hz = f.child("rate").number();
    if (c.rate_hz < 0.0) f.child("rate").fail("must be >= 0 Hz (0: every control step)");
  }
  if (f.has("latency")) {
    c.latency = f.child("latency").number();
    if (c.latency < 0.0) f.child("latency").fail("must be >= 0 s");
  }
  if (f.has("noise")) c.sigma = sigma(f.child("noise"));
}

}  // namespace

SensorParams parse_sensors(const Field& f, std::uint64_t seed) {
  f.require_map({"position", "attitude", "gyro", "velocity"});
  SensorParams p;
  p.seed = seed;
  for (const char* name : {"position", "attitude", "velocity"}) {
    if (!f.has(name)) continue;
    const Field c = f.child(name);
    c.require_map({"rate", "latency", "noise"});
    SensorChannel& channel = std::string(name) == "position"   ? p.position
                             : std::string(name) == "attitude" ? p.attitude
                                                               : p.velocity.emplace();
    parse_channel(c, channel);
  }
  if (f.has("gyro")) {
    const Field g = f.child("gyro");
    g.require_map({"rate", "latency", "noise", "bias_walk", "bias_initial"});
    parse_channel(g, p.gyro);
    if (g.has("bias_walk")) p.gyro.bias_walk = sigma(g.child("bias_walk"));
    if (g.has("bias_initial")) p.gyro.bias_initial = g.child("bias_initial").vec3();
  }
  return p;
}

void check_sensor_timing(const Field& f, const SensorParams& p, double dt, const char* mode) {
  const std::vector<std::string> errors = p.check(dt);
  if (!errors.empty()) f.fail(errors.front() + " (" + mode + ")");
}

VelocitySourceChoice parse_velocity_source(const Field& f, const SensorParams& sensors) {
  if (f.node().IsMap()) {
    f.require_map({"type", "cutoff_hz"});
  } else if (!f.node().IsScalar()) {
    f.fail("must be a source's name or {type: finite_difference, cutoff_hz}");
  }
  // (A Field is not assigned: assigning yaml-cpp nodes writes into the document.)
  const Field name = f.node().IsMap() ? f["type"] : f;
  const auto source = velocity_source_named(name.text());
  if (!source)
    name.fail("must be 'observer', 'finite_difference' or 'measured', got '" + name.text() + "'");
  VelocitySourceChoice c;
  c.source = *source;
  if (f.node().IsMap() && f.has("cutoff_hz")) {
    if (c.source != VelocitySource::FiniteDifference)
      f.child("cutoff_hz").fail("only finite_difference has a cutoff");
    c.cutoff_hz = f.child("cutoff_hz").positive();
  }
  if (c.source == VelocitySource::Measured && !sensors.velocity)
    f.fail("'measured' needs a velocity sensor (sensors.velocity)");
  return c;
}

}  // namespace quad::scenario_detail
