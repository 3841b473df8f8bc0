// A process's fault injection on its inputs (quad/faults/link_fault.h): the rules in force (from
// the launcher's `faults` table) and the decisions, shared by every reader of loop samples
// (Reader::take_each drops or holds a sample as told; held samples are released by the next
// take_each after their time). The main loop asks when a held sample falls due, to wake
// then. Thread-safe.
#pragma once

#include <atomic>
#include <chrono>
#include <climits>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "quad/faults/link_fault.h"

namespace quad::dds {

class FaultGate {
 public:
  // `wake`: wakes the main loop (called when a held sample falls due sooner than it planned).
  FaultGate(std::string reader_role, std::function<void()> wake)
      : injector_(std::move(reader_role)), wake_(std::move(wake)) {}

  // The launcher's table `version` (0: none yet).
  void set_rules(const std::vector<FaultRule>& rules, std::uint64_t seed,
                 unsigned long long version = 0) {
    std::lock_guard<std::mutex> lock(mutex_);
    injector_.set_rules(rules, seed);
    active_ = injector_.any();
    table_ = {version, seed, rules};
    ++changes_;
  }
  // Times the rules were set: a reader of table() may keep a copy until this moves.
  unsigned long changes() const { return changes_; }
  // The table in force (for the status file).
  struct Table {
    unsigned long long version = 0;
    std::uint64_t seed = 0;
    std::vector<FaultRule> rules;
  };
  Table table() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return table_;
  }
  bool active() const { return active_; }
  FaultDecision decide(const std::string& topic, int vehicle) {
    std::lock_guard<std::mutex> lock(mutex_);
    return injector_.decide(topic, vehicle);
  }
  long dropped() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return injector_.dropped();
  }
  long delayed() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return injector_.delayed();
  }

  // A reader holds a sample until `t_ns` (steady clock).
  void note_due(long long t_ns) {
    long long cur = next_due_ns_.load();
    while (t_ns < cur && !next_due_ns_.compare_exchange_weak(cur, t_ns)) {
    }
    // The main loop, asleep until later, must wake for it (not while it drains the readers
    // itself: it plans its sleep afterwards).
    if (t_ns < planned_ns_.load() && wake_) wake_();
  }
  // The main loop, before it drains every reader (they note again what they still hold).
  void clear_due() {
    planned_ns_ = LLONG_MIN;
    next_due_ns_ = LLONG_MAX;
  }
  // How long the main loop may sleep: `tick`, or less when a held sample falls due sooner.
  std::chrono::microseconds wait(std::chrono::microseconds tick) {
    const long long now = steady_ns();
    planned_ns_ = now + static_cast<long long>(tick.count()) * 1000;
    const long long due = next_due_ns_.load();
    if (due == LLONG_MAX) return tick;
    planned_ns_ = std::min(planned_ns_.load(), due);
    const long long left_us = (due - now) / 1000;
    if (left_us <= 0) return std::chrono::microseconds(0);
    return std::min(tick, std::chrono::microseconds(left_us));
  }
  static long long steady_ns() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }

 private:
  mutable std::mutex mutex_;
  FaultInjector injector_;
  std::atomic<bool> active_{false};
  std::atomic<unsigned long> changes_{0};
  std::function<void()> wake_;
  std::atomic<long long> next_due_ns_{LLONG_MAX};
  std::atomic<long long> planned_ns_{LLONG_MAX};  // when the main loop plans to wake
  Table table_;
};

}  // namespace quad::dds
