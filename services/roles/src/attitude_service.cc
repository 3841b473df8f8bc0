#include "quad/roles/attitude_service.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "text.h"

namespace quad::roles {

AttitudeService::AttitudeService(const RoleSetup& setup, std::uint32_t strength, Outputs out)
    : setup_(setup),
      strength_(strength),
      out_(std::move(out)),
      stale_after_ns_(static_cast<std::int64_t>(setup.deadline_s * 1e9)) {
  for (const VehicleConfig& c : setup_.vehicles)
    vehicles_.emplace(static_cast<unsigned>(c.id), Vehicle(c));
}

void AttitudeService::say(Event::Level level, const std::string& text) const {
  if (out_.event) out_.event({level, text});
}

void AttitudeService::check_order(unsigned id, const Vehicle& v, long k, const char* what) const {
  if (setup_.lockstep() && k > v.next)
    throw std::runtime_error("vehicle " + std::to_string(id) + ": " + what + " step " +
                             std::to_string(k) + ", expected " + std::to_string(v.next));
}

void AttitudeService::compute(unsigned id, Vehicle& v, long k, std::int64_t steady_ns) {
  const bool meas_stale = steady_ns - v.meas_ns > stale_after_ns_;
  const bool sp_stale = steady_ns - v.sp_ns > stale_after_ns_;
  if (!setup_.lockstep() && v.last >= 0 && (meas_stale || sp_stale)) {
    if (!v.stale) {
      ++v.stale_episodes;
      say(Event::Level::Warn, "vehicle " + std::to_string(id) + ": " +
                                  (meas_stale ? "measurement" : "setpoint") +
                                  " silent for more than a deadline: stale input, no command "
                                  "until it is fresh");
    }
    v.stale = true;
    ++v.stale_skipped;
    v.stale_longest = std::max(v.stale_longest, v.stale_skipped);
    ++v.stale_total;
    ++stale_total_;
    return;
  }
  if (v.stale) {
    say(Event::Level::Warn, "vehicle " + std::to_string(id) + ": inputs fresh again at step " +
                                std::to_string(k) + " (" + std::to_string(v.stale_skipped) +
                                " stale step(s) skipped)");
    v.stale = false;
    v.stale_skipped = 0;
  }
  const double dt = control_step(setup_, k, v.last);
  const PositionOutput& sp = v.sp.setpoint;
  const AttitudeOutput out =
      v.controller->update({v.meas.Q_WB, v.meas.w_B, sp.Q_d, sp.w_d_B, sp.w_d_dot_B}, dt);
  v.last = k;
  v.next = k + 1;
  v.last_held = k != v.sp_step;
  if (v.last_held) {
    ++v.held_setpoint;
    ++held_total_;
  }
  if (!out.tau_B.allFinite() || !std::isfinite(sp.thrust)) {
    // Never send a non-finite command; say what came in, once per vehicle.
    if (!v.reported_non_finite) {
      const auto n = [](double x) { return fixed(x, 6); };
      say(Event::Level::Error,
          "vehicle " + std::to_string(id) + ": step " + std::to_string(k) +
              ": non-finite command not sent (thrust " + n(sp.thrust) + ", tau " +
              n(out.tau_B.x()) + " " + n(out.tau_B.y()) + " " + n(out.tau_B.z()) + "; q_d eta " +
              n(sp.Q_d.eta) + ", w_d " + n(sp.w_d_B.x()) + " " + n(sp.w_d_B.y()) + " " +
              n(sp.w_d_B.z()) + ", q eta " + n(v.meas.Q_WB.eta) + ", w " + n(v.meas.w_B.x()) + " " +
              n(v.meas.w_B.y()) + " " + n(v.meas.w_B.z()) + ", dt " + n(dt) + ")");
      v.reported_non_finite = true;
    }
    return;
  }
  v.last_out = {{id, k, v.sp.stamp.t}, sp.thrust, out, strength_};
  out_.actuator(v.last_out, true);
  stepping_ |= k >= 1;
  if (!v.done && k >= setup_.last_step) {
    v.done = true;
    ++done_;
  }
}

std::vector<AttitudeService::VehicleStatus> AttitudeService::vehicle_status() const {
  std::vector<VehicleStatus> out;
  for (const auto& [id, v] : vehicles_)
    out.push_back({id, v.stale_total, v.stale_episodes, v.stale_longest, v.held_setpoint,
                   v.reported_non_finite});
  return out;
}

void AttitudeService::on_measurement(const MeasurementSample& m, std::int64_t steady_ns) {
  const unsigned id = m.stamp.vehicle_id;
  Vehicle* found = vehicles_.find(id);
  if (!found) return;
  Vehicle& v = *found;
  const long k = m.stamp.step;
  if (k <= v.meas_step || k < v.next) return;
  check_order(id, v, k, "measurement");
  v.meas = m.x;
  v.meas_step = k;
  v.meas_ns = steady_ns;
  if (setup_.lockstep()) {
    if (v.sp_step == k) compute(id, v, k, steady_ns);
    return;
  }
  // Real time: a setpoint waiting for its first measurement is computed now (the setpoint of
  // step 0 may come first, and its repeats are ignored as old). Else, when the step before
  // this one was never computed (its setpoint lost or late), it is now, with this attitude and
  // the newest setpoint: the inner loop then needs only its own two links, not the outer
  // chain's three, for a command to reach the plant.
  if (v.sp_step >= 0 && v.last < v.sp_step)
    compute(id, v, v.sp_step, steady_ns);
  else if (v.last >= 0 && v.sp_step >= 0 && v.last < k - 1)
    compute(id, v, k - 1, steady_ns);
}

void AttitudeService::on_setpoint(const SetpointSample& sp, std::int64_t steady_ns) {
  const unsigned id = sp.stamp.vehicle_id;
  Vehicle* found = vehicles_.find(id);
  if (!found) return;
  Vehicle& v = *found;
  const long k = sp.stamp.step;
  if (!setup_.lockstep() && k == v.last && !v.last_held) {
    out_.actuator(v.last_out, false);  // a repeated step 0 while the loop closes
    return;
  }
  if (k <= v.sp_step) return;
  if (k < v.next) {
    // Real time: a setpoint that comes after its step was computed without it is still the
    // newest one, for the next step that must do without its own.
    if (!setup_.lockstep()) {
      v.sp = sp;
      v.sp_step = k;
      v.sp_ns = steady_ns;
    }
    return;
  }
  check_order(id, v, k, "setpoint");
  v.sp = sp;
  v.sp_step = k;
  v.sp_ns = steady_ns;
  if (setup_.lockstep() ? v.meas_step == k : v.meas_step >= 0) compute(id, v, k, steady_ns);
}

}  // namespace quad::roles
