#include "quad/monitor/fleet_scene.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>

namespace quad::monitor {

using json = nlohmann::json;

const char* to_string(VehicleState s) {
  switch (s) {
    case VehicleState::Flying:
      return "flying";
    case VehicleState::Failsafe:
      return "failsafe";
    case VehicleState::Crashed:
      return "crashed";
  }
  return "?";
}

namespace {

json stamp(std::uint64_t ns) {
  return {{"sec", ns / 1'000'000'000ULL}, {"nsec", ns % 1'000'000'000ULL}};
}
json vec(double x, double y, double z) { return {{"x", x}, {"y", y}, {"z", z}}; }
json vec(const Vec3& v) { return vec(v.x(), v.y(), v.z()); }
// A rotation about z by `yaw` [rad], as Foxglove's {x, y, z, w}.
json yawed(double yaw) {
  return {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(yaw / 2)}, {"w", std::cos(yaw / 2)}};
}
json pose(const json& position, const json& orientation) {
  return {{"position", position}, {"orientation", orientation}};
}
json rgba(double r, double g, double b, double a = 1.0) {
  return {{"r", r}, {"g", g}, {"b", b}, {"a", a}};
}
// The state's colour, `light` for the front rotors.
json colour(VehicleState s, bool light = false) {
  const double k = light ? 0.45 : 0.0;  // towards white
  const auto mix = [k](double c) { return c + (1.0 - c) * k; };
  switch (s) {
    case VehicleState::Failsafe:
      return rgba(mix(1.0), mix(0.62), mix(0.0));
    case VehicleState::Crashed:
      return rgba(mix(0.85), mix(0.1), mix(0.1));
    case VehicleState::Flying:
      break;
  }
  return rgba(mix(0.12), mix(0.47), mix(0.9));
}
bool finite(const Vec3& v) { return v.allFinite(); }

}  // namespace

// The two messages written per vehicle and frame are formatted here directly (a third of
// the cost of building them as nlohmann::json trees); the rare entities are trees.
namespace {

// `"name":value` and a comma unless last: for a double the shortest decimal that reads back
// as the same double (std::to_chars), null for one that is not finite (JSON has none).
void key(std::string& out, const char* name) {
  out += '"';
  out += name;
  out += "\":";
}
void field(std::string& out, const char* name, double v, bool last = false) {
  key(out, name);
  if (std::isfinite(v)) {
    char buf[32];
    out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
  } else {
    out += "null";
  }
  if (!last) out += ',';
}
void count_field(std::string& out, const char* name, unsigned long long v, bool last = false) {
  key(out, name);
  out += std::to_string(v);
  if (!last) out += ',';
}

}  // namespace

std::string frame_transform_json(unsigned id, std::uint64_t stamp_ns, const Vec3& p_W,
                                 const Quat& q_WB) {
  std::string out = R"({"timestamp":{)";
  count_field(out, "sec", stamp_ns / 1'000'000'000ULL);
  count_field(out, "nsec", stamp_ns % 1'000'000'000ULL, true);
  out += R"(},"parent_frame_id":"world","child_frame_id":"vehicle_)" + std::to_string(id);
  out += R"(","translation":{)";
  field(out, "x", p_W.x());
  field(out, "y", p_W.y());
  field(out, "z", p_W.z(), true);
  // q_WB is scalar first (eta, eps); Foxglove's quaternion is {x, y, z, w}, w the scalar.
  out += R"(},"rotation":{)";
  field(out, "x", q_WB.eps.x());
  field(out, "y", q_WB.eps.y());
  field(out, "z", q_WB.eps.z());
  field(out, "w", q_WB.eta, true);
  return out + "}}";
}

std::string sample_errors_json(unsigned id, long step, double t, double err_p, double err_p_obs,
                               double err_v_obs, double dq_eps) {
  std::string out = "{";
  count_field(out, "vehicle_id", id);
  count_field(out, "step", static_cast<unsigned long long>(step < 0 ? 0 : step));
  field(out, "t", t);
  field(out, "err_p", err_p);
  field(out, "err_p_obs", err_p_obs);
  field(out, "err_v_obs", err_v_obs);
  field(out, "dq_eps", dq_eps, true);
  return out + "}";
}

std::string vehicle_entities_json(unsigned id, std::uint64_t stamp_ns, double l, VehicleState state,
                                  const std::vector<Vec3>& reference) {
  const std::string name = "vehicle_" + std::to_string(id);
  const double a = l / std::sqrt(2.0);
  const json none = yawed(0.0);
  json cubes = json::array(), cylinders = json::array();
  // The hub, and the arms along the diagonals (rotor 3 to 4 and rotor 1 to 2).
  cubes.push_back({{"pose", pose(vec(0, 0, 0), none)},
                   {"size", vec(0.35 * l, 0.35 * l, 0.15 * l)},
                   {"color", colour(state)}});
  for (const double yaw : {M_PI / 4, -M_PI / 4})
    cubes.push_back({{"pose", pose(vec(0, 0, 0), yawed(yaw))},
                     {"size", vec(2.0 * l, 0.08 * l, 0.06 * l)},
                     {"color", colour(state)}});
  // Rotor discs at (+-a, +-a), a little above the arms; the front (x > 0) ones lighter.
  for (const double x : {a, -a})
    for (const double y : {a, -a})
      cylinders.push_back({{"pose", pose(vec(x, y, 0.06 * l), none)},
                           {"size", vec(0.8 * l, 0.8 * l, 0.02 * l)},
                           {"bottom_scale", 1.0},
                           {"top_scale", 1.0},
                           {"color", colour(state, x > 0)}});
  const json body = {{"timestamp", stamp(stamp_ns)},
                     {"frame_id", name},
                     {"id", name},
                     {"lifetime", {{"sec", 0}, {"nsec", 0}}},
                     {"frame_locked", true},
                     {"metadata", json::array({{{"key", "state"}, {"value", to_string(state)}}})},
                     {"arrows", json::array()},
                     {"cubes", cubes},
                     {"spheres", json::array()},
                     {"cylinders", cylinders},
                     {"lines", json::array()},
                     {"triangles", json::array()},
                     {"models", json::array()},
                     {"texts", json::array({{{"pose", pose(vec(0, 0, 0.5 * l), none)},
                                             {"billboard", true},
                                             {"font_size", 14.0},
                                             {"scale_invariant", true},
                                             {"color", rgba(1, 1, 1)},
                                             {"text", std::to_string(id)}}})}};
  json points = json::array();
  for (const Vec3& p : reference) points.push_back(vec(p));
  const json line = {{"timestamp", stamp(stamp_ns)},
                     {"frame_id", "world"},
                     {"id", name + "/reference"},
                     {"lifetime", {{"sec", 0}, {"nsec", 0}}},
                     {"frame_locked", false},
                     {"metadata", json::array()},
                     {"arrows", json::array()},
                     {"cubes", json::array()},
                     {"spheres", json::array()},
                     {"cylinders", json::array()},
                     {"triangles", json::array()},
                     {"models", json::array()},
                     {"lines", json::array({{{"type", 0},
                                             {"pose", pose(vec(0, 0, 0), none)},
                                             {"thickness", 2.0},
                                             {"scale_invariant", true},
                                             {"points", points},
                                             {"color", rgba(0.6, 0.6, 0.6, 0.8)},
                                             {"colors", json::array()},
                                             {"indices", json::array()}}})},
                     {"texts", json::array()}};
  return json{{"deletions", json::array()}, {"entities", json::array({body, line})}}.dump();
}

double next_frame_slot(double t, double period) {
  return (std::floor(t / period + 1e-9) + 1.0) * period - 1e-9;
}

void FleetScene::add_vehicle(unsigned id, const VehicleLook& look) {
  Vehicle v;
  v.look = look;
  const int n = std::max(2, p_.reference_points);
  for (int i = 0; i < n; ++i)
    v.reference.push_back(evaluate(look.trajectory, look.duration * i / (n - 1)).p_W);
  vehicles_[id] = std::move(v);
}

VehicleState FleetScene::state_of(const Vehicle& v) const {
  if (v.crashed) return VehicleState::Crashed;
  return v.failsafe ? VehicleState::Failsafe : VehicleState::Flying;
}

VehicleState FleetScene::state(unsigned id) const {
  const auto it = vehicles_.find(id);
  return it == vehicles_.end() ? VehicleState::Flying : state_of(it->second);
}

void FleetScene::redraw_if_changed(unsigned id, Vehicle& v, std::uint64_t stamp_ns,
                                   const Emit& emit) {
  const VehicleState now = state_of(v);
  if (v.drawn && now == v.drawn_as) return;
  emit({kSceneEntities, vehicle_entities_json(id, stamp_ns, v.look.arm_length, now, v.reference),
        "vehicle_" + std::to_string(id)});
  v.drawn = true;
  v.drawn_as = now;
}

void FleetScene::set_failsafe(unsigned id, bool on, std::uint64_t stamp_ns, const Emit& emit) {
  const auto it = vehicles_.find(id);
  if (it == vehicles_.end()) return;
  it->second.failsafe = on;
  if (it->second.drawn) redraw_if_changed(id, it->second, stamp_ns, emit);
}

void FleetScene::truth(unsigned id, double t, std::uint64_t stamp_ns, const Vec3& p_W,
                       const Vec3& v_W, const Quat& q_WB, const Emit& emit) {
  const auto it = vehicles_.find(id);
  if (it == vehicles_.end()) return;
  Vehicle& v = it->second;
  const bool ok = finite(p_W) && finite(v_W) && std::isfinite(q_WB.eta) && finite(q_WB.eps);
  // Frozen: moving at 1 mm/s or more moves p by far more than its rounding in one step (a
  // vehicle at rest, |v| ~ 1e-13 m/s, keeps p to the bit).
  const bool frozen = v.has_p && p_W == v.last_p && v_W.norm() >= 1e-3;
  const bool diverged = ok && (p_W - evaluate(v.look.trajectory, t).p_W).norm() > p_.diverged_err_p;
  if (!ok || frozen || diverged) v.crashed = true;  // for good: a crash is not undone
  v.last_p = p_W;
  v.has_p = true;
  redraw_if_changed(id, v, stamp_ns, emit);
  if (!ok || t < v.next_frame_t) return;
  emit({kSceneTransforms, frame_transform_json(id, stamp_ns, p_W, q_WB), ""});
  v.next_frame_t = next_frame_slot(t, p_.frame_period_s);
}

}  // namespace quad::monitor
