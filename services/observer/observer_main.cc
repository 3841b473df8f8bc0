// quad_observer: the observer role (quad/roles/observer_service.h) as a DDS process, for a
// set of vehicles. Reads measurement and actuator, writes estimate and its recording feed
// (record_estimate), and reports its links. What it decides lives in ObserverService; this
// file only wires it to the node.
#include <spdlog/spdlog.h>

#include "QuadPubSubTypes.h"
#include "quad/cli/cli.h"
#include "quad/dds/codec.h"
#include "quad/dds/topics.h"
#include "quad/roles/observer_service.h"
#include "quad/runtime/main_loop.h"
#include "quad/runtime/record_feed.h"
#include "quad/runtime/startup.h"
#include "quad/runtime/status.h"

using namespace quad;
using namespace quad::dds;

int main(int argc, char** argv) {
  CLI::App app{
      "quad_observer: Luenberger observer of eq. (4) over DDS (estimate from "
      "measurement and actuator)."};
  quad::cli::add_version(app);
  ServiceOptions opt;
  add_service_options(app, opt);
  if (const auto rc = quad::cli::parse(app, argc, argv)) return *rc;
  return run_process("observer", [&] {
    const ServiceSetup S = load_setup(opt);
    Node node(node_options(opt, S, "observer"));
    if (S.mode == Mode::Realtime) node.watch_stalls(stall_threshold_s(S));  // stall_watch.h
    Startup startup(node, Startup::Role::Announces, opt.name_or("observer"), opt.status);
    auto measurement = node.reader<quad_msgs::Measurement, quad_msgs::MeasurementPubSubType>(
        topics::kMeasurement, profile(S.mode, "loop", false), S.deadline_s);
    // Fan-out order (startup.h): the actuator goes to the plants first, so this reader is
    // created once the plants are up.
    if (!startup.wait_matched(S, {topics::kMeasurement})) return declare_exit(Exit::Ok);
    auto actuator = node.reader<quad_msgs::Actuator, quad_msgs::ActuatorPubSubType>(
        topics::kActuator, profile(S.mode, "actuator", false), S.deadline_s);
    auto estimate = node.writer<quad_msgs::Estimate, quad_msgs::EstimatePubSubType>(
        topics::kEstimate, profile(S.mode, "loop", true), S.deadline_s);
    auto feed = RecordFeed<quad_msgs::Estimate, quad_msgs::EstimateBatch>::make<
        quad_msgs::EstimateBatchPubSubType>(node, topics::kRecordEstimate, S);

    roles::ObserverService service(role_setup(S), {[&](const roles::EstimateSample& e, bool fresh) {
                                                     const quad_msgs::Estimate m = to_message(e);
                                                     estimate.write(m);
                                                     if (fresh) feed.add(m);
                                                   },
                                                   log_event});
    spdlog::info("serving {} vehicle(s), {} mode, dt {} s", S.vehicles.size(),
                 S.mode == Mode::Lockstep ? "lock-step" : "real-time", S.control_dt);
    if (!startup.wait_matched(S)) return declare_exit(Exit::Ok);
    startup.announce();
    const bool finished = serve(node, service, estimate, [&] {
      // One arrival time per take (a set's samples came together).
      measurement.take_each([&, now = steady_ns()](const quad_msgs::Measurement& m) {
        service.on_measurement(measurement_sample(m), now);
      });
      actuator.take_each([&, now = steady_ns()](const quad_msgs::Actuator& a) {
        service.on_actuator(actuator_sample(a), now);
      });
    });
    nlohmann::json st =
        finish_role(node, service, feed, estimate, finished, "observer", opt,
                    "failsafe_thrust_entries=" + std::to_string(service.failsafe_entries()) + "; ");
    st["failsafe_thrust_entries"] = service.failsafe_entries();
    for (const auto& v : service.vehicle_status())
      st["vehicles"].push_back({{"id", v.id},
                                {"failsafe_thrust_entries", v.failsafe_entries},
                                {"joined_at_step", v.joined_at}});
    write_status(opt.status, st);
    return declare_exit(Exit::Ok);
  });
}
