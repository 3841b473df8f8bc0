// quad_launch's job, from its parsed options: starts this host's share of the run's processes
// (plan.h: recorder, then per group of vehicles an observer, a position and an attitude
// controller, then the plants), publishes the missions and the faults in force
// (coordinator.h), watches the run to its end (supervise.h), and leaves the recording, the logs
// and the figures in the output folder (quad/monitor/run_folder.h: one it owns).
#pragma once

#include <string>
#include <vector>

#include "launch_options.h"

namespace quad::launch {

// The run; its exit code (verdict.h). `args`: the command line, forwarded to the other hosts'
// launchers with --all. Throws ConfigError on bad configuration.
int launch(const LaunchOptions& o, const std::vector<std::string>& args);

// --replay RUN: quad_replay in this process's place (its exit status and signals are the
// user's); returns only when it cannot be started.
int exec_replay(const LaunchOptions& o);

}  // namespace quad::launch
