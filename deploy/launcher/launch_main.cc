// quad_launch: the main job. Starts the processes of a scenario on this machine (plan.h:
// recorder, then per group of vehicles an observer, a position and an attitude controller,
// then the plants), publishes every vehicle's mission and the faults in force
// (coordinator.h), watches the run to its end (supervise.h), and leaves the recording, the
// logs and the figures in the output folder (run_folder.h: one it owns). Exit (verdict.h): 0
// every vehicle flew to the end, recorded whole, converged; 1 a failure (a child failed, a
// crash, a stall, an incomplete recording, a time-out); 2 bad configuration
// (launch_options.h); 4 not converged; 5 the recording has gaps; 130 interrupted.
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>
#include <optional>
#include <thread>
#include <vector>

#include "coordinator.h"
#include "deploy_host.h"
#include "launch_options.h"
#include "plan.h"
#include "quad/cli/cli.h"
#include "quad/monitor/dashboard_server.h"
#include "quad/monitor/dashboard_token.h"
#include "quad/monitor/recording.h"
#include "quad/runtime/service.h"
#include "quad/runtime/status.h"
#include "run_folder.h"
#include "supervise.h"
#include "verdict.h"

using namespace quad;
using namespace quad::launch;
namespace fs = std::filesystem;

namespace {

// The figures of the recording (quad_figures); false when they failed.
bool render_figures(const fs::path& bin_dir, const fs::path& out_dir) {
  const fs::path log = out_dir / "logs" / "figures.log";
  const std::string cmd = "'" + (bin_dir / "quad_figures").string() + "' '" + out_dir.string() +
                          "' > '" + log.string() + "' 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    spdlog::error("figures failed (log: {})", log.string());
    return false;
  }
  spdlog::info("figures in {}", (out_dir / "figures").string());
  return true;
}

// A recorder killed by a signal may have died inside a write: its CSVs are cut back to their
// last whole line (quad/monitor/recording.h).
void repair_recording(const std::vector<Child>& children, const fs::path& out_dir) {
  bool killed = false;
  for (const auto& ch : children)
    killed |= ch.role == Role::Recorder && ch.exited && WIFSIGNALED(ch.status);
  if (!killed) return;
  for (const auto& e : fs::directory_iterator(out_dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("vehicle_", 0) != 0 || e.path().extension() != ".csv" || e.is_symlink())
      continue;
    if (const long cut = trim_torn_line(e.path()); cut > 0)
      spdlog::warn("{}: the killed recorder left a part line: {} byte(s) cut", e.path().string(),
                   cut);
  }
}

// The run's end: what it says, the figures, the verdict (verdict.h); the exit status.
Verdict finish(const SuperviseResult& run, const std::vector<Child>& children,
               const LaunchOptions& o, const LaunchConfig& c) {
  repair_recording(children, c.out_dir);
  bool recorded_here = false;
  std::vector<fs::path> plants;
  for (const auto& ch : children) {
    recorded_here |= ch.role == Role::Recorder;
    if (ch.role == Role::Plant) plants.push_back(c.out_dir / "logs" / (ch.name + ".status.json"));
  }
  int supervised = run.exit_code >= 0 ? run.exit_code : code(Exit::Ok);
  if (run.exit_code < 0) {
    if (run.monitor_failed) {
      spdlog::error(
          "run finished in {:.2f} s, but the monitor failed: the recording in {} is "
          "incomplete",
          run.elapsed_s, c.out_dir.string());
      supervised = code(Exit::Failed);
    } else {
      spdlog::info("run finished in {:.2f} s; recording in {}", run.elapsed_s, c.out_dir.string());
    }
    if (!run.failed_over.empty()) {
      spdlog::error("{} died during the run; the hot standby flew on (exit 1)", run.failed_over);
      supervised = code(Exit::Failed);
    }
  }
  const bool summary_here = recorded_here && !o.no_recorder && !run.monitor_failed;
  Verdict v = judge(supervised, plants, summary_here ? c.out_dir / "summary.json" : fs::path());
  // The other hosts' launchers (--all) judged their shares: the worst verdict is the run's.
  for (const auto& ch : children)
    if (ch.role == Role::Launcher && ch.exited && WIFEXITED(ch.status))
      v.merge_remote(ch.name, WEXITSTATUS(ch.status));
  for (const auto& f : v.failures) spdlog::error("{}", f);
  for (const auto& g : v.gaps) spdlog::error("{}", g);
  for (const auto& u : v.unsettled) spdlog::warn("{}", u);
  if (v.exit_code == code(Exit::RecordingGaps))
    spdlog::error("flown to the end, but the recording of {} vehicle(s) has gaps (exit {})",
                  v.gaps.size(), code(Exit::RecordingGaps));
  if (v.exit_code == code(Exit::NotConverged))
    spdlog::warn("flown and recorded whole, but {} vehicle(s) did not converge (exit {})",
                 v.unsettled.size(), code(Exit::NotConverged));
  if (run.exit_code < 0 && !o.no_figures && recorded_here && !run.monitor_failed &&
      !render_figures(c.bin_dir, c.out_dir) && v.exit_code != code(Exit::Failed)) {
    v.failures.push_back("the figures failed");
    v.exit_code = code(Exit::Failed);
  }
  return v;
}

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

// --replay RUN: quad_replay in this process's place (its exit status and signals are the
// user's); returns only when it cannot be started.
int exec_replay(const LaunchOptions& o) {
  const fs::path exe = (o.bin_dir.empty() ? quad::dds::program_dir() : o.bin_dir) / "quad_replay";
  const std::string port = std::to_string(o.http_port > 0 ? o.http_port : 8080);
  std::vector<std::string> args = {exe.string(),  o.replay.string(), "--http", port,
                                   "--http-bind", o.http_bind,       "-l",     o.log_level};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv(exe.c_str(), argv.data());
  std::fprintf(stderr, "quad_launch: cannot start %s: %s\n", exe.c_str(), std::strerror(errno));
  return code(Exit::BadInput);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "quad_launch: flies a scenario with one process per role (plant, observer, "
      "position and attitude controllers) and a recorder, over Fast DDS on this "
      "machine; leaves <out>/vehicle_<id>.csv, summary.json, figures/ and logs/."};
  quad::cli::add_version(app);
  LaunchOptions o;
  add_launch_options(app, o);
  if (const auto rc = quad::cli::parse(app, argc, argv)) return *rc;
  if (!o.replay.empty()) return exec_replay(o);
  return quad::dds::run_process("launch", [&]() -> int {
    spdlog::set_level(spdlog::level::from_str(o.log_level));
    LaunchConfig c = resolve(o);        // its match timeout grows with the start stagger, below
    if (quad::dds::stop_requested()) {  // a signal while the files were read: nothing started
      spdlog::info("stopped before the run started");
      return quad::dds::declare_exit(Exit::Interrupted);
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

    // The processes of the whole run (plan.h); this host starts its share.
    std::vector<Child> children;
    std::vector<int> group_of;
    for (auto& pc : plan_run(plan_options(o, c, ::isatty(STDOUT_FILENO)), c.vehicle_ids)) {
      if (c.deployment && pc.host != o.host) continue;
      children.push_back(pc.child);
      group_of.push_back(pc.group);
    }
    // Secured runs: the processes start a little apart (--start-stagger); the first then waits
    // that much longer for the last, so a default match timeout grows by the span.
    const double span = stagger_starts(children, c.start_stagger);
    if (o.match_timeout < 0.0) c.match_timeout += span;  // the default, not --match-timeout
    add_common_arguments(children, o, c);
    const bool records_here = std::any_of(children.begin(), children.end(), [](const Child& ch) {
      return ch.role == Role::Recorder;
    });
    if (o.http_port > 0 && records_here) announce_dashboard(o, c);
    if (c.deployment) {
      const auto peers = peer_arguments(*c.deployment);
      for (auto& ch : children) ch.argv.insert(ch.argv.end(), peers.begin(), peers.end());
      add_discovery_server(*c.deployment, o.host, c.out_dir, children, group_of);
      if (o.all_hosts)  // the repository and files at the same place on every machine
        for (auto& r : remote_launchers(
                 *c.deployment, o.host, o.remote,
                 forwarded_arguments({argv, argv + argc}, c.bin_dir / "quad_launch"), c.out_dir)) {
          children.push_back(r);
          group_of.push_back(0);
        }
    }
    if (o.pin == "on" || (o.pin == "auto" && c.mode == Mode::Lockstep)) {
      const std::string placement = pin_children(children, group_of, allowed_cpus());
      if (!placement.empty()) spdlog::info("pinned (--pin {}): {}", o.pin, placement);
    }
    spdlog::info("scenario '{}': {} vehicle(s), {} mode, domain {}; {}{} processes{}",
                 c.scenario.name, c.vehicle_ids.size(), o.mode, o.domain,
                 c.deployment ? "host " + o.host + " of " + c.deployment->file.string() + ": " : "",
                 children.size(),
                 c.deployment && c.coordinator ? " (and the missions and faults)" : "");

    const SuperviseResult run = supervise(
        children, {o.timeout, o.respawn, c.startup_retries, c.match_timeout, o.standby}, [&] {
          if (coordinator) coordinator->poll();
        });
    const Verdict verdict = finish(run, children, o, c);
    const int rc = verdict.exit_code;
    const std::string me = c.deployment ? "launch-" + o.host : "launch";
    nlohmann::json st = launch_status(children, run, rc);
    st["run_id"] = c.run_id;
    st["verdict"] = verdict.json();
    // The discovery server every child was told of (deploy_host.h), if any.
    const char* server = std::getenv("ROS_DISCOVERY_SERVER");
    st["discovery_server"] = server ? nlohmann::json(server) : nlohmann::json();
    quad::dds::write_status(c.out_dir / "logs" / (me + ".status.json"), st);
    return quad::dds::declare_exit(rc);
  });
}
