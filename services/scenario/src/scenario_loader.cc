#include "quad/scenario/scenario_loader.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "field.h"
#include "quad/common/checks.h"
#include "scenario_environment.h"
#include "scenario_faults.h"
#include "scenario_laws.h"
#include "scenario_sensors.h"

namespace quad {
namespace {

using scenario_detail::Field;
using scenario_detail::find_duplicate_key;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

void apply_errors(const Field& f, const Errors& errors) {
  if (!errors.empty()) f.fail(errors.front());
}

TrajectorySpec parse_trajectory(const Field& f) {
  f.require_map({"type", "centre", "radius", "period", "phase_deg", "z_amplitude", "z_period",
                 "z_phase_deg"});
  const std::string type = f["type"].text();
  TrajectorySpec s;
  if (type == "paper") {
    s = paper_trajectory();
  } else if (type == "hover") {
    s.kind = TrajectoryKind::Hover;
  } else if (type == "circle") {
    s.kind = TrajectoryKind::Circle;
  } else if (type == "figure_eight") {
    s.kind = TrajectoryKind::FigureEight;
  } else {
    f["type"].fail("unknown trajectory type '" + type +
                   "' (allowed: paper, hover, circle, figure_eight)");
  }
  const bool moving = s.kind != TrajectoryKind::Hover;
  if (type == "hover" || type == "paper") {
    if (type == "hover" && !f.has("centre")) f.fail("missing required key 'centre'");
  } else {
    for (const char* key : {"centre", "radius", "period"})
      if (!f.has(key)) f.fail(std::string("missing required key '") + key + "'");
  }
  if (!moving) {
    for (const char* key : {"radius", "period", "phase_deg", "z_amplitude", "z_period"})
      if (f.has(key)) f.child(key).fail("not used by a hover trajectory");
  }
  if (f.has("centre")) s.centre_W = f.child("centre").vec3();
  if (f.has("radius")) {
    const Field r = f.child("radius");
    if (r.node().IsSequence()) {
      if (r.size() != 2) r.fail("must be a number or a list of 2 numbers [rx, ry]");
      s.radius_x = r.at(0).positive();
      s.radius_y = r.at(1).positive();
    } else {
      s.radius_x = s.radius_y = r.positive();
    }
  }
  if (f.has("period")) s.period = f.child("period").positive();
  if (f.has("phase_deg")) s.phase = f.child("phase_deg").number() * kDeg;
  if (f.has("z_amplitude")) s.z_amplitude = f.child("z_amplitude").number();
  if (f.has("z_period")) s.z_period = f.child("z_period").positive();
  if (f.has("z_phase_deg")) s.z_phase = f.child("z_phase_deg").number() * kDeg;
  apply_errors(f, s.check());
  return s;
}

Quat parse_attitude(const Field& f) {
  if (!f.node().IsSequence() || f.size() != 4)
    f.fail("must be a quaternion [eta, eps_x, eps_y, eps_z] (scalar first)");
  const Quat q{f.at(0).number(), Vec3(f.at(1).number(), f.at(2).number(), f.at(3).number())};
  if (std::abs(q.norm() - 1.0) > 1e-3)
    f.fail("must be a unit quaternion (norm " + std::to_string(q.norm()) +
           " is more than 1e-3 from 1)");
  return q.normalized();
}

// rotors: the X-configuration rotors and motors (quad/plant/rotors.h); they must lift the body.
RotorParams parse_rotors(const Field& f, const RigidBodyParams& body) {
  f.require_map({"arm_length", "thrust_coefficient", "torque_coefficient", "time_constant",
                 "speed_min", "speed_max"});
  RotorParams r;
  r.arm_length = f["arm_length"].positive();
  r.thrust_coefficient = f["thrust_coefficient"].positive();
  r.torque_coefficient = f["torque_coefficient"].positive();
  r.time_constant = f["time_constant"].positive();
  r.speed_min = f.has("speed_min") ? f.child("speed_min").number() : 0.0;
  r.speed_max = f["speed_max"].positive();
  apply_errors(f, r.check());
  if (!(4.0 * r.force_max() > body.mass * body.gravity))
    f.fail("cannot lift the vehicle: 4 thrust_coefficient speed_max^2 = " +
           std::to_string(4.0 * r.force_max()) +
           " N is not above m g = " + std::to_string(body.mass * body.gravity) + " N");
  return r;
}

// The plant integrates the motor lag and the linear drag with RK4; a step beyond its stability
// bound (quad/common/checks.h) would grow their errors without bound, so such a vehicle is
// refused, naming the bound. Each step the plant takes (lock-step dt, real-time physics_dt).
void check_stable_steps(const Field& f, const VehicleConfig& v,
                        const std::vector<std::pair<double, const char*>>& steps) {
  const auto format_number = [](double x) {
    std::ostringstream o;
    o << x;  // six significant digits
    return o.str();
  };
  const auto refuse = [&](const Field& at, const std::string& what, double tau, double dt,
                          const char* step) {
    at.fail(what + " " + format_number(tau) + " s is too short for " + step + " = " +
            format_number(dt) + " s: RK4 is unstable beyond a step of " +
            format_number(kRk4StableStepPerTimeConstant) + " times it (" +
            format_number(kRk4StableStepPerTimeConstant * tau) + " s)");
  };
  for (const auto& [dt, step] : steps) {
    if (v.rotors && dt > kRk4StableStepPerTimeConstant * v.rotors->time_constant)
      refuse(f.child("rotors").child("time_constant"), "the motor lag's time_constant",
             v.rotors->time_constant, dt, step);
    const double drag = v.plant.drag.maxCoeff();
    if (drag > 0.0 && dt > kRk4StableStepPerTimeConstant * v.plant.mass / drag)
      refuse(f.child("drag"), "the drag's time constant mass / drag", v.plant.mass / drag, dt,
             step);
  }
}

// `wind`: the scenario's (top level), which a vehicle's own `wind` replaces whole.
VehicleConfig parse_vehicle(const Field& f, double gravity, const EnvironmentParams& scenario) {
  f.require_map({"id", "mass", "inertia", "controller_mass", "initial", "observer_initial",
                 "theta_hat_initial", "gains", "trajectory", "limits", "rotors", "drag", "wind",
                 "disturbances", "attitude_law", "sensors", "velocity_source"});
  VehicleConfig v;
  v.id = f["id"].integer();
  v.plant.mass = f["mass"].positive();
  const Field inertia = f["inertia"];
  v.plant.inertia = inertia.vec3();
  if (!(v.plant.inertia.minCoeff() > 0.0)) inertia.fail("must be 3 numbers > 0 (diag J)");
  v.plant.gravity = gravity;

  const Field init = f["initial"];
  init.require_map({"position", "velocity", "attitude", "angular_velocity"});
  v.initial.p_W = init["position"].vec3();
  v.initial.Q_WB = parse_attitude(init["attitude"]);
  if (init.has("velocity")) v.initial.v_W = init.child("velocity").vec3();
  if (init.has("angular_velocity")) v.initial.w_B = init.child("angular_velocity").vec3();

  if (f.has("observer_initial")) {
    const Field o = f.child("observer_initial");
    o.require_map({"position", "velocity"});
    if (o.has("position")) v.observer_initial.p_hat_W = o.child("position").vec3();
    if (o.has("velocity")) v.observer_initial.v_hat_W = o.child("velocity").vec3();
  }
  if (f.has("theta_hat_initial"))
    v.attitude_initial.theta_hat = f.child("theta_hat_initial").vec3();

  const double m_nominal =
      f.has("controller_mass") ? f.child("controller_mass").positive() : v.plant.mass;
  const Field g = f["gains"];
  g.require_map({"K1", "K2", "L1", "L2", "K_xi", "k_eps", "Gamma", "lambda", "filter"});
  v.position.K1 = g["K1"].gain();
  v.position.K2 = g["K2"].gain();
  v.observer.L1 = g["L1"].gain();
  v.observer.L2 = g["L2"].gain();
  v.attitude.K_xi = g["K_xi"].gain();
  v.attitude.k_eps = g["k_eps"].positive();
  v.attitude.Gamma = g["Gamma"].gain();
  v.position.lambda = g["lambda"].positive();
  if (g.has("filter")) {
    const std::string reading = g.child("filter").text();
    if (reading == "cutoff") {
      v.position.reading = FilterReading::Cutoff;
    } else if (reading == "time_constant") {
      v.position.reading = FilterReading::TimeConstant;
    } else {
      g.child("filter").fail("must be 'cutoff' or 'time_constant', got '" + reading + "'");
    }
  }
  v.position.mass = v.observer.mass = m_nominal;
  v.position.gravity = v.observer.gravity = gravity;

  if (f.has("limits")) {
    const Field l = f.child("limits");
    l.require_map({"tilt_max_deg", "thrust_min", "thrust_max"});
    if (l.has("tilt_max_deg")) {
      const Field t = l.child("tilt_max_deg");
      const double deg = t.number();
      if (!(deg > 0.0 && deg < 180.0)) t.fail("must be in (0, 180) degrees");
      v.position.limits.tilt_max = deg * kDeg;
    }
    if (l.has("thrust_min")) {
      v.position.limits.thrust_min = l.child("thrust_min").number();
      if (v.position.limits.thrust_min < 0.0) l.child("thrust_min").fail("must be >= 0");
    }
    if (l.has("thrust_max")) v.position.limits.thrust_max = l.child("thrust_max").positive();
    apply_errors(l, v.position.check());
  }
  v.trajectory = parse_trajectory(f["trajectory"]);
  if (f.has("rotors")) v.rotors = parse_rotors(f.child("rotors"), v.plant);
  if (f.has("drag")) {
    v.plant.drag = f.child("drag").vec3();
    if (!(v.plant.drag.minCoeff() >= 0.0))
      f.child("drag").fail("must be 3 numbers >= 0 (diag D in the body frame [N s/m])");
  }
  v.environment = scenario;
  if (f.has("wind")) v.environment.wind = scenario_detail::parse_wind(f.child("wind"));
  if (f.has("disturbances"))
    v.environment.disturbances = scenario_detail::parse_disturbances(f.child("disturbances"));
  apply_errors(f, v.environment.check());
  if (f.has("sensors"))
    v.sensors = scenario_detail::parse_sensors(f.child("sensors"), scenario.seed);
  if (f.has("velocity_source"))
    v.velocity = scenario_detail::parse_velocity_source(f.child("velocity_source"), v.sensors);

  apply_errors(f, v.plant.check());
  apply_errors(g, v.observer.check());
  apply_errors(g, v.position.check());
  apply_errors(g, v.attitude.check());
  if (f.has("attitude_law"))
    v.attitude_law = scenario_detail::parse_attitude_law(f.child("attitude_law"), v);
  return v;
}

}  // namespace

namespace {
Scenario parse_checked(const std::string& text, const std::string& origin);
}

// Every check raises ScenarioError with its place; a yaml-cpp error from a node of the wrong
// kind that a check did not foresee (found by fuzzing: a mapping as a key) becomes one too.
Scenario parse_scenario(const std::string& text, const std::string& origin) {
  try {
    return parse_checked(text, origin);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(origin + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg +
                        " (a value or key of the wrong kind)");
  }
}

namespace {
Scenario parse_checked(const std::string& text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(origin + ":" + std::to_string(e.mark.line + 1) +
                        ": YAML syntax error: " + e.msg);
  }
  if (const auto d = scenario_detail::exceeds_bounds(root))
    throw ScenarioError(origin + ":" + std::to_string(d->line) + ": " + d->message);
  if (const auto d = find_duplicate_key(root))
    throw ScenarioError(origin + ":" + std::to_string(d->line) + ": " + d->message);
  const Field top(root, "", &origin);
  if (!root.IsMap()) top.fail("a scenario must be a mapping with keys dt, duration, vehicles");
  top.require_map({"name", "dt", "duration", "gravity", "realtime", "vehicle_defaults", "vehicles",
                   "faults", "fault_seed", "stall_timeout", "converge_within", "seed", "wind"});
  Scenario s;
  s.name =
      top.has("name") ? top.child("name").text() : std::filesystem::path(origin).stem().string();
  s.dt = top["dt"].positive();
  s.duration = top["duration"].positive();
  if (s.duration < s.dt) top["duration"].fail("must be at least one step (dt)");
  // The count as a double first: lround of a count beyond long's range is undefined (1e19 s
  // gave a negative count that passed a check on the rounded value).
  if (!(s.duration / s.dt <= 1e8)) top["duration"].fail("more than 1e8 steps: dt too small?");
  s.realtime.physics_dt = s.realtime.control_dt = s.dt;
  if (top.has("realtime")) {
    const Field rt = top.child("realtime");
    rt.require_map({"physics_dt", "control_dt", "deadline_periods", "lateness_bound", "failsafe"});
    if (rt.has("failsafe")) {
      const Field fs = rt.child("failsafe");
      fs.require_map({"timeout", "level", "descent_rate"});
      FailsafeConfig& c = s.realtime.failsafe;
      if (fs.has("timeout")) c.timeout_s = fs.child("timeout").positive();
      if (fs.has("level")) c.level_s = fs.child("level").number();
      if (fs.has("descent_rate")) c.descent_rate = fs.child("descent_rate").positive();
      const auto errors = c.check();
      if (!errors.empty()) fs.fail(errors.front());
    }
    if (rt.has("physics_dt")) s.realtime.physics_dt = rt.child("physics_dt").positive();
    if (rt.has("control_dt")) s.realtime.control_dt = rt.child("control_dt").positive();
    if (rt.has("deadline_periods")) {
      s.realtime.deadline_periods = rt.child("deadline_periods").integer();
      if (s.realtime.deadline_periods < 1) rt.child("deadline_periods").fail("must be >= 1");
    }
    if (rt.has("lateness_bound")) {
      s.realtime.lateness_bound_s = rt.child("lateness_bound").positive();
      if (s.realtime.lateness_bound_s > 1.0) rt.child("lateness_bound").fail("must be <= 1 s");
    }
    const double ratio = s.realtime.control_dt / s.realtime.physics_dt;
    if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || std::round(ratio) < 1)
      rt.fail("control_dt must be a whole multiple (>= 1) of physics_dt");
    if (s.realtime.physics_dt < 1e-5) rt.child("physics_dt").fail("must be >= 1e-5 s");
    if (!(s.duration / s.realtime.physics_dt <= 1e9))
      rt.child("physics_dt").fail("more than 1e9 real-time physics steps over the duration");
  }
  const double gravity = top.has("gravity") ? top.child("gravity").number() : 9.8;
  if (!(gravity >= 0.0 && gravity < 1e3)) top.child("gravity").fail("must be in [0, 1000)");

  YAML::Node defaults;
  if (top.has("vehicle_defaults")) {
    if (!top.child("vehicle_defaults").node().IsMap())
      top.child("vehicle_defaults").fail("must be a mapping");
    defaults = root["vehicle_defaults"];
  }
  EnvironmentParams environment;  // what a vehicle without its own wind gets
  if (top.has("seed")) {
    const long seed = top.child("seed").integer();
    if (seed < 0) top.child("seed").fail("must be >= 0");
    s.seed = static_cast<std::uint64_t>(seed);
  }
  environment.seed = s.seed;
  if (top.has("wind")) environment.wind = scenario_detail::parse_wind(top.child("wind"));
  const Field vehicles = top["vehicles"];
  if (!vehicles.node().IsSequence() || vehicles.size() == 0)
    vehicles.fail("must be a non-empty list of vehicles");
  std::set<int> ids;
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    const Field raw = vehicles.at(i);
    if (!raw.node().IsMap()) raw.fail("must be a mapping");
    const Field vehicle(raw.node(), raw.path(), &origin, raw.line(), defaults);
    VehicleConfig v = parse_vehicle(vehicle, gravity, environment);
    if (vehicle.has("sensors")) {
      scenario_detail::check_sensor_timing(vehicle.child("sensors"), v.sensors, s.dt,
                                           "lock-step: dt");
      scenario_detail::check_sensor_timing(vehicle.child("sensors"), v.sensors,
                                           s.realtime.control_dt, "real time: control_dt");
    }
    check_stable_steps(vehicle, v, {{s.dt, "dt"}, {s.realtime.physics_dt, "realtime.physics_dt"}});
    if (!ids.insert(v.id).second)
      vehicle["id"].fail("duplicate vehicle id " + std::to_string(v.id));
    s.vehicles.push_back(v);
  }
  if (top.has("stall_timeout")) s.stall_timeout = top.child("stall_timeout").positive();
  if (top.has("converge_within")) s.converge_within = top.child("converge_within").positive();
  if (top.has("fault_seed")) {
    const long seed = top.child("fault_seed").integer();
    if (seed < 0) top.child("fault_seed").fail("must be >= 0");
    s.fault_seed = static_cast<std::uint64_t>(seed);
  }
  if (top.has("faults")) s.faults = scenario_detail::parse_faults(top.child("faults"), ids);
  return s;
}
}  // namespace

Scenario load_scenario(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path.string() + ": cannot open scenario file");
  std::stringstream buf;
  buf << in.rdbuf();
  return parse_scenario(buf.str(), path.string());
}

}  // namespace quad
