// Machine stalls, seen from inside a process: on every CPU the process may run on, a thread
// pinned there at the highest SCHED_FIFO priority sleeps 1 ms at a time and counts the
// wake-ups that came `threshold` or more late. Nothing of the project runs above it, so such a
// wake-up means that CPU was taken away (the hypervisor, the kernel), not that the loop was
// slow. One per CPU because a stall can hit one vCPU only, which a watcher on another CPU does
// not see. Real time only; the real-time test
// excuses deadline misses only within what these stalls explain.
#pragma once

#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace quad::dds {

class StallWatch {
 public:
  explicit StallWatch(double threshold_s)
      : threshold_ns_(static_cast<long long>(threshold_s * 1e9)) {
    cpu_set_t allowed;
    CPU_ZERO(&allowed);
    if (sched_getaffinity(0, sizeof allowed, &allowed) != 0) CPU_SET(0, &allowed);
    for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu)
      if (CPU_ISSET(cpu, &allowed)) threads_.emplace_back([this, cpu] { run(cpu); });
  }
  ~StallWatch() {
    stop_ = true;
    for (auto& t : threads_) t.join();
  }
  StallWatch(const StallWatch&) = delete;
  StallWatch& operator=(const StallWatch&) = delete;
  long stalls() const { return stalls_; }

 private:
  static long long mono_ns() {
    timespec t{};
    clock_gettime(CLOCK_MONOTONIC, &t);
    return static_cast<long long>(t.tv_sec) * 1000000000LL + t.tv_nsec;
  }
  void run(int cpu) {
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(cpu, &one);
    pthread_setaffinity_np(pthread_self(), sizeof one, &one);
    sched_param p{};
    p.sched_priority = sched_get_priority_max(SCHED_FIFO);
    pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);  // best effort: else inherited
    const timespec one_ms{0, 1000000};
    while (!stop_) {
      const long long before = mono_ns();
      clock_nanosleep(CLOCK_MONOTONIC, 0, &one_ms, nullptr);
      if (mono_ns() - before - 1000000LL >= threshold_ns_) ++stalls_;
    }
  }
  long long threshold_ns_;
  std::atomic<bool> stop_{false};
  std::atomic<long> stalls_{0};
  std::vector<std::thread> threads_;
};

}  // namespace quad::dds
