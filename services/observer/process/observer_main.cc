// quad_observer: the Luenberger observer of eq. (4) as a DDS service, for a set of vehicles.
//
// Inputs:  measurement (p, Q of step k), actuator (the thrust applied at step k).
// Outputs: estimate (p_hat, v_hat of step k and the derivative terms the position loop needs);
//          also record_estimate (the same in batches, for the monitor:
//          record_feed.h); link_report (what it saw of its inputs).
// Lock-step: estimate_k on measurement_k; advance to k+1 on actuator_k (vehicle_loop.h, steps
// 2 and 5). Samples come from two writers, so measurement_{k+1} may be taken before
// actuator_k: inputs wait in a per-vehicle inbox and are used in step order. Real time: the same on arrival; when an actuator sample is missing, the next
// measurement advances the state with the last thrust over the elapsed time; once the
// actuator link has been silent for realtime.failsafe.timeout, the plant flies the vehicle
// on its failsafe (quad/failsafe.h), and the thrust used is the failsafe law's, evaluated on
// the estimate: a stale thrust is not used past the point where the plant stops using it.
#include <algorithm>
#include <chrono>
#include <map>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "QuadPubSubTypes.h"
#include "quad/dds/codec.h"
#include "quad/dds/main_loop.h"
#include "quad/dds/record_feed.h"
#include "quad/dds/startup.h"
#include "quad/dds/topics.h"
#include "quad/failsafe.h"

using namespace quad;
using namespace quad::dds;

namespace {

struct Vehicle {
  explicit Vehicle(const Observer& o) : observer(o) {}
  Observer observer;
  long next = 0;                 // lock-step: the step expected next
  long meas_step = -1;           // step of the held measurement (-1: none)
  bool pending = false;          // held measurement not yet used to advance the state
  RigidBodyState meas;
  double last_thrust = 0.0;      // [N]
  // Real time: when the last thrust came (steady clock), and the failsafe's phase it implies.
  std::chrono::steady_clock::time_point last_actuator{};
  bool commanded = false;
  FailsafePhase failsafe = FailsafePhase::Off;
  long failsafe_entries = 0;
  bool done = false;
  quad_msgs::Estimate last_out;                // the latest estimate, repeated for a repeat
  std::map<long, RigidBodyState> early_meas;   // lock-step inbox, by step
  std::map<long, double> early_thrust;         // lock-step inbox, by step [N]
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"quad_observer: Luenberger observer of eq. (4) over DDS (estimate from "
               "measurement and actuator)."};
  ServiceOptions opt;
  add_service_options(app, opt);
  CLI11_PARSE(app, argc, argv);
  return run_process("observer", [&] {
    const ServiceSetup S = load_setup(opt);
    const double deadline = S.deadline_s;
    Node node(node_options(opt, S, "observer"));
    if (S.mode == Mode::Realtime) node.watch_stalls(stall_threshold_s(S));  // stall_watch.h
    Startup startup(node, Startup::Role::Announces, opt.name_or("observer"));
    auto measurement = node.reader<quad_msgs::Measurement, quad_msgs::MeasurementPubSubType>(
        topics::kMeasurement, profile(S.mode, "loop", false), deadline);
    // Fan-out order (startup.h): the actuator goes to the plants first, so this reader is
    // created once the plants are up (it then matches the attitude controller's writer after
    // the plants' readers did).
    if (!startup.wait_matched(S, {topics::kMeasurement})) return 0;
    auto actuator = node.reader<quad_msgs::Actuator, quad_msgs::ActuatorPubSubType>(
        topics::kActuator, profile(S.mode, "actuator", false), deadline);
    auto estimate = node.writer<quad_msgs::Estimate, quad_msgs::EstimatePubSubType>(
        topics::kEstimate, profile(S.mode, "loop", true), deadline);
    auto estimate_feed = RecordFeed<quad_msgs::Estimate, quad_msgs::EstimateBatch>::make<
        quad_msgs::EstimateBatchPubSubType>(node, topics::kRecordEstimate, S);

    std::map<unsigned, Vehicle> vehicles;
    for (const auto& v : S.vehicles)
      vehicles.emplace(v.id, Vehicle(Observer(v.observer, v.observer_initial)));
    std::size_t done = 0;
    bool stepping = false;  // a step >= 1 was handled
    const bool lockstep = S.mode == Mode::Lockstep;
    spdlog::info("serving {} vehicle(s), {} mode, dt {} s", vehicles.size(),
                 lockstep ? "lock-step" : "real-time", S.control_dt);

    // Real time: the thrust the plant applies now, as far as this process can tell: the last
    // command, or, once that is older than the failsafe's timeout, the failsafe's thrust for
    // the estimated state (with the observer's nominal mass: the failsafe commands an
    // acceleration, m (g + kv (vz_d - vz)) / b3.z with the plant's own mass).
    const FailsafeConfig& fs = S.scenario.realtime.failsafe;
    std::map<unsigned, RigidBodyParams> nominal;
    for (const auto& c : S.vehicles) {
      RigidBodyParams b = c.plant;
      b.mass = c.observer.mass;
      b.gravity = c.observer.gravity;
      nominal[static_cast<unsigned>(c.id)] = b;
    }
    const auto thrust_now = [&](unsigned id, Vehicle& v) {
      if (lockstep || !v.commanded) return v.last_thrust;
      const double age = std::chrono::duration<double>(std::chrono::steady_clock::now() - v.last_actuator).count();
      const FailsafePhase p = failsafe_phase(fs, age);
      if (p != v.failsafe) {
        if (v.failsafe == FailsafePhase::Off) {
          ++v.failsafe_entries;
          spdlog::warn("vehicle {}: no thrust for {:.3f} s: integrating with the plant failsafe's ({})",
                       id, age, to_string(p));
        }
        v.failsafe = p;
      }
      if (p == FailsafePhase::Off) return v.last_thrust;
      RigidBodyState x = v.meas;
      x.p_W = v.observer.state().p_hat_W;
      x.v_W = v.observer.state().v_hat_W;
      return failsafe_command(fs, nominal.at(id), x, p).thrust;
    };

    const auto advance = [&](Vehicle& v, double thrust, double dt) {
      v.observer.update(v.meas.p_W, rotation(v.meas.Q_WB), thrust, dt);
      v.pending = false;
    };

    const auto publish_estimate = [&](unsigned id, Vehicle& v, long k, const RigidBodyState& x) {
      v.meas = x;
      v.meas_step = k;
      v.pending = true;
      stepping |= k >= 1;
      v.last_out = to_estimate({id, k, static_cast<double>(k) * S.control_dt},
                               v.observer.output(x.p_W, rotation(x.Q_WB)));
      estimate.write(v.last_out);
      estimate_feed.add(v.last_out);
    };
    const auto mark_done = [&](Vehicle& v, long k) {
      if (!v.done && k >= S.last_step) {
        v.done = true;
        ++done;
      }
    };
    // Lock-step: use the inbox in step order: measurement_k, then actuator_k, then k+1.
    const auto run_inbox = [&](unsigned id, Vehicle& v) {
      while (true) {
        if (!v.pending) {
          auto m = v.early_meas.find(v.next);
          if (m == v.early_meas.end()) return;
          publish_estimate(id, v, v.next, m->second);
          v.early_meas.erase(m);
        }
        auto a = v.early_thrust.find(v.next);
        if (a == v.early_thrust.end()) return;
        advance(v, a->second, S.control_dt);
        v.early_thrust.erase(a);
        mark_done(v, v.next);
        ++v.next;
      }
    };
    const auto lockstep_guard = [&](unsigned id, const Vehicle& v, long k, const char* what) {
      if (k > v.next + 1)
        throw std::runtime_error("vehicle " + std::to_string(id) + ": " + what + " step " +
                                 std::to_string(k) + " while at step " + std::to_string(v.next));
    };

    // Every endpoint matched (startup.h), then tell the plant.
    if (!startup.wait_matched(S)) return 0;
    startup.announce();
    const bool finished = run_until_done(node, [&] {
      estimate.resend_to_new_readers();  // a reader that matched late gets the latest
      measurement.take_each([&](const quad_msgs::Measurement& m) {
        auto it = vehicles.find(m.vehicle_id());
        if (it == vehicles.end()) return;
        Vehicle& v = it->second;
        const long k = static_cast<long>(m.header().step());
        if (lockstep) {
          if (k < v.next || (k == v.next && v.pending)) return;  // replayed
          lockstep_guard(m.vehicle_id(), v, k, "measurement");
          v.early_meas.emplace(k, from_measurement(m));
          run_inbox(m.vehicle_id(), v);
        } else {
          if (k < v.meas_step) return;  // old
          if (v.meas_step < 0 && k > 0) {
            // Joined a flight under way (started late, or restarted): start at the measured
            // position, at rest, rather than at the take-off point of the scenario.
            for (const auto& c : S.vehicles)
              if (static_cast<unsigned>(c.id) == m.vehicle_id())
                v.observer = Observer(c.observer, ObserverState{Vec3(m.p_W()[0], m.p_W()[1], m.p_W()[2]),
                                                                Vec3::Zero()});
            spdlog::info("vehicle {}: joined at step {}: the observer starts at the measured position",
                         m.vehicle_id(), k);
          }
          if (k == v.meas_step) {
            // The plant repeats step 0 until the loop is closed: answer each repeat with the
            // same estimate (even if this observer already advanced: its actuator sample may
            // have reached us but not the plant).
            estimate.write(v.last_out);
            return;
          }
          // Missed steps (lost samples, a stalled process): advance one control period at a
          // time with the held measurement and thrust. One Euler step over the whole gap is
          // unstable beyond 2 / 10 s = 0.2 s with the Table 1 gains (error poles at -6 and
          // -10 1/s on z) and, on a loaded machine, turned the estimates to infinity.
          // The state is at step meas_step + 1 once the held measurement was used (its
          // actuator came), at meas_step while it is pending: it must reach step k. (Until
          // this was counted from the state's step, a lost measurement whose actuator had come
          // left the observer a step behind for good: 10 % loss on this link raised the RMS
          // error ninefold and 30 % diverged, fault sweep.)
          if (v.meas_step >= 0) {
            const long gap = std::min<long>(k - v.meas_step, 100000);
            const long updates = v.pending ? gap : gap - 1;
            for (long i = 0; i < updates; ++i)
              v.observer.update(v.meas.p_W, rotation(v.meas.Q_WB), thrust_now(m.vehicle_id(), v), S.control_dt);
            v.pending = false;
          }
          publish_estimate(m.vehicle_id(), v, k, from_measurement(m));
        }
      });
      actuator.take_each([&](const quad_msgs::Actuator& a) {
        auto it = vehicles.find(a.vehicle_id());
        if (it == vehicles.end()) return;
        Vehicle& v = it->second;
        const long k = static_cast<long>(a.header().step());
        if (lockstep) {
          if (k < v.next) return;  // replayed
          lockstep_guard(a.vehicle_id(), v, k, "actuator");
          v.early_thrust.emplace(k, a.thrust());
          run_inbox(a.vehicle_id(), v);
        } else {
          if (k == v.meas_step && v.pending) advance(v, a.thrust(), S.control_dt);
          v.last_thrust = a.thrust();
          v.last_actuator = std::chrono::steady_clock::now();
          v.commanded = true;
          if (v.failsafe != FailsafePhase::Off) {
            spdlog::warn("vehicle {}: thrust again at step {}: the plant's failsafe is over", a.vehicle_id(), k);
            v.failsafe = FailsafePhase::Off;
          }
          mark_done(v, k);
        }
      });
      // Deadline misses count from step 1 (the loop is closed) until this process is done.
      node.set_running(stepping && done < vehicles.size());
      return done == vehicles.size();
    });
    estimate_feed.finish(finished);
    estimate.wait_for_acks(std::chrono::milliseconds(2000));
    long failsafe_entries = 0;
    for (const auto& [id, v] : vehicles) failsafe_entries += v.failsafe_entries;
    spdlog::info("{} ({} vehicle(s) done); failsafe_thrust_entries={}; status: {}",
                 finished ? "finished" : "stopped", done, failsafe_entries, node.status_report());
    return 0;
  });
}
