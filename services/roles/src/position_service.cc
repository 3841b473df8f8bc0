#include "quad/roles/position_service.h"

#include <stdexcept>

namespace quad::roles {

PositionService::PositionService(const RoleSetup& setup, Outputs out)
    : setup_(setup), out_(std::move(out)) {
  for (const VehicleConfig& c : setup_.vehicles)
    vehicles_.emplace(static_cast<unsigned>(c.id), Vehicle(c));
}

void PositionService::say(Event::Level level, const std::string& text) const {
  if (out_.event) out_.event({level, text});
}

std::vector<PositionService::VehicleStatus> PositionService::vehicle_status() const {
  std::vector<VehicleStatus> out;
  for (const auto& [id, v] : vehicles_) out.push_back({id, v.trajectory.has_value(), v.last});
  return out;
}

std::string PositionService::missing_missions() const {
  std::string missing;
  for (const auto& [id, v] : vehicles_)
    if (!v.trajectory) missing += (missing.empty() ? "" : ",") + std::to_string(id);
  return missing;
}

void PositionService::compute(Vehicle& v, const EstimateSample& e) {
  const long k = e.stamp.step;
  const double t = e.stamp.t;
  const double dt = control_step(setup_, k, v.last);
  const TrajectorySample ref = evaluate(*v.trajectory, t);
  const PositionOutput out = v.controller.update({e.estimate, ref}, dt);
  v.last_out = {{e.stamp.vehicle_id, k, t}, out, ref};
  out_.setpoint(v.last_out, true);
  v.last = k;
  v.next = k + 1;
  stepping_ |= k >= 1;
  if (!v.done && k >= setup_.last_step) {
    v.done = true;
    ++done_;
  }
}

void PositionService::on_mission(unsigned id, const std::optional<TrajectorySpec>& spec,
                                 unsigned kind) {
  Vehicle* found = vehicles_.find(id);
  if (!found) return;
  Vehicle& v = *found;
  if (!spec) {
    say(Event::Level::Error, "vehicle " + std::to_string(id) + ": mission rejected (unknown kind " +
                                 std::to_string(kind) + " or invalid numbers)");
    return;
  }
  if (!v.trajectory)
    say(Event::Level::Info, "vehicle " + std::to_string(id) + ": mission received");
  v.trajectory = spec;
  if (v.held) {
    const EstimateSample e = *v.held;
    v.held.reset();
    compute(v, e);
  }
}

void PositionService::on_estimate(const EstimateSample& e) {
  const unsigned id = e.stamp.vehicle_id;
  Vehicle* found = vehicles_.find(id);
  if (!found) return;
  Vehicle& v = *found;
  const long k = e.stamp.step;
  if (!setup_.lockstep() && k == v.last) {
    out_.setpoint(v.last_out, false);  // a repeated step 0 while the loop closes
    return;
  }
  if (k < v.next || (v.held && v.held->stamp.step == k)) return;
  if (setup_.lockstep() && k > v.next)
    throw std::runtime_error("vehicle " + std::to_string(id) + ": estimate step " +
                             std::to_string(k) + ", expected " + std::to_string(v.next));
  if (!v.trajectory) {
    v.held = e;  // no mission yet: keep the newest estimate
    return;
  }
  compute(v, e);
}

}  // namespace quad::roles
