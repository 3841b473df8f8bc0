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
      stale_after_ns_(static_cast<std::int64_t>(setup.deadline_s * 1e9)),
      sp_period_ns_(setup.lockstep() ? 0 : static_cast<std::int64_t>(setup.control_dt * 1e9)) {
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
  // Real time computes on the measurement, before its own step's setpoint comes: the newest
  // setpoint is then a period older than the measurement, which the rule allows for.
  const bool sp_stale = steady_ns - v.sp_ns > stale_after_ns_ + sp_period_ns_;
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
  if (k - v.sp_step > 1) {  // the previous step's setpoint never came
    ++v.held_setpoint;
    ++held_total_;
  }
  // The whole sample, as its readers' input guard checks it (theta_hat can overflow first).
  if (!out.tau_B.allFinite() || !out.theta_hat.allFinite() || !std::isfinite(sp.thrust)) {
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
  // Real time: a setpoint still waiting for a measurement is computed now (the setpoint of
  // step 0 comes after the measurement of step 0, and its repeats are ignored as old); else
  // this step, with the newest setpoint (the previous step's, or older if it was lost).
  if (v.sp_step >= 0 && v.last < v.sp_step)
    compute(id, v, v.sp_step, steady_ns);
  else if (v.sp_step >= 0 && v.last < k)
    compute(id, v, k, steady_ns);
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
    // Real time: a setpoint that comes after its step was computed (on the step's
    // measurement) is the newest one, for the steps to come.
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
