#include "quad/roles/observer_service.h"

#include <algorithm>
#include <stdexcept>

#include "quad/plant/failsafe.h"
#include "text.h"

namespace quad::roles {

ObserverService::ObserverService(const RoleSetup& setup, Outputs out)
    : setup_(setup), out_(std::move(out)) {
  for (const VehicleConfig& c : setup_.vehicles) {
    RigidBodyParams nominal = c.plant;
    nominal.mass = c.observer.mass;
    nominal.gravity = c.observer.gravity;
    vehicles_.emplace(static_cast<unsigned>(c.id), Vehicle(c, nominal, setup_.control_dt));
  }
}

std::vector<ObserverService::VehicleStatus> ObserverService::vehicle_status() const {
  std::vector<VehicleStatus> out;
  for (const auto& [id, v] : vehicles_) out.push_back({id, v.failsafe_entries, v.joined_at});
  return out;
}

long ObserverService::failsafe_entries() const {
  long n = 0;
  for (const auto& [id, v] : vehicles_) n += v.failsafe_entries;
  return n;
}

void ObserverService::say(Event::Level level, const std::string& text) const {
  if (out_.event) out_.event({level, text});
}

// Real time: the thrust the plant applies now, as far as this process can tell: the last
// command, or, once that is older than the failsafe's timeout, the failsafe's thrust for the
// estimated state (the failsafe commands an acceleration, m (g + kv (vz_d - vz)) / b3.z with
// the plant's own mass; the observer knows only its nominal one).
double ObserverService::thrust_now(unsigned id, Vehicle& v, std::int64_t steady_ns) {
  if (setup_.lockstep() || !v.commanded) return v.last_thrust;
  const FailsafeConfig& fs = setup_.realtime.failsafe;
  const double age = seconds(steady_ns - v.last_actuator_ns);
  const FailsafePhase p = failsafe_phase(fs, age);
  if (p != v.failsafe) {
    if (v.failsafe == FailsafePhase::Off) {
      ++v.failsafe_entries;
      say(Event::Level::Warn, "vehicle " + std::to_string(id) + ": no thrust for " + fixed(age, 3) +
                                  " s: integrating with the plant failsafe's (" + to_string(p) +
                                  ")");
    }
    v.failsafe = p;
  }
  if (p == FailsafePhase::Off) return v.last_thrust;
  RigidBodyState x = v.meas.x;
  const ObserverState e = v.estimator.state();
  x.p_W = e.p_hat_W;
  x.v_W = e.v_hat_W;
  return failsafe_command(fs, v.nominal, x, p).thrust;
}

void ObserverService::advance(Vehicle& v, double thrust) {
  v.estimator.update(estimator_input(v.meas), thrust, setup_.control_dt);
  v.pending = false;
}

void ObserverService::publish(unsigned id, Vehicle& v, long k, const SensorReading& m) {
  v.meas = m;
  v.meas_step = k;
  v.pending = true;
  stepping_ |= k >= 1;
  v.last_out = {{id, k, static_cast<double>(k) * setup_.control_dt},
                v.estimator.output(estimator_input(m))};
  out_.estimate(v.last_out, true);
}

void ObserverService::mark_done(Vehicle& v, long k) {
  if (!v.done && k >= setup_.last_step) {
    v.done = true;
    ++done_;
  }
}

// Lock-step: the inbox in step order: measurement_k, then actuator_k, then k+1.
void ObserverService::run_inbox(unsigned id, Vehicle& v) {
  while (true) {
    if (!v.pending) {
      const SensorReading* m = v.early_meas.find(v.next);
      if (!m) return;
      const SensorReading reading = *m;
      v.early_meas.erase(v.next);
      publish(id, v, v.next, reading);
    }
    const double* a = v.early_thrust.find(v.next);
    if (!a) return;
    const double thrust = *a;
    v.early_thrust.erase(v.next);
    advance(v, thrust);
    mark_done(v, v.next);
    ++v.next;
  }
}

void ObserverService::check_order(unsigned id, const Vehicle& v, long k, const char* what) const {
  if (k > v.next + 1)
    throw std::runtime_error("vehicle " + std::to_string(id) + ": " + what + " step " +
                             std::to_string(k) + " while at step " + std::to_string(v.next));
}

void ObserverService::on_measurement(const MeasurementSample& m, std::int64_t steady_ns) {
  const unsigned id = m.stamp.vehicle_id;
  Vehicle* found = vehicles_.find(id);
  if (!found) return;
  Vehicle& v = *found;
  const long k = m.stamp.step;
  if (setup_.lockstep()) {
    if (k < v.next || (k == v.next && v.pending)) return;  // replayed
    check_order(id, v, k, "measurement");
    v.early_meas.put(k, SensorReading{m.x, m.fresh});
    run_inbox(id, v);
    return;
  }
  if (k < v.meas_step) return;  // old
  if (v.meas_step < 0 && k > 0) {
    // Joined a flight under way (started late, or restarted): start at the measured position,
    // at rest, rather than at the take-off point of the scenario.
    v.estimator.reset(ObserverState{m.x.p_W, Vec3::Zero()});
    v.joined_at = k;
    say(Event::Level::Info, "vehicle " + std::to_string(id) + ": joined at step " +
                                std::to_string(k) +
                                ": the observer starts at the measured position");
  }
  if (k == v.meas_step) {
    // The plant repeats step 0 until the loop is closed: answer each repeat with the same
    // estimate (even if this observer already advanced: its actuator sample may have reached
    // us but not the plant).
    out_.estimate(v.last_out, false);
    return;
  }
  // The state is at step meas_step + 1 once the held measurement was used (its actuator
  // came), at meas_step while it is pending: it must reach step k. (Counted from the state's
  // step: a lost measurement whose actuator had come must not leave the observer a step
  // behind for good.)
  if (v.meas_step >= 0) {
    const long gap = std::min<long>(k - v.meas_step, 100000);
    const long updates = v.pending ? gap : gap - 1;
    const EstimatorInput held = estimator_input(v.meas);
    for (long i = 0; i < updates; ++i)
      v.estimator.update(held, thrust_now(id, v, steady_ns), setup_.control_dt);
    v.pending = false;
  }
  publish(id, v, k, SensorReading{m.x, m.fresh});
}

void ObserverService::on_actuator(const ActuatorSample& a, std::int64_t steady_ns) {
  const unsigned id = a.stamp.vehicle_id;
  Vehicle* found = vehicles_.find(id);
  if (!found) return;
  Vehicle& v = *found;
  const long k = a.stamp.step;
  if (setup_.lockstep()) {
    if (k < v.next) return;  // replayed
    check_order(id, v, k, "actuator");
    v.early_thrust.put(k, a.thrust);
    run_inbox(id, v);
    return;
  }
  if (k == v.meas_step && v.pending) advance(v, a.thrust);
  v.last_thrust = a.thrust;
  v.last_actuator_ns = steady_ns;
  v.commanded = true;
  if (v.failsafe != FailsafePhase::Off) {
    say(Event::Level::Warn, "vehicle " + std::to_string(id) + ": thrust again at step " +
                                std::to_string(k) + ": the plant's failsafe is over");
    v.failsafe = FailsafePhase::Off;
  }
  mark_done(v, k);
}

}  // namespace quad::roles
