// wake_pingpong: what waking a sleeping thread costs on this machine, the part of a lock-step
// hop that is the scheduler's and not DDS's. Two threads pass a turn back and forth through a
// futex (FUTEX_WAIT on a shared word until it is theirs, FUTEX_WAKE after handing it over: what
// a mutex and condition variable, and Fast DDS's shared-memory port, come down to), each pinned
// to a CPU of --cpus A,B (A = B: the hand-over within one core, as two roles placed on one
// core have it). Every wait sleeps: no spinning. Prints, after a warm-up, the round trip's
// p50, p90 and mean over N round trips [us]; a round trip is two wake-ups.
#include <linux/futex.h>
#include <pthread.h>
#include <sched.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "quad/cli/cli.h"

namespace {

std::atomic<int> turn{0};  // whose turn: 0 the timing thread, 1 the echo

void wait_for(int me) {
  int seen = turn.load(std::memory_order_acquire);
  while (seen != me) {
    // Sleeps unless the word changed since it was read (then the kernel returns at once).
    syscall(SYS_futex, reinterpret_cast<int*>(&turn), FUTEX_WAIT_PRIVATE, seen, nullptr, nullptr,
            0);
    seen = turn.load(std::memory_order_acquire);
  }
}

void hand_to(int other) {
  turn.store(other, std::memory_order_release);
  syscall(SYS_futex, reinterpret_cast<int*>(&turn), FUTEX_WAKE_PRIVATE, 1, nullptr, nullptr, 0);
}

bool pin(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof(set), &set) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "wake_pingpong: the round trip of two threads waking each other through a futex, pinned "
      "to two CPUs (the scheduler's share of a hop). Prints p50, p90 and mean [us]."};
  long n = 20000;
  std::vector<int> cpus{0, 1};
  app.add_option("-n,--round-trips", n, "round trips to time (after as many again to warm up)")
      ->check(CLI::Range(1L, 10000000L))
      ->capture_default_str();
  app.add_option("--cpus", cpus, "the two CPUs the threads run on (the same twice: one core)")
      ->delimiter(',')
      ->expected(2)
      ->check(CLI::Range(0, CPU_SETSIZE - 1));
  quad::cli::add_version(app);
  if (const auto rc = quad::cli::parse(app, argc, argv)) return *rc;
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  for (int c : cpus)
    if (c >= cores) {
      std::fprintf(stderr, "wake_pingpong: --cpus %d: this machine has CPUs 0 to %ld\n", c,
                   cores - 1);
      return 2;
    }
  std::thread echo([&] {
    if (!pin(cpus[1])) std::fprintf(stderr, "wake_pingpong: cannot pin to CPU %d\n", cpus[1]);
    for (long i = 0; i < 2 * n; ++i) {
      wait_for(1);
      hand_to(0);
    }
  });
  if (!pin(cpus[0])) {
    std::fprintf(stderr, "wake_pingpong: cannot pin to CPU %d\n", cpus[0]);
    echo.detach();
    return 1;
  }
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(n));
  for (long i = 0; i < 2 * n; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    hand_to(1);
    wait_for(0);
    const auto t1 = std::chrono::steady_clock::now();
    if (i >= n) us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  echo.join();
  std::sort(us.begin(), us.end());
  double sum = 0.0;
  for (double u : us) sum += u;
  const auto at = [&](double q) { return us[static_cast<std::size_t>(q * (us.size() - 1))]; };
  std::printf("wake_pingpong cpus=%d,%d round_trips=%ld p50_us=%.2f p90_us=%.2f mean_us=%.2f\n",
              cpus[0], cpus[1], n, at(0.5), at(0.9), sum / static_cast<double>(us.size()));
  return 0;
}
