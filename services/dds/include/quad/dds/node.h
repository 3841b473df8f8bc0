// A process's node: its participant (participant.h), its wall clock (clock.h), and typed
// writers and readers on it, with every QoS taken from the named profiles of an XML file
// (deploy/qos/quad_qos.xml); the code names profiles, never QoS values. Each reader passes its
// samples through a chain of stages (ReaderChain). A process's state is touched only by its
// handler, which runs under one mutex: on the DDS thread that delivered the data (no hand-off to
// another thread, so a hop costs one wake-up), and once from the main loop; readers also wake the
// main loop.
#pragma once

#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "quad/dds/clock.h"
#include "quad/dds/endpoint.h"
#include "quad/dds/fault_gate.h"
#include "quad/dds/participant.h"
#include "quad/dds/reader.h"
#include "quad/dds/safe_type.h"
#include "quad/dds/sample_set.h"
#include "quad/dds/writer.h"
#include "quad/inputs/input_guard.h"

namespace quad::dds {

// The stages a loop sample passes at a reader before its service sees it, in this order
// (reader.h). Every loop reader of a service has the whole chain (Node::reader's default); a
// tool or a test may leave stages out.
struct ReaderChain {
  bool faults = true;     // the process's fault injection: dropped, or held (fault_gate.h)
  bool guard = true;      // the input guard, when the node has one (quad/inputs/input_guard.h)
  bool ownership = true;  // samples with a writer strength: the strongest writer alive wins
                          // (owner_arbiter.h)
  bool meter = true;      // the link meter (link_meter.h): in this process's link reports
};

struct NodeOptions {
  ParticipantOptions participant;  // domain, QoS file, name, transports, discovery, security
  // [s] added to this process's wall clock (clock.h: send stamps, receive times): a host whose
  // clock is off, for what the monitor's clock check does with it.
  double clock_offset = 0.0;
  // Loop samples checked by the readers' input guard: non-finite numbers, quaternion norm,
  // steps, and vehicles not in `known_vehicles` (the scenario's; empty: any). Unset: no checks.
  std::optional<InputGuardParams> input_guard;
  std::set<unsigned> known_vehicles;
  // Vehicles per part of this process's sample sets (sample_set.h: set_part_vehicles of the
  // vehicles it serves).
  std::size_t set_part_vehicles = kSampleSetMax;
  // Receives every endpoint's status events (matches, deadline misses, ...) from DDS threads
  // (an event log). Here, not set later: a match can come while an endpoint is being created.
  EventSink events;
};

class Node {
 public:
  // Loads the XML profiles and creates the participant; throws DdsError naming the file or the
  // profile that failed.
  explicit Node(const NodeOptions& options);
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  Wakeup& wakeup() { return wakeup_; }
  const WallClock& clock() const { return clock_; }
  Dispatcher& dispatcher() { return dispatcher_; }

  // "deadline_missed=N liveliness_lost=N incompatible_qos=N (outside the run: deadline_missed=N)",
  // summed over every endpoint: the line each process logs at exit, which tests read.
  std::string status_report() const;
  const Participant& participant() const { return *participant_; }
  // The same counters as JSON: {"deadline_missed", "deadline_missed_outside", "liveliness_lost",
  // "incompatible_qos", "samples_lost", "machine_stalls" (real time only), "transport":
  // {"received", "dropped", "delayed"} (a lossy or delayed transport only), "readers": per
  // topic read {"topic", "matched", "deadline_missed", "liveliness_lost",
  // "first_liveliness_lost_ns" (wall clock; null: never), "liveliness_lost_ns" (the first 16
  // losses' times), "deadline_missed_ns" (the run's first 64 misses' times)}, "short_stalls"
  // (real time only: {"min_late_ms", "count", "at_ns", "late_ms"}, the stall watch's first 512
  // wake-ups that late), "udp_only" (no shared memory),
  // "security_role" (the identity it runs with; null: no security), "set_part_vehicles" (the
  // vehicles per part of its sample sets: a deadline miss of a part is a miss for each of
  // them), "faults": the table in force
  // {"version", "seed", "rules" (as quadctl prints them), "dropped", "delayed"} (a process
  // that reads loop samples)} (status.h).
  nlohmann::json counters() const;
  // The endpoints of `expect`'s topics that have fewer matches than it asks, as
  // "estimate 0/1, actuator 1/2" ("" when all have them); throws DdsError naming a topic this
  // process has no endpoint on (a wrong --expect).
  std::string unmatched(const std::map<std::string, int>& expect) const;
  // Deadline misses count as the run's between set_running(true) (the loop is closed and
  // stepping) and set_running(false) (this process is done); others are counted apart.
  void set_running(bool on) { running_ = on; }
  // Real time: counts this process's machine stalls (stall_watch.h) for the status line, and
  // notes when those `note_s` or longer happened.
  void watch_stalls(double threshold_s, double note_s = 0.002);
  // Whether the stall watch noted a stall within [from_ns, to_ns] (wall clock; false without
  // a watch): StallWatch::overlaps.
  bool stalled_between(long long from_ns, long long to_ns) const;
  // Publishes what every reader of loop samples saw of its link, per vehicle (link_meter.h),
  // on link_report for the monitor, if `period` passed since the last time (or `now`); does
  // nothing in a process without such readers.
  // The reports are made on a thread of their own at normal scheduling (link_report.cc); the
  // final one (`now`) by the caller, after that thread stopped.
  void report_links(bool now = false,
                    std::chrono::milliseconds period = std::chrono::milliseconds(200));
  // Makes the report writer now (a process with readers of loop samples), so that the first
  // report in the loop does not: an entity and its discovery held the plant's first step up
  // for some 30 ms at 128 vehicles. Called before the loop starts (main_loop.h, the plant).
  void start_link_reports();
  // The fault injection on this process's inputs (fault_gate.h), following the launcher's
  // `faults` table once a reader of loop samples exists.
  FaultGate& faults() { return *faults_; }

  // `deadline_s` > 0 replaces the profile's deadline period [s]: it is a number of control
  // periods, and the control period is scenario data, so it cannot live in the XML.
  template <typename Msg, typename PubSubType>
  Writer<Msg> writer(const std::string& topic, const std::string& profile,
                     double deadline_s = 0.0) {
    auto l = std::make_shared<EndpointListener>(topic, &wakeup_, &dispatcher_, &running_, &events_,
                                                &clock_);
    listeners_.push_back(l);
    if constexpr (has_set<Msg>::value) {
      using Set = typename set_of<Msg>::type;
      fdds::DataWriter* w = participant_->writer(topic_for<typename set_of<Msg>::pubsub>(topic),
                                                 profile, l.get(), deadline_s);
      auto set = std::make_shared<Set>();
      set->writer_id(participant_->writer_id());
      auto parts = std::make_shared<unsigned>(0);  // parts written so far
      Writer<Msg> out(
          w, l, &clock_,
          [w, set, parts](std::vector<Msg>& gathered, std::size_t first, std::size_t n,
                          unsigned part) {
            set->part(part);
            *parts = std::max(*parts, part + 1);
            if (first == 0 && n == gathered.size()) {  // the whole of it: no copy
              set->items().swap(gathered);
              const bool ok = static_cast<bool>(w->write(set.get()));
              set->items().swap(gathered);
              return ok;
            }
            set->items().assign(gathered.begin() + static_cast<std::ptrdiff_t>(first),
                                gathered.begin() + static_cast<std::ptrdiff_t>(first + n));
            return static_cast<bool>(w->write(set.get()));
          },
          [w, id = participant_->writer_id(), parts] {
            Set key;
            key.writer_id(id);
            for (unsigned p = 0; p < *parts; ++p) {
              key.part(p);
              w->dispose(&key, fdds::HANDLE_NIL);
              w->unregister_instance(&key, fdds::HANDLE_NIL);
            }
          },
          options_.set_part_vehicles);
      flushers_.push_back([out]() mutable { out.flush(); });
      return out;
    } else {
      fdds::DataWriter* w =
          participant_->writer(topic_for<PubSubType>(topic), profile, l.get(), deadline_s);
      return Writer<Msg>(w, l, &clock_);
    }
  }
  // Sends what every writer of sample sets gathered (after each run of the handler: main_loop.h).
  void flush_sets() {
    for (auto& f : flushers_) f();
  }

  // A reader whose samples pass `chain` (loop samples: fault gate, input guard, ownership,
  // link meter).
  template <typename Msg, typename PubSubType>
  Reader<Msg> reader(const std::string& topic, const std::string& profile, double deadline_s = 0.0,
                     const ReaderChain& chain = {}) {
    auto l = std::make_shared<EndpointListener>(topic, &wakeup_, &dispatcher_, &running_, &events_,
                                                &clock_);
    listeners_.push_back(l);
    l->reads = true;
    l->metered = is_stamped<Msg>::value && chain.meter;
    if (is_stamped<Msg>::value && chain.guard && options_.input_guard)
      l->meter.guard(*options_.input_guard, options_.known_vehicles);
    fdds::Topic* t;
    if constexpr (has_set<Msg>::value)
      t = topic_for<typename set_of<Msg>::pubsub>(topic);
    else
      t = topic_for<PubSubType>(topic);
    fdds::DataReader* r = participant_->reader(t, profile, l.get(), deadline_s);
    if constexpr (has_strength<Msg>::value)
      if (chain.ownership)
        l->owners = std::make_shared<OwnerArbiter<LinkMeter::Handle>>(Participant::lease_ns(r));
    FaultGate* faults = nullptr;
    if constexpr (is_stamped<Msg>::value) {
      if (chain.faults) {
        follow_faults();
        faults = faults_.get();
      }
    }
    return Reader<Msg>(r, l, &clock_, faults);
  }

  // Replaces the reader's DDS reader by a new one of the same topic, QoS and listener
  // (Participant::renew_reader): what it had not taken is gone, a TRANSIENT_LOCAL writer's
  // history comes again.
  template <typename Msg>
  void renew(Reader<Msg>& reader) {
    reader.rebind(participant_->renew_reader(reader.raw(), reader.listener()));
  }

 private:
  template <typename PubSubType>
  fdds::Topic* topic_for(const std::string& name) {
    return participant_->topic(name, fdds::TypeSupport(new SafeType<PubSubType>()));
  }

  NodeOptions options_;
  WallClock clock_;
  Wakeup wakeup_;
  Dispatcher dispatcher_;
  std::atomic<bool> running_{false};
  EventSink events_;
  std::shared_ptr<class StallWatch> stall_watch_;
  std::shared_ptr<class LinkReporter> link_reporter_;
  void write_link_report(const std::vector<const EndpointListener*>& metered);  // link_report.cc
  void stop_link_reports();
  void follow_faults();  // fault_follow.cc
  std::shared_ptr<FaultGate> faults_;
  std::shared_ptr<fdds::DataReaderListener> faults_listener_;
  fdds::DataReader* faults_reader_ = nullptr;
  std::vector<std::shared_ptr<EndpointListener>> listeners_;
  std::vector<std::function<void()>> flushers_;  // writers of sample sets
  // Last: its entities go first (~Node resets it before the listeners they call).
  std::unique_ptr<Participant> participant_;
};

}  // namespace quad::dds
