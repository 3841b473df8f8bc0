// quad_attitude: the attitude-controller role (quad/roles/attitude_service.h) as a DDS
// process, for a set of vehicles. Reads measurement and attitude_setpoint, writes actuator
// (with this writer's ownership strength: 10, or 5 with --standby, a hot standby;
// owner_arbiter.h) and its recording feed (record_actuator), and reports its links. What it
// decides lives in AttitudeService; this file only wires it to the node.
#include <spdlog/spdlog.h>

#include <cstdint>

#include "QuadPubSubTypes.h"
#include "quad/cli/cli.h"
#include "quad/dds/codec.h"
#include "quad/dds/topics.h"
#include "quad/roles/attitude_service.h"
#include "quad/runtime/main_loop.h"
#include "quad/runtime/record_feed.h"
#include "quad/runtime/startup.h"
#include "quad/runtime/status.h"

using namespace quad;
using namespace quad::dds;

int main(int argc, char** argv) {
  CLI::App app{
      "quad_attitude: adaptive attitude (inner-loop) controller of eqs. (13)-(19) "
      "over DDS (actuator from measurement and attitude setpoint)."};
  quad::cli::add_version(app);
  ServiceOptions opt;
  add_service_options(app, opt);
  bool standby = false;
  app.add_flag("--standby", standby,
               "hot standby (real time): write actuator with the lower ownership strength of the "
               "*_standby profiles, so the plant follows this controller only while the primary "
               "is not alive; it runs its own adaptation on the same inputs meanwhile");
  if (const auto rc = quad::cli::parse(app, argc, argv)) return *rc;
  return run_process("attitude", [&] {
    const ServiceSetup S = load_setup(opt);
    if (standby && S.mode == Mode::Lockstep)
      throw ConfigError("--standby needs real time (a lock-step loop has no failover to do)");
    Node node(node_options(opt, S, "attitude"));
    if (S.mode == Mode::Realtime) node.watch_stalls(stall_threshold_s(S));  // stall_watch.h
    Startup startup(node, Startup::Role::Announces, opt.name_or("attitude"), opt.status);
    auto setpoint = node.reader<quad_msgs::AttitudeSetpoint, quad_msgs::AttitudeSetpointPubSubType>(
        topics::kAttitudeSetpoint, profile(S.mode, "loop", false), S.deadline_s);
    const std::string role = standby ? "_standby" : "";
    auto actuator = node.writer<quad_msgs::Actuator, quad_msgs::ActuatorPubSubType>(
        topics::kActuator, profile(S.mode, "actuator" + role, true), S.deadline_s);
    auto feed = RecordFeed<quad_msgs::Actuator, quad_msgs::ActuatorBatch>::make<
        quad_msgs::ActuatorBatchPubSubType>(node, topics::kRecordActuator, S,
                                            "record_actuator" + role);
    // Readers follow the strongest writer alive: the strength is the profile's.
    const auto strength =
        static_cast<std::uint32_t>(actuator.raw()->get_qos().ownership_strength().value);
    if (standby)
      spdlog::info(
          "hot standby (strength {}): the plant follows this controller while the primary is not "
          "alive",
          strength);
    // Fan-out order (startup.h): the measurement goes to the observers first, so this reader
    // is created once the actuator writer has matched every reader.
    if (!startup.wait_matched(S, {topics::kActuator})) return declare_exit(Exit::Ok);
    auto measurement = node.reader<quad_msgs::Measurement, quad_msgs::MeasurementPubSubType>(
        topics::kMeasurement, profile(S.mode, "loop", false), S.deadline_s);

    roles::AttitudeService service(role_setup(S), strength,
                                   {[&](const roles::ActuatorSample& a, bool fresh) {
                                      const quad_msgs::Actuator m = to_message(a);
                                      actuator.write(m);
                                      if (fresh) feed.add(m);
                                    },
                                    log_event});
    spdlog::info("serving {} vehicle(s), {} mode, dt {} s", S.vehicles.size(),
                 S.mode == Mode::Lockstep ? "lock-step" : "real-time", S.control_dt);
    if (!startup.wait_matched(S)) return declare_exit(Exit::Ok);
    startup.announce();
    const bool finished = serve(node, service, actuator, [&] {
      // One arrival time per take (a set's samples came together): a clock read per sample
      // was a measurable share of a step at 64 vehicles.
      measurement.take_each([&, now = steady_ns()](const quad_msgs::Measurement& m) {
        service.on_measurement(measurement_sample(m), now);
      });
      setpoint.take_each([&, now = steady_ns()](const quad_msgs::AttitudeSetpoint& sp) {
        service.on_setpoint(setpoint_sample(sp), now);
      });
    });
    nlohmann::json st =
        finish_role(node, service, feed, actuator, finished, "attitude", opt,
                    "stale_inputs_skipped=" + std::to_string(service.stale_skipped()) + "; ");
    st["standby"] = standby;
    st["stale_inputs_skipped"] = service.stale_skipped();
    st["held_setpoint_steps"] = service.held_setpoint();
    for (const auto& v : service.vehicle_status())
      st["vehicles"].push_back({{"id", v.id},
                                {"stale_inputs_skipped", v.stale_skipped},
                                {"stale_episodes", v.stale_episodes},
                                {"stale_longest_steps", v.stale_longest},
                                {"held_setpoint_steps", v.held_setpoint},
                                {"non_finite_held_back", v.non_finite}});
    write_status(opt.status, st);
    return declare_exit(Exit::Ok);
  });
}
