// quad_attitude: the adaptive attitude (inner-loop) controller, eqs. (13)-(19), as a DDS
// service.
//
// Inputs:  measurement (Q, w of step k), attitude_setpoint (of step k).
// Outputs: actuator (T, tau, theta_hat of step k, and this writer's ownership strength from
//          its profile: 10; 5 with --standby, a hot standby; owner_arbiter.h); also
//          record_actuator (the same in batches, for the monitor: record_feed.h);
//          link_report (what it saw of its inputs).
// Lock-step: actuator_k once both inputs of step k are in. Real time: on each setpoint, with
// the newest measurement, unless one of the two links has been silent for more than a deadline
// (a stale input: no command, and the plant's failsafe takes over).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>

#include <spdlog/spdlog.h>

#include "QuadPubSubTypes.h"
#include "quad/dds/codec.h"
#include "quad/dds/main_loop.h"
#include "quad/dds/record_feed.h"
#include "quad/dds/startup.h"
#include "quad/dds/topics.h"

using namespace quad;
using namespace quad::dds;

namespace {

struct Vehicle {
  explicit Vehicle(const AttitudeController& c) : controller(c) {}
  AttitudeController controller;
  long meas_step = -1, sp_step = -1;
  RigidBodyState meas;
  quad_msgs::AttitudeSetpoint sp;
  long next = 0;   // lock-step: step expected next
  long last = -1;  // last step computed
  quad_msgs::Actuator last_out;  // its command, repeated for a repeated setpoint
  bool done = false;
  bool reported_non_finite = false;
  bool stale = false;    // real time: an input silent for more than a deadline; not acted on
  long stale_skipped = 0;
  std::chrono::steady_clock::time_point meas_at{}, sp_at{};  // arrival of the latest ones
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"quad_attitude: adaptive attitude (inner-loop) controller of eqs. (13)-(19) "
               "over DDS (actuator from measurement and attitude setpoint)."};
  ServiceOptions opt;
  add_service_options(app, opt);
  bool standby = false;
  app.add_flag("--standby", standby,
               "hot standby (real time): write actuator with the lower ownership strength of the "
               "*_standby profiles, so the plant follows this controller only while the primary "
               "is not alive; it runs its own adaptation on the same inputs meanwhile");
  CLI11_PARSE(app, argc, argv);
  return run_process("attitude", [&] {
    const ServiceSetup S = load_setup(opt);
    const double deadline = S.deadline_s;
    Node node(node_options(opt, S, "attitude"));
    if (S.mode == Mode::Realtime) node.watch_stalls(stall_threshold_s(S));  // stall_watch.h
    Startup startup(node, Startup::Role::Announces, opt.name_or("attitude"));
    auto setpoint = node.reader<quad_msgs::AttitudeSetpoint, quad_msgs::AttitudeSetpointPubSubType>(
        topics::kAttitudeSetpoint, profile(S.mode, "loop", false), deadline);
    if (standby && S.mode == Mode::Lockstep)
      throw ConfigError("--standby needs real time (a lock-step loop has no failover to do)");
    const std::string role = standby ? "_standby" : "";
    auto actuator = node.writer<quad_msgs::Actuator, quad_msgs::ActuatorPubSubType>(
        topics::kActuator, profile(S.mode, "actuator" + role, true), deadline);
    auto actuator_feed = RecordFeed<quad_msgs::Actuator, quad_msgs::ActuatorBatch>::make<
        quad_msgs::ActuatorBatchPubSubType>(node, topics::kRecordActuator, S, "record_actuator" + role);
    // Readers follow the strongest writer alive (owner_arbiter.h): the strength is the
    // profile's, stamped in every command.
    const auto strength = static_cast<std::uint32_t>(actuator.raw()->get_qos().ownership_strength().value);
    if (standby) spdlog::info("hot standby (strength {}): the plant follows this controller while the primary is not alive", strength);
    // Fan-out order (startup.h): the measurement goes to the observers first (the critical
    // path; here it is needed only when the setpoint comes), so this reader is created once
    // the actuator writer has matched every reader, which is after the plants started and
    // their measurement writers matched the observers.
    if (!startup.wait_matched(S, {topics::kActuator})) return 0;
    auto measurement = node.reader<quad_msgs::Measurement, quad_msgs::MeasurementPubSubType>(
        topics::kMeasurement, profile(S.mode, "loop", false), deadline);

    std::map<unsigned, Vehicle> vehicles;
    for (const auto& v : S.vehicles)
      vehicles.emplace(v.id, Vehicle(AttitudeController(v.attitude, v.attitude_initial)));
    const bool lockstep = S.mode == Mode::Lockstep;
    std::size_t done = 0;
    bool stepping = false;  // a step >= 1 was handled
    spdlog::info("serving {} vehicle(s), {} mode, dt {} s", vehicles.size(),
                 lockstep ? "lock-step" : "real-time", S.control_dt);

    // Real time: an input whose link has been silent for more than a deadline (dead, not
    // merely late: a delayed link still delivers at the full rate) is not combined with the
    // other one: no command then, so that the plant's failsafe takes over rather than a
    // command computed on old data.
    const auto stale_after = std::chrono::duration<double>(S.deadline_s);
    long stale_total = 0;
    const auto compute = [&](unsigned id, Vehicle& v) {
      const long k = v.sp_step;
      const auto now = std::chrono::steady_clock::now();
      if (!lockstep && v.last >= 0 && (now - v.meas_at > stale_after || now - v.sp_at > stale_after)) {
        if (!v.stale)
          spdlog::warn("vehicle {}: {} silent for more than a deadline: stale input, no command "
                       "until it is fresh", id, now - v.meas_at > stale_after ? "measurement" : "setpoint");
        v.stale = true;
        ++v.stale_skipped;
        ++stale_total;
        return;
      }
      if (v.stale) {
        spdlog::warn("vehicle {}: inputs fresh again at step {} ({} stale step(s) skipped)", id, k,
                     v.stale_skipped);
        v.stale = false;
        v.stale_skipped = 0;
      }
      // Real time: the time since the last step, but at most a deadline (16 ms): a longer gap
      // (a stalled process) is not integrated in one forward-Euler step of the filters and
      // the adaptation, which would be unstable beyond a few hundred ms, on stale inputs.
      const double dt = (lockstep || v.last < 0)
                            ? S.control_dt
                            : std::min(static_cast<double>(k - v.last) * S.control_dt, S.deadline_s);
      const PositionOutput sp = from_setpoint(v.sp);
      const AttitudeOutput out = v.controller.update(
          {v.meas.Q_WB, v.meas.w_B, sp.Q_d, sp.w_d_B, sp.w_d_dot_B}, dt);
      if (!out.tau_B.allFinite() || !std::isfinite(sp.thrust)) {
        // Never send a non-finite command; say what came in, once per vehicle.
        if (!v.reported_non_finite)
          spdlog::error("vehicle {}: step {}: non-finite command not sent (thrust {}, tau {} {} {}; "
                        "q_d eta {}, w_d {} {} {}, w_d_dot {} {} {}, q eta {}, w {} {} {}, dt {})",
                        id, k, sp.thrust, out.tau_B.x(), out.tau_B.y(), out.tau_B.z(), sp.Q_d.eta,
                        sp.w_d_B.x(), sp.w_d_B.y(), sp.w_d_B.z(), sp.w_d_dot_B.x(),
                        sp.w_d_dot_B.y(), sp.w_d_dot_B.z(), v.meas.Q_WB.eta, v.meas.w_B.x(),
                        v.meas.w_B.y(), v.meas.w_B.z(), dt);
        v.reported_non_finite = true;
        v.last = k;
        v.next = k + 1;
        return;
      }
      v.last_out = to_actuator({id, k, v.sp.header().t()}, sp.thrust, out);
      v.last_out.strength(strength);
      actuator.write(v.last_out);
      actuator_feed.add(v.last_out);
      v.last = k;
      v.next = k + 1;
      stepping |= k >= 1;
      if (!v.done && k >= S.last_step) {
        v.done = true;
        ++done;
      }
    };
    const auto check_order = [&](unsigned id, const Vehicle& v, long k, const char* what) {
      if (lockstep && k > v.next)
        throw std::runtime_error("vehicle " + std::to_string(id) + ": " + what + " step " +
                                 std::to_string(k) + ", expected " + std::to_string(v.next));
    };

    // Every endpoint matched (startup.h), then tell the plant.
    if (!startup.wait_matched(S)) return 0;
    startup.announce();
    const bool finished = run_until_done(node, [&] {
      actuator.resend_to_new_readers();  // a reader that matched late gets the latest
      measurement.take_each([&](const quad_msgs::Measurement& m) {
        auto it = vehicles.find(m.vehicle_id());
        if (it == vehicles.end()) return;
        Vehicle& v = it->second;
        const long k = static_cast<long>(m.header().step());
        if (k <= v.meas_step || k < v.next) return;
        check_order(m.vehicle_id(), v, k, "measurement");
        v.meas = from_measurement(m);
        v.meas_step = k;
        v.meas_at = std::chrono::steady_clock::now();
        // A setpoint waiting for its first measurement is computed now (real time: the
        // setpoint of step 0 may come first, and its repeats are ignored as old).
        if (lockstep ? v.sp_step == k : (v.sp_step >= 0 && v.last < v.sp_step))
          compute(m.vehicle_id(), v);
      });
      setpoint.take_each([&](const quad_msgs::AttitudeSetpoint& sp) {
        auto it = vehicles.find(sp.vehicle_id());
        if (it == vehicles.end()) return;
        Vehicle& v = it->second;
        const long k = static_cast<long>(sp.header().step());
        if (!lockstep && k == v.last) {
          actuator.write(v.last_out);  // a repeated step 0 while the loop closes
          return;
        }
        if (k <= v.sp_step || k < v.next) return;
        check_order(sp.vehicle_id(), v, k, "setpoint");
        v.sp = sp;
        v.sp_step = k;
        v.sp_at = std::chrono::steady_clock::now();
        if (lockstep ? v.meas_step == k : v.meas_step >= 0) compute(sp.vehicle_id(), v);
      });
      // Deadline misses count from step 1 (the loop is closed) until this process is done.
      node.set_running(stepping && done < vehicles.size());
      return done == vehicles.size();
    });
    actuator_feed.finish(finished);
    actuator.wait_for_acks(std::chrono::milliseconds(2000));
    spdlog::info("{} ({} vehicle(s) done); stale_inputs_skipped={}; status: {}",
                 finished ? "finished" : "stopped", done, stale_total, node.status_report());
    return 0;
  });
}
