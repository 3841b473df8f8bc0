// What every process shares: its command-line options, loading the scenario and the set of
// vehicles it serves, QoS profile names, stopping on SIGINT/SIGTERM, and one exit convention:
// 0 done, 1 failed while running, 2 bad configuration (one message, before anything starts).
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "quad/dds/node.h"
#include "quad/cli/config_error.h"
#include "quad/loop/scenario.h"
#include "quad/process/teardown.h"
#include "quad/roles/samples.h"

namespace quad::dds {

using quad::ConfigError;  // quad/cli/config_error.h

// The start-up did not complete within --match-timeout: a peer never matched, no mission or
// no first command came. run_process exits with Exit::StartupIncomplete for it, which the
// launcher may answer by starting the process again (quad_launch --startup-retries).
class StartupIncomplete : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ServiceOptions {
  std::filesystem::path scenario;
  std::string vehicles = "all";  // "all", or ids and ranges: "0,2,4-7"
  int domain = 0;
  std::filesystem::path qos;  // default: default_qos_file()
  std::string mode = "lockstep";
  std::string log_level = "info";
  int rt_priority = 0;              // SCHED_FIFO priority of the whole process (0: normal)
  std::vector<std::string> expect;  // "TOPIC=N": wait for N matches on TOPIC before starting
  double match_timeout = 60.0;      // [s] for those matches (then fail)
  std::string name;                 // process name ("observer-1"); default: the role
  double transport_loss = -1.0;     // >= 0: UDP only, dropping this share of datagrams
  double transport_delay = 0.0;     // > 0: UDP only, received datagrams handed on later [s]
  bool udp_only = false;            // UDP only, no shared memory (NodeOptions::udp_only)
  std::string peers;                // "a.b.c.d,..." discovery by initial peers
  double clock_offset = 0.0;        // [s] NodeOptions::clock_offset
  std::filesystem::path security;   // DDS Security folder (ParticipantOptions::security_dir)
  std::filesystem::path status;     // the final status as JSON (status.h); empty: none
  std::string run_id = "default";   // the run's identity (ParticipantOptions::run_id)
  bool localhost_only = false;      // discovery on this host only (ParticipantOptions)
  bool no_record_feeds = false;     // no recording feeds (record_feed.h): a run without recorder
  // The process name: --name, or `role` without one.
  std::string name_or(const char* role) const { return name.empty() ? role : name; }
};

void add_service_options(CLI::App& app, ServiceOptions& o);

// "" when `id` is a valid run id (1 to 32 of A-Z a-z 0-9 _ -), else why not.
std::string run_id_problem(const std::string& id);

// The most vehicles a run takes: the QoS profiles' max_instances (deploy/qos/quad_qos.xml),
// also the largest fleet flown here (lock-step with and without the recorder, real time at
// 250 Hz: docs/performance.md).
inline constexpr std::size_t kMaxVehiclesPerRun = 512;
// Throws ConfigError when `s` has more vehicles than a run takes, saying what to do instead.
void check_fleet_size(const Scenario& s, const std::filesystem::path& file);

struct ServiceSetup {
  Scenario scenario;
  Mode mode = Mode::Lockstep;
  std::vector<VehicleConfig> vehicles;  // the ones this process serves, in id order
  double control_dt = 0.0;              // [s]
  long last_step = 0;                   // control steps 0 .. last_step
  double deadline_s = 0.0;              // loop-topic deadline [s]: real time only, else 0
  std::filesystem::path qos_file;
  std::map<std::string, int> expect;  // topic -> matches each of its endpoints here needs
  double match_timeout = 60.0;        // [s]
  bool record_feeds = true;           // write the recording feeds (record_feed.h)
};

// What a role service (quad/roles/) needs of the setup.
roles::RoleSetup role_setup(const ServiceSetup& S);

// Logs a role service's event at its level.
void log_event(const roles::Event& e);

// Real time: the shortest machine stall that can make a loop topic miss its deadline. A
// writer's samples are a control period apart, so a stall of (deadline - control period)
// already opens a gap of a deadline; a threshold of the deadline itself would miss such stalls.
inline double stall_threshold_s(const ServiceSetup& S) { return S.deadline_s - S.control_dt; }

// The participant of a process in `role`: domain, QoS file, name and transport faults.
NodeOptions node_options(const ServiceOptions& o, const ServiceSetup& S, const char* role);

// Loads and validates everything the options name; throws ConfigError (or ScenarioError).
ServiceSetup load_setup(const ServiceOptions& o);

// "TOPIC=N" items of --expect; throws ConfigError naming a malformed one.
std::map<std::string, int> parse_expectations(const std::vector<std::string>& items);

// "all" | comma-separated ids and ranges a-b; every id must be in the scenario.
std::vector<int> parse_vehicle_list(const std::string& text, const Scenario& s);

// QoS profile of a topic class in a mode: "<lockstep|realtime>_<class>_<writer|reader>" with
// class loop, actuator, record or record_actuator (the recorder's readers);
// "config_<writer|reader>" for mission and control topics.
std::string profile(Mode mode, const std::string& topic_class, bool writer);

// The folder of this executable (/proc/self/exe).
std::filesystem::path program_dir();

// The folder of the data the programs read (quad_qos.xml, web/): in a build tree the
// executable's own folder (build/bin holds copies), once installed PREFIX/share/quad-dds
// (found from PREFIX/bin). The first of the two that has quad_qos.xml; the installed one if
// neither has, so that the error names where the file was expected.
std::filesystem::path data_dir();

// The default QoS file: data_dir()/quad_qos.xml.
std::filesystem::path default_qos_file();

// Puts the calling thread (and the threads it starts later, e.g. Fast DDS's) under SCHED_FIFO
// at `priority` (1-99); 0 does nothing. Logs a warning when not permitted.
void set_realtime_priority(int priority);

// Installs SIGINT/SIGTERM handlers; stop_requested() turns true on either.
void install_stop_handlers();
bool stop_requested();

// While one lives, SIGINT/SIGTERM end the process at once with exit 130 (Exit::Interrupted):
// for the loading of its files, before anything is started (no child, no participant, no file
// of the run), so that a long load (a huge file) stops on the signal instead of after it.
class LoadingPhase {
 public:
  LoadingPhase();
  ~LoadingPhase();
  LoadingPhase(const LoadingPhase&) = delete;
  LoadingPhase& operator=(const LoadingPhase&) = delete;
};

// Runs body() with the exit convention above: logs the one message of a ConfigError,
// ScenarioError or DdsError and returns 2; any other exception, 1. The body ends with
// `return declare_exit(code);` so that a hung DDS teardown still exits with it (teardown.h).
int run_process(const char* name, const std::function<int()>& body);

}  // namespace quad::dds
