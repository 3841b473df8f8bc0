#include "launch_run.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>
#include <optional>
#include <thread>

#include "coordinator.h"
#include "deploy_host.h"
#include "plan.h"
#include "quad/monitor/dashboard_server.h"
#include "quad/monitor/dashboard_token.h"
#include "quad/monitor/run_folder.h"
#include "quad/process/process_log.h"
#include "quad/runtime/service.h"
#include "quad/runtime/status.h"
#include "run_end.h"
#include "supervise.h"

namespace quad::launch {

namespace fs = std::filesystem;

namespace {

// The dashboard's write token (dashboard_token.h): made here, in OUT/dashboard.token (0600) for
// the recorder (--http-token-file); the page's address with it goes to a terminal only, never
// into a log file.
void announce_dashboard(const LaunchOptions& o, const LaunchConfig& c) {
  const std::string token = make_dashboard_token();
  write_dashboard_token(c.out_dir / "dashboard.token", token);
  const std::string host =
      o.http_bind == "0.0.0.0" || o.http_bind == "::" ? "localhost" : o.http_bind;
  const std::string page = "http://" + host + ":" + std::to_string(o.http_port) + "/";
  if (::isatty(STDOUT_FILENO)) std::printf("dashboard: %s#token=%s\n", page.c_str(), token.c_str());
  spdlog::info(
      "dashboard on {} (to change faults from it: the address with #token=<the token in "
      "{}>)",
      page, (c.out_dir / "dashboard.token").string());
}

// The processes this host starts, with their vehicle groups (for pinning).
struct Share {
  std::vector<Child> children;
  std::vector<int> group_of;
};

// This host's share of the run's processes (plan.h), with their arguments, discovery, the
// other hosts' launchers (--all) and CPU placement; grows c.match_timeout by the start stagger.
Share host_share(const LaunchOptions& o, LaunchConfig& c, const std::vector<std::string>& args) {
  Share s;
  for (auto& pc : plan_run(plan_options(o, c, ::isatty(STDOUT_FILENO)), c.vehicle_ids)) {
    if (c.deployment && pc.host != o.host) continue;
    s.children.push_back(pc.child);
    s.group_of.push_back(pc.group);
  }
  // Secured runs: the processes start a little apart (--start-stagger); the first then waits
  // that much longer for the last, so a default match timeout grows by the span.
  const double span = stagger_starts(s.children, c.start_stagger);
  if (o.match_timeout < 0.0) c.match_timeout += span;  // the default, not --match-timeout
  add_common_arguments(s.children, o, c);
  if (c.deployment) {
    const auto peers = peer_arguments(*c.deployment);
    for (auto& ch : s.children) ch.argv.insert(ch.argv.end(), peers.begin(), peers.end());
    add_discovery_server(*c.deployment, o.host, c.out_dir, s.children, s.group_of);
    if (o.all_hosts)  // the repository and files at the same place on every machine
      for (auto& r :
           remote_launchers(*c.deployment, o.host, o.remote,
                            forwarded_arguments(args, c.bin_dir / "quad_launch"), c.out_dir)) {
        s.children.push_back(r);
        s.group_of.push_back(0);
      }
  }
  if (o.pin == "on" || (o.pin == "auto" && c.mode == Mode::Lockstep)) {
    const std::string placement = pin_children(s.children, s.group_of, allowed_cpus());
    if (!placement.empty()) spdlog::info("pinned (--pin {}): {}", o.pin, placement);
  }
  return s;
}

// A run id given with --run-id (not a fresh one, not a deployment's whose hosts share it, not
// a secured run's) that
// another run on the domain already uses: its processes would read each other's samples (one
// run's recording silently differed from its reference; the other's plant aborted in Fast
// DDS). Before any child starts, every participant of this id heard within `listen_s` is
// another run's; throws ConfigError naming the first.
void refuse_run_id_in_use(const LaunchOptions& o, const LaunchConfig& c, const Coordinator& co,
                          double listen_s = 1.5) {
  // A secured run is closed to a process without its credentials (whose discovery is still
  // heard, before its authentication fails: test_security_flight's intruder).
  if (o.run_id.empty() || c.deployment || !c.security.empty()) return;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(listen_s);
  while (std::chrono::steady_clock::now() < until && !dds::stop_requested()) {
    const std::vector<std::string> others = co.same_run();
    if (!others.empty())
      throw dds::ConfigError(
          "run id '" + c.run_id + "' is in use on domain " + std::to_string(o.domain) +
          " by another run: participant " + others.front() +
          (others.size() > 1 ? " and " + std::to_string(others.size() - 1) + " more" : "") +
          "; give another --run-id, or none (a fresh one)");
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

// logs/launch[-HOST].status.json: the children, the run, the verdict.
void write_launch_status(const LaunchOptions& o, const LaunchConfig& c,
                         const std::vector<Child>& children, const SuperviseResult& run,
                         const Verdict& verdict) {
  const std::string me = c.deployment ? "launch-" + o.host : "launch";
  nlohmann::json st = launch_status(children, run, verdict.exit_code);
  st["run_id"] = c.run_id;
  st["verdict"] = verdict.json();
  st["fastdds_log"] = dds::fastdds_log_counts();  // its own participant's (process_log.h)
  // The discovery server every child was told of (deploy_host.h), if any.
  const char* server = std::getenv("ROS_DISCOVERY_SERVER");
  st["discovery_server"] = server ? nlohmann::json(server) : nlohmann::json();
  dds::write_status(c.out_dir / "logs" / (me + ".status.json"), st);
}

}  // namespace

int launch(const LaunchOptions& o, const std::vector<std::string>& args) {
  spdlog::set_level(spdlog::level::from_str(o.log_level));
  LaunchConfig c = [&] {
    const dds::LoadingPhase loading;  // a signal while the files are read ends it at once
    return resolve(o);                // its match timeout grows with the start stagger (host_share)
  }();
  if (dds::stop_requested()) {  // a signal while the files were read: nothing started
    spdlog::info("stopped before the run started");
    return code(Exit::Interrupted);
  }
  if (o.http_port > 0)
    if (const std::string w = dashboard_exposure(o.http_bind, o.http_port); !w.empty())
      spdlog::warn("{}", w);
  if (o.stop_on_eof)  // the parent launcher (--all) is gone when its pipe closes
    std::thread([] {
      std::cin.ignore(std::numeric_limits<std::streamsize>::max());
      std::raise(SIGTERM);
    }).detach();
  if (c.deployment) set_discovery_environment(*c.deployment);
  const RunFolder folder(c.out_dir, c.run_id, o.force);  // run_folder.h: empty, locked
  if (folder.cleared() > 0)
    spdlog::info("--force: cleared {} entries of {}", folder.cleared(), c.out_dir.string());
  fs::create_directories(c.out_dir / "logs");
  std::optional<Coordinator> coordinator;
  if (c.coordinator) coordinator.emplace(o, c);
  if (coordinator) refuse_run_id_in_use(o, c, *coordinator);

  Share share = host_share(o, c, args);
  std::vector<Child>& children = share.children;
  const bool records_here = std::any_of(children.begin(), children.end(),
                                        [](const Child& ch) { return ch.role == Role::Recorder; });
  if (o.http_port > 0 && records_here) announce_dashboard(o, c);
  spdlog::info("scenario '{}': {} vehicle(s), {} mode, domain {}; {}{} processes{}",
               c.scenario.name, c.vehicle_ids.size(), o.mode, o.domain,
               c.deployment ? "host " + o.host + " of " + c.deployment->file.string() + ": " : "",
               children.size(),
               c.deployment && c.coordinator ? " (and the missions and faults)" : "");

  const SuperviseResult run = supervise(
      children, {o.timeout, o.respawn, c.startup_retries, c.match_timeout, o.standby}, [&] {
        if (coordinator) coordinator->poll();
      });
  const Verdict verdict = finish_run(run, children, o, c);
  write_launch_status(o, c, children, run, verdict);
  return verdict.exit_code;
}

int exec_replay(const LaunchOptions& o) {
  const fs::path exe = (o.bin_dir.empty() ? dds::program_dir() : o.bin_dir) / "quad_replay";
  const std::string port = std::to_string(o.http_port > 0 ? o.http_port : 8080);
  std::vector<std::string> args = {exe.string(),  o.replay.string(), "--http", port,
                                   "--http-bind", o.http_bind,       "-l",     o.log_level};
  for (const std::string& h : o.http_hosts) args.insert(args.end(), {"--http-host", h});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv(exe.c_str(), argv.data());
  std::fprintf(stderr, "quad_launch: cannot start %s: %s\n", exe.c_str(), std::strerror(errno));
  return code(Exit::BadInput);
}

}  // namespace quad::launch
