#include "launch_options.h"

#include <unistd.h>

#include <fstream>
#include <sstream>

#include "deploy_host.h"
#include "quad/cli/cli.h"
#include "quad/monitor/run_folder.h"
#include "quad/runtime/service.h"
#include "quad/scenario/scenario_loader.h"

namespace quad::launch {

namespace fs = std::filesystem;
using dds::ConfigError;

void add_launch_options(CLI::App& app, LaunchOptions& o) {
  app.add_option("-s,--scenario", o.scenario_path,
                 "scenario YAML file (with --deploy: the file's)");
  app.add_option("--deploy", o.deploy_path,
                 "deployment file (deploy/deployments/*.yaml): which host runs which processes, "
                 "discovery, transport, the scenario; with --host");
  app.add_option("--host", o.host, "with --deploy: start this host's share of the run");
  app.add_flag("--all", o.all_hosts,
               "with --deploy and --host: also start every other host's share, through --remote, "
               "and stop them all when this launcher ends");
  app.add_option("--remote", o.remote,
                 "with --all: the command prefix that runs a launcher on another host; {host} "
                 "and {address} are replaced (e.g. \"ip netns exec ns-{host}\")")
      ->capture_default_str();
  app.add_option("--clock-offset", o.clock_offset,
                 "seconds added to the wall clock of this launcher's processes (a host whose "
                 "clock is off: the monitor's clock check flags it)")
      ->check(quad::cli::range(-10.0, 10.0));
  app.add_option("--security", o.security,
                 "DDS Security for the whole run: the folder deploy/security/make_security.sh "
                 "made (with --deploy: the file's 'security' key)");
  app.add_flag("--stop-on-eof", o.stop_on_eof,
               "stop (as on SIGTERM) when standard input closes: how --all stops the others");
  app.add_option("-o,--out", o.out_dir,
                 "output folder (default: out/<scenario name>); it must be empty or new, and no "
                 "other run may be using it");
  app.add_flag("--force", o.force,
               "clear a non-empty output folder first (never one another run is using)");
  app.add_option("--discovery", o.discovery,
                 "localhost: the run's processes find each other on this machine only (a "
                 "laptop on a lab network does not meet strangers' runs); network: on every "
                 "network of the machine (with --deploy: the deployment file decides)")
      ->check(CLI::IsMember({"localhost", "network"}))
      ->capture_default_str();
  app.add_option("--run-id", o.run_id,
                 "the run's identity (1 to 32 of A-Z a-z 0-9 _ -): processes of other runs on "
                 "the same domain are ignored (default: a fresh one; with --deploy, one derived "
                 "from the deployment file, so that its hosts' launchers agree)");
  cli::add_mode_option(app, o.mode);
  cli::add_domain_option(
      app, o.domain,
      "DDS domain id (runs may share one: each is in the partition of its --run-id)");
  app.add_option("-n,--vehicles-per-process", o.per_process,
                 "vehicles each role process serves (0: all in one process per role)")
      ->check(CLI::Range(0L, 100000L))
      ->capture_default_str();
  app.add_option("-d,--decimate", o.decimate, "keep every N-th step in the CSV and the MCAP")
      ->check(CLI::Range(1L, 1000000L))
      ->capture_default_str();
  app.add_flag("--no-mcap", o.no_mcap, "the recorder writes no run.mcap");
  cli::add_csv_option(app, o.csv);
  app.add_option("--mcap-compression", o.mcap_compression, "run.mcap's chunks: zstd, lz4, none")
      ->check(CLI::IsMember({"zstd", "lz4", "none"}))
      ->capture_default_str();
  cli::add_qos_option(app, o.qos,
                      "Fast DDS XML QoS profiles (default: quad_qos.xml beside the executables, "
                      "or in PREFIX/share/quad-dds once installed)");
  app.add_option("--bin", o.bin_dir, "folder of the quad_* executables (default: this one's)");
  cli::add_log_level_option(app, o.log_level, "log level of the launcher and its children");
  app.add_option("--timeout", o.timeout, "wall seconds before the run is stopped as failed")
      ->check(quad::cli::positive())
      ->capture_default_str();
  app.add_option("--start-delay", o.delays,
                 "ROLE=SECONDS: start that role's processes late (plant, observer, position, "
                 "attitude, recorder); repeatable");
  app.add_flag("--no-figures", o.no_figures, "do not render the figures at the end");
  app.add_option(
         "--transport-loss", o.transport_loss,
         "every process (and the launcher) on UDP only, dropping this fraction of the "
         "datagrams it receives: RELIABLE traffic is repaired by retransmission, so a "
         "lock-step run gives the same numbers, slower (default: the QoS file's transports)")
      ->check(quad::cli::range(0.0, 0.99));
  app.add_option("--transport-delay", o.transport_delay,
                 "every process (and the launcher) on UDP only, handing each datagram it receives "
                 "on this many seconds late; with --transport-loss, the ones not dropped")
      ->check(quad::cli::range(0.0, 1.0));
  app.add_flag("--standby", o.standby,
               "real time: a hot-standby attitude controller per group beside the primary "
               "(quad_attitude --standby, lower ownership strength): the plant follows it when "
               "the primary dies; both attitude controllers then use UDP only");
  app.add_option("--respawn", o.respawn,
                 "restart an observer, position or attitude controller that dies, 0.5 s later, "
                 "up to N times each (it rejoins: mission and faults by durability; these "
                 "processes then use UDP only); 0: a dying child stops the run")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  app.add_option("--match-timeout", o.match_timeout,
                 "seconds each process waits for its start-up (its matches, the missions, the "
                 "first commands) before it gives up with exit status 3 (default: 10 with "
                 "--security, else 60)")
      ->check(quad::cli::range(1.0, 3600.0));
  app.add_option("--startup-retries", o.startup_retries,
                 "start a process whose start-up did not complete (exit status 3) again, 0.5 s "
                 "later, up to N times (default: 3 with --security, where Fast DDS 2.9's "
                 "authentication between two participants sometimes never completes; else 0)")
      ->check(CLI::Range(0, 100));
  app.add_option("--start-stagger", o.start_stagger,
                 "seconds between two processes' starts, in start order, for those without a "
                 "--start-delay; every process still waits for all the others (default: 0.5 "
                 "with --security, where Fast DDS 2.9's authentication often never completes "
                 "between participants that start at the same moment; else 0)")
      ->check(quad::cli::range(0.0, 10.0));
  app.add_flag("--no-recorder", o.no_recorder,
               "fly without the recorder (nothing is recorded, no figures, and the roles write "
               "no recording feeds: the loop alone, e.g. for benchmarks; with a deployment, "
               "give it on every host)");
  app.add_option("--pin", o.pin,
                 "CPU placement: on puts each group's plant and attitude controller on one CPU "
                 "and its observer and position controller on the next (hand-offs within a "
                 "CPU are cheap, and the deliveries off the critical path land on the idle "
                 "one); off leaves it to the scheduler; auto: on in lock-step, off in real "
                 "time. The recorder is never pinned")
      ->check(CLI::IsMember({"auto", "on", "off"}))
      ->capture_default_str();
  app.add_option("--view", o.view,
                 "the monitor's live view: table (refreshing in this terminal), log (lines in "
                 "logs/recorder.log), none; auto: table when this is a terminal, else log")
      ->check(CLI::IsMember({"auto", "table", "log", "none"}))
      ->capture_default_str();
  app.add_option("--http", o.http_port,
                 "the monitor serves its web dashboard on this port (0: off)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  app.add_option("--replay", o.replay,
                 "serve a finished run's recording (RUN_DIR or its run.mcap) in the dashboard, "
                 "with a time slider, on --http (default 8080): runs quad_replay, nothing flies")
      ->excludes("--scenario")
      ->excludes("--deploy");
  app.add_option("--http-bind", o.http_bind,
                 "address the dashboard listens on (default localhost only; 0.0.0.0: all)")
      ->check(cli::ip_address())
      ->capture_default_str();
  app.add_option(
      "--http-host", o.http_hosts,
      "a host name the page may be reached by (besides IP addresses, localhost and this machine's "
      "name; any other Host header is refused, against DNS rebinding); repeatable");
  app.add_option("--foxglove", o.foxglove_port,
                 "the monitor serves the run live to Foxglove Studio or Lichtblick (Foxglove "
                 "WebSocket protocol: the channels of run.mcap) on this port (0: off)")
      ->check(CLI::Range(0, 65535))
      ->excludes("--no-mcap")
      ->excludes("--no-recorder")
      ->capture_default_str();
  app.add_option("--foxglove-bind", o.foxglove_bind,
                 "address the Foxglove server listens on (default localhost only; any other: "
                 "every client that reaches it sees the run)")
      ->check(cli::ip_address())
      ->capture_default_str();
  app.add_option("--scene-hz", o.scene_hz,
                 "the 3D scene the monitor records and serves to Foxglove (/scene/transforms, "
                 "/scene/entities): each vehicle's pose this many times a second of flight "
                 "(0: none)")
      ->check(cli::range(0.0, 1000.0))
      ->capture_default_str();
  app.add_option("--rt-priority", o.rt_priority,
                 "SCHED_FIFO priority of the services (0: normal; default: 20 in real time, "
                 "0 in lock-step); the plant gets 10 more, the recorder (off the loop) none")
      ->check(CLI::Range(0, 99));
}

std::map<Role, double> parse_start_delays(const std::vector<std::string>& items) {
  std::map<Role, double> delay;
  for (const auto& d : items) {
    const auto eq = d.find('=');
    const std::optional<Role> role = parse_role(d.substr(0, eq));
    if (eq == std::string::npos || !role ||
        std::find(kHostRoles.begin(), kHostRoles.end(), *role) == kHostRoles.end())
      throw ConfigError("--start-delay '" + d + "': expected ROLE=SECONDS with ROLE one of " +
                        host_roles_list());
    try {
      delay[*role] = std::stod(d.substr(eq + 1));
    } catch (const std::exception&) {
      throw ConfigError("--start-delay '" + d + "': SECONDS is not a number");
    }
  }
  return delay;
}

LaunchConfig resolve(const LaunchOptions& o) {
  LaunchConfig c;
  c.scenario_path = o.scenario_path;
  if (!o.deploy_path.empty()) {
    try {
      c.deployment = load_deployment(o.deploy_path);
    } catch (const DeploymentError& e) {
      throw ConfigError(e.what());
    }
    if (o.host.empty()) throw ConfigError("--deploy needs --host NAME (one of the file's hosts)");
    if (!c.deployment->host(o.host))
      throw ConfigError("--host '" + o.host + "': not a host of " + o.deploy_path.string());
    if (!o.scenario_path.empty() && o.scenario_path != c.deployment->scenario)
      throw ConfigError("--scenario: the deployment file names its own scenario (" +
                        c.deployment->scenario.string() + ")");
    c.scenario_path = c.deployment->scenario;
  } else if (!o.host.empty() || o.all_hosts) {
    throw ConfigError("--host and --all need --deploy FILE");
  } else if (o.scenario_path.empty()) {
    throw ConfigError("--scenario is required (or --deploy FILE --host NAME)");
  }
  if (c.deployment && o.per_process > 0)
    throw ConfigError(
        "--vehicles-per-process: with --deploy the file says which vehicles run where");
  c.scenario = load_scenario(c.scenario_path);
  dds::check_fleet_size(c.scenario, c.scenario_path);
  for (const auto& v : c.scenario.vehicles) c.vehicle_ids.push_back(v.id);
  if (c.deployment) {
    try {
      check_vehicles(*c.deployment, c.vehicle_ids);
    } catch (const DeploymentError& e) {
      throw ConfigError(e.what());
    }
  }
  c.coordinator = !c.deployment || c.deployment->coordinator == o.host;
  c.security = o.security;
  if (c.deployment && !c.deployment->security.empty()) {
    if (!o.security.empty() && fs::absolute(o.security) != fs::absolute(c.deployment->security))
      throw ConfigError("--security: the deployment file names its own (" +
                        c.deployment->security.string() + ")");
    c.security = c.deployment->security;
  }
  if (!c.security.empty()) {
    c.security = fs::absolute(c.security);
    if (!fs::is_regular_file(c.security / "governance.smime"))
      throw ConfigError(
          "--security " + c.security.string() +
          ": no governance.smime there (make it with deploy/security/make_security.sh)");
  }
  c.mode = o.mode == "realtime" ? Mode::Realtime : Mode::Lockstep;
  if (o.standby && c.mode == Mode::Lockstep)
    throw ConfigError("--standby needs -m realtime (a lock-step loop has no failover to do)");
  if (o.csv == "end" && o.no_mcap)
    throw ConfigError("--csv end: the CSVs are written from run.mcap, which --no-mcap leaves out");
  c.rt_priority = o.rt_priority >= 0 ? o.rt_priority : (c.mode == Mode::Realtime ? 20 : 0);
  c.bin_dir = o.bin_dir.empty() ? dds::program_dir() : fs::absolute(o.bin_dir);
  c.qos = o.qos.empty() ? dds::default_qos_file() : o.qos;
  c.out_dir = o.out_dir.empty() ? fs::path("out") / c.scenario.name : o.out_dir;
  if (!o.run_id.empty()) {
    if (const std::string why = dds::run_id_problem(o.run_id); !why.empty())
      throw ConfigError("--run-id '" + o.run_id + "': " + why);
    c.run_id = o.run_id;
  } else if (c.deployment) {
    std::ifstream in(c.deployment->file);
    std::stringstream text;
    text << in.rdbuf();
    c.run_id = derived_run_id(text.str());
  } else {
    c.run_id = fresh_run_id();
  }
  c.localhost_only = !c.deployment && o.discovery == "localhost";
  c.start_delay = parse_start_delays(o.delays);
  for (const char* exe :
       {"quad_plant", "quad_observer", "quad_position", "quad_attitude", "quad_recorder"})
    if (::access((c.bin_dir / exe).c_str(), X_OK) != 0)
      throw ConfigError((c.bin_dir / exe).string() + ": not found or not executable (--bin)");
  c.match_timeout = o.match_timeout >= 0.0 ? o.match_timeout : (c.security.empty() ? 60.0 : 10.0);
  c.startup_retries = o.startup_retries >= 0 ? o.startup_retries : (c.security.empty() ? 0 : 3);
  c.start_stagger = o.start_stagger >= 0.0 ? o.start_stagger : (c.security.empty() ? 0.0 : 0.5);
  return c;
}

PlanOptions plan_options(const LaunchOptions& o, const LaunchConfig& c, bool tty) {
  PlanOptions po;
  po.scenario = c.scenario_path;
  po.bin_dir = c.bin_dir;
  po.qos = c.qos;
  po.out_dir = c.out_dir;
  po.mode = o.mode;
  po.log_level = o.log_level;
  po.domain = o.domain;
  po.rt_priority = c.rt_priority;
  po.transport_loss = o.transport_loss;
  po.transport_delay = o.transport_delay;
  po.udp_only = c.deployment && c.deployment->udp_only;
  po.standby = o.standby;
  po.respawn = o.respawn > 0;
  po.no_recorder = o.no_recorder;
  po.per_process = static_cast<std::size_t>(o.per_process);
  po.decimate = o.decimate;
  po.no_mcap = o.no_mcap;
  po.mcap_compression = o.mcap_compression;
  po.csv = o.csv;
  // The monitor's live table goes to this terminal (its fd 3); without one, log lines.
  const bool table = o.view == "table" || (o.view == "auto" && tty);
  po.recorder_view = table ? "table" : (o.view == "none" ? "none" : "log");
  po.view_fd = table ? "3" : "1";
  po.http_port = o.http_port;
  po.http_bind = o.http_bind;
  po.http_hosts = o.http_hosts;
  po.foxglove_port = o.foxglove_port;
  po.foxglove_bind = o.foxglove_bind;
  po.scene_hz = o.scene_hz;
  if (o.http_port > 0) po.http_token_file = c.out_dir / "dashboard.token";
  po.start_delay = c.start_delay;
  po.deployment = c.deployment ? &*c.deployment : nullptr;
  return po;
}

double stagger_starts(std::vector<Child>& children, double stagger_s) {
  double span = 0.0;
  std::size_t i = 0;
  for (Child& ch : children) {
    if (ch.start_delay_s > 0.0) continue;  // its own --start-delay
    ch.start_delay_s = static_cast<double>(i++) * stagger_s;
    span = ch.start_delay_s;
  }
  return span;
}

void add_common_arguments(std::vector<Child>& children, const LaunchOptions& o,
                          const LaunchConfig& c) {
  for (auto& ch : children) {
    if (o.clock_offset != 0.0)
      ch.argv.insert(ch.argv.end(), {"--clock-offset", std::to_string(o.clock_offset)});
    if (!c.security.empty()) ch.argv.insert(ch.argv.end(), {"--security", c.security.string()});
    if (ch.role != Role::Discovery)
      ch.argv.insert(ch.argv.end(), {"--match-timeout", std::to_string(c.match_timeout)});
    if (ch.role != Role::Discovery) ch.argv.insert(ch.argv.end(), {"--run-id", c.run_id});
    if (c.localhost_only && ch.role != Role::Discovery && ch.role != Role::Launcher)
      ch.argv.push_back("--localhost-only");
  }
}

std::vector<std::string> forwarded_arguments(const std::vector<std::string>& argv,
                                             const fs::path& launcher) {
  std::vector<std::string> args = {launcher.string()};
  for (std::size_t i = 1; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a == "--all" || a == "--stop-on-eof") continue;
    if (a == "--host" || a == "--remote") {
      ++i;
      continue;
    }
    if (a.rfind("--host=", 0) == 0 || a.rfind("--remote=", 0) == 0) continue;
    args.push_back(a);
    const bool path =
        a == "--deploy" || a == "-o" || a == "--out" || a == "-q" || a == "--qos" || a == "--bin";
    if (path && i + 1 < argv.size()) args.push_back(fs::absolute(argv[++i]).string());
  }
  return args;
}

std::string pin_children(std::vector<Child>& children, const std::vector<int>& group_of,
                         const std::vector<int>& cpus) {
  std::string placement;
  if (cpus.size() < 2) return placement;
  for (std::size_t i = 0; i < children.size(); ++i) {
    Child& c = children[i];
    if (c.role == Role::Recorder || c.role == Role::Discovery) continue;
    const std::size_t g = static_cast<std::size_t>(group_of[i]);
    const bool first = c.role == Role::Plant || c.role == Role::Attitude;
    c.cpu = cpus[(2 * g + (first ? 0 : 1)) % cpus.size()];
    placement += (placement.empty() ? "" : ", ") + c.name + "@" + std::to_string(c.cpu);
  }
  return placement;
}

}  // namespace quad::launch
