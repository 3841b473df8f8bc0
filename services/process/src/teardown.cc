#include "quad/process/teardown.h"

#include <execinfo.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>

namespace quad::dds {
namespace {
std::atomic<int> g_declared{-1};
const char* g_process = "process";

// Only async-signal-safe calls: write, backtrace_symbols_fd (backtrace is loaded beforehand).
void say(const char* text) {
  const ssize_t n = ::write(STDERR_FILENO, text, std::strlen(text));
  (void)n;
}

void on_fatal_signal(int sig) {
  say("[");
  say(g_process);
  say("] fatal signal ");
  say(sigabbrev_np(sig) ? sigabbrev_np(sig) : "?");
  say("; backtrace:\n");
  void* frames[64];
  const int n = ::backtrace(frames, 64);
  ::backtrace_symbols_fd(frames, n, STDERR_FILENO);
  const int declared = g_declared.load();
  if (declared >= 0) {
    char code[12] = {};
    int i = 10;
    int v = declared;
    do {
      code[i--] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v > 0 && i >= 0);
    say("[");
    say(g_process);
    say("] the crash came after the process's work was done and reported (exit code ");
    say(code + i + 1);
    say(" declared): a teardown crash; exiting with that code\n");
    ::_exit(declared);
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}
}  // namespace

void install_crash_report(const char* process) {
  g_process = process;
  void* warm[1];
  ::backtrace(warm, 1);  // loads libgcc now, not in the handler
  struct sigaction sa {};
  sa.sa_handler = on_fatal_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) ::sigaction(sig, &sa, nullptr);
}

int declare_exit(int code) {
  g_declared.store(code);
  return code;
}

int declared_exit() {
  const int c = g_declared.load();
  return c < 0 ? code(Exit::Failed) : c;
}

TeardownWatch::TeardownWatch(const char* what, std::chrono::milliseconds limit)
    : thread_([this, what, limit] {
        std::unique_lock lock(m_);
        if (cv_.wait_for(lock, limit, [this] { return done_; })) return;
        const int code = declared_exit();
        spdlog::error(
            "{} did not return in {} s (a Fast DDS teardown hang); exiting with the run's code "
            "{}{} without it",
            what, limit.count() / 1000.0, code, g_declared.load() < 0 ? " (none declared)" : "");
        spdlog::default_logger()->flush();
        std::fflush(nullptr);
        ::_exit(code);
      }) {}

TeardownWatch::~TeardownWatch() {
  {
    std::lock_guard lock(m_);
    done_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

}  // namespace quad::dds
