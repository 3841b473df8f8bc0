#include "recorder_setup.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include "quad/cli/cli.h"
#include "quad/dds/codec.h"
#include "quad/dds/fault_codec.h"
#include "quad/dds/topics.h"
#include "quad/monitor/dashboard_token.h"
#include "quad/monitor/link_row.h"
#include "quad/scenario/deployment.h"

namespace quad {

double RecorderOptions::period() const {
  if (view_period > 0) return view_period;
  return view == "log" || !::isatty(view_fd) ? 2.0 : 0.2;
}

void add_recorder_options(CLI::App& app, RecorderOptions& o) {
  app.add_option("-o,--out", o.out_dir, "output folder (created if missing)")->required();
  app.add_option("-d,--decimate", o.decimate, "keep every N-th step in the CSV and the MCAP")
      ->check(CLI::Range(1L, 1000000L))
      ->capture_default_str();
  app.add_flag("--no-csv", o.no_csv, "write no vehicle_<id>.csv (quad_figures needs them)");
  cli::add_csv_option(app, o.csv);
  app.add_flag("--no-mcap", o.no_mcap, "write no run.mcap");
  app.add_option("--mcap-compression", o.mcap_compression, "run.mcap's chunks: zstd, lz4, none")
      ->check(CLI::IsMember({"zstd", "lz4", "none"}))
      ->capture_default_str();
  app.add_option("--window", o.window,
                 "real time: give up a step once one this many steps newer is complete")
      ->check(CLI::Range(1L, 100000L))
      ->capture_default_str();
  app.add_option("--view", o.view,
                 "live view: table (refreshing, one row per vehicle), log (a line per period in "
                 "the log), none; auto: table when --view-fd is a terminal, else log")
      ->check(CLI::IsMember({"auto", "table", "log", "none"}))
      ->capture_default_str();
  app.add_option("--view-fd", o.view_fd, "file descriptor the table goes to (default 1, stdout)")
      ->check(CLI::Range(0, 1048576))
      ->capture_default_str();
  app.add_option("--view-period", o.view_period,
                 "seconds between refreshes (default 0.2 for the table, 2 for log lines)")
      ->check(quad::cli::positive());
  app.add_option("--http", o.http_port,
                 "serve the web dashboard on this TCP port (0: off); page, JSON endpoints "
                 "/api/fleet, /api/vehicles/<id>/series and /api/faults (POST: with the token), "
                 "server-sent events /events")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  app.add_option("--http-token-file", o.http_token_file,
                 "the dashboard's write token (quad_launch makes it); default: a new one, "
                 "written to OUT/dashboard.token (mode 0600)");
  app.add_option("--http-bind", o.http_bind,
                 "address the dashboard listens on (default localhost only; 0.0.0.0: all)")
      ->check(cli::ip_address())
      ->capture_default_str();
  app.add_option(
      "--http-host", o.http_hosts,
      "a host name the page may be reached by (besides IP addresses, localhost and this machine's "
      "name; any other Host header is refused, against DNS rebinding); repeatable");
  app.add_option("--foxglove", o.foxglove_port,
                 "serve the run to Foxglove Studio or Lichtblick on this TCP port (Foxglove "
                 "WebSocket protocol v1: run.mcap's channels, live; 0: off)")
      ->check(CLI::Range(0, 65535))
      ->excludes("--no-mcap")
      ->capture_default_str();
  app.add_option("--foxglove-bind", o.foxglove_bind,
                 "address the Foxglove server listens on (default localhost only; any other is "
                 "warned about: every client that reaches it sees the run)")
      ->check(cli::ip_address())
      ->capture_default_str();
  app.add_option("--scene-hz", o.scene_hz,
                 "the 3D scene in run.mcap and on the Foxglove server (/scene/transforms, "
                 "/scene/entities): each vehicle's pose this many times a second of flight "
                 "(0: no scene)")
      ->check(cli::range(0.0, 1000.0))
      ->capture_default_str();
  app.add_option("--deploy", o.deploy_path,
                 "the run's deployment file: the monitor then reports the latency between hosts "
                 "and flags clock offsets (quad_launch --deploy sets it)");
}

ControlFeeds::ControlFeeds(dds::Node& node, Mode mode)
    : joined_(node.reader<quad_msgs::ProcessReady, quad_msgs::ProcessReadyPubSubType>(
          dds::topics::kProcessReady, dds::profile(mode, "config", false))),
      faults_(node.reader<quad_msgs::FaultTable, quad_msgs::FaultTablePubSubType>(
          dds::topics::kFaults, dds::profile(mode, "config", false))),
      plant_status_(node.reader<quad_msgs::PlantStatus, quad_msgs::PlantStatusPubSubType>(
          dds::topics::kPlantStatus, dds::profile(mode, "config", false))),
      link_reports_(node.reader<quad_msgs::LinkReport, quad_msgs::LinkReportPubSubType>(
          dds::topics::kLinkReport, dds::profile(mode, "config", false))) {}

void ControlFeeds::take(EventLog& events, LiveView& live, const Sinks& sinks) {
  using namespace dds;
  McapRecording* mcap = sinks.mcap;
  const std::uint64_t log_time = sinks.log_time;
  joined_.take_each([&](const quad_msgs::ProcessReady& r) {
    if (mcap) mcap->write(r, log_time);
    events.add(topics::kProcessReady, "process ready: " + r.name().to_string());
  });
  faults_.take_each([&](const quad_msgs::FaultTable& t) {
    if (mcap) mcap->write(t, log_time);
    if (sinks.desk) sinks.desk->on_table(t);
    events.add(topics::kFaults, "faults in force (version " + std::to_string(t.version()) +
                                    ", seed " + std::to_string(t.seed()) +
                                    "): " + describe(from_msg(t)));
  });
  plant_status_.take_each([&](const quad_msgs::PlantStatus& p) {
    if (mcap) mcap->write(p, log_time);
    if (sinks.scene) sinks.scene->failsafe(p.vehicle_id(), p.failsafe() != 0, log_time);
    static const char* phases[] = {"off", "level", "descend"};
    const std::string phase = p.failsafe() < 3 ? phases[p.failsafe()] : "?";
    live.set_failsafe(static_cast<int>(p.vehicle_id()), phase,
                      static_cast<long>(p.failsafe_entries()));
    char age[32];
    std::snprintf(age, sizeof age, "%.3f", p.command_age_s());
    events.add(topics::kPlantStatus, "vehicle " + std::to_string(p.vehicle_id()) + ": failsafe " +
                                         phase + " (last actuator command " + age + " s old; " +
                                         std::to_string(p.failsafe_entries()) + " so far)");
  });
  link_reports_.take_each([&](const quad_msgs::LinkReport& r) {
    if (mcap) mcap->write(r, log_time);
    if (sinks.links)
      for (const quad_msgs::LinkEntry& e : r.links()) sinks.links->write(link_row(r, e, sinks.t));
    live.report_links(
        r, [&](const std::string& topic, const std::string& e) { events.add(topic, e); });
  });
}

std::map<std::pair<std::string, int>, std::string> hosts_of(const std::filesystem::path& deploy,
                                                            const dds::ServiceSetup& S) {
  std::map<std::pair<std::string, int>, std::string> host_of;
  std::vector<int> ids;
  for (const auto& v : S.scenario.vehicles) ids.push_back(v.id);
  try {
    const launch::Deployment d = launch::load_deployment(deploy);
    for (const auto& h : d.hosts)
      for (Role role : h.roles)
        if (role != Role::Recorder)
          for (int id : launch::vehicle_ids(h.vehicles, ids, deploy.string() + ": " + h.name))
            host_of[{to_string(role), id}] = h.name;
  } catch (const launch::DeploymentError& e) {
    throw dds::ConfigError(e.what());
  }
  return host_of;
}

std::unique_ptr<DashboardServer> start_dashboard(const RecorderOptions& o, LiveView& live,
                                                 FaultDesk* desk) {
  if (o.http_port <= 0) return nullptr;
  DashboardServer::Config dc;
  dc.bind = o.http_bind;
  dc.port = o.http_port;
  dc.hosts = o.http_hosts;
  dc.web_dir = dds::data_dir() / "web";
  // The write token: the launcher's (--http-token-file), else one of our own in the run folder.
  const std::filesystem::path token_file =
      o.http_token_file.empty() ? o.out_dir / "dashboard.token" : o.http_token_file;
  std::unique_ptr<DashboardServer> d;
  try {
    if (o.http_token_file.empty()) {
      dc.token = make_dashboard_token();
      write_dashboard_token(token_file, dc.token);
    } else {
      dc.token = read_dashboard_token(token_file);
    }
    DashboardServer::Source src;
    src.snapshot = [&live] { return live.snapshot(); };
    src.series = [&live](int id, double since) { return live.series(id, since); };
    src.fleet_series = [&live](std::size_t buckets) { return live.fleet_series(buckets); };
    src.link_series = [&live](int vehicle, double since) {
      return live.link_series(vehicle, since);
    };
    src.marks = [&live](double since) { return live.marks(since); };
    if (desk) {
      src.faults = [desk] { return desk->table_json(); };
      src.fault_command = [desk](const std::string& op, const std::string& body) {
        return desk->submit(op, body);
      };
    }
    d = std::make_unique<DashboardServer>(dc, src);
    d->start();
  } catch (const std::runtime_error& e) {
    throw dds::ConfigError(e.what());
  }
  // The token is not logged (the log files are not private): it is in the token file.
  spdlog::info("dashboard on http://{}:{}/ (writes: the token in {})", o.http_bind, o.http_port,
               token_file.string());
  if (const std::string w = dashboard_exposure(o.http_bind, o.http_port); !w.empty())
    spdlog::warn("{}", w);
  return d;
}

void log_host_links(const Snapshot& last) {
  for (const auto& h : last.hosts.latencies)
    if (h.from != h.to)
      spdlog::info("hosts: {} -> {}: latency p50 {:.0f} us (median of {} link(s))", h.from, h.to,
                   h.latency_p50_us, h.links);
  for (const auto& p : last.hosts.pairs) {
    if (p.both_ways)
      spdlog::log(
          p.clock_suspect ? spdlog::level::warn : spdlog::level::info,
          "hosts: {} <-> {}: round trip {:.0f} us; clock of {} minus {}'s ~ {:.0f} us{}", p.a, p.b,
          p.round_trip_us, p.b, p.a, p.offset_us,
          p.clock_suspect ? ": clock offset suspected, one-way latencies are not meaningful" : "");
    else if (p.clock_suspect)
      spdlog::warn("hosts: {} <-> {}: a negative one-way latency: clock offset suspected", p.a,
                   p.b);
  }
}

std::string monitor_id(const std::string& name) {
  char host[32] = {};
  ::gethostname(host, sizeof host - 1);
  return (name + "@" + host).substr(0, 48) + ":" + std::to_string(::getpid());
}

}  // namespace quad
