#include "quad/runtime/service.h"

#include <sched.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <csignal>
#include <cstring>

#include "quad/cli/cli.h"
#include "quad/dds/node.h"
#include "quad/process/process_log.h"
#include "quad/process/teardown.h"
#include "quad/scenario/scenario_loader.h"

namespace quad::dds {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<bool> g_loading{false};  // a LoadingPhase lives
extern "C" void on_stop_signal(int) {
  if (g_loading) {
    static const char msg[] = "stopped while loading its files: nothing started\n";
    [[maybe_unused]] const auto n = ::write(STDERR_FILENO, msg, sizeof msg - 1);
    ::_exit(code(Exit::Interrupted));
  }
  g_stop = true;
}

}  // namespace

void add_service_options(CLI::App& app, ServiceOptions& o) {
  app.add_option("-s,--scenario", o.scenario, "scenario YAML file")->required();
  app.add_option("-v,--vehicles", o.vehicles,
                 "vehicles this process serves: all, or ids and ranges like 0,2,4-7")
      ->capture_default_str();
  cli::add_domain_option(app, o.domain);
  cli::add_qos_option(app, o.qos);
  cli::add_mode_option(app, o.mode);
  cli::add_log_level_option(app, o.log_level);
  app.add_option("--rt-priority", o.rt_priority,
                 "run under SCHED_FIFO at this priority (1-99, needs root or CAP_SYS_NICE); "
                 "0: normal scheduling")
      ->check(CLI::Range(0, 99))
      ->capture_default_str();
  app.add_option("--expect", o.expect,
                 "TOPIC=N: before taking part, wait until every endpoint of this process on "
                 "TOPIC has matched N remote endpoints (repeatable; quad_launch sets them)");
  app.add_option("--name", o.name,
                 "process name in discovery tools, link reports and the monitor's event log "
                 "(default: the role; quad_launch gives ROLE-GROUP, e.g. observer-0)");
  app.add_option("--transport-loss", o.transport_loss,
                 "UDP only (no shared memory), dropping this fraction of the received datagrams "
                 "(a fault for RELIABLE traffic, which retransmission repairs); default: the "
                 "QoS file's transports")
      ->check(quad::cli::range(0.0, 0.99));
  app.add_option("--transport-delay", o.transport_delay,
                 "UDP only (no shared memory), handing every received datagram on this many "
                 "seconds late (with --transport-loss: the ones not dropped)")
      ->check(quad::cli::range(0.0, 1.0));
  app.add_flag("--udp-only", o.udp_only,
               "UDP only, no shared memory: the others survive this process's SIGKILL without "
               "a freeze (quad_launch --standby sets it on both attitude controllers), and a "
               "process that joins a flying run does not pause its writers (a second "
               "quad_recorder, with --localhost-only for a run on this machine; "
               "docs/operations.md, joining a flying run)");
  app.add_option("--peers", o.peers,
                 "discovery by initial peers too: comma-separated IPv4 addresses of the hosts "
                 "of the run (for networks without multicast; quad_launch --deploy sets it)");
  app.add_option("--clock-offset", o.clock_offset,
                 "seconds added to this process's wall clock (send stamps, receive times): "
                 "shows what a host with an offset clock does to the latency figures")
      ->check(quad::cli::range(-10.0, 10.0));
  app.add_option("--status", o.status,
                 "write the final status (the status line's counters and the role's figures) "
                 "as JSON to this file at exit (quad_launch gives <out>/logs/<name>.status.json)");
  app.add_option("--security", o.security,
                 "DDS Security: the folder deploy/security/make_security.sh made; this process "
                 "authenticates with its role's identity and may use only its role's topics");
  app.add_option("--run-id", o.run_id,
                 "the run this process belongs to: its endpoints are in the DDS partition "
                 "quad.<run-id> and never match another run's (quad_launch gives each run its "
                 "own)")
      ->check([](const std::string& id) { return run_id_problem(id); })
      ->capture_default_str();
  app.add_flag("--localhost-only", o.localhost_only,
               "discovery and UDP on the loopback interface only (and shared memory): nothing "
               "on other machines is found (quad_launch sets it unless a deployment spans "
               "machines)");
  app.add_flag("--no-record-feeds", o.no_record_feeds,
               "write no recording feeds (record_*): the run has no recorder (quad_launch "
               "--no-recorder, or a deployment without one), so their batches would go nowhere");
  app.add_option("--match-timeout", o.match_timeout,
                 "seconds to wait for those matches, a mission or a first command (then exit 3)")
      ->check(quad::cli::positive())
      ->capture_default_str();
}

std::map<std::string, int> parse_expectations(const std::vector<std::string>& items) {
  std::map<std::string, int> out;
  for (const auto& item : items) {
    const auto eq = item.find('=');
    const std::string topic = item.substr(0, eq);
    int n = -1;
    try {
      std::size_t used = 0;
      if (eq != std::string::npos) n = std::stoi(item.substr(eq + 1), &used);
      if (eq + 1 + used != item.size()) n = -1;
    } catch (const std::exception&) {
      n = -1;
    }
    if (topic.empty() || n < 0)
      throw ConfigError("--expect '" + item + "': expected TOPIC=N with N a whole number >= 0");
    out[topic] = n;
  }
  return out;
}

void set_realtime_priority(int priority) {
  if (priority <= 0) return;
  sched_param p{};
  p.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &p) != 0)
    spdlog::warn("cannot run under SCHED_FIFO {} ({}): normal scheduling", priority,
                 std::strerror(errno));
  else
    spdlog::debug("SCHED_FIFO priority {}", priority);
}

std::vector<int> parse_vehicle_list(const std::string& text, const Scenario& s) {
  std::set<int> known, chosen;
  for (const auto& v : s.vehicles) known.insert(v.id);
  if (text == "all") return {known.begin(), known.end()};
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t comma = text.find(',', pos);
    const std::string item = text.substr(pos, comma == std::string::npos ? comma : comma - pos);
    int a = -1, b = -1;
    char extra = 0;
    const int n = std::sscanf(item.c_str(), "%d-%d%c", &a, &b, &extra);
    if (n == 1) b = a;
    if ((n != 1 && n != 2) || a < 0 || b < a)
      throw ConfigError("--vehicles '" + text + "': '" + item +
                        "' is not an id or a range a-b (a <= b)");
    for (int id = a; id <= b; ++id) {
      if (!known.count(id))
        throw ConfigError("--vehicles '" + text + "': vehicle " + std::to_string(id) +
                          " is not in the scenario");
      chosen.insert(id);
    }
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return {chosen.begin(), chosen.end()};
}

std::filesystem::path program_dir() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return std::filesystem::current_path();
  buf[n] = '\0';
  return std::filesystem::path(buf).parent_path();
}

std::filesystem::path data_dir() {
  const std::filesystem::path here = program_dir();
  if (std::filesystem::is_regular_file(here / "quad_qos.xml")) return here;
  // QUAD_DATA_FROM_BIN: the installed data folder relative to the installed bin folder
  // (services/dds/CMakeLists.txt, from GNUInstallDirs).
  return (here / QUAD_DATA_FROM_BIN).lexically_normal();
}

std::filesystem::path default_qos_file() { return data_dir() / "quad_qos.xml"; }

std::string run_id_problem(const std::string& id) {
  if (id.empty() || id.size() > 32) return "must be 1 to 32 characters";
  for (char c : id)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
      return std::string("'") + c + "' is not allowed (A-Z, a-z, 0-9, _ and - are)";
  return "";
}

void check_fleet_size(const Scenario& s, const std::filesystem::path& file) {
  if (s.vehicles.size() <= kMaxVehiclesPerRun) return;
  throw ConfigError(file.string() + ": " + std::to_string(s.vehicles.size()) +
                    " vehicles; a run takes at most " + std::to_string(kMaxVehiclesPerRun) +
                    " (the QoS profiles' max_instances): split "
                    "the fleet into runs of " +
                    std::to_string(kMaxVehiclesPerRun) +
                    " or fewer, each with its own --run-id (they may share the domain)");
}

ServiceSetup load_setup(const ServiceOptions& o) {
  spdlog::set_level(spdlog::level::from_str(o.log_level));
  ServiceSetup s;
  {
    const LoadingPhase loading;
    s.scenario = load_scenario(o.scenario);
  }
  check_fleet_size(s.scenario, o.scenario);
  s.mode = o.mode == "realtime" ? Mode::Realtime : Mode::Lockstep;
  for (int id : parse_vehicle_list(o.vehicles, s.scenario))
    for (const auto& v : s.scenario.vehicles)
      if (v.id == id) s.vehicles.push_back(v);
  s.control_dt = s.scenario.control_dt(s.mode);
  s.last_step = s.scenario.control_steps(s.mode);
  if (s.mode == Mode::Realtime)
    s.deadline_s = s.scenario.realtime.deadline_periods * s.scenario.realtime.control_dt;
  s.qos_file = o.qos.empty() ? default_qos_file() : o.qos;
  s.expect = parse_expectations(o.expect);
  s.match_timeout = o.match_timeout;
  s.record_feeds = !o.no_record_feeds;
  set_realtime_priority(o.rt_priority);  // before the participant starts its threads
  if (!std::filesystem::is_regular_file(s.qos_file))
    throw ConfigError(s.qos_file.string() + ": QoS profile file not found (--qos)");
  return s;
}

NodeOptions node_options(const ServiceOptions& o, const ServiceSetup& S, const char* role) {
  NodeOptions n;
  ParticipantOptions& p = n.participant;
  p.domain = o.domain;
  p.qos_file = S.qos_file;
  p.name = o.name_or(role);
  p.transport_loss = o.transport_loss;
  p.transport_delay = o.transport_delay;
  p.udp_only = o.udp_only;
  // 64 KiB a vehicle served: a 256-vehicle plant with the recorder in real time overflowed the
  // profile's 2 MiB (docs/performance.md); a small fleet keeps the profile's.
  // (At most kMaxVehiclesPerRun, 512: 32 MiB.)
  p.shm_segment_min = static_cast<std::uint32_t>(S.vehicles.size() * 65536);
  p.security_dir = o.security;
  p.security_role = role;
  p.run_id = o.run_id;
  p.localhost_only = o.localhost_only;
  n.clock_offset = o.clock_offset;
  // Lock-step: one step either way (a resend; the next step), never a jump. Real time: a
  // second of steps either way, and a writer back from a freeze or a cut link is followed
  // after 3 agreeing steps.
  InputGuardParams g;
  if (S.mode == Mode::Lockstep) {
    g.max_lag_steps = 1;
    g.max_lead_steps = 1;
    g.resync_after = 0;
  } else {
    const long second = std::max(1L, std::lround(1.0 / S.control_dt));
    g.max_lag_steps = second;
    g.max_lead_steps = second;
    g.resync_after = 3;
  }
  n.input_guard = g;
  for (const auto& v : S.scenario.vehicles) n.known_vehicles.insert(static_cast<unsigned>(v.id));
  n.set_part_vehicles = set_part_vehicles(S.vehicles.size(), S.mode == Mode::Lockstep);
  for (std::size_t pos = 0; !o.peers.empty() && pos <= o.peers.size();) {
    const std::size_t comma = o.peers.find(',', pos);
    p.initial_peers.push_back(
        o.peers.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos));
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return n;
}

std::string profile(Mode mode, const std::string& topic_class, bool writer) {
  const std::string end = writer ? "_writer" : "_reader";
  if (topic_class == "config") return "config" + end;
  return std::string(mode == Mode::Lockstep ? "lockstep_" : "realtime_") + topic_class + end;
}

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool stop_requested() { return g_stop.load(); }

LoadingPhase::LoadingPhase() { g_loading = true; }
LoadingPhase::~LoadingPhase() { g_loading = false; }

int run_process(const char* name, const std::function<int()>& body) {
  setup_process_log(name);  // process_log.h
  install_stop_handlers();
  install_crash_report(name);  // teardown.h
  // Fast DDS logs on a thread of its own: its lines are drained before ours that end the
  // process (they often say why), and before it ends.
  const auto failed = [](const char* prefix, const std::exception& e) {
    flush_fastdds_log();
    spdlog::error("{}{}", prefix, e.what());
  };
  int rc = 2;
  try {
    rc = body();
  } catch (const ScenarioError& e) {
    failed("", e);
  } catch (const ConfigError& e) {
    failed("", e);
  } catch (const DdsError& e) {
    failed("", e);
  } catch (const StartupIncomplete& e) {
    failed("", e);
    rc = code(Exit::StartupIncomplete);
  } catch (const std::exception& e) {
    failed("failed: ", e);
    rc = 1;
  }
  flush_fastdds_log();
  return rc;
}

roles::RoleSetup role_setup(const ServiceSetup& S) {
  roles::RoleSetup r;
  r.mode = S.mode;
  r.control_dt = S.control_dt;
  r.last_step = S.last_step;
  r.deadline_s = S.deadline_s;
  r.realtime = S.scenario.realtime;
  r.vehicles = S.vehicles;
  return r;
}

void log_event(const roles::Event& e) {
  using L = roles::Event::Level;
  switch (e.level) {
    case L::Debug:
      spdlog::debug("{}", e.text);
      break;
    case L::Info:
      spdlog::info("{}", e.text);
      break;
    case L::Warn:
      spdlog::warn("{}", e.text);
      break;
    case L::Error:
      spdlog::error("{}", e.text);
      break;
  }
}

}  // namespace quad::dds
