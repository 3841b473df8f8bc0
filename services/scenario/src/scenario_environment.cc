#include "scenario_environment.h"

namespace quad::scenario_detail {
namespace {

void nonnegative(const Field& f, const Vec3& v, const char* what) {
  if (!(v.minCoeff() >= 0.0)) f.fail(std::string("must be 3 numbers >= 0 (") + what + ")");
}

DrydenParams parse_turbulence(const Field& f) {
  f.require_map({"intensity", "length_scale", "airspeed"});
  DrydenParams d;
  d.intensity = f["intensity"].vec3();
  nonnegative(f.child("intensity"), d.intensity, "sigma_u, sigma_v, sigma_w [m/s]");
  if (f.has("length_scale")) {
    d.length_scale = f.child("length_scale").vec3();
    if (!(d.length_scale.minCoeff() > 0.0))
      f.child("length_scale").fail("must be 3 numbers > 0 (L_u, L_v, L_w [m])");
  }
  if (f.has("airspeed")) d.airspeed = f.child("airspeed").positive();
  return d;
}

}  // namespace

WindParams parse_wind(const Field& f) {
  f.require_map({"mean", "turbulence", "gusts"});
  WindParams w;
  if (f.has("mean")) w.mean_W = f.child("mean").vec3();
  if (f.has("turbulence")) w.turbulence = parse_turbulence(f.child("turbulence"));
  if (f.has("gusts")) {
    const Field list = f.child("gusts");
    if (!list.node().IsSequence()) list.fail("must be a list of {start, duration, amplitude}");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const Field g = list.at(i);
      g.require_map({"start", "duration", "amplitude"});
      Gust gust;
      gust.start = g["start"].number();
      if (gust.start < 0.0) g.child("start").fail("must be >= 0 [s]");
      gust.duration = g["duration"].positive();
      gust.amplitude_W = g["amplitude"].vec3();
      w.gusts.push_back(gust);
    }
  }
  return w;
}

std::vector<Disturbance> parse_disturbances(const Field& list) {
  if (!list.node().IsSequence())
    list.fail("must be a list of {force | torque: [x, y, z], shape?, at?, frequency?, phase?}");
  std::vector<Disturbance> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Field f = list.at(i);
    f.require_map({"force", "torque", "shape", "at", "frequency", "phase"});
    if (f.has("force") == f.has("torque")) f.fail("needs exactly one of 'force' and 'torque'");
    Disturbance d;
    d.target = f.has("force") ? Disturbance::Target::Force : Disturbance::Target::Torque;
    d.value = f.child(f.has("force") ? "force" : "torque").vec3();
    const std::string shape = f.has("shape") ? f.child("shape").text() : "constant";
    if (shape == "constant") {
      d.shape = Disturbance::Shape::Constant;
    } else if (shape == "step") {
      d.shape = Disturbance::Shape::Step;
      d.at = f["at"].number();
      if (d.at < 0.0) f.child("at").fail("must be >= 0 [s]");
    } else if (shape == "sine") {
      d.shape = Disturbance::Shape::Sine;
      d.frequency = f["frequency"].positive();
      if (f.has("phase")) d.phase = f.child("phase").number();
    } else {
      f.child("shape").fail("must be 'constant', 'step' or 'sine', got '" + shape + "'");
    }
    if (shape != "step" && f.has("at")) f.child("at").fail("only a step disturbance has 'at'");
    if (shape != "sine")
      for (const char* key : {"frequency", "phase"})
        if (f.has(key)) f.child(key).fail("only a sine disturbance has '" + std::string(key) + "'");
    out.push_back(d);
  }
  return out;
}

}  // namespace quad::scenario_detail
