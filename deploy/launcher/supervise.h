// The launcher's watch over its children: starts each at its time, reaps them, restarts the
// ones the policy says (an incomplete start-up, a dying service with --respawn), lets a hot
// standby fly on, lets the flight go on without a dead monitor, and ends the run: when every
// child is done, a few seconds after the plants are, on a failure, a stop signal or the
// timeout.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "children.h"

namespace quad::launch {

struct SupervisePolicy {
  double timeout_s = 900.0;       // [s] wall time before the run is stopped as failed
  int respawn = 0;                // restarts of a dying observer, position or attitude controller
  int startup_retries = 0;        // restarts of a child whose start-up did not complete (exit 3)
  double match_timeout_s = 60.0;  // [s] the children's start-up limit (for the log)
  bool standby = false;           // a dying primary attitude controller leaves its standby flying
};

struct SuperviseResult {
  int exit_code = -1;           // >= 0: the launcher exits with it now; -1: the run completed
  bool monitor_failed = false;  // the monitor died: the recording is incomplete
  std::string failed_over;      // primaries that died with a standby flying on
  double elapsed_s = 0.0;       // [s] since supervise() began
};

// Runs until the run's end; `poll` is called every 10 ms (the fault table's service).
SuperviseResult supervise(std::vector<Child>& children, const SupervisePolicy& p,
                          const std::function<void()>& poll);

// The launcher's status file (quad/runtime/status.h): {"exit_code", "elapsed_s", "monitor_failed",
// "failed_over", "startup_restarts" (all children's), "children": [{"name", "role", "started",
// "exited", "exit_code" (null when killed), "signal" (null when it exited), "restarts",
// "startup_restarts", "started_s" (since the launch), "cpu_s", "max_rss_kb"}]}.
nlohmann::json launch_status(const std::vector<Child>& children, const SuperviseResult& run,
                             int exit_code);

}  // namespace quad::launch
