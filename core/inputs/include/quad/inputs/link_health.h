// Health of one link (a topic, for one vehicle) as its reader sees it: sample rate, sample
// age, end-to-end latency (send stamp to arrival), losses counted from gaps in the step
// numbers, and the DDS status events of the reader (deadline misses, liveliness changes).
// Measured by the receiving services (quad/dds/link_meter.h) and reported to the monitor.
// Pure: std only. Times are wall-clock nanoseconds (CLOCK_REALTIME, as the send stamps).
#pragma once

#include <cstddef>
#include <deque>
#include <vector>

#include "quad/inputs/input_guard.h"

namespace quad {

struct LinkStats {
  long samples = 0;      // received
  double rate_hz = 0.0;  // arrivals per second over about the last window (LinkHealth)
  double age_s = -1.0;   // since the last arrival [s]; -1: none yet
  double latency_p50_us = 0.0, latency_p99_us = 0.0;  // over the last latency_window samples
  long lost = 0;          // steps that never came (a gap of g steps counts g - 1, less
                          // those of its steps that came late)
  long out_of_order = 0;  // a step not after the last one (repeats, reordering)
  long deadline_missed = 0;
  long liveliness_lost = 0;  // alive -> not alive transitions of its writers
  long writer_changes = 0;   // samples from another writer than the last (a failover)
  double gap_max_s = 0.0;    // the longest time between two arrivals [s]
  RejectCounts rejected;     // samples refused before the service saw them (input_guard.h)
  bool stale = false;        // no sample for longer than the stale threshold
};

class LinkHealth {
 public:
  struct Config {
    double rate_window_s = 1.0;        // [s]
    std::size_t latency_window = 512;  // samples
    double stale_after_s = 0.5;        // [s]
  };
  LinkHealth() : LinkHealth(Config{}) {}
  explicit LinkHealth(const Config& c);

  void on_sample(long step, long long send_ns, long long recv_ns);
  void on_deadline_missed(long count = 1) { deadline_missed_ += count; }
  void on_liveliness_lost(long count = 1) { liveliness_lost_ += count; }
  void on_writer_change() { ++writer_changes_; }

  LinkStats stats(long long now_ns) const;
  // stats() in two parts, for a caller that holds a lock: counts() is everything but the
  // latency percentiles, latencies_us() the window they come from (in no particular order);
  // copy both under the lock, then set_latency_percentiles() after releasing it.
  LinkStats counts(long long now_ns) const;
  const std::vector<float>& latencies_us() const { return latencies_us_; }

 private:
  Config cfg_;
  long samples_ = 0, lost_ = 0, out_of_order_ = 0, deadline_missed_ = 0, liveliness_lost_ = 0;
  long writer_changes_ = 0;
  long long gap_max_ns_ = 0;
  long last_step_ = -1;
  long long last_recv_ns_ = 0;
  // The rate: arrivals counted in time slots of rate_window_s / kRateSlots, the current slot
  // and the kRateSlots - 1 before it (a ring by slot number). rate_hz is their count over the
  // time they span, from the start of the oldest (or the first arrival, if later, which then
  // only opens the span) to now: at a steady rate it reads that rate, and it falls to 0 a
  // window after the last arrival. A few counters per link, not every arrival time in the
  // window: a ring of those (up to 8 KiB a link at 1 kHz, read a window after it was written)
  // cost a cache miss per sample.
  static constexpr long kRateSlots = 20;
  static std::size_t ring(long long slot);  // the slot's place in arrivals_
  long long slot_ns_;                       // a slot's width [ns]
  long arrivals_[kRateSlots] = {};
  long long newest_slot_ = -1;  // the slot number (time / slot_ns) of the last arrival
  long long first_recv_ns_ = 0;
  // The last latency_window latencies, a ring: `latencies_next_` is the slot written next.
  // As floats (to 0.01 us below 100 ms): half the memory of a link's 512, which the loop's
  // processes write one per vehicle and step.
  std::vector<float> latencies_us_;
  std::size_t latencies_next_ = 0;
  static constexpr std::size_t kMissingKept = 256;
  std::deque<long> missing_;  // the latest steps of gaps (late arrivals are found here)
};

// Sets the p50 and p99 latencies of `s` from a window's `latencies` (which it reorders);
// nothing for an empty window.
void set_latency_percentiles(LinkStats& s, std::vector<double>& latencies);

}  // namespace quad
