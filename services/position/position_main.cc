// quad_position: the position-controller role (quad/roles/position_service.h) as a DDS
// process, for a set of vehicles. Reads estimate and mission (durable: a late joiner gets
// it), writes attitude_setpoint and its recording feed (record_attitude_setpoint), and
// reports its links. What it decides lives in PositionService; this file only wires it.
#include <spdlog/spdlog.h>

#include "QuadPubSubTypes.h"
#include "quad/cli/cli.h"
#include "quad/dds/codec.h"
#include "quad/dds/topics.h"
#include "quad/roles/position_service.h"
#include "quad/runtime/main_loop.h"
#include "quad/runtime/record_feed.h"
#include "quad/runtime/startup.h"
#include "quad/runtime/status.h"

using namespace quad;
using namespace quad::dds;

int main(int argc, char** argv) {
  CLI::App app{
      "quad_position: position (outer-loop) controller of eqs. (7)-(11) over DDS "
      "(attitude setpoint from estimate and mission)."};
  quad::cli::add_version(app);
  ServiceOptions opt;
  add_service_options(app, opt);
  if (const auto rc = quad::cli::parse(app, argc, argv)) return *rc;
  return run_process("position", [&] {
    const ServiceSetup S = load_setup(opt);
    Node node(node_options(opt, S, "position"));
    if (S.mode == Mode::Realtime) node.watch_stalls(stall_threshold_s(S));  // stall_watch.h
    Startup startup(node, Startup::Role::Announces, opt.name_or("position"), opt.status);
    auto estimate = node.reader<quad_msgs::Estimate, quad_msgs::EstimatePubSubType>(
        topics::kEstimate, profile(S.mode, "loop", false), S.deadline_s);
    auto mission = node.reader<quad_msgs::Mission, quad_msgs::MissionPubSubType>(
        topics::kMission, profile(S.mode, "config", false));
    auto setpoint = node.writer<quad_msgs::AttitudeSetpoint, quad_msgs::AttitudeSetpointPubSubType>(
        topics::kAttitudeSetpoint, profile(S.mode, "loop", true), S.deadline_s);
    auto feed = RecordFeed<quad_msgs::AttitudeSetpoint, quad_msgs::AttitudeSetpointBatch>::make<
        quad_msgs::AttitudeSetpointBatchPubSubType>(node, topics::kRecordAttitudeSetpoint, S);

    roles::PositionService service(role_setup(S),
                                   {[&](const roles::SetpointSample& sp, bool fresh) {
                                      const quad_msgs::AttitudeSetpoint m = to_message(sp);
                                      setpoint.write(m);
                                      if (fresh) feed.add(m);
                                    },
                                    log_event});
    const auto take_missions = [&] {
      mission.take_each([&](const quad_msgs::Mission& m) {
        service.on_mission(m.vehicle_id(), valid_mission(m), m.kind());
      });
    };
    spdlog::info("serving {} vehicle(s), {} mode, dt {} s; waiting for missions", S.vehicles.size(),
                 S.mode == Mode::Lockstep ? "lock-step" : "real-time", S.control_dt);
    // Every endpoint matched and every vehicle's mission in (startup.h: a durable sample
    // reaches a reader some tens of ms after the match), then tell the plant.
    if (!startup.wait_matched(S)) return declare_exit(Exit::Ok);
    if (!startup.wait_for("missions", S, [&] {
          take_missions();
          const std::string missing = service.missing_missions();
          return missing.empty() ? missing : "no valid mission for vehicle(s) " + missing;
        }))
      return declare_exit(Exit::Ok);
    startup.announce();
    const bool finished = serve(node, service, setpoint, [&] {
      take_missions();  // a new mission replaces the trajectory
      estimate.take_each(
          [&](const quad_msgs::Estimate& e) { service.on_estimate(estimate_sample(e)); });
    });
    nlohmann::json st = finish_role(node, service, feed, setpoint, finished, "position", opt);
    for (const auto& v : service.vehicle_status())
      st["vehicles"].push_back({{"id", v.id}, {"mission", v.mission}, {"last_step", v.last_step}});
    write_status(opt.status, st);
    return declare_exit(Exit::Ok);
  });
}
