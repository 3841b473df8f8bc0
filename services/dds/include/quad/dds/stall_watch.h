// Machine stalls, seen from inside a process: on every CPU the process may run on, a thread
// pinned there at the highest SCHED_FIFO priority sleeps 1 ms at a time and counts the
// wake-ups that came `threshold` or more late. Nothing of the project runs above it, so such a
// wake-up means that CPU was taken away (the hypervisor, the kernel), not that the loop was
// slow. One per CPU because a stall can hit one vCPU only, which a watcher on another CPU does
// not see. Real time only.
//
// It also notes when the shorter stalls happened: the wall-clock time and lateness of the
// first kNoted wake-ups that came `note` or more late. Several such stalls on the hops of one
// loop add up to a deadline miss that none of them reaches alone, so a test matches each miss
// with the stalls just before it (tests/tools/check_deadline_misses.py) instead of trusting the
// count.
#pragma once

#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <thread>
#include <vector>

#include "quad/dds/clock.h"

namespace quad::dds {

class StallWatch {
 public:
  static constexpr int kNoted = 512;
  struct Stall {
    long long at_ns;  // the late wake-up, on the process's wall clock [ns]
    double late_s;    // how late it came [s]
  };

  StallWatch(double threshold_s, double note_s, const WallClock& clock)
      : threshold_ns_(static_cast<long long>(threshold_s * 1e9)),
        note_ns_(static_cast<long long>(note_s * 1e9)),
        clock_(clock) {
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
  double note_s() const { return static_cast<double>(note_ns_) * 1e-9; }
  long noted() const { return noted_; }  // all of them, also those past kNoted
  std::vector<Stall> noted_stalls() const {
    std::vector<Stall> out;
    for (int i = 0; i < std::min<long>(noted_.load(), kNoted); ++i) {
      const long long at = at_ns_[static_cast<std::size_t>(i)];
      if (at != 0)  // 0: its thread has the slot and is still writing it
        out.push_back({at, static_cast<double>(late_ns_[static_cast<std::size_t>(i)]) * 1e-9});
    }
    return out;
  }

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
      const long long late = mono_ns() - before - 1000000LL;
      if (late >= threshold_ns_) ++stalls_;
      if (late >= note_ns_) {
        const long i = noted_.fetch_add(1);
        if (i < kNoted) {
          late_ns_[static_cast<std::size_t>(i)] = late;
          at_ns_[static_cast<std::size_t>(i)] = clock_.now_ns();
        }
      }
    }
  }
  long long threshold_ns_, note_ns_;
  WallClock clock_;
  std::atomic<bool> stop_{false};
  std::atomic<long> stalls_{0}, noted_{0};
  std::array<std::atomic<long long>, kNoted> at_ns_{}, late_ns_{};
  std::vector<std::thread> threads_;
};

}  // namespace quad::dds
