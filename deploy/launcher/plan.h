// The processes of a run and what each waits for (startup.h): one plan for the whole run,
// on every host; each host's launcher starts the processes placed on it.
//
// Without a deployment file everything is on this machine: the vehicles are split into
// groups of --vehicles-per-process, one plant, observer, position and attitude controller per
// group, and a recorder. With one (deployment.h), each host runs one process per role it
// lists, for its vehicles. A reader of a loop topic matches the writers of every process of
// the writing role (the topics are keyed, not partitioned), so the counts it waits for are
// the numbers of processes per role, wherever they run.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "children.h"
#include "quad/scenario/deployment.h"

namespace quad::launch {

struct PlanOptions {
  std::filesystem::path scenario, bin_dir, qos, out_dir;
  std::string mode = "lockstep", log_level = "info";
  int domain = 0;
  int rt_priority = 0;  // services; the plant gets 10 more, the recorder none
  double transport_loss = -1.0, transport_delay = 0.0;
  bool udp_only = false, standby = false, no_recorder = false;
  bool respawn = false;         // dying observers and controllers are restarted (--respawn)
  std::size_t per_process = 0;  // vehicles per group (0: all); no deployment only
  long decimate = 1;
  bool no_mcap = false;
  std::string mcap_compression = "zstd";
  std::string csv = "auto";
  std::string recorder_view = "log";  // table, log, none
  std::string view_fd = "1";
  int http_port = 0;
  std::string http_bind = "127.0.0.1";
  int foxglove_port = 0;
  std::string foxglove_bind = "127.0.0.1";
  double scene_hz = 30.0;
  std::vector<std::string> http_hosts;    // the recorder's --http-host
  std::filesystem::path http_token_file;  // the dashboard's write token ("": the recorder's own)
  std::map<Role, double> start_delay;     // role -> s
  const Deployment* deployment = nullptr;
};

struct PlannedChild {
  Child child;
  std::string host;  // "" without a deployment
  int group = 0;     // its group of vehicles (without a deployment) or its host's index
};

// Every process of the run, in start order (recorder, services, plants).
std::vector<PlannedChild> plan_run(const PlanOptions& o, const std::vector<int>& vehicle_ids);

}  // namespace quad::launch
