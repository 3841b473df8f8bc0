// quad_launch's options, and what they resolve to once the files they name are read: the
// deployment (if any), the scenario, the mode, the paths, the start-up limits. Every check of
// the options is here (ConfigError, exit 2), before any process starts.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "plan.h"
#include "quad/loop/scenario.h"
#include "quad/scenario/deployment.h"

namespace quad::launch {

struct LaunchOptions {
  std::filesystem::path scenario_path, out_dir, qos, bin_dir;
  std::string mode = "lockstep", log_level = "info";
  int domain = 0, per_process = 0;
  long decimate = 1;
  double timeout = 900.0;
  bool no_figures = false, no_recorder = false;
  bool no_mcap = false;  // the recorder writes no run.mcap
  std::string mcap_compression = "zstd";
  std::string csv = "auto";  // the recorder's vehicle CSVs: live, end, auto (recording_options.h)
  int respawn = 0;
  double match_timeout = -1.0;  // [s]; < 0: 10 with --security, else 60
  int startup_retries = -1;     // < 0: 3 with --security, else 0
  double start_stagger = -1.0;  // [s]; < 0: 0.5 with --security, else 0
  double transport_loss = -1.0;
  double transport_delay = 0.0;
  bool standby = false;
  std::string pin = "auto";
  std::string view = "auto";
  int http_port = 0;
  std::string http_bind = "127.0.0.1";
  int foxglove_port = 0;  // --foxglove: the recorder's Foxglove server
  std::string foxglove_bind = "127.0.0.1";
  double scene_hz = 30.0;               // --scene-hz: the recorder's 3D scene
  std::vector<std::string> http_hosts;  // --http-host
  std::filesystem::path replay;         // --replay RUN: quad_replay serves it, nothing flies
  int rt_priority = -1;                 // < 0: 20 in real time, else 0
  std::vector<std::string> delays;
  std::filesystem::path deploy_path;
  std::string host, remote = "ssh -o BatchMode=yes {address}";
  bool all_hosts = false, stop_on_eof = false;
  double clock_offset = 0.0;
  std::filesystem::path security;
  bool force = false;                   // clear a non-empty output folder first
  std::string run_id;                   // "": a fresh one (a deployment's: derived from its file)
  std::string discovery = "localhost";  // or "network" (a deployment: its file's)
};
void add_launch_options(CLI::App& app, LaunchOptions& o);

struct LaunchConfig {
  std::optional<Deployment> deployment;
  Scenario scenario;
  std::filesystem::path scenario_path;
  Mode mode = Mode::Lockstep;
  bool coordinator = true;  // this launcher publishes the missions and the faults
  std::filesystem::path security, bin_dir, qos, out_dir;
  std::map<Role, double> start_delay;  // role -> s
  double match_timeout = 60.0;
  int startup_retries = 0;
  double start_stagger = 0.0;  // [s] between two processes' starts
  int rt_priority = 0;
  std::vector<int> vehicle_ids;
  std::string run_id;  // the run's identity (run_folder.h): its DDS partition, its folder's lock
  bool localhost_only = false;  // discovery on this machine only
};

// Reads and checks what the options name; throws dds::ConfigError naming the first problem.
LaunchConfig resolve(const LaunchOptions& o);

// "ROLE=SECONDS" items of --start-delay; throws dds::ConfigError naming a bad one.
std::map<Role, double> parse_start_delays(const std::vector<std::string>& items);

// The plan's options for this run (plan.h); `tty`: the launcher's stdout is a terminal.
PlanOptions plan_options(const LaunchOptions& o, const LaunchConfig& c, bool tty);

// Starts the children `stagger_s` apart, in their order, each not given a --start-delay of its
// own; returns the span from the first start to the last [s].
double stagger_starts(std::vector<Child>& children, double stagger_s);

// The arguments every child gets besides the plan's: clock offset, security, start-up limit.
void add_common_arguments(std::vector<Child>& children, const LaunchOptions& o,
                          const LaunchConfig& c);

// --all: this launcher's arguments for the other hosts' launchers: without --all,
// --stop-on-eof, --host and --remote, with the paths made absolute (an ssh command runs in
// the home folder).
std::vector<std::string> forwarded_arguments(const std::vector<std::string>& argv,
                                             const std::filesystem::path& launcher);

// CPU placement (--pin): group g's plant and attitude controller on CPU 2g, its observer and
// position controller on 2g + 1, modulo `cpus` (the two hops within a pair wake a process on
// the same CPU; the deliveries off the critical path go to the CPU idle at that moment).
// Recorder and discovery server are not pinned. Returns "name@cpu, ..." of what it placed.
std::string pin_children(std::vector<Child>& children, const std::vector<int>& group_of,
                         const std::vector<int>& cpus);

}  // namespace quad::launch
