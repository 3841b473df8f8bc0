// quad_launch: the main job. Starts the processes of a scenario on this machine (plan.h:
// recorder, then per group of vehicles an observer, a position and an attitude controller,
// then the plants), publishes every vehicle's mission and the faults in force
// (coordinator.h), watches the run to its end (supervise.h), and leaves the recording, the
// logs and the figures in the output folder. Exit: 0 success, 1 a child failed or the run
// timed out, 2 bad configuration (launch_options.h), 130 interrupted.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <optional>
#include <thread>

#include "coordinator.h"
#include "deploy_host.h"
#include "launch_options.h"
#include "plan.h"
#include "quad/cli/cli.h"
#include "quad/dds/service.h"
#include "quad/dds/status.h"
#include "quad/monitor/dashboard_server.h"
#include "supervise.h"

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

// The run's end: what it says, the figures; the launcher's exit status.
int finish(const SuperviseResult& run, const std::vector<Child>& children, const LaunchOptions& o,
           const LaunchConfig& c) {
  if (run.exit_code >= 0) return run.exit_code;
  if (run.monitor_failed) {
    spdlog::error(
        "run finished in {:.2f} s, but the monitor failed: the recording in {} is "
        "incomplete",
        run.elapsed_s, c.out_dir.string());
    return 1;
  }
  spdlog::info("run finished in {:.2f} s; recording in {}", run.elapsed_s, c.out_dir.string());
  if (!run.failed_over.empty())
    spdlog::error("{} died during the run; the hot standby flew on (exit 1)", run.failed_over);
  bool recorded_here = false;
  for (const auto& ch : children) recorded_here |= ch.role == "recorder";
  if (!o.no_figures && recorded_here && !render_figures(c.bin_dir, c.out_dir)) return 1;
  return run.failed_over.empty() ? 0 : 1;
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
  return quad::dds::run_process("launch", [&]() -> int {
    spdlog::set_level(spdlog::level::from_str(o.log_level));
    const LaunchConfig c = resolve(o);
    if (o.http_port > 0)
      if (const std::string w = dashboard_exposure(o.http_bind, o.http_port); !w.empty())
        spdlog::warn("{}", w);
    if (o.stop_on_eof)  // the parent launcher (--all) is gone when its pipe closes
      std::thread([] {
        std::cin.ignore(std::numeric_limits<std::streamsize>::max());
        std::raise(SIGTERM);
      }).detach();
    if (c.deployment) set_discovery_environment(*c.deployment);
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
    add_common_arguments(children, o, c);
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
    const int rc = finish(run, children, o, c);
    const std::string me = c.deployment ? "launch-" + o.host : "launch";
    nlohmann::json st = launch_status(children, run, rc);
    // The discovery server every child was told of (deploy_host.h), if any.
    const char* server = std::getenv("ROS_DISCOVERY_SERVER");
    st["discovery_server"] = server ? nlohmann::json(server) : nlohmann::json();
    quad::dds::write_status(c.out_dir / "logs" / (me + ".status.json"), st);
    return rc;
  });
}
