// quad_position: the position (outer-loop) controller, eqs. (7)-(11), as a DDS service.
//
// Inputs:  estimate (step k), mission (the vehicle's trajectory; by durability, so a late
//          joiner gets it).
// Outputs: attitude_setpoint (T, Q_d, w_d, w_d_dot, p_d, v_d of step k); also
//          record_attitude_setpoint (the same in batches, for the monitor: record_feed.h);
//          link_report (what it saw of its inputs).
// Parameters: the scenario's gains and limits; the trajectory comes from the mission topic.
#include <chrono>
#include <algorithm>
#include <map>
#include <optional>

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
  explicit Vehicle(const PositionController& c) : controller(c) {}
  PositionController controller;
  std::optional<TrajectorySpec> trajectory;      // from the mission topic
  std::optional<quad_msgs::Estimate> held;       // lock-step: waiting for the mission
  long next = 0;                                 // lock-step: step expected next
  long last = -1;                                // last step computed
  quad_msgs::AttitudeSetpoint last_out;          // its setpoint, repeated for a repeated input
  bool done = false;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"quad_position: position (outer-loop) controller of eqs. (7)-(11) over DDS "
               "(attitude setpoint from estimate and mission)."};
  ServiceOptions opt;
  add_service_options(app, opt);
  CLI11_PARSE(app, argc, argv);
  return run_process("position", [&] {
    const ServiceSetup S = load_setup(opt);
    const double deadline = S.deadline_s;
    Node node(node_options(opt, S, "position"));
    if (S.mode == Mode::Realtime) node.watch_stalls(stall_threshold_s(S));  // stall_watch.h
    Startup startup(node, Startup::Role::Announces, opt.name_or("position"));
    auto estimate = node.reader<quad_msgs::Estimate, quad_msgs::EstimatePubSubType>(
        topics::kEstimate, profile(S.mode, "loop", false), deadline);
    auto mission = node.reader<quad_msgs::Mission, quad_msgs::MissionPubSubType>(
        topics::kMission, profile(S.mode, "config", false));
    auto setpoint = node.writer<quad_msgs::AttitudeSetpoint, quad_msgs::AttitudeSetpointPubSubType>(
        topics::kAttitudeSetpoint, profile(S.mode, "loop", true), deadline);
    auto setpoint_feed =
        RecordFeed<quad_msgs::AttitudeSetpoint, quad_msgs::AttitudeSetpointBatch>::make<
            quad_msgs::AttitudeSetpointBatchPubSubType>(node, topics::kRecordAttitudeSetpoint, S);

    std::map<unsigned, Vehicle> vehicles;
    for (const auto& v : S.vehicles) vehicles.emplace(v.id, Vehicle(PositionController(v.position)));
    const bool lockstep = S.mode == Mode::Lockstep;
    std::size_t done = 0;
    bool stepping = false;  // a step >= 1 was handled
    spdlog::info("serving {} vehicle(s), {} mode, dt {} s; waiting for missions", vehicles.size(),
                 lockstep ? "lock-step" : "real-time", S.control_dt);

    const auto compute = [&](Vehicle& v, const quad_msgs::Estimate& e) {
      const long k = static_cast<long>(e.header().step());
      const double t = e.header().t();
      // Real time: the time since the last step, but at most a deadline (16 ms): a longer gap
      // (a stalled process) is not integrated in one forward-Euler step of the filters and
      // the adaptation, which would be unstable beyond a few hundred ms, on stale inputs.
      const double dt = (lockstep || v.last < 0)
                            ? S.control_dt
                            : std::min(static_cast<double>(k - v.last) * S.control_dt, S.deadline_s);
      const TrajectorySample ref = evaluate(*v.trajectory, t);
      const PositionOutput out = v.controller.update({from_estimate(e), ref}, dt);
      v.last_out = to_setpoint({e.vehicle_id(), k, t}, out, ref);
      setpoint.write(v.last_out);
      setpoint_feed.add(v.last_out);
      v.last = k;
      v.next = k + 1;
      stepping |= k >= 1;
      if (!v.done && k >= S.last_step) {
        v.done = true;
        ++done;
      }
    };

    const auto take_missions = [&] {
      mission.take_each([&](const quad_msgs::Mission& m) {
        auto it = vehicles.find(m.vehicle_id());
        if (it == vehicles.end()) return;
        const auto spec = valid_mission(m);
        if (!spec) {
          spdlog::error("vehicle {}: mission rejected (unknown kind {} or invalid numbers)",
                        m.vehicle_id(), m.kind());
          return;
        }
        if (!it->second.trajectory) spdlog::info("vehicle {}: mission received", m.vehicle_id());
        it->second.trajectory = spec;
        if (it->second.held) {
          const quad_msgs::Estimate e = *it->second.held;
          it->second.held.reset();
          compute(it->second, e);
        }
      });
    };

    // Every endpoint matched and every vehicle's mission in (startup.h: a durable sample
    // reaches a reader some tens of ms after the match), then tell the plant.
    if (!startup.wait_matched(S)) return 0;
    const auto t_mission = std::chrono::steady_clock::now();
    while (true) {
      take_missions();
      std::string missing;
      for (const auto& [id, v] : vehicles)
        if (!v.trajectory) missing += (missing.empty() ? "" : ",") + std::to_string(id);
      if (missing.empty()) break;
      if (stop_requested()) return 0;
      if (std::chrono::steady_clock::now() - t_mission > std::chrono::duration<double>(S.match_timeout))
        throw StartupIncomplete("start-up: no valid mission for vehicle(s) " + missing + " after " +
                                 std::to_string(S.match_timeout) + " s (--match-timeout)");
      node.wakeup().wait_for(std::chrono::milliseconds(5));
    }
    startup.announce();
    const bool finished = run_until_done(node, [&] {
      setpoint.resend_to_new_readers();  // a reader that matched late gets the latest
      take_missions();  // a new mission replaces the trajectory
      estimate.take_each([&](const quad_msgs::Estimate& e) {
        auto it = vehicles.find(e.vehicle_id());
        if (it == vehicles.end()) return;
        Vehicle& v = it->second;
        const long k = static_cast<long>(e.header().step());
        if (!lockstep && k == v.last) {
          setpoint.write(v.last_out);  // a repeated step 0 while the loop closes
          return;
        }
        if (k < v.next || (v.held && static_cast<long>(v.held->header().step()) == k)) return;
        if (lockstep && k > v.next)
          throw std::runtime_error("vehicle " + std::to_string(e.vehicle_id()) +
                                   ": estimate step " + std::to_string(k) + ", expected " +
                                   std::to_string(v.next));
        if (!v.trajectory) {
          v.held = e;  // no mission yet: keep the newest estimate
          return;
        }
        compute(v, e);
      });
      // Deadline misses count from step 1 (the loop is closed) until this process is done.
      node.set_running(stepping && done < vehicles.size());
      return done == vehicles.size();
    });
    setpoint_feed.finish(finished);
    setpoint.wait_for_acks(std::chrono::milliseconds(2000));
    spdlog::info("{} ({} vehicle(s) done); status: {}", finished ? "finished" : "stopped", done,
                 node.status_report());
    return 0;
  });
}
