#include "quad/roles/plant_service.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "quad/plant/crash.h"
#include "quad/plant/failsafe.h"
#include "text.h"

namespace quad::roles {
namespace {

constexpr std::uint64_t kFnvPrime = 1099511628211ULL;

// Folds a state's numbers, bit for bit, into an FNV-1a digest, a 64-bit word (a double's
// bits) at a time (13 multiplications a state, not 104): each step is a bijection of the
// digest, so a state that differs in any one word changes it.
void fold(std::uint64_t& h, const RigidBodyState& x) {
  const double v[13] = {x.p_W.x(), x.p_W.y(),  x.p_W.z(),      x.v_W.x(),      x.v_W.y(),
                        x.v_W.z(), x.Q_WB.eta, x.Q_WB.eps.x(), x.Q_WB.eps.y(), x.Q_WB.eps.z(),
                        x.w_B.x(), x.w_B.y(),  x.w_B.z()};
  std::uint64_t words[13];
  std::memcpy(words, v, sizeof v);
  for (std::uint64_t w : words) h = (h ^ w) * kFnvPrime;
}

std::string vehicle(unsigned id) { return "vehicle " + std::to_string(id); }

}  // namespace

long physics_substeps(const RoleSetup& s) {
  return std::lround(s.control_dt / s.realtime.physics_dt);
}

PlantService::PlantService(const RoleSetup& setup, long record_window, Outputs out)
    : setup_(setup),
      out_(std::move(out)),
      flow_(record_window, 3.0),
      keeping_(LoopKeeping::from(setup)) {
  const double dt = setup_.mode == Mode::Lockstep ? setup_.control_dt : setup_.realtime.physics_dt;
  for (const VehicleConfig& c : setup_.vehicles)
    vehicles_.emplace(static_cast<unsigned>(c.id), Vehicle(c, dt, setup_.control_dt));
}

void PlantService::say(Event::Level level, const std::string& text) const {
  if (out_.event) out_.event({level, text});
}

void PlantService::publish(unsigned id, Vehicle& v, std::int64_t wall_ns) {
  const Stamp s{id, v.k, static_cast<double>(v.k) * setup_.control_dt};
  v.sent_ns[static_cast<std::size_t>(v.k % 64)] = wall_ns;
  out_.publish({s, v.reading.x, v.reading.fresh},
               {s, v.x, {v.rotor_speeds, v.applied, v.env.wind_W}});
  fold(v.digest, v.x);
}

void PlantService::publish_all(std::int64_t wall_ns) {
  for (auto& [id, v] : vehicles_) publish(id, v, wall_ns);
}

void PlantService::integrate(unsigned id, Vehicle& v, const RigidBodyInput& u, double dt) {
  if (v.crashed) return;
  const PlantStep step = v.model.step({v.x, v.rotor_speeds, v.rotors_started}, {u.thrust, u.tau_B},
                                      dt, v.environment ? &v.env : nullptr);
  if (v.environment) v.env = v.environment->next();
  const std::string why = crash_reason(step.next.body);
  if (why.empty()) {
    v.x = step.next.body;
    v.rotor_speeds = step.next.rotor_speeds;
    v.rotors_started = step.next.rotors_started;
    v.applied = step.applied;
    v.saturated_steps += step.saturated ? 1 : 0;
    return;
  }
  // Crashed is done: its last plausible state is held and published no more in lock-step, and
  // the loop no longer waits for its commands; the run's verdict is the crash.
  v.crashed = true;
  v.crash = "at step " + std::to_string(v.k) + ": " + why;
  ++crashed_;
  if (!v.done) {
    v.done = true;
    ++done_;
  }
  say(Event::Level::Error, vehicle(id) + ": crashed at step " + std::to_string(v.k) + " (" + why +
                               "): its state is held from now on, the vehicle is done");
}

void PlantService::on_actuator(const ActuatorSample& a, std::int64_t steady_ns,
                               std::int64_t wall_ns) {
  const unsigned id = a.stamp.vehicle_id;
  Vehicle* found = vehicles_.find(id);
  if (!found) return;
  Vehicle& v = *found;
  const long k = a.stamp.step;
  if (k <= v.u_step || v.crashed) return;  // replayed or late; or for a vehicle that is done
  // Never a NaN in the state: a non-finite command is refused, the last good one held.
  if (!std::isfinite(a.thrust) || !a.output.tau_B.allFinite()) {
    if (rejected_++ == 0)
      say(Event::Level::Error, vehicle(id) + ": non-finite actuator command at step " +
                                   std::to_string(k) +
                                   " refused (holding the last good one; counted in "
                                   "rejected_commands)");
    return;
  }
  if (setup_.lockstep() && k != v.k)
    throw std::runtime_error(vehicle(id) + ": actuator step " + std::to_string(k) +
                             " at plant step " + std::to_string(v.k));
  // The measurement's wall time, while its slot holds it; whether the machine stalled on the
  // command's way (the loop latency's), or since its step came due (the loop keeping's: a
  // plant that stalled sends its measurements late, then catches its ticks up).
  const bool sent_known = v.k - k < 64;
  const std::int64_t sent_ns = sent_known ? v.sent_ns[static_cast<std::size_t>(k % 64)] : 0;
  const auto stalled = [&](std::int64_t from_ns) {
    return out_.machine_stalled && from_ns <= wall_ns && out_.machine_stalled(from_ns, wall_ns);
  };
  const bool way_stalled = sent_known && stalled(sent_ns);
  if (!setup_.lockstep()) {
    if (!behind_.empty()) return;  // the failsafe flies every vehicle now
    // It acts from the next tick on, which starts at ticks_ physics_dt.
    const double delay = static_cast<double>(ticks_) * setup_.realtime.physics_dt -
                         static_cast<double>(k) * setup_.control_dt;
    const double lateness = delay - (out_.injected_delay ? out_.injected_delay(id) : 0.0);
    // One older than the failsafe's timeout comes from a link or process that was silent
    // (frozen, cut): the failsafe's case, vehicle by vehicle, not the machine's pace. So do
    // the ones after such a silence until one is on time again (a restarted controller
    // catching up, a link's backlog draining).
    const double timeout = setup_.realtime.failsafe.timeout_s;
    if (v.commanded && seconds(steady_ns - v.last_command_ns) > timeout) v.catching_up = true;
    if (v.catching_up && lateness <= keeping_.params().bound_s) v.catching_up = false;
    if (lateness <= timeout && !v.catching_up) {
      const bool due_stalled =
          clock_start_ns_ && stalled(*clock_start_ns_ + std::llround(static_cast<double>(k) *
                                                                     setup_.control_dt * 1e9));
      keeping_.add(lateness, way_stalled || due_stalled);
    }
  }
  v.u = {a.thrust, a.output.tau_B};
  if (sent_known) {
    const double us = 1e-3 * static_cast<double>(wall_ns - sent_ns);
    latency_us_.add(us);
    if (!way_stalled) latency_calm_us_.add(us);
    if (us > 2000.0)
      say(Event::Level::Debug,
          vehicle(id) + ": step " + std::to_string(k) + " command after " + fixed(us, 0) + " us");
  }
  v.u_step = k;
  v.commanded = true;
  v.last_command_ns = steady_ns;
}

void PlantService::on_progress(const std::string& monitor, unsigned vehicle_id, long step,
                               double flow_s) {
  flow_.report(monitor, vehicle_id, step, flow_s);
}

bool PlantService::step(int monitors, double flow_s, std::int64_t wall_ns) {
  for (auto& [id, v] : vehicles_) {
    if (v.done || !v.commanded) continue;
    if (!flow_.may_step(id, v.k, monitors, flow_s)) {
      ++deferred_;
      continue;  // let the recorder catch up
    }
    v.commanded = false;
    if (v.k >= setup_.last_step) {  // the command of the last step is in: done
      v.done = true;
      ++done_;
      continue;
    }
    integrate(id, v, v.u, setup_.control_dt);
    if (v.crashed) continue;  // done at its step k, the last it published
    ++v.k;
    v.read();
    publish(id, v, wall_ns);
  }
  for (const std::string& e : flow_.take_events())
    say(Event::Level::Warn, "recording flow control: " + e);
  return done_ == vehicles_.size();
}

bool PlantService::loop_closed() const {
  for (const auto& [id, v] : vehicles_)
    if (!v.commanded) return false;
  return true;
}

void PlantService::physics_tick(std::int64_t steady_ns) {
  const FailsafeConfig& fs = setup_.realtime.failsafe;
  for (auto& [id, v] : vehicles_) {
    if (!v.commanded || v.crashed) continue;  // a crashed vehicle has no failsafe to flap
    // Fallen behind: the failsafe's phases from then on, as if the commands had stopped.
    const double age = behind_.empty() ? seconds(steady_ns - v.last_command_ns)
                                       : fs.timeout_s + static_cast<double>(ticks_ - behind_tick_) *
                                                            setup_.realtime.physics_dt;
    const FailsafePhase p = failsafe_phase(fs, age);
    if (p != v.failsafe) {
      if (v.failsafe == FailsafePhase::Off) {
        ++v.failsafe_entries;
        if (v.first_failsafe_age_s < 0) {
          v.first_failsafe_age_s = age;
          v.first_failsafe_tilt_deg = tilt_deg(v.x.Q_WB);
        }
        v.failsafe_since_ns = steady_ns;
        say(Event::Level::Warn,
            vehicle(id) + ": failsafe: " + to_string(p) +
                (behind_.empty() ? " (no fresh actuator command for " + fixed(age, 3) + " s)"
                                 : " (the loop could not keep real time)"));
      } else if (p == FailsafePhase::Off) {
        ++v.failsafe_exits;
        say(Event::Level::Warn, vehicle(id) + ": failsafe left after " +
                                    fixed(seconds(steady_ns - v.failsafe_since_ns), 3) +
                                    " s: fresh commands again");
      } else {
        say(Event::Level::Warn, vehicle(id) + ": failsafe: " + to_string(p));
      }
      if (p == FailsafePhase::Descend) ++v.failsafe_descents;
      v.failsafe = p;
      if (out_.status) out_.status({id, p, v.failsafe_entries, age});
    }
    integrate(id, v,
              p == FailsafePhase::Off ? v.u : failsafe_command(fs, v.model.body_params(), v.x, p),
              setup_.realtime.physics_dt);
  }
  ++ticks_;
}

void PlantService::publish_step(long k, std::int64_t wall_ns) {
  for (auto& [id, v] : vehicles_) {
    if (v.crashed) continue;  // done: its last state was published at its crash
    if (k != v.k) {
      v.k = k;
      v.read();
    }
    publish(id, v, wall_ns);
  }
  long flying = 0;  // the commands due in this period: one per vehicle flying
  for (const auto& [id, v] : vehicles_) flying += v.commanded && !v.crashed ? 1 : 0;
  if (keeping_.end_period(k, flying)) {
    behind_ = "could not keep real time " + keeping_.reason();
    // Within the first second: the fleet is too much for this machine from the start.
    if (static_cast<double>(k) * setup_.control_dt <= 1.0)
      behind_ += "; from the start: " + std::to_string(vehicles_.size()) + " vehicle(s) at " +
                 fixed(1.0 / setup_.control_dt, 0) +
                 " Hz are more than this machine flies in real time (fewer vehicles, a lower "
                 "control rate, or lock-step)";
    behind_step_ = k;
    behind_tick_ = ticks_;
    say(Event::Level::Error, behind_ + ": every vehicle goes into the failsafe");
  }
}

std::uint64_t PlantService::digest() const {
  std::uint64_t d = 1469598103934665603ULL;
  for (const auto& [id, v] : vehicles_)
    for (int i = 0; i < 8; ++i) d = (d ^ ((v.digest >> (8 * i)) & 0xff)) * kFnvPrime;
  return d;
}

long PlantService::steps() const {
  long steps = setup_.last_step;
  for (const auto& [id, v] : vehicles_) steps = std::min(steps, v.k);
  return steps;
}

std::vector<PlantService::VehicleStatus> PlantService::vehicle_status() const {
  std::vector<VehicleStatus> out;
  for (const auto& [id, v] : vehicles_)
    out.push_back({id, v.k, v.failsafe_entries, v.failsafe_descents, v.failsafe_exits,
                   v.first_failsafe_age_s, v.first_failsafe_tilt_deg, v.failsafe, v.crashed, v.done,
                   v.model.has_rotors(), v.saturated_steps, v.x});
  return out;
}

long PlantService::failsafe_entries() const {
  long n = 0;
  for (const auto& [id, v] : vehicles_) n += v.failsafe_entries;
  return n;
}

long PlantService::total_steps() const {
  long n = 0;
  for (const auto& [id, v] : vehicles_) n += v.k + (v.done ? 1 : 0);
  return n;
}

std::string PlantService::waiting_for() const {
  std::string commands, recorders;
  int n_commands = 0, n_recorders = 0;
  for (const auto& [id, v] : vehicles_) {
    if (v.done) continue;
    std::string& list = v.commanded ? recorders : commands;
    int& n = v.commanded ? n_recorders : n_commands;
    if (++n <= 8)
      list +=
          (list.empty() ? "" : ", ") + std::to_string(id) + " (step " + std::to_string(v.k) + ")";
  }
  std::string out;
  const auto more = [](int n) { return n > 8 ? " and " + std::to_string(n - 8) + " more" : ""; };
  if (n_commands > 0)
    out += "vehicle(s) " + commands + more(n_commands) +
           " wait for their actuator command (from the attitude controller)";
  if (n_recorders > 0)
    out += std::string(out.empty() ? "" : "; ") + "vehicle(s) " + recorders + more(n_recorders) +
           " wait for the recorders' progress (flow control)";
  return out.empty() ? "nothing (every vehicle is done)" : out;
}

std::vector<std::string> PlantService::crashes() const {
  std::vector<std::string> out;
  for (const auto& [id, v] : vehicles_)
    if (v.crashed) out.push_back("vehicle " + std::to_string(id) + " " + v.crash);
  return out;
}

}  // namespace quad::roles
