#include "plant_process.h"

#include <spdlog/spdlog.h>

#include <chrono>

#include "QuadPubSubTypes.h"
#include "plant_loop.h"
#include "plant_report.h"
#include "quad/dds/codec.h"
#include "quad/dds/topics.h"
#include "quad/roles/plant_service.h"
#include "quad/runtime/record_feed.h"
#include "quad/runtime/startup.h"
#include "quad/runtime/status.h"

namespace quad::dds {
namespace {

// The delay faults put on purpose on a vehicle's inner loop: the rules on its measurement to
// the attitude controller and its command to the plant, and the transport delay of both hops
// (the launcher gives every process the same). The rules are read again when they change.
class InjectedDelay {
 public:
  InjectedDelay(const FaultGate& gate, double transport_delay_s)
      : gate_(gate), transport_s_(2.0 * transport_delay_s) {}
  double delay_s(unsigned vehicle) {
    if (!gate_.active()) return transport_s_;
    if (const unsigned long c = gate_.changes(); c != seen_) {
      seen_ = c;
      rules_ = gate_.table().rules;
    }
    const int v = static_cast<int>(vehicle);
    return transport_s_ + injected_delay_bound_s(rules_, topics::kMeasurement, "attitude", v) +
           injected_delay_bound_s(rules_, topics::kActuator, "plant", v);
  }

 private:
  const FaultGate& gate_;
  double transport_s_;
  unsigned long seen_ = ~0UL;
  std::vector<FaultRule> rules_;
};

}  // namespace

int run_plant(const ServiceOptions& opt, int expect_ready) {
  const ServiceSetup S = load_setup(opt);
  const bool lockstep = S.mode == Mode::Lockstep;
  Node node(node_options(opt, S, "plant"));
  if (!lockstep) node.watch_stalls(stall_threshold_s(S));  // stall_watch.h
  Startup startup(node, Startup::Role::Waits, opt.name_or("plant"), opt.status);
  auto actuator = node.reader<quad_msgs::Actuator, quad_msgs::ActuatorPubSubType>(
      topics::kActuator, profile(S.mode, "actuator", false), S.deadline_s);
  auto measurement = node.writer<quad_msgs::Measurement, quad_msgs::MeasurementPubSubType>(
      topics::kMeasurement, profile(S.mode, "loop", true), S.deadline_s);
  auto truth = node.writer<quad_msgs::Truth, quad_msgs::TruthPubSubType>(
      topics::kTruth, profile(S.mode, "loop", true), S.deadline_s);
  auto feed =
      RecordFeed<quad_msgs::Truth, quad_msgs::TruthBatch>::make<quad_msgs::TruthBatchPubSubType>(
          node, topics::kRecordTruth, S);
  auto measurement_feed = RecordFeed<quad_msgs::Measurement, quad_msgs::MeasurementBatch>::make<
      quad_msgs::MeasurementBatchPubSubType>(node, topics::kRecordMeasurement, S);
  auto progress = node.reader<quad_msgs::RecorderProgress, quad_msgs::RecorderProgressPubSubType>(
      topics::kRecorderProgress, profile(S.mode, "config", false));
  auto plant_status = node.writer<quad_msgs::PlantStatus, quad_msgs::PlantStatusPubSubType>(
      topics::kPlantStatus, profile(S.mode, "config", true));

  InjectedDelay injected(node.faults(), opt.transport_delay);
  // The loop's sample first: truth goes only to the recorder, off the critical path.
  roles::PlantService plant(
      role_setup(S), kRecordWindow,
      {[&](const roles::MeasurementSample& m, const roles::TruthSample& t) {
         const quad_msgs::Measurement ms = to_measurement(m.stamp, m.x, m.fresh);
         measurement.write(ms);
         measurement_feed.add(ms);
         const quad_msgs::Truth tr = to_truth(t.stamp, t.x, t.plant);
         truth.write(tr);
         feed.add(tr);
       },
       [&](const roles::PlantStatusSample& st) {
         plant_status.write(to_message(st, node.clock().now_ns()));
       },
       log_event,
       lockstep ? roles::PlantService::StallQuery()
                : [&](std::int64_t from_ns,
                      std::int64_t to_ns) { return node.stalled_between(from_ns, to_ns); },
       [&](unsigned id) { return injected.delay_s(id); }});
  const auto take_commands = [&] {
    // One arrival time per take (a set's samples came together).
    actuator.take_each(
        [&, now = steady_ns(), wall = node.clock().now_ns()](const quad_msgs::Actuator& a) {
          plant.on_actuator(actuator_sample(a), now, wall);
        });
  };
  spdlog::info("serving {} vehicle(s); waiting for matches and {} ready process(es)",
               S.vehicles.size(), expect_ready);
  if (!startup.wait_matched(S) || !startup.wait_ready(expect_ready, S))
    return declare_exit(Exit::Ok);
  spdlog::info("matched; {} mode, {} steps of {} s", lockstep ? "lock-step" : "real-time",
               S.last_step, S.control_dt);
  const long long t_run = steady_ns();
  bool finished = false;
  std::string stall;  // lock-step: why the loop stalled
  RealtimeRun rt;
  if (lockstep) {
    finished = run_lockstep(
        node, plant, S, t_run,
        [&](double flow_s) {
          measurement.resend_to_new_readers();  // a reader that matched late gets the latest
          truth.resend_to_new_readers();
          take_commands();
          progress.take_each([&](const quad_msgs::RecorderProgress& p) {
            plant.on_progress(p.monitor().to_string(), p.vehicle_id(), static_cast<long>(p.step()),
                              flow_s);
          });
        },
        [&] { return feed.matched(); }, stall);
  } else {
    rt = run_realtime(node, plant, S, take_commands);
    finished = rt.finished;
  }
  node.set_running(false);
  // The loop's own time: from matched to the last step (not the wait for the others below).
  const double wall = 1e-9 * static_cast<double>(steady_ns() - t_run);
  const std::string status = node.status_report();  // before the others stop
  feed.finish(finished);
  measurement_feed.finish(finished);
  if (!lockstep) {  // in lock-step every sample was answered before the loop ended
    measurement.wait_for_acks(std::chrono::milliseconds(500));
    node.report_links(true);  // the final counts
  }
  if (!stall.empty()) finished = false;
  report(plant, node, opt, finished, lockstep, wall, status, rt, stall);
  if (!stall.empty() || !rt.behind.empty()) {
    spdlog::error("{}", stall.empty() ? rt.behind : stall);
    return declare_exit(Exit::Failed);
  }
  // A crashed vehicle fails the run, as a diverged one fails the reference runner's.
  const auto crashes = plant.crashes();
  for (const auto& c : crashes) spdlog::error("{} (the run failed)", c);
  return declare_exit(crashes.empty() ? Exit::Ok : Exit::Failed);
}

}  // namespace quad::dds
