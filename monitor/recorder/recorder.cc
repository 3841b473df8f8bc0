#include "recorder.h"

#include <spdlog/spdlog.h>
#include <time.h>

#include <chrono>

#include "quad/cli/cli.h"
#include "quad/dds/codec.h"
#include "quad/dds/topics.h"
#include "quad/runtime/main_loop.h"
#include "quad/runtime/record_feed.h"

namespace quad {

using namespace quad::dds;
namespace fs = std::filesystem;

namespace {

// `dir`, created (with its parents); throws ConfigError.
const fs::path& made(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw ConfigError(dir.string() + ": cannot create output folder: " + ec.message());
  return dir;
}

std::optional<McapRecording> open_mcap(const RecorderOptions& ro, const ServiceSetup& S) {
  if (ro.no_mcap) return std::nullopt;
  const bool lockstep = S.mode == Mode::Lockstep;
  return std::optional<McapRecording>(
      std::in_place, ro.out_dir / "run.mcap",
      mcap::WriterOptions{mcap::compression_of(ro.mcap_compression), 1024 * 1024, "",
                          quad::cli::version()},
      mcap::Metadata{{"scenario", S.scenario.name},
                     {"mode", lockstep ? "lockstep" : "realtime"},
                     {"dt", fmt::format("{}", S.control_dt)},
                     {"log_time", lockstep ? "simulation time" : "receive time (wall clock, ns)"}});
}

constexpr long long kHousekeepingNs = 100'000'000;  // CSV lines out within kFlushSeconds
constexpr long long kStalledFeedNs = 1'000'000'000;
constexpr long long kMcapChunkAgeNs = 1'000'000'000;  // chunks out within ~1 s
constexpr long long kTakeTurnsNs = 50'000'000;        // the feeds' turns in one step, at most

// The node's options with its endpoints' status events sent to `log`, from the first match on.
dds::NodeOptions with_events(dds::NodeOptions o, EventLog& log) {
  o.events = [&log](const std::string& topic, const std::string& e) { log.add(topic, e); };
  return o;
}

// The CPU time this process used so far [s].
double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

Recorder::Recorder(const ServiceOptions& opt, const RecorderOptions& ro)
    : opt_(opt),
      ro_(ro),
      S_(load_setup(opt)),
      times_{S_.mode == Mode::Lockstep, ro.decimate},
      clock_(opt.clock_offset),
      // run.mcap's /events: from the first event on (the matches of start-up come before the
      // file opens); those of the node's shutdown come after it closes, in events.jsonl only.
      events_(made(ro.out_dir) / "events.jsonl", clock_, !ro.no_mcap,
              [this](const std::string& topic, const std::string& e) {
                live_.add_event(topic, e);  // constructed before the node, whose events come first
              }),
      live_(ro.view, ro.view_fd, ro.period(), clock_),
      node_(with_events(node_options(opt, S_, "recorder"), events_)),
      control_(node_, S_.mode),
      startup_(node_, Startup::Role::Announces, opt.name_or("recorder"), opt.status),
      estimate_(node_, S_.mode, topics::kRecordEstimate, "record"),
      setpoint_(node_, S_.mode, topics::kRecordAttitudeSetpoint, "record"),
      actuator_(node_, S_.mode, topics::kRecordActuator, "record_actuator"),
      // Keyed by a name unique to the process: the plant waits for the slowest monitor.
      progress_(node_.writer<quad_msgs::RecorderProgress, quad_msgs::RecorderProgressPubSubType>(
          topics::kRecorderProgress, profile(S_.mode, "config", true))),
      truth_(node_, S_.mode, topics::kRecordTruth, "record"),
      measurement_(node_, S_.mode, topics::kRecordMeasurement, "record"),
      mcap_(open_mcap(ro, S_)),
      links_(ro.out_dir / "links.csv"),
      me_(monitor_id(opt.name_or("recorder"))),
      recorder_(role_setup(S_), ro.window, kRecordProgressEvery,
                {[this](unsigned id, const VehicleSample& s) {
                   if (const auto w = csv_.find(id); w != csv_.end()) w->second->write(s);
                   live_.add(static_cast<int>(id), s);
                   if (scene_) scene_->sample(id, s, times_.log_time(s.t, clock_.now_ns()));
                 },
                 [this](unsigned id, long step) {
                   quad_msgs::RecorderProgress p;
                   p.monitor(me_);
                   p.vehicle_id(id);
                   p.step(step);
                   progress_.write(p);
                 }}),
      silence_(0),
      csv_at_end_(!ro.no_csv && csv_at_end(ro.csv, S_.vehicles.size(), !ro.no_mcap)) {
  if (ro.csv == "end" && ro.no_mcap)
    throw ConfigError("--csv end: the CSVs are written from run.mcap, which --no-mcap leaves out");
  if (S_.mode != Mode::Lockstep) node_.watch_stalls(stall_threshold_s(S_));  // stall_watch.h
  if (!ro.deploy_path.empty()) live_.set_hosts(hosts_of(ro.deploy_path, S_));
  for (const auto& v : S_.vehicles) {
    live_.expect_vehicle(v.id);
    if (!ro.no_csv && !csv_at_end_)
      csv_[v.id] = std::make_unique<CsvWriter>(
          ro.out_dir / ("vehicle_" + std::to_string(v.id) + ".csv"), ro.decimate);
  }
  // The dashboard's fault panel: commands to the launcher, as quadctl's (fault_desk.h).
  if (ro.http_port > 0) desk_.emplace(node_, S_.mode, me_);
  dashboard_ = start_dashboard(ro, live_, desk_ ? &*desk_ : nullptr);
  if (mcap_ && ro.scene_hz > 0) scene_.emplace(S_, ro.scene_hz, *mcap_);
  if (ro.foxglove_port > 0 && mcap_) {
    monitor::FoxgloveServer::Options fo;
    fo.bind = ro.foxglove_bind;
    fo.port = ro.foxglove_port;
    fo.simulated_time = S_.mode == Mode::Lockstep;
    fo.name = "quad-dds " + quad::cli::version() + ": " + S_.scenario.name;
    fo.session = opt.run_id;
    try {
      foxglove_ = std::make_unique<monitor::FoxgloveServer>(fo);
    } catch (const std::runtime_error& e) {
      throw ConfigError(e.what());
    }
    foxglove_tap_ = std::make_unique<FoxgloveTap>(*foxglove_, fo.simulated_time);
    mcap_->set_tap(foxglove_tap_.get());
    spdlog::info("Foxglove WebSocket server on ws://{}:{} (Open connection, Foxglove WebSocket)",
                 fo.bind, foxglove_->port());
    if (fo.bind != "127.0.0.1" && fo.bind != "::1")
      spdlog::warn(
          "the Foxglove server listens on {}: whoever reaches it sees the run (it has "
          "no authentication)",
          fo.bind);
  }
  spdlog::info("recording {} vehicle(s) into {}", S_.vehicles.size(), ro.out_dir.string());
}

template <class Msg>
void Recorder::record(const Msg& m, const std::vector<std::uint8_t>* cdr) {
  if (!mcap_ || !times_.records(m.header().step())) return;
  const std::uint64_t at = times_.log_time(m.header().t(), clock_.now_ns());
  mcap_->write(m, at, McapTimes::publish_time(m.header().send_time_ns(), at), cdr);
  if constexpr (std::is_same_v<Msg, quad_msgs::Truth>)
    if (scene_) scene_->truth(m, at);
}

void Recorder::take_events() {
  if (!mcap_) return;
  const std::uint64_t at = times_.log_time(sim_t_, clock_.now_ns());
  events_.take_lines([&](const std::string& l) { mcap_->write_event(l, at); });
}

void Recorder::renew_stalled() {
  const unsigned stalled = recorder_.stalled_feeds(steady_ns(), kStalledFeedNs);
  const auto renew = [&](auto& source, unsigned bit) {
    if (!(stalled & bit)) return;
    spdlog::warn("{}: no sample for a step held up 1 s while newer steps came: its reader renewed",
                 source.topic());
    source.renew(node_);
    ++feeds_.renewed;
  };
  using A = SampleAssembler;
  renew(truth_, A::kTruth);
  renew(estimate_, A::kEstimate);
  renew(setpoint_, A::kSetpoint);
  renew(actuator_, A::kActuator);
}

void Recorder::housekeep() {
  for (auto& [id, w] : csv_) w->flush_if_due();
  links_.flush_if_due();
  take_events();
  if (mcap_) mcap_->flush_if_due(steady_ns(), kMcapChunkAgeNs);
  renew_stalled();
  if (const auto quiet = silence_.check(steady_ns(), truth_.matched()))
    spdlog::warn("{}", quiet->message({truth_.topic(), opt_.domain, opt_.run_id,
                                       opt_.udp_only && !opt_.localhost_only}));
}

bool Recorder::step() {
  control_.take(events_, live_,
                {mcap_ ? &*mcap_ : nullptr, &links_, times_.log_time(sim_t_, clock_.now_ns()),
                 sim_t_, desk_ ? &*desk_ : nullptr, scene_ ? &*scene_ : nullptr});
  // The feeds in turns, a few batches each, until none has more (or 50 ms went by: then the
  // main loop comes back at once, after the live view and the housekeeping).
  const long long until = steady_ns() + kTakeTurnsNs;
  bool more = true;
  bool done = false;
  while (more && !done) {
    more = take_feeds();
    done = recorder_.poll();
    if (more && steady_ns() >= until) {
      node_.wakeup().notify();
      break;
    }
  }
  if (steady_ns() >= next_housekeeping_) {
    housekeep();
    next_housekeeping_ = steady_ns() + kHousekeepingNs;
  }
  live_.render();
  return done;
}

bool Recorder::take_feeds() {
  using Cdr = const std::vector<std::uint8_t>*;
  bool more = false;
  more |= truth_.take_each([&](const quad_msgs::Truth& tr, Cdr cdr) {
    silence_.on_truth(steady_ns());
    if (!recorder_.started()) t_start_ = steady_ns();
    sim_t_ = std::max(sim_t_, tr.header().t());
    record(tr, cdr);
    recorder_.on_truth({stamp_of(tr), from_truth(tr), plant_truth_of(tr)});
  });
  more |= measurement_.take_each([&](const quad_msgs::Measurement& m, Cdr cdr) { record(m, cdr); });
  more |= estimate_.take_each([&](const quad_msgs::Estimate& e, Cdr cdr) {
    record(e, cdr);
    recorder_.on_estimate(estimate_sample(e));
  });
  more |= setpoint_.take_each([&](const quad_msgs::AttitudeSetpoint& sp, Cdr cdr) {
    record(sp, cdr);
    recorder_.on_setpoint(setpoint_sample(sp));
  });
  more |= actuator_.take_each([&](const quad_msgs::Actuator& a, Cdr cdr) {
    record(a, cdr);
    recorder_.on_actuator(actuator_sample(a));
  });
  return more;
}

Exit Recorder::run() {
  // Every writer it records matched (startup.h): the plant may start, and waits for it.
  if (!startup_.wait_matched(S_)) return Exit::Ok;
  recorder_.start();
  startup_.announce();
  t_start_ = steady_ns();
  cpu_startup_s_ = process_cpu_s();
  silence_ = SilenceWatch(t_start_);
  bool finished = false;
  try {
    // On the main thread: the DDS receive threads only hand the batches over (endpoint.h).
    node_.dispatcher().keep_to_main_thread();
    finished = run_until_done(node_, [this] { return step(); });
    live_.render(true);
    log_host_links(live_.snapshot());
    progress_.wait_for_acks(std::chrono::milliseconds(2000));
    take_events();
    links_.close();
    if (mcap_) mcap_->close();
    const double recorded = process_cpu_s();
    cpu_recording_s_ = recorded - cpu_startup_s_;
    if (csv_at_end_) write_csv_from_mcap();
    cpu_csv_export_s_ = process_cpu_s() - recorded;
  } catch (const RecordingWriteError& e) {
    // A full disk: reported now, and the run ended (the launcher stops it on this status);
    // what was written is whole lines (recording.h).
    spdlog::error("{}: the recording stops here", e.what());
    return Exit::RecordingFailed;
  }
  return finish(finished);
}

}  // namespace quad
