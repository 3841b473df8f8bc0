// quad_plant: the plant role (quad/roles/plant_service.h) as a DDS process, for a set of
// vehicles. Reads actuator (per vehicle the strongest writer alive wins: owner_arbiter.h) and
// the recorders' progress; writes measurement, truth and their recording feeds (record_truth,
// record_measurement),
// plant_status (the failsafe's phase changes), and reports its links. It starts the loop: it
// waits until its endpoints have matched (--expect) and the other processes are ready
// (--expect-ready, startup.h), so that every sample of step 0 reaches its readers at once.
// What it decides lives in PlantService; this file wires it and keeps the clock.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "QuadPubSubTypes.h"
#include "quad/cli/cli.h"
#include "quad/dds/codec.h"
#include "quad/dds/topics.h"
#include "quad/roles/plant_service.h"
#include "quad/runtime/main_loop.h"
#include "quad/runtime/record_feed.h"
#include "quad/runtime/startup.h"
#include "quad/runtime/status.h"

using namespace quad;
using namespace quad::dds;

namespace {

// p50, p99 and max of the loop latencies [us], as a log line.
std::string latency_report(const roles::LatencyHistogram& h) {
  if (h.count() == 0) return "no samples";
  char buf[160];
  std::snprintf(buf, sizeof buf, "p50 %.0f us, p99 %.0f us, max %.0f us over %ld", h.quantile(0.5),
                h.quantile(0.99), h.max(), h.count());
  return buf;
}

// A vehicle's state for the status file: position, velocity, tilt and body rate.
nlohmann::json final_state(const RigidBodyState& x) {
  const auto v3 = [](const Vec3& v) { return nlohmann::json{v.x(), v.y(), v.z()}; };
  return {{"position_m", v3(x.p_W)},
          {"velocity_m_s", v3(x.v_W)},
          {"tilt_deg", tilt_deg(x.Q_WB)},
          {"rate_rad_s", x.w_B.norm()}};
}

std::string fixed_s(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", s);
  return buf;
}

std::chrono::microseconds micros(double s) {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::duration<double>(s));
}

// Real time: close the loop, then keep the physics clock.
struct RealtimeRun {
  bool finished = false;  // false: stopped
  long late_ticks = 0;    // physics steps started more than a step late
  double latest_ms = 0;   // the latest start of a physics step [ms late]
};
template <typename TakeCommands>
RealtimeRun run_realtime(Node& node, roles::PlantService& plant, const ServiceSetup& S,
                         TakeCommands&& take_commands) {
  // Close the loop before the clock starts: step 0 goes out every control period until every
  // vehicle's command for it is in (a reader that matched late gets a repeat), so no
  // controller runs against a plant that is not yet listening.
  const long long t_close = steady_ns();
  while (true) {
    take_commands();
    if (plant.loop_closed() || stop_requested()) break;
    if (steady_ns() - t_close > static_cast<long long>(S.match_timeout * 1e9))
      throw StartupIncomplete("start-up: no actuator command for step 0 after " +
                              std::to_string(S.match_timeout) + " s");
    plant.publish_all(node.clock().now_ns());
    node.flush_sets();
    node.wakeup().wait_for(micros(S.control_dt));
  }
  spdlog::info("loop closed after {:.3f} s; clock started",
               1e-9 * static_cast<double>(steady_ns() - t_close));
  const roles::RoleSetup R = role_setup(S);
  node.start_link_reports();  // not in the first physics step
  roles::TickClock ticks(steady_ns(), static_cast<long long>(R.realtime.physics_dt * 1e9));
  node.set_running(true);
  for (long k = 1; k <= S.last_step && !stop_requested(); ++k) {
    for (long i = 0; i < roles::physics_substeps(R); ++i) {
      ticks.advance();
      // Wait for the tick, taking commands the moment they arrive (their latency is measured
      // on arrival); they act from this tick on (zero-order hold).
      while (true) {
        take_commands();
        const long long now = steady_ns();
        if (now >= ticks.next()) {
          ticks.taken(now);
          break;
        }
        node.wakeup().wait_for(std::chrono::microseconds((ticks.next() - now) / 1000));
      }
      plant.physics_tick(steady_ns());
    }
    plant.publish_step(k, node.clock().now_ns());
    node.flush_sets();
    node.report_links();
  }
  const RealtimeRun r{!stop_requested(), ticks.overruns(),
                      1e-6 * static_cast<double>(ticks.worst_ns())};
  if (r.late_ticks > 0)
    spdlog::warn("{} physics step(s) started more than a step late (the latest by {:.1f} ms)",
                 r.late_ticks, r.latest_ms);
  return r;
}

// The final log lines and the status file (status.h).
void report(const roles::PlantService& plant, const Node& node, const ServiceOptions& opt,
            bool finished, bool lockstep, double wall, const std::string& status,
            const RealtimeRun& rt, const std::string& stall) {
  if (plant.deferred() > 0)
    spdlog::info("vehicles waited {} time(s) for the recorder", plant.deferred());
  spdlog::info(
      "state digest {:016x} (FNV-1a of every state published); rejected_commands={} "
      "failsafe_entries={} crashed_vehicles={}",
      plant.digest(), plant.rejected_commands(), plant.failsafe_entries(),
      plant.crashed_vehicles());
  spdlog::info("{} {} steps in {:.3f} s ({:.0f} steps/s); loop latency {}; status: {}",
               finished ? "finished" : "stopped", plant.steps(), wall,
               static_cast<double>(plant.steps()) / wall, latency_report(plant.latencies_us()),
               status);
  if (!lockstep)
    spdlog::info("loop latency outside the machine's stalls: {}",
                 latency_report(plant.latencies_outside_stalls_us()));
  nlohmann::json st = status_of(node, "plant", opt.name_or("plant"), finished);
  char digest[17];
  std::snprintf(digest, sizeof digest, "%016llx", static_cast<unsigned long long>(plant.digest()));
  st["digest"] = digest;
  st["steps"] = plant.steps();
  st["wall_s"] = wall;
  st["steps_per_s"] = static_cast<double>(plant.steps()) / wall;
  st["loop_latency"] = percentiles(plant.latencies_us());
  if (!lockstep)
    st["loop_latency_outside_stalls"] = percentiles(plant.latencies_outside_stalls_us());
  st["rejected_commands"] = plant.rejected_commands();
  st["failsafe_entries"] = plant.failsafe_entries();
  st["crashed_vehicles"] = plant.crashed_vehicles();
  st["crashes"] = plant.crashes();
  st["stall"] = stall.empty() ? nlohmann::json() : nlohmann::json(stall);
  st["recorder_waits"] = plant.deferred();
  st["recorders_dropped"] = plant.recorders_dropped();
  if (!lockstep) st["physics_ticks"] = {{"late", rt.late_ticks}, {"latest_ms", rt.latest_ms}};
  for (const auto& v : plant.vehicle_status())
    st["vehicles"].push_back({{"id", v.id},
                              {"step", v.step},
                              {"failsafe_entries", v.failsafe_entries},
                              {"failsafe_descents", v.failsafe_descents},
                              {"failsafe_exits", v.failsafe_exits},
                              {"first_failsafe_age_s", v.first_failsafe_age_s},
                              {"failsafe", to_string(v.failsafe)},
                              {"crashed", v.crashed},
                              {"done", v.done},
                              {"first_failsafe_tilt_deg", v.first_failsafe_tilt_deg},
                              {"rotors", v.rotors},
                              {"saturated_steps", v.saturated_steps},
                              {"final", final_state(v.state)}});
  write_status(opt.status, st);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "quad_plant: rigid-body quadrotor plant of eqs. (1)-(2) over DDS (measurement "
      "and truth from actuator)."};
  quad::cli::add_version(app);
  ServiceOptions opt;
  add_service_options(app, opt);
  int expect_ready = 0;
  app.add_option("--expect-ready", expect_ready,
                 "before step 0, wait until this many processes (services, monitors) have "
                 "announced on process_ready that all their endpoints matched")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  if (const auto rc = quad::cli::parse(app, argc, argv)) return *rc;
  return run_process("plant", [&] {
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
                        std::int64_t to_ns) { return node.stalled_between(from_ns, to_ns); }});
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
      node.set_running(true);
      plant.publish_all(node.clock().now_ns());
      node.flush_sets();  // step 0 of every vehicle, in one sample per topic (sample_set.h)
      // A stall: no vehicle stepped for the scenario's stall_timeout.
      long last_steps = -1;
      long long last_progress = steady_ns();
      finished = run_until_done(node, [&] {
        measurement.resend_to_new_readers();  // a reader that matched late gets the latest
        truth.resend_to_new_readers();
        take_commands();
        const double flow_s = 1e-9 * static_cast<double>(steady_ns() - t_run);
        progress.take_each([&](const quad_msgs::RecorderProgress& p) {
          plant.on_progress(p.monitor().to_string(), p.vehicle_id(), static_cast<long>(p.step()),
                            flow_s);
        });
        const bool done = plant.step(feed.matched(), flow_s, node.clock().now_ns());
        const long steps = plant.total_steps();
        const long long now = steady_ns();
        if (steps != last_steps) {
          last_steps = steps;
          last_progress = now;
        } else if (!done &&
                   now - last_progress > static_cast<long long>(S.scenario.stall_timeout * 1e9)) {
          stall = "the loop stalled: no step for " + fixed_s(S.scenario.stall_timeout) +
                  " s (stall_timeout): " + plant.waiting_for();
          return true;
        }
        return done;
      });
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
    if (!stall.empty()) {
      spdlog::error("{}", stall);
      return declare_exit(Exit::Failed);
    }
    // A crashed vehicle fails the run, as a diverged one fails the reference runner's.
    const auto crashes = plant.crashes();
    for (const auto& c : crashes) spdlog::error("{} (the run failed)", c);
    return declare_exit(crashes.empty() ? Exit::Ok : Exit::Failed);
  });
}
