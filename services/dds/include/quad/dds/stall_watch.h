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
// count. And it keeps the latest RecentStalls::kKept of them, so that the plant can tell the loop
// latencies of samples on their way during a stall from the rest (overlaps()).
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

// The latest kKept stalls a watch noted, to ask whether one came within a time span. Noted by
// the watch's threads, asked by the loop's: lock-free. A stall is a watcher's wake-up `late`
// ns late at `at` (wall clock): the CPU was taken within [at - late - 1 ms, at], the sleep
// it made late.
class RecentStalls {
 public:
  static constexpr long kKept = 64;
  void note(long long at_ns, long long late_ns) {
    const auto slot = static_cast<std::size_t>(n_.fetch_add(1) % kKept);
    at_[slot].store(0, std::memory_order_relaxed);  // being written: skipped
    late_[slot].store(late_ns, std::memory_order_relaxed);
    at_[slot].store(at_ns, std::memory_order_release);
    long long seen = latest_.load();
    while (seen < at_ns && !latest_.compare_exchange_weak(seen, at_ns)) {
    }
  }
  bool overlaps(long long from_ns, long long to_ns) const {
    if (latest_.load(std::memory_order_acquire) < from_ns) return false;  // the usual case
    const long n = n_.load(std::memory_order_acquire);
    for (long i = std::max(0L, n - kKept); i < n; ++i) {
      const auto slot = static_cast<std::size_t>(i % kKept);
      const long long at = at_[slot].load(std::memory_order_acquire);
      const long long begin = at - late_[slot].load(std::memory_order_relaxed) - 1000000LL;
      if (at != 0 && at >= from_ns && begin <= to_ns) return true;
    }
    return false;
  }

 private:
  std::array<std::atomic<long long>, kKept> at_{}, late_{};  // a ring, by n_ % kKept
  std::atomic<long> n_{0};                                   // slots taken so far
  std::atomic<long long> latest_{0};                         // the latest `at` noted
};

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
  // Whether a stall of the latest RecentStalls::kKept noted took the CPU within [from_ns,
  // to_ns] (wall clock). A stall is noted as its watcher wakes, so a query made at its very
  // end may miss it.
  bool overlaps(long long from_ns, long long to_ns) const {
    return recent_.overlaps(from_ns, to_ns);
  }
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
        const long long at = clock_.now_ns();
        const long i = noted_.fetch_add(1);
        if (i < kNoted) {
          late_ns_[static_cast<std::size_t>(i)] = late;
          at_ns_[static_cast<std::size_t>(i)] = at;
        }
        recent_.note(at, late);
      }
    }
  }
  long long threshold_ns_, note_ns_;
  WallClock clock_;
  std::atomic<bool> stop_{false};
  std::atomic<long> stalls_{0}, noted_{0};
  std::array<std::atomic<long long>, kNoted> at_ns_{}, late_ns_{};
  RecentStalls recent_;
  std::vector<std::thread> threads_;
};

}  // namespace quad::dds
