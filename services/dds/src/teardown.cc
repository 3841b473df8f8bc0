#include "quad/dds/teardown.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>

namespace quad::dds {
namespace {
std::atomic<int> g_declared{-1};
}

int declare_exit(int code) {
  g_declared.store(code);
  return code;
}

int declared_exit() {
  const int c = g_declared.load();
  return c < 0 ? kExitUndeclared : c;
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
