// Child processes of the launcher: started with their output in a log file, watched, and
// stopped (SIGTERM, then SIGKILL after a grace period). Children die with the launcher
// (PR_SET_PDEATHSIG), so a killed launcher leaves nothing running.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "quad/scenario/role.h"

namespace quad::launch {

struct Child {
  std::string name;               // e.g. "observer-0"
  Role role = Role::Plant;        // what the child is (quad/scenario/role.h)
  std::vector<std::string> argv;  // argv[0] is the executable path
  std::filesystem::path log;
  double start_delay_s = 0.0;  // start this long after the launch
  int cpu = -1;                // run it (every thread) on this CPU only; -1: any
  int fd3 = -1;                // a descriptor of the launcher the child gets as fd 3
  bool stdin_pipe = false;     // stdin: a pipe from the launcher, closed when it exits
  int stdin_fd = -1;           // its write end (held, never written)
  pid_t pid = -1;
  bool started = false, exited = false;
  int status = 0;       // waitpid status once exited
  double cpu_s = 0.0;   // once exited: user + system CPU time [s] (wait4)
  long max_rss_kb = 0;  // once exited: peak resident memory [KiB]
  bool term_sent = false;
  int restarts = 0;          // times restarted after dying (--respawn)
  int startup_restarts = 0;  // times restarted after an incomplete start-up
  double started_s = -1.0;   // when it was (last) started, since the launch [s]
  std::chrono::steady_clock::time_point term_time;
};

// The CPUs this process may run on, in order.
std::vector<int> allowed_cpus();

// Starts `c` (fork, exec; argv[0] looked up in PATH when it has no '/'). Throws
// std::runtime_error naming the child on failure.
void start(Child& c);

// Collects children that exited; returns the ones that exited now.
std::vector<Child*> reap(std::vector<Child>& children);

// "exited with status 3", "killed by signal 9".
std::string describe_exit(int status);
// The last error a child logged (its "[error]" line without the time and the process's name),
// from the end of its log; "" for none: the cause of its exit, for the console.
std::string last_error(const std::filesystem::path& log);
// Exited 0; for another host's launcher also 4 or 5, a verdict on a run flown to the end.
bool exited_ok(const Child& c);

void send_term(Child& c);
// Sends SIGTERM to every running child, waits up to `grace` for them, then SIGKILLs the rest.
void stop_all(std::vector<Child>& children, std::chrono::milliseconds grace);

}  // namespace quad::launch
