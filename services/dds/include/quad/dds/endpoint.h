// A process's endpoints as Fast DDS sees them: their status counters and events, the
// handler dispatcher that runs the process's step on whichever thread has data, and the
// wake-up of its main loop (node.h has the participant; writer.h and reader.h the typed
// endpoints).
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "quad/dds/clock.h"
#include "quad/dds/link_meter.h"
#include "quad/dds/owner_arbiter.h"
#include "quad/inputs/input_guard.h"

namespace quad::dds {

namespace fdds = eprosima::fastdds::dds;

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Wakes the main loop when data or a status change arrives.
class Wakeup {
 public:
  void notify();
  // Waits until notified since the last call, or for `timeout`; returns true when notified.
  bool wait_for(std::chrono::microseconds timeout);

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool pending_ = false;
};

// The times [ns] of the first N events of a kind, noted by any thread, read by anyone.
template <int N>
class FirstTimes {
 public:
  void note(long long ns) {
    const int i = noted_.fetch_add(1);
    if (i < N) at_[static_cast<std::size_t>(i)] = ns;
  }
  std::vector<long long> times() const {
    std::vector<long long> out;
    for (int i = 0; i < std::min(noted_.load(), N); ++i)
      if (const long long t = at_[static_cast<std::size_t>(i)]; t != 0) out.push_back(t);
    return out;  // a slot still 0 is being written: left out
  }

 private:
  std::array<std::atomic<long long>, N> at_{};
  std::atomic<int> noted_{0};
};

// Status counters of one endpoint, updated by DDS threads, read by anyone.
struct EndpointStatus {
  std::atomic<int> matched{0};
  std::atomic<long> deadline_missed{0};          // while the run is on (Node::set_running)
  std::atomic<long> deadline_missed_outside{0};  // while the loop closes, or after the end
  std::atomic<int> alive_writers{0};             // readers: writers currently alive
  std::atomic<long> liveliness_lost{0};          // readers: alive -> not alive transitions seen
  std::atomic<long> incompatible_qos{0};
  std::atomic<long> samples_lost{0};  // readers: samples the writer gave up on (RELIABLE)
  std::atomic<long long> first_liveliness_lost_ns{0};  // readers: wall clock [ns]; 0: never
  // Readers: the wall-clock times of the first 16 losses (a loss during a machine stall
  // before the one a test provokes must not hide it) and of the run's first 64 deadline misses
  // (a test matches each with a machine stall before it: stall_watch.h).
  FirstTimes<16> liveliness_lost_at;
  FirstTimes<64> deadline_missed_at;
};

// The process's data handler, run by whichever thread has new data, one at a time. A DDS
// thread never waits for the handler (it holds its reader's lock, which the handler may need):
// it marks data pending and leaves if another thread is in; that thread runs the handler again
// before it leaves. Returns true once the handler said the process is done.
class Dispatcher {
 public:
  void set(std::function<bool()> handler);
  void clear() { set(nullptr); }
  // Runs the handler now or makes the running thread run it again; `wait` blocks for the lock
  // instead (the main loop, which holds no DDS lock).
  bool run(bool wait = false);
  bool has_handler() const { return has_handler_; }
  // The handler runs on the main loop's thread only: a DDS thread that has data wakes the main
  // loop instead (the recorder: its work per sample must not hold up a receive thread, whose
  // writers' batches would wait, then be lost, behind it).
  void keep_to_main_thread() { main_only_ = true; }
  bool main_only() const { return main_only_; }
  bool done() const { return done_; }
  // An exception the handler threw (on whichever thread): the run is over; the main loop
  // rethrows it.
  std::exception_ptr error() const;

 private:
  mutable std::mutex mutex_;
  std::function<bool()> handler_;
  std::exception_ptr error_;
  std::atomic<bool> has_handler_{false}, pending_{false}, done_{false}, main_only_{false};
};

// Receives an endpoint's status events as text ("reader matched 2 writer(s)", "deadline
// missed", ...), from DDS threads: for an event log (NodeOptions::events).
using EventSink = std::function<void(const std::string& topic, const std::string& event)>;

class EndpointListener : public fdds::DataReaderListener, public fdds::DataWriterListener {
 public:
  // `clock`: the node's wall clock, for the time of the first liveliness loss.
  EndpointListener(std::string topic, Wakeup* wakeup, Dispatcher* dispatcher,
                   const std::atomic<bool>* running, const EventSink* events = nullptr,
                   const WallClock* clock = nullptr)
      : topic_(std::move(topic)),
        wakeup_(wakeup),
        dispatcher_(dispatcher),
        running_(running),
        events_(events),
        clock_(clock) {}
  EndpointStatus status;
  // Readers of stamped loop samples: their link, per vehicle (reported by Node::report_links).
  LinkMeter meter;
  std::atomic<bool> metered{false};
  bool reads = false;  // a reader's (Node::reader), not a writer's
  // Readers of samples that carry their writer's ownership strength (actuator): which writer
  // each vehicle follows (owner_arbiter.h); an unmatched writer is forgotten here.
  std::shared_ptr<OwnerArbiter<LinkMeter::Handle>> owners;
  bool running() const { return running_->load(); }
  const std::string& topic() const { return topic_; }

  void on_data_available(fdds::DataReader*) override;
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus&) override;
  void on_requested_deadline_missed(fdds::DataReader*,
                                    const fdds::RequestedDeadlineMissedStatus&) override;
  void on_liveliness_changed(fdds::DataReader*, const fdds::LivelinessChangedStatus&) override;
  void on_requested_incompatible_qos(fdds::DataReader*,
                                     const fdds::RequestedIncompatibleQosStatus&) override;
  void on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus&) override;
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus&) override;
  void on_offered_deadline_missed(fdds::DataWriter*,
                                  const fdds::OfferedDeadlineMissedStatus&) override;
  void on_offered_incompatible_qos(fdds::DataWriter*,
                                   const fdds::OfferedIncompatibleQosStatus&) override;

 private:
  void poke();
  void event(const std::string& what) const {
    if (events_ && *events_) (*events_)(topic_, what);
  }
  std::string topic_;
  Wakeup* wakeup_;
  Dispatcher* dispatcher_;
  const std::atomic<bool>* running_;
  const EventSink* events_;
  const WallClock* clock_;
};

// Logs a refused loop sample (the first of each kind per vehicle and topic; the rest are
// counted in the link reports).
void log_refusal(const std::string& topic, unsigned vehicle, unsigned long long step,
                 Rejection why);

// Steady-clock time [ns] (ages, timeouts: what the role services are given).
inline long long steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace quad::dds
