#pragma once
// The end of a process whose DDS teardown may hang.
//
// Fast DDS 2.9 sometimes never returns from deleting a participant or its entities (seen: a
// lock-step plant, its 6000 steps flown and its status written, stuck in the deletion beside
// another run's fleet on the same domain until the launcher's timeout killed it). Everything a
// process reports is written before its participant goes, so such a hang must not turn a
// finished run into a hang or a kill: ~Participant arms a TeardownWatch, and if the teardown
// takes longer than its limit the watch logs it and ends the process at once (_exit) with the
// code the process declared with declare_exit, or Exit::Failed when it declared none (an
// exception, or a path that forgot: never reported as success).
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "quad/cli/exit_code.h"

namespace quad::dds {

// Returned by a hung teardown when the process declared no exit code.

// How long a participant's deletion may take before the process ends without it.
inline constexpr std::chrono::milliseconds kTeardownLimit{10000};

// Records the code the process will exit with and returns it: `return declare_exit(rc);` at the
// end of run_process's body, before its locals (and so its DDS entities) are destroyed.
int declare_exit(int code);
inline int declare_exit(Exit e) { return declare_exit(code(e)); }

// The code declared last, or Exit::Failed.
int declared_exit();

// Fatal signals (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT) write the signal and a backtrace to
// standard error (the process's log). Before declare_exit the crash then takes its course (the
// launcher sees the signal: a crash during the run is a failed run). After it, the process's
// work is done and reported (everything is written before its participant goes), so a crash
// in the teardown (once seen: a real-time plant, its status written, SIGSEGV while its DDS
// entities were deleted) ends the process with the declared code, saying so.
void install_crash_report(const char* process);

// While alive, a thread waits `limit`; if the watch is still alive then, it logs `what` and
// _exits with declared_exit(). The destructor stops the thread.
class TeardownWatch {
 public:
  TeardownWatch(const char* what, std::chrono::milliseconds limit = kTeardownLimit);
  ~TeardownWatch();
  TeardownWatch(const TeardownWatch&) = delete;
  TeardownWatch& operator=(const TeardownWatch&) = delete;

 private:
  std::mutex m_;
  std::condition_variable cv_;
  bool done_ = false;
  std::thread thread_;
};

}  // namespace quad::dds
