// quad_recorder: the monitor's recording process, with its live views (terminal, web). It
// records every loop topic and writes, for a distributed run, the same per-vehicle CSV and
// summary JSON as the reference runner (so the two compare with cmp, and quad_figures renders
// both).
//
// Inputs:  record_truth, record_estimate, record_attitude_setpoint, record_actuator: the loop
//          topics in batches (quad/dds/record_feed.h; it never reads a loop topic itself);
//          link_report (what the loop's readers see of their links: link_meter.h);
//          process_ready (who joined); faults (the faults in force, into the event log);
//          plant_status (the failsafe's phases: event log and live views).
// Outputs: <out>/vehicle_<id>.csv, <out>/summary.json, <out>/events.jsonl (event_log.h);
//          recorder_progress (lock-step flow control: the plant waits for it).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>

#include <spdlog/spdlog.h>

#include "QuadPubSubTypes.h"
#include "quad/dds/codec.h"
#include "quad/dds/fault_codec.h"
#include "quad/dds/main_loop.h"
#include "quad/dds/record_feed.h"
#include "quad/dds/startup.h"
#include "quad/dds/topics.h"
#include "quad/recording.h"
#include "quad/sample_assembler.h"
#include "event_log.h"
#include "deployment.h"
#include "live_view.h"
#include "quad/dashboard_server.h"

using namespace quad;
using namespace quad::dds;
namespace fs = std::filesystem;

namespace {

// One recorded topic: its batched feed, sample by sample.
template <typename Msg, typename Batch, typename BatchPubSub>
class Source {
 public:
  Source(Node& node, Mode mode, const std::string& feed_topic, const std::string& topic_class)
      : batches_(node.reader<Batch, BatchPubSub>(feed_topic, profile(mode, topic_class, false))) {}
  // Calls f on every sample that arrived, in order.
  template <typename F>
  void take_each(F&& f) {
    batches_.take_each([&](const Batch& b) {
      for (const Msg& m : b.samples()) f(m);
    });
  }

 private:
  Reader<Batch> batches_;
};

struct Vehicle {
  SampleAssembler assembler;
  std::unique_ptr<CsvWriter> csv;
  RunAccumulator stats;
  long first_written = -1;
  long last_written = -1;
  long last_reported = -1;
  bool done = false;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"quad_recorder: records a distributed run (per-vehicle CSV and summary.json, "
               "the reference runner's format)."};
  ServiceOptions opt;
  add_service_options(app, opt);
  fs::path out_dir;
  long decimate = 1;
  long window = 50;
  std::string view = "auto";
  int view_fd = 1;
  double view_period = 0.0;
  int http_port = 0;
  std::string http_bind = "127.0.0.1";
  fs::path deploy_path;
  app.add_option("-o,--out", out_dir, "output folder (created if missing)")->required();
  app.add_option("-d,--decimate", decimate, "keep every N-th step in the CSV")
      ->check(CLI::Range(1L, 1000000L))
      ->capture_default_str();
  app.add_option("--window", window,
                 "real time: give up a step once one this many steps newer is complete")
      ->check(CLI::Range(1L, 100000L))
      ->capture_default_str();
  app.add_option("--view", view,
                 "live view: table (refreshing, one row per vehicle), log (a line per period in "
                 "the log), none; auto: table when --view-fd is a terminal, else log")
      ->check(CLI::IsMember({"auto", "table", "log", "none"}))
      ->capture_default_str();
  app.add_option("--view-fd", view_fd, "file descriptor the table goes to (default 1, stdout)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--view-period", view_period,
                 "seconds between refreshes (default 0.2 for the table, 2 for log lines)")
      ->check(CLI::PositiveNumber);
  app.add_option("--http", http_port,
                 "serve the web dashboard on this TCP port (0: off); page, JSON endpoints "
                 "/api/fleet and /api/vehicles/<id>/series, server-sent events /events")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  app.add_option("--http-bind", http_bind,
                 "address the dashboard listens on (default localhost only; 0.0.0.0: all)")
      ->capture_default_str();
  app.add_option("--deploy", deploy_path,
                 "the run's deployment file: the monitor then reports the latency between hosts "
                 "and flags clock offsets (quad_launch --deploy sets it)");
  CLI11_PARSE(app, argc, argv);
  return run_process("recorder", [&] {
    const ServiceSetup S = load_setup(opt);
    const bool lockstep = S.mode == Mode::Lockstep;
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    if (ec) throw ConfigError(out_dir.string() + ": cannot create output folder: " + ec.message());
    EventLog events(out_dir / "events.jsonl");  // outlives the node: DDS threads write to it
    Node node(node_options(opt, S, "recorder"));
    if (S.mode == Mode::Realtime) node.watch_stalls(stall_threshold_s(S));  // stall_watch.h
    node.set_event_sink([&](const std::string& topic, const std::string& e) { events.add(topic, e); });
    // Processes announcing themselves (startup.h): who joined, and when.
    auto joined = node.reader<quad_msgs::ProcessReady, quad_msgs::ProcessReadyPubSubType>(
        topics::kProcessReady, profile(S.mode, "config", false));
    Startup startup(node, Startup::Role::Announces, opt.name_or("recorder"));
    auto fault_tables = node.reader<quad_msgs::FaultTable, quad_msgs::FaultTablePubSubType>(
        topics::kFaults, profile(S.mode, "config", false));
    auto plant_status = node.reader<quad_msgs::PlantStatus, quad_msgs::PlantStatusPubSubType>(
        topics::kPlantStatus, profile(S.mode, "config", false));
    auto link_reports = node.reader<quad_msgs::LinkReport, quad_msgs::LinkReportPubSubType>(
        topics::kLinkReport, profile(S.mode, "config", false));
    Source<quad_msgs::Estimate, quad_msgs::EstimateBatch, quad_msgs::EstimateBatchPubSubType>
        estimate(node, S.mode, topics::kRecordEstimate, "record");
    Source<quad_msgs::AttitudeSetpoint, quad_msgs::AttitudeSetpointBatch,
           quad_msgs::AttitudeSetpointBatchPubSubType>
        setpoint(node, S.mode, topics::kRecordAttitudeSetpoint, "record");
    Source<quad_msgs::Actuator, quad_msgs::ActuatorBatch, quad_msgs::ActuatorBatchPubSubType>
        actuator(node, S.mode, topics::kRecordActuator, "record_actuator");
    // Lock-step flow control (record_flow.h): this monitor's progress per vehicle, keyed by a
    // name unique to the process, so the plant waits for the slowest of several monitors.
    auto progress = node.writer<quad_msgs::RecorderProgress, quad_msgs::RecorderProgressPubSubType>(
        topics::kRecorderProgress, profile(S.mode, "config", true));
    const std::string monitor_id = [&] {
      char host[32] = {};
      ::gethostname(host, sizeof host - 1);
      return (opt.name_or("recorder") + "@" + host).substr(0, 48) + ":" + std::to_string(::getpid());
    }();
    const auto report_progress = [&](unsigned id, long step) {
      quad_msgs::RecorderProgress p;
      p.monitor(monitor_id);
      p.vehicle_id(id);
      p.step(step);
      progress.write(p);
    };
    Source<quad_msgs::Truth, quad_msgs::TruthBatch, quad_msgs::TruthBatchPubSubType> truth(
        node, S.mode, topics::kRecordTruth, "record");

    LiveView live(view, view_fd,
                  view_period > 0 ? view_period : (view == "log" || !::isatty(view_fd) ? 2.0 : 0.2));
    std::map<unsigned, Vehicle> vehicles;
    if (!deploy_path.empty()) {
      // Where each (role, vehicle) runs: the latency between hosts (host_links.h).
      std::map<std::pair<std::string, int>, std::string> host_of;
      std::vector<int> ids;
      for (const auto& v : S.scenario.vehicles) ids.push_back(v.id);
      try {
        const launch::Deployment d = launch::load_deployment(deploy_path);
        for (const auto& h : d.hosts)
          for (const auto& role : h.roles)
            if (role != "recorder")
              for (int id : launch::vehicle_ids(h.vehicles, ids, deploy_path.string() + ": " + h.name))
                host_of[{role, id}] = h.name;
      } catch (const launch::DeploymentError& e) {
        throw ConfigError(e.what());
      }
      live.set_hosts(std::move(host_of));
    }
    for (const auto& v : S.vehicles) {
      live.expect_vehicle(v.id);
      Vehicle& r = vehicles[v.id];
      r.assembler = SampleAssembler(lockstep ? 0 : window);
      r.csv = std::make_unique<CsvWriter>(out_dir / ("vehicle_" + std::to_string(v.id) + ".csv"),
                                          decimate);
    }
    std::unique_ptr<DashboardServer> dashboard;
    if (http_port > 0) {
      DashboardServer::Config dc;
      dc.bind = http_bind;
      dc.port = http_port;
      dc.web_dir = default_qos_file().parent_path() / "web";
      try {
        dashboard = std::make_unique<DashboardServer>(
            dc, DashboardServer::Source{[&] { return live.snapshot(); },
                                        [&](int id, double since) { return live.series(id, since); }});
        dashboard->start();
      } catch (const std::runtime_error& e) {
        throw ConfigError(e.what());
      }
      spdlog::info("dashboard on http://{}:{}/", http_bind, http_port);
    }
    spdlog::info("recording {} vehicle(s) into {}", vehicles.size(), out_dir.string());
    std::size_t done = 0;
    bool started = false;
    auto t_start = std::chrono::steady_clock::now();
    const auto find = [&](unsigned id) -> Vehicle* {
      auto it = vehicles.find(id);
      return it == vehicles.end() ? nullptr : &it->second;
    };

    // Handled on arrival: a batch of up to kRecordBatch steps per topic.
    // Every writer it records matched (startup.h): the plant may start.
    if (!startup.wait_matched(S)) return 0;
    // Matched, nothing recorded yet: the plant waits for this monitor from now on. Not before
    // its feeds matched: a monitor that cannot hear them yet (a secure handshake still under
    // way) must not hold the loop.
    if (lockstep)
      for (const auto& [id, v] : vehicles) report_progress(id, -1);
    startup.announce();
    const bool finished = run_until_done(node, [&] {
      joined.take_each([&](const quad_msgs::ProcessReady& r) {
        events.add(topics::kProcessReady, "process ready: " + r.name().to_string());
      });
      fault_tables.take_each([&](const quad_msgs::FaultTable& t) {
        events.add(topics::kFaults, "faults in force (version " + std::to_string(t.version()) +
                                        ", seed " + std::to_string(t.seed()) + "): " +
                                        describe(from_msg(t)));
      });
      plant_status.take_each([&](const quad_msgs::PlantStatus& p) {
        static const char* phases[] = {"off", "level", "descend"};
        const std::string phase = p.failsafe() < 3 ? phases[p.failsafe()] : "?";
        live.set_failsafe(static_cast<int>(p.vehicle_id()), phase, static_cast<long>(p.failsafe_entries()));
        char age[32];
        std::snprintf(age, sizeof age, "%.3f", p.command_age_s());
        events.add(topics::kPlantStatus, "vehicle " + std::to_string(p.vehicle_id()) + ": failsafe " +
                                             phase + " (last actuator command " + age + " s old; " +
                                             std::to_string(p.failsafe_entries()) + " so far)");
      });
      link_reports.take_each([&](const quad_msgs::LinkReport& r) {
        live.report_links(r, [&](const std::string& topic, const std::string& e) { events.add(topic, e); });
      });
      truth.take_each([&](const quad_msgs::Truth& tr) {
        if (Vehicle* v = find(tr.vehicle_id())) {
          if (!started) {
            started = true;
            t_start = std::chrono::steady_clock::now();
          }
          v->assembler.add_truth(static_cast<long>(tr.header().step()), tr.header().t(),
                                 from_truth(tr));
        }
      });
      estimate.take_each([&](const quad_msgs::Estimate& e) {
        if (Vehicle* v = find(e.vehicle_id()))
          v->assembler.add_estimate(static_cast<long>(e.header().step()), from_estimate(e));
      });
      setpoint.take_each([&](const quad_msgs::AttitudeSetpoint& sp) {
        if (Vehicle* v = find(sp.vehicle_id())) {
          TrajectorySample ref;
          const PositionOutput o = from_setpoint(sp, &ref);
          v->assembler.add_setpoint(static_cast<long>(sp.header().step()), o, ref);
        }
      });
      actuator.take_each([&](const quad_msgs::Actuator& a) {
        if (Vehicle* v = find(a.vehicle_id()))
          v->assembler.add_actuator(static_cast<long>(a.header().step()), from_actuator(a));
      });
      for (auto& [id, v] : vehicles) {
        for (const VehicleSample& s : v.assembler.pop_complete()) {
          v.csv->write(s);
          v.stats.add(s);
          live.add(static_cast<int>(id), s);
          if (v.first_written < 0) v.first_written = s.step;
          v.last_written = s.step;
        }
        if (lockstep && (v.last_written - v.last_reported >= kRecordProgressEvery ||
                         (v.last_written >= S.last_step && v.last_reported < S.last_step))) {
          report_progress(id, v.last_written);
          v.last_reported = v.last_written;
        }
        if (!v.done && v.last_written >= S.last_step) {
          v.done = true;
          ++done;
        }
      }
      live.render();
      return done == vehicles.size();
    });
    live.render(true);
    // Between hosts: what the loop's links measured, and the clock check (host_links.h).
    const Snapshot last = live.snapshot();
    for (const auto& h : last.hosts.latencies)
      if (h.from != h.to)
        spdlog::info("hosts: {} -> {}: latency p50 {:.0f} us (median of {} link(s))", h.from, h.to,
                     h.latency_p50_us, h.links);
    for (const auto& p : last.hosts.pairs) {
      if (p.both_ways)
        spdlog::log(p.clock_suspect ? spdlog::level::warn : spdlog::level::info,
                    "hosts: {} <-> {}: round trip {:.0f} us; clock of {} minus {}'s ~ {:.0f} us{}",
                    p.a, p.b, p.round_trip_us, p.b, p.a, p.offset_us,
                    p.clock_suspect ? ": clock offset suspected, one-way latencies are not meaningful" : "");
      else if (p.clock_suspect)
        spdlog::warn("hosts: {} <-> {}: a negative one-way latency: clock offset suspected", p.a, p.b);
    }
    progress.wait_for_acks(std::chrono::milliseconds(2000));
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    std::vector<VehicleSummary> summaries;
    long dropped = 0;
    for (auto& [id, v] : vehicles) {
      v.csv->close();
      summaries.push_back({static_cast<int>(id), v.stats.summary()});
      dropped += v.assembler.dropped();
      if (v.assembler.skipped_at_start() > 0)
        spdlog::info("vehicle {}: joined late: recording from step {} ({} older step(s) were no "
                     "longer in every feed's history)", id, v.first_written,
                     v.assembler.skipped_at_start());
      if (!v.done)
        spdlog::warn("vehicle {}: recorded up to step {} of {} ({})", id, v.last_written,
                     S.last_step, v.assembler.waiting_for());
    }
    write_summary(out_dir / "summary.json",
                  {S.scenario.name, lockstep ? "lockstep" : "realtime", S.control_dt, S.last_step,
                   wall},
                  summaries);
    spdlog::info("{}: {} vehicle(s) complete, {} incomplete step(s) dropped, {:.2f} s; wrote {}; "
                 "status: {}",
                 finished ? "finished" : "stopped", done, dropped, wall, out_dir.string(),
                 node.status_report());
    if (events.failed()) {
      spdlog::error("the event log could not be written completely");
      return 1;
    }
    if (lockstep && done < vehicles.size()) {
      spdlog::error("lock-step recording incomplete: {} of {} vehicle(s) recorded to the end",
                    done, vehicles.size());
      return 1;
    }
    return 0;
  });
}
