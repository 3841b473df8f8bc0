// quad_launch: the main job. Starts the processes of a scenario on this machine (recorder,
// then per group of vehicles an observer, a position and an attitude controller, then the
// plants), publishes every vehicle's mission and the faults in force (and takes quadctl's
// fault commands: fault_service.h), waits for the run to end, stops every child
// (also on Ctrl-C and when a child fails), and leaves the recording, the logs and the figures
// in the output folder. Exit: 0 success, 1 a child failed or the run timed out, 2 bad
// configuration, 130 interrupted.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <csignal>
#include <iostream>
#include <map>
#include <optional>
#include <thread>

#include <spdlog/spdlog.h>

#include "QuadPubSubTypes.h"
#include "children.h"
#include "deploy_host.h"
#include "deployment.h"
#include "fault_service.h"
#include "plan.h"
#include "supervise.h"
#include "quad/dds/codec.h"
#include "quad/dds/node.h"
#include "quad/dds/service.h"
#include "quad/dds/topics.h"
#include "quad/scenario_loader.h"

using namespace quad;
using namespace quad::dds;
using namespace quad::launch;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
  CLI::App app{"quad_launch: flies a scenario with one process per role (plant, observer, "
               "position and attitude controllers) and a recorder, over Fast DDS on this "
               "machine; leaves <out>/vehicle_<id>.csv, summary.json, figures/ and logs/."};
  fs::path scenario_path, out_dir, qos, bin_dir;
  std::string mode = "lockstep", log_level = "info";
  int domain = 0, per_process = 0;
  long decimate = 1;
  double timeout = 900.0;
  bool no_figures = false, no_recorder = false;
  int respawn = 0;
  double match_timeout = -1.0;  // [s]; < 0: 10 with --security, else 60
  int startup_retries = -1;     // < 0: 3 with --security, else 0
  double transport_loss = -1.0;
  double transport_delay = 0.0;
  bool standby = false;
  std::string pin = "auto";
  std::string view = "auto";
  int http_port = 0;
  std::string http_bind = "127.0.0.1";
  int rt_priority = -1;
  std::vector<std::string> delays;
  fs::path deploy_path;
  std::string host, remote = "ssh -o BatchMode=yes {address}";
  bool all_hosts = false, stop_on_eof = false;
  double clock_offset = 0.0;
  fs::path security;
  app.add_option("-s,--scenario", scenario_path, "scenario YAML file (with --deploy: the file's)");
  app.add_option("--deploy", deploy_path,
                 "deployment file (deploy/deployments/*.yaml): which host runs which processes, "
                 "discovery, transport, the scenario; with --host");
  app.add_option("--host", host, "with --deploy: start this host's share of the run");
  app.add_flag("--all", all_hosts,
               "with --deploy and --host: also start every other host's share, through --remote, "
               "and stop them all when this launcher ends");
  app.add_option("--remote", remote,
                 "with --all: the command prefix that runs a launcher on another host; {host} "
                 "and {address} are replaced (e.g. \"ip netns exec ns-{host}\")")
      ->capture_default_str();
  app.add_option("--clock-offset", clock_offset,
                 "seconds added to the wall clock of this launcher's processes (a host whose "
                 "clock is off: the monitor's clock check flags it)")
      ->check(CLI::Range(-10.0, 10.0));
  app.add_option("--security", security,
                 "DDS Security for the whole run: the folder deploy/security/make_security.sh "
                 "made (with --deploy: the file's 'security' key)");
  app.add_flag("--stop-on-eof", stop_on_eof,
               "stop (as on SIGTERM) when standard input closes: how --all stops the others");
  app.add_option("-o,--out", out_dir, "output folder (default: out/<scenario name>)");
  app.add_option("-m,--mode", mode, "lockstep or realtime")
      ->check(CLI::IsMember({"lockstep", "realtime"}))
      ->capture_default_str();
  app.add_option("-D,--domain", domain, "DDS domain id (one per concurrent run)")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  app.add_option("-n,--vehicles-per-process", per_process,
                 "vehicles each role process serves (0: all in one process per role)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("-d,--decimate", decimate, "keep every N-th step in the CSV")
      ->check(CLI::Range(1L, 1000000L))
      ->capture_default_str();
  app.add_option("-q,--qos", qos, "Fast DDS XML QoS profiles (default: beside the executables)");
  app.add_option("--bin", bin_dir, "folder of the quad_* executables (default: this one's)");
  app.add_option("-l,--log-level", log_level, "log level of the launcher and its children")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}))
      ->capture_default_str();
  app.add_option("--timeout", timeout, "wall seconds before the run is stopped as failed")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--start-delay", delays,
                 "ROLE=SECONDS: start that role's processes late (plant, observer, position, "
                 "attitude, recorder); repeatable");
  app.add_flag("--no-figures", no_figures, "do not render the figures at the end");
  app.add_option("--transport-loss", transport_loss,
                 "every process (and the launcher) on UDP only, dropping this fraction of the "
                 "datagrams it receives: RELIABLE traffic is repaired by retransmission, so a "
                 "lock-step run gives the same numbers, slower (default: the QoS file's transports)")
      ->check(CLI::Range(0.0, 0.99));
  app.add_option("--transport-delay", transport_delay,
                 "every process (and the launcher) on UDP only, handing each datagram it receives "
                 "on this many seconds late; with --transport-loss, the ones not dropped")
      ->check(CLI::Range(0.0, 1.0));
  app.add_flag("--standby", standby,
               "real time: a hot-standby attitude controller per group beside the primary "
               "(quad_attitude --standby, lower ownership strength): the plant follows it when "
               "the primary dies; both attitude controllers then use UDP only");
  app.add_option("--respawn", respawn,
                 "restart an observer, position or attitude controller that dies, 0.5 s later, "
                 "up to N times each (it rejoins: mission and faults by durability); 0: a "
                 "dying child stops the run")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  app.add_option("--match-timeout", match_timeout,
                 "seconds each process waits for its start-up (its matches, the missions, the "
                 "first commands) before it gives up with exit status 3 (default: 10 with "
                 "--security, else 60)")
      ->check(CLI::Range(1.0, 3600.0));
  app.add_option("--startup-retries", startup_retries,
                 "start a process whose start-up did not complete (exit status 3) again, 0.5 s "
                 "later, up to N times (default: 3 with --security, where Fast DDS 2.9's "
                 "authentication between two participants sometimes never completes; else 0)")
      ->check(CLI::Range(0, 100));
  app.add_flag("--no-recorder", no_recorder,
               "fly without the recorder (nothing is recorded, no figures; the loop alone, "
               "e.g. for benchmarks)");
  app.add_option("--pin", pin,
                 "CPU placement: on puts each group's plant and attitude controller on one CPU "
                 "and its observer and position controller on the next (hand-offs within a "
                 "CPU are cheap, and the deliveries off the critical path land on the idle "
                 "one); off leaves it to the scheduler; auto: on in lock-step, off in real "
                 "time. The recorder is never pinned")
      ->check(CLI::IsMember({"auto", "on", "off"}))
      ->capture_default_str();
  app.add_option("--view", view,
                 "the monitor's live view: table (refreshing in this terminal), log (lines in "
                 "logs/recorder.log), none; auto: table when this is a terminal, else log")
      ->check(CLI::IsMember({"auto", "table", "log", "none"}))
      ->capture_default_str();
  app.add_option("--http", http_port,
                 "the monitor serves its web dashboard on this port (0: off)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  app.add_option("--http-bind", http_bind,
                 "address the dashboard listens on (default localhost only; 0.0.0.0: all)")
      ->capture_default_str();
  app.add_option("--rt-priority", rt_priority,
                 "SCHED_FIFO priority of the services (0: normal; default: 20 in real time, "
                 "0 in lock-step); the plant gets 10 more, the recorder (off the loop) none")
      ->check(CLI::Range(0, 99));
  CLI11_PARSE(app, argc, argv);

  return run_process("launch", [&]() -> int {
    spdlog::set_level(spdlog::level::from_str(log_level));
    std::optional<Deployment> deployment;
    if (!deploy_path.empty()) {
      try {
        deployment = load_deployment(deploy_path);
      } catch (const DeploymentError& e) {
        throw ConfigError(e.what());
      }
      if (host.empty()) throw ConfigError("--deploy needs --host NAME (one of the file's hosts)");
      if (!deployment->host(host))
        throw ConfigError("--host '" + host + "': not a host of " + deploy_path.string());
      if (!scenario_path.empty() && scenario_path != deployment->scenario)
        throw ConfigError("--scenario: the deployment file names its own scenario (" +
                          deployment->scenario.string() + ")");
      scenario_path = deployment->scenario;
    } else if (!host.empty() || all_hosts) {
      throw ConfigError("--host and --all need --deploy FILE");
    } else if (scenario_path.empty()) {
      throw ConfigError("--scenario is required (or --deploy FILE --host NAME)");
    }
    if (deployment && per_process > 0)
      throw ConfigError("--vehicles-per-process: with --deploy the file says which vehicles run where");
    if (stop_on_eof)  // the parent launcher (--all) is gone when its pipe closes
      std::thread([] {
        std::cin.ignore(std::numeric_limits<std::streamsize>::max());
        std::raise(SIGTERM);
      }).detach();
    const Scenario scenario = load_scenario(scenario_path);
    if (deployment) {
      std::vector<int> scenario_ids;
      for (const auto& v : scenario.vehicles) scenario_ids.push_back(v.id);
      try {
        check_vehicles(*deployment, scenario_ids);
      } catch (const DeploymentError& e) {
        throw ConfigError(e.what());
      }
      set_discovery_environment(*deployment);
    }
    const bool is_coordinator = !deployment || deployment->coordinator == host;
    if (deployment && !deployment->security.empty()) {
      if (!security.empty() && fs::absolute(security) != fs::absolute(deployment->security))
        throw ConfigError("--security: the deployment file names its own (" + deployment->security.string() + ")");
      security = deployment->security;
    }
    if (!security.empty()) {
      security = fs::absolute(security);
      if (!fs::is_regular_file(security / "governance.smime"))
        throw ConfigError("--security " + security.string() +
                          ": no governance.smime there (make it with deploy/security/make_security.sh)");
    }
    const Mode m = mode == "realtime" ? Mode::Realtime : Mode::Lockstep;
    if (standby && m == Mode::Lockstep)
      throw ConfigError("--standby needs -m realtime (a lock-step loop has no failover to do)");
    if (rt_priority < 0) rt_priority = m == Mode::Realtime ? 20 : 0;
    bin_dir = bin_dir.empty() ? default_qos_file().parent_path() : fs::absolute(bin_dir);
    if (qos.empty()) qos = bin_dir / "quad_qos.xml";
    if (out_dir.empty()) out_dir = fs::path("out") / scenario.name;
    std::map<std::string, double> delay;
    for (const auto& d : delays) {
      const auto eq = d.find('=');
      const std::string role = d.substr(0, eq);
      if (eq == std::string::npos ||
          !(role == "plant" || role == "observer" || role == "position" || role == "attitude" ||
            role == "recorder"))
        throw ConfigError("--start-delay '" + d + "': expected ROLE=SECONDS with ROLE one of "
                          "plant, observer, position, attitude, recorder");
      try {
        delay[role] = std::stod(d.substr(eq + 1));
      } catch (const std::exception&) {
        throw ConfigError("--start-delay '" + d + "': SECONDS is not a number");
      }
    }
    for (const char* exe : {"quad_plant", "quad_observer", "quad_position", "quad_attitude",
                            "quad_recorder"})
      if (::access((bin_dir / exe).c_str(), X_OK) != 0)
        throw ConfigError((bin_dir / exe).string() + ": not found or not executable (--bin)");
    fs::create_directories(out_dir / "logs");

    // Missions, by durability to whoever joins; the coordinator's launcher only.
    NodeOptions node_opts;
    node_opts.domain = domain;
    node_opts.qos_file = qos;
    node_opts.name = "launcher";
    node_opts.transport_loss = transport_loss;
    node_opts.transport_delay = transport_delay;
    node_opts.security_dir = security;
    node_opts.security_role = "launcher";
    if (deployment) {
      node_opts.udp_only = deployment->udp_only;
      node_opts.initial_peers = deployment->discovery == Deployment::Discovery::Peers
                                    ? deployment->peer_addresses()
                                    : std::vector<std::string>{};
    }
    std::optional<Node> node;
    std::optional<FaultService> faults;
    if (is_coordinator) {
      node.emplace(node_opts);
      auto mission = node->writer<quad_msgs::Mission, quad_msgs::MissionPubSubType>(
          topics::kMission, profile(m, "config", true));
      for (const auto& v : scenario.vehicles)
        mission.write(to_mission(static_cast<unsigned>(v.id), v.trajectory, scenario.control_dt(m),
                                 scenario.control_steps(m)));
      // The faults in force, by durability too; quadctl changes them (fault_service.h).
      faults.emplace(*node, scenario, m);
    }

    // The processes of the whole run (plan.h); this host starts its share.
    PlanOptions po;
    po.scenario = scenario_path;
    po.bin_dir = bin_dir;
    po.qos = qos;
    po.out_dir = out_dir;
    po.mode = mode;
    po.log_level = log_level;
    po.domain = domain;
    po.rt_priority = rt_priority;
    po.transport_loss = transport_loss;
    po.transport_delay = transport_delay;
    po.udp_only = deployment && deployment->udp_only;
    po.standby = standby;
    po.no_recorder = no_recorder;
    po.per_process = static_cast<std::size_t>(per_process);
    po.decimate = decimate;
    // The monitor's live table goes to this terminal (its fd 3); without one, log lines.
    const bool tty = view == "table" || (view == "auto" && ::isatty(STDOUT_FILENO));
    po.recorder_view = tty ? "table" : (view == "none" ? "none" : "log");
    po.view_fd = tty ? "3" : "1";
    po.http_port = http_port;
    po.http_bind = http_bind;
    po.start_delay = delay;
    po.deployment = deployment ? &*deployment : nullptr;
    std::vector<int> ids;
    for (const auto& v : scenario.vehicles) ids.push_back(v.id);
    std::vector<Child> children;
    std::vector<int> group_of;
    for (auto& pc : plan_run(po, ids)) {
      if (deployment && pc.host != host) continue;
      children.push_back(pc.child);
      group_of.push_back(pc.group);
    }
    if (clock_offset != 0.0)
      for (auto& c : children) c.argv.insert(c.argv.end(), {"--clock-offset", std::to_string(clock_offset)});
    if (!security.empty())
      for (auto& c : children) c.argv.insert(c.argv.end(), {"--security", security.string()});
    if (match_timeout < 0.0) match_timeout = security.empty() ? 60.0 : 10.0;
    if (startup_retries < 0) startup_retries = security.empty() ? 0 : 3;
    for (auto& c : children)
      if (c.role != "discovery") c.argv.insert(c.argv.end(), {"--match-timeout", std::to_string(match_timeout)});
    if (deployment) {
      const auto peers = peer_arguments(*deployment);
      for (auto& c : children) c.argv.insert(c.argv.end(), peers.begin(), peers.end());
      add_discovery_server(*deployment, host, out_dir, children, group_of);
      if (all_hosts) {
        // The others get this launcher's arguments but --all, --host and --remote, with
        // absolute paths (an ssh command runs in the home folder): the repository and the
        // files must be at the same place on every machine.
        std::vector<std::string> args = {(bin_dir / "quad_launch").string()};
        for (int i = 1; i < argc; ++i) {
          const std::string a = argv[i];
          if (a == "--all" || a == "--stop-on-eof") continue;
          if (a == "--host" || a == "--remote") { ++i; continue; }
          if (a.rfind("--host=", 0) == 0 || a.rfind("--remote=", 0) == 0) continue;
          args.push_back(a);
          const bool path = a == "--deploy" || a == "-o" || a == "--out" || a == "-q" ||
                            a == "--qos" || a == "--bin";
          if (path && i + 1 < argc) args.push_back(fs::absolute(argv[++i]).string());
        }
        for (auto& r : remote_launchers(*deployment, host, remote, args, out_dir)) {
          children.push_back(r);
          group_of.push_back(0);
        }
      }
    }
    const bool ls = m == Mode::Lockstep;
    // CPU placement (--pin): the loop of group g is plant -> observer -> position -> attitude
    // -> plant; with plant and attitude on CPU 2g and observer and position on CPU 2g + 1
    // (modulo the CPUs there are) the two hops within a pair wake a process on the same CPU,
    // and the measurement to the attitude controller and the actuator to the observer, off
    // the critical path, go to the CPU that is idle at that moment.
    const std::vector<int> cpus = allowed_cpus();
    if ((pin == "on" || (pin == "auto" && ls)) && cpus.size() >= 2) {
      std::string placement;
      for (std::size_t i = 0; i < children.size(); ++i) {
        Child& c = children[i];
        if (c.role == "recorder" || c.role == "discovery") continue;
        const std::size_t g = static_cast<std::size_t>(group_of[i]);
        const bool first = c.role == "plant" || c.role == "attitude";
        c.cpu = cpus[(2 * g + (first ? 0 : 1)) % cpus.size()];
        placement += (placement.empty() ? "" : ", ") + c.name + "@" + std::to_string(c.cpu);
      }
      spdlog::info("pinned (--pin {}): {}", pin, placement);
    }
    if (deployment)
      spdlog::info("scenario '{}': {} vehicle(s), {} mode, domain {}; host {} of {}: {} processes{}",
                   scenario.name, ids.size(), mode, domain, host, deployment->file.string(),
                   children.size(), is_coordinator ? " (and the missions and faults)" : "");
    else
      spdlog::info("scenario '{}': {} vehicle(s), {} mode, domain {}; {} processes",
                   scenario.name, ids.size(), mode, domain, children.size());

    SupervisePolicy policy;
    policy.timeout_s = timeout;
    policy.respawn = respawn;
    policy.startup_retries = startup_retries;
    policy.match_timeout_s = match_timeout;
    policy.standby = standby;
    const SuperviseResult run = supervise(children, policy, [&] {
      if (faults) faults->poll();
    });
    if (run.exit_code >= 0) return run.exit_code;
    if (run.monitor_failed) {
      spdlog::error("run finished in {:.2f} s, but the monitor failed: the recording in {} is "
                    "incomplete", run.elapsed_s, out_dir.string());
      return 1;
    }
    spdlog::info("run finished in {:.2f} s; recording in {}", run.elapsed_s, out_dir.string());
    if (!run.failed_over.empty())
      spdlog::error("{} died during the run; the hot standby flew on (exit 1)", run.failed_over);
    bool recorded_here = false;
    for (const auto& c : children) recorded_here |= c.role == "recorder";
    if (!no_figures && recorded_here) {
      const std::string cmd = "'" + (bin_dir / "quad_figures").string() + "' '" +
                              out_dir.string() + "' > '" + (out_dir / "logs" / "figures.log").string() +
                              "' 2>&1";
      if (std::system(cmd.c_str()) != 0) {
        spdlog::error("figures failed (log: {})", (out_dir / "logs" / "figures.log").string());
        return 1;
      }
      spdlog::info("figures in {}", (out_dir / "figures").string());
    }
    return run.failed_over.empty() ? 0 : 1;
  });
}
