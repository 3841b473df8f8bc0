// quad_recorder: the recorder role (quad/monitor/recorder_service.h) as a DDS process, with
// the monitor's live views (terminal, web). It reads the loop topics in batches
// (record_<topic>: quad/runtime/record_feed.h; never a loop topic itself) and the run's control
// topics (recorder_setup.h), and writes, for a distributed run, the reference runner's
// per-vehicle CSV and summary JSON (so the two compare with cmp, and quad_figures renders
// both), <out>/run.mcap (every sample as it came, the control topics and the events:
// quad/monitor/mcap_recording.h) and <out>/events.jsonl (event_log.h); lock-step,
// recorder_progress for the plant's flow control.
#include <spdlog/spdlog.h>

#include <chrono>
#include <csignal>
#include <limits>
#include <map>
#include <memory>
#include <optional>

#include "QuadPubSubTypes.h"
#include "quad/cli/cli.h"
#include "quad/dds/codec.h"
#include "quad/dds/topics.h"
#include "quad/monitor/dashboard_json.h"
#include "quad/monitor/mcap_recording.h"
#include "quad/monitor/recorder_service.h"
#include "quad/monitor/recording.h"
#include "quad/roles/startup_gate.h"
#include "quad/runtime/main_loop.h"
#include "quad/runtime/record_feed.h"
#include "quad/runtime/startup.h"
#include "quad/runtime/status.h"
#include "recorder_setup.h"

using namespace quad;
using namespace quad::dds;
namespace fs = std::filesystem;

namespace {

// What the feeds did, for the status file.
struct FeedCounts {
  long renewed = 0;           // readers re-created on a stalled feed (lock-step)
  double first_truth_s = -1;  // the first truth after start-up [s]; -1: never
  long silence_notes = 0;     // warnings that nothing had come yet
};

// Closes the CSVs, writes summary.json (the reference runner's format) and the status file
// (status.h), and logs what was recorded.
void write_outputs(const monitor::RecorderService& recorder, const Node& node,
                   const ServiceSetup& S, const ServiceOptions& opt, const RecorderOptions& ro,
                   std::map<unsigned, std::unique_ptr<CsvWriter>>& csv, bool finished, double wall,
                   bool event_log_complete, const Snapshot& last, const FeedCounts& feeds) {
  const bool lockstep = S.mode == Mode::Lockstep;
  std::vector<VehicleSummary> summaries;
  for (const auto& [id, v] : recorder.vehicles()) {
    if (const auto w = csv.find(id); w != csv.end()) w->second->close();
    summaries.push_back({static_cast<int>(id), v.stats.summary(), v.first_written, v.last_written,
                         v.assembler.dropped(), v.done});
    if (v.assembler.skipped_at_start() > 0)
      spdlog::info(
          "vehicle {}: joined late: recording from step {} ({} older step(s) were no "
          "longer in every feed's history)",
          id, v.first_written, v.assembler.skipped_at_start());
    if (!v.done)
      spdlog::warn("vehicle {}: recorded up to step {} of {} ({})", id, v.last_written, S.last_step,
                   v.assembler.waiting_for());
  }
  write_summary(ro.out_dir / "summary.json",
                {S.scenario.name, lockstep ? "lockstep" : "realtime", S.control_dt, S.last_step,
                 wall, S.scenario.converge_within},
                summaries);
  spdlog::info(
      "{}: {} vehicle(s) complete, {} incomplete step(s) dropped, {:.2f} s; wrote {}; "
      "status: {}",
      finished ? "finished" : "stopped", recorder.vehicles_done(), recorder.dropped(), wall,
      ro.out_dir.string(), node.status_report());
  nlohmann::json st = status_of(node, "recorder", opt.name_or("recorder"), finished);
  st["vehicles_complete"] = recorder.vehicles_done();
  st["dropped_steps"] = recorder.dropped();
  st["wall_s"] = wall;
  st["event_log_complete"] = event_log_complete;
  st["feeds_renewed"] = feeds.renewed;  // readers re-created on a stalled feed (lock-step)
  // When the first truth came after start-up [s] (null: never), and the warnings that nothing
  // had come yet.
  st["first_truth_s"] =
      feeds.first_truth_s < 0.0 ? nlohmann::json() : nlohmann::json(feeds.first_truth_s);
  st["silence_warnings"] = feeds.silence_notes;
  st["fleet"] = fleet_json(last);  // what /api/fleet said last: errors, links, hosts
  for (const auto& [id, v] : recorder.vehicles())
    st["vehicles"].push_back({{"id", id},
                              {"first_step", v.first_written},
                              {"last_step", v.last_written},
                              {"complete", v.done},
                              {"dropped_steps", v.assembler.dropped()},
                              {"skipped_at_start", v.assembler.skipped_at_start()}});
  write_status(opt.status, st);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "quad_recorder: records a distributed run (per-vehicle CSV and summary.json, "
      "the reference runner's format)."};
  quad::cli::add_version(app);
  ServiceOptions opt;
  add_service_options(app, opt);
  RecorderOptions ro;
  add_recorder_options(app, ro);
  if (const auto rc = quad::cli::parse(app, argc, argv)) return *rc;
  // A file-size limit (RLIMIT_FSIZE) then shows as a failed write, as a full disk does,
  // instead of ending the process.
  std::signal(SIGXFSZ, SIG_IGN);
  return run_process("recorder", [&] {
    const ServiceSetup S = load_setup(opt);
    const bool lockstep = S.mode == Mode::Lockstep;
    std::error_code ec;
    fs::create_directories(ro.out_dir, ec);
    if (ec)
      throw ConfigError(ro.out_dir.string() + ": cannot create output folder: " + ec.message());
    const WallClock clock(opt.clock_offset);  // the node's too (node_options)
    EventLog events(ro.out_dir / "events.jsonl",
                    clock);  // outlives the node: DDS threads write to it
    // run.mcap's /events: from the first event on (the matches of start-up come before the
    // file opens); those of the node's shutdown come after it closes, in events.jsonl only.
    if (!ro.no_mcap) events.keep_lines();
    // Before the node: its DDS threads mark events on the dashboard's time axis from the start.
    LiveView live(ro.view, ro.view_fd, ro.period(), clock);
    events.set_listener(
        [&live](const std::string& topic, const std::string& e) { live.add_event(topic, e); });
    Node node(node_options(opt, S, "recorder"));
    if (!lockstep) node.watch_stalls(stall_threshold_s(S));  // stall_watch.h
    node.set_event_sink(
        [&](const std::string& topic, const std::string& e) { events.add(topic, e); });
    ControlFeeds control(node, S.mode);
    Startup startup(node, Startup::Role::Announces, opt.name_or("recorder"), opt.status);
    Source<quad_msgs::Estimate, quad_msgs::EstimateBatch, quad_msgs::EstimateBatchPubSubType>
        estimate(node, S.mode, topics::kRecordEstimate, "record");
    Source<quad_msgs::AttitudeSetpoint, quad_msgs::AttitudeSetpointBatch,
           quad_msgs::AttitudeSetpointBatchPubSubType>
        setpoint(node, S.mode, topics::kRecordAttitudeSetpoint, "record");
    Source<quad_msgs::Actuator, quad_msgs::ActuatorBatch, quad_msgs::ActuatorBatchPubSubType>
        actuator(node, S.mode, topics::kRecordActuator, "record_actuator");
    // Keyed by a name unique to the process: the plant waits for the slowest of the monitors.
    auto progress = node.writer<quad_msgs::RecorderProgress, quad_msgs::RecorderProgressPubSubType>(
        topics::kRecorderProgress, profile(S.mode, "config", true));
    Source<quad_msgs::Truth, quad_msgs::TruthBatch, quad_msgs::TruthBatchPubSubType> truth(
        node, S.mode, topics::kRecordTruth, "record");
    // The measurements go to run.mcap only (the CSV row has the truth).
    Source<quad_msgs::Measurement, quad_msgs::MeasurementBatch,
           quad_msgs::MeasurementBatchPubSubType>
        measurement(node, S.mode, topics::kRecordMeasurement, "record");

    if (!ro.deploy_path.empty()) live.set_hosts(hosts_of(ro.deploy_path, S));
    std::map<unsigned, std::unique_ptr<CsvWriter>> csv;
    for (const auto& v : S.vehicles) {
      live.expect_vehicle(v.id);
      if (!ro.no_csv)
        csv[v.id] = std::make_unique<CsvWriter>(
            ro.out_dir / ("vehicle_" + std::to_string(v.id) + ".csv"), ro.decimate);
    }
    // run.mcap: log time = simulation time in lock-step (the control topics and events at the
    // newest step's), the receive time on the wall clock in real time; publish time = the
    // sample's send stamp.
    std::optional<McapRecording> mcap;
    if (!ro.no_mcap) {
      mcap.emplace(ro.out_dir / "run.mcap",
                   mcap::WriterOptions{mcap::compression_of(ro.mcap_compression), 1024 * 1024, "",
                                       quad::cli::version()},
                   mcap::Metadata{{"scenario", S.scenario.name},
                                  {"mode", lockstep ? "lockstep" : "realtime"},
                                  {"dt", fmt::format("{}", S.control_dt)},
                                  {"log_time", lockstep ? "simulation time"
                                                        : "receive time (wall clock, ns)"}});
    }
    LinksCsvWriter links(ro.out_dir / "links.csv");  // links_csv.h
    double sim_t = 0.0;                              // the newest step's time seen [s]
    const auto log_time = [&](double t) -> std::uint64_t {
      return lockstep ? mcap_time(t) : static_cast<std::uint64_t>(clock.now_ns());
    };
    const auto record = [&](const auto& m) {
      if (!mcap || m.header().step() % static_cast<unsigned long long>(ro.decimate) != 0) return;
      const std::uint64_t at = log_time(m.header().t());
      const long long sent = m.header().send_time_ns();
      mcap->write(m, at, sent > 0 ? static_cast<std::uint64_t>(sent) : at);
    };
    const auto take_events = [&] {
      if (mcap)
        events.take_lines([&](const std::string& l) { mcap->write_event(l, log_time(sim_t)); });
    };
    const std::string me = monitor_id(opt.name_or("recorder"));
    monitor::RecorderService recorder(role_setup(S), ro.window, kRecordProgressEvery,
                                      {[&](unsigned id, const VehicleSample& s) {
                                         if (!ro.no_csv) csv.at(id)->write(s);
                                         live.add(static_cast<int>(id), s);
                                       },
                                       [&](unsigned id, long step) {
                                         quad_msgs::RecorderProgress p;
                                         p.monitor(me);
                                         p.vehicle_id(id);
                                         p.step(step);
                                         progress.write(p);
                                       }});
    // The dashboard's fault panel: commands to the launcher, as quadctl's (fault_desk.h).
    std::optional<FaultDesk> desk;
    if (ro.http_port > 0) desk.emplace(node, S.mode, me);
    const std::unique_ptr<DashboardServer> dashboard =
        start_dashboard(ro, live, desk ? &*desk : nullptr);
    spdlog::info("recording {} vehicle(s) into {}", S.vehicles.size(), ro.out_dir.string());

    // Every writer it records matched (startup.h): the plant may start, and waits for it.
    if (!startup.wait_matched(S)) return declare_exit(Exit::Ok);
    recorder.start();
    startup.announce();
    long long t_start = steady_ns();
    // A recorder that hears nothing says so after 5 s, and every 10 s after (a process started
    // by hand beside a run waits for it silently otherwise): when its first truth came, in the
    // status file.
    const long long t_listen = t_start;
    double first_truth_s = -1.0;  // after start-up [s]; -1: none yet
    long silence_notes = 0;
    roles::StartupGate silence(std::numeric_limits<double>::infinity());
    const auto note_silence = [&] {
      if (first_truth_s >= 0.0) return;
      const double waited = 1e-9 * static_cast<double>(steady_ns() - t_listen);
      if (silence.check("truth", waited) != roles::StartupGate::Verdict::Note) return;
      ++silence_notes;
      std::string why = truth.matched() == 0
                            ? "no writer of it matched: is a run flying on domain " +
                                  std::to_string(opt.domain) + " with run id '" + opt.run_id + "'?"
                            : std::to_string(truth.matched()) +
                                  " writer(s) matched, but none of their samples came";
      if (opt.udp_only && !opt.localhost_only)
        why +=
            " A run on this host is reached on UDP at 127.0.0.1 only: start this process "
            "with --localhost-only too.";
      spdlog::warn("nothing recorded after {:.0f} s: no sample on {} yet; {}", waited,
                   truth.topic(), why);
    };
    long long next_flush = 0;
    // Lock-step: a feed that holds a vehicle at one step for 1 s while newer steps come gets a
    // new reader (RecorderService::stalled_feeds); well within the plant's 3 s patience.
    long feeds_renewed = 0;
    const auto renew_stalled = [&] {
      const unsigned stalled = recorder.stalled_feeds(steady_ns(), 1'000'000'000LL);
      const auto renew = [&](auto& source, unsigned bit) {
        if (!(stalled & bit)) return;
        spdlog::warn(
            "{}: no sample for a step held up 1 s while newer steps came: its reader "
            "renewed",
            source.topic());
        source.renew(node);
        ++feeds_renewed;
      };
      using A = SampleAssembler;
      renew(truth, A::kTruth);
      renew(estimate, A::kEstimate);
      renew(setpoint, A::kSetpoint);
      renew(actuator, A::kActuator);
    };
    bool finished = false;
    try {
      finished = run_until_done(node, [&] {
        control.take(
            events, live,
            {mcap ? &*mcap : nullptr, &links, log_time(sim_t), sim_t, desk ? &*desk : nullptr});
        truth.take_each([&](const quad_msgs::Truth& tr) {
          if (first_truth_s < 0.0)
            first_truth_s = 1e-9 * static_cast<double>(steady_ns() - t_listen);
          if (!recorder.started()) t_start = steady_ns();
          sim_t = std::max(sim_t, tr.header().t());
          record(tr);
          recorder.on_truth({stamp_of(tr), from_truth(tr), plant_truth_of(tr)});
        });
        measurement.take_each([&](const quad_msgs::Measurement& m) { record(m); });
        estimate.take_each([&](const quad_msgs::Estimate& e) {
          record(e);
          recorder.on_estimate(estimate_sample(e));
        });
        setpoint.take_each([&](const quad_msgs::AttitudeSetpoint& sp) {
          record(sp);
          recorder.on_setpoint(setpoint_sample(sp));
        });
        actuator.take_each([&](const quad_msgs::Actuator& a) {
          record(a);
          recorder.on_actuator(actuator_sample(a));
        });
        const bool done = recorder.poll();
        if (steady_ns() >= next_flush) {  // lines out within CsvWriter::kFlushSeconds
          for (auto& [id, w] : csv) w->flush_if_due();
          links.flush_if_due();
          take_events();
          if (mcap) mcap->flush_if_due(steady_ns(), 1'000'000'000LL);  // chunks out within ~1 s
          renew_stalled();
          note_silence();
          next_flush = steady_ns() + 100'000'000;
        }
        live.render();
        return done;
      });
    } catch (const RecordingWriteError& e) {
      // A full disk: reported now, and the run ended (the launcher stops it on this status);
      // what was written is whole lines (recording.h).
      spdlog::error("{}: the recording stops here", e.what());
      return declare_exit(Exit::RecordingFailed);
    }
    live.render(true);
    log_host_links(live.snapshot());
    progress.wait_for_acks(std::chrono::milliseconds(2000));
    try {
      take_events();
      links.close();
      if (mcap) mcap->close();
    } catch (const RecordingWriteError& e) {
      spdlog::error("{}: the recording stops here", e.what());
      return declare_exit(Exit::RecordingFailed);
    }
    const double wall = 1e-9 * static_cast<double>(steady_ns() - t_start);
    write_outputs(recorder, node, S, opt, ro, csv, finished, wall, !events.failed(),
                  live.snapshot(), {feeds_renewed, first_truth_s, silence_notes});
    if (events.failed()) {
      spdlog::error("the event log could not be written completely");
      return declare_exit(Exit::Failed);
    }
    if (lockstep && !recorder.done()) {
      spdlog::error("lock-step recording incomplete: {} of {} vehicle(s) recorded to the end",
                    recorder.vehicles_done(), S.vehicles.size());
      return declare_exit(Exit::Failed);
    }
    return declare_exit(Exit::Ok);
  });
}
