// One DDS participant per process, and typed writers and readers on it, with every QoS taken
// from the named profiles of an XML file (deploy/qos/quad_qos.xml); the code names profiles,
// never QoS values. A process's state is touched only by its handler, which runs under one
// mutex: on the DDS thread that delivered the data (no hand-off to another thread, so a hop
// costs one wake-up), and once from the main loop; readers also wake the main loop.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "quad/dds/fault_gate.h"
#include "quad/dds/link_meter.h"
#include "quad/dds/owner_arbiter.h"
#include "quad/dds/safe_type.h"
#include "quad/dds/sample_content.h"
#include "quad/dds/sample_set.h"
#include "quad/input_guard.h"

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

// Status counters of one endpoint, updated by DDS threads, read by anyone.
struct EndpointStatus {
  std::atomic<int> matched{0};
  std::atomic<long> deadline_missed{0};          // while the run is on (Node::set_running)
  std::atomic<long> deadline_missed_outside{0};  // while the loop closes, or after the end
  std::atomic<int> alive_writers{0};       // readers: writers currently alive
  std::atomic<long> liveliness_lost{0};    // readers: alive -> not alive transitions seen
  std::atomic<long> incompatible_qos{0};
  std::atomic<long> samples_lost{0};       // readers: samples the writer gave up on (RELIABLE)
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
  bool done() const { return done_; }
  // An exception the handler threw (on whichever thread): the run is over; the main loop
  // rethrows it.
  std::exception_ptr error() const;

 private:
  mutable std::mutex mutex_;
  std::function<bool()> handler_;
  std::exception_ptr error_;
  std::atomic<bool> has_handler_{false}, pending_{false}, done_{false};
};

// Receives an endpoint's status events as text ("reader matched 2 writer(s)", "deadline
// missed", ...), from DDS threads: for an event log. Set before the endpoints are created.
using EventSink = std::function<void(const std::string& topic, const std::string& event)>;

class EndpointListener : public fdds::DataReaderListener, public fdds::DataWriterListener {
 public:
  EndpointListener(std::string topic, Wakeup* wakeup, Dispatcher* dispatcher,
                   const std::atomic<bool>* running, const EventSink* events = nullptr)
      : topic_(std::move(topic)),
        wakeup_(wakeup),
        dispatcher_(dispatcher),
        running_(running),
        events_(events) {}
  EndpointStatus status;
  // Readers of stamped loop samples: their link, per vehicle (reported by Node::report_links).
  LinkMeter meter;
  std::atomic<bool> metered{false};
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
  void on_offered_deadline_missed(fdds::DataWriter*, const fdds::OfferedDeadlineMissedStatus&) override;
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
};

struct NodeOptions {
  int domain = 0;                     // DDS domain id
  std::filesystem::path qos_file;     // XML profiles
  std::string participant_profile = "quad_participant";
  std::string name;                   // participant name (shown in discovery tools)
  // >= 0: UDP only, through a transport that drops this fraction of the datagrams it
  // receives (lossy_transport.h); < 0: the profile's transports.
  double transport_loss = -1.0;
  // > 0: UDP only too, every received datagram handed on this much later [s].
  double transport_delay = 0.0;
  // UDP only, no shared memory: a process whose SIGKILL others must survive (a hot standby's
  // primary). Killed while it holds a shared-memory port's lock, a process froze the other
  // writers to that port (its other controller) for about a second.
  bool udp_only = false;
  // Discovery by initial peers (IPv4 addresses; each stands for the first 32 participants of
  // the domain on that host), beside multicast: for networks without it.
  std::vector<std::string> initial_peers;
  // [s] added to this process's wall clock (now_ns: send stamps, receive times): a host whose
  // clock is off, for what the monitor's clock check does with it. Control uses the steady
  // clock and is not affected.
  double clock_offset = 0.0;
  // DDS Security (deploy/security/make_security.sh): the folder with the CA, the identities,
  // the governance and the permissions, and the role whose identity and permissions this
  // participant uses (plant, observer, position, attitude, recorder, launcher, quadctl).
  // Empty: no security.
  std::filesystem::path security_dir;
  std::string security_role;
  // Loop samples checked by every reader before the service sees them (quad/input_guard.h):
  // non-finite numbers, quaternion norm, steps, and vehicles not in `known_vehicles` (the
  // scenario's; empty: any). Unset: no checks.
  std::optional<InputGuardParams> input_guard;
  std::set<unsigned> known_vehicles;
};

// Logs a refused loop sample (the first of each kind per vehicle and topic; the rest are
// counted in the link reports).
void log_refusal(const std::string& topic, unsigned vehicle, unsigned long long step, Rejection why);

// Wall-clock time [ns] for send timestamps (CLOCK_REALTIME, plus NodeOptions::clock_offset).
long long now_ns();

// A loop sample: keyed by vehicle, with a step and a send stamp in its header.
template <typename Msg, typename = void>
struct is_stamped : std::false_type {};
// A sample keyed by vehicle.
template <typename Msg, typename = void>
struct has_vehicle_id : std::false_type {};
template <typename Msg>
struct has_vehicle_id<Msg, std::void_t<decltype(std::declval<const Msg&>().vehicle_id())>>
    : std::true_type {};

// A sample that carries its writer's ownership strength: its readers arbitrate (owner_arbiter.h).
template <typename Msg, typename = void>
struct has_strength : std::false_type {};
template <typename Msg>
struct has_strength<Msg, std::void_t<decltype(std::declval<const Msg&>().strength())>>
    : std::true_type {};

template <typename Msg>
struct is_stamped<Msg, std::void_t<decltype(std::declval<const Msg&>().vehicle_id()),
                                   decltype(std::declval<const Msg&>().header().send_time_ns())>>
    : std::true_type {};

// What a topic of Msg carries on the wire: Msg, or its sample set (sample_set.h).
template <typename Msg, typename = void>
struct wire_type {
  using type = Msg;
};
template <typename Msg>
struct wire_type<Msg, std::enable_if_t<has_set<Msg>::value>> {
  using type = typename set_of<Msg>::type;
};

// A writer that remembers its latest sample per vehicle, so that it can send it again to a
// reader that matches late (in lock-step the loop waits for that reader; receivers drop a
// sample of a step they already have). On a topic of sample sets (sample_set.h) it gathers
// the samples written until flush() (Node::flush_sets) and sends them as sets; a second
// sample of a vehicle already gathered sends the gathered ones first (a set holds one sample
// per vehicle, in the order written).
template <typename Msg>
class Writer {
 public:
  // Sends gathered samples as sets: (first, count) of one set's items.
  using SetSender = std::function<bool(const Msg* items, std::size_t n, unsigned part)>;
  Writer() = default;
  // `retire_sets`: disposes and unregisters every set instance written (retire()).
  Writer(fdds::DataWriter* w, std::shared_ptr<EndpointListener> l, SetSender send_set = nullptr,
         std::function<void()> retire_sets = nullptr)
      : w_(w), l_(std::move(l)), gather_(std::make_shared<Gather>()) {
    gather_->send = std::move(send_set);
    gather_->retire = std::move(retire_sets);
  }
  // Throws DdsError when the sample cannot be written (e.g. a reliable reader stopped
  // acknowledging for longer than the profile's max_blocking_time): never a silent loss.
  void write(const Msg& m) {
    // Readers matched at the first write get it: only later ones need a resend.
    if constexpr (has_vehicle_id<Msg>::value) {
      if (latest_.empty()) matched_seen_ = l_->status.matched;
      latest_[m.vehicle_id()] = m;
    }
    if constexpr (has_set<Msg>::value) {
      auto& p = gather_->pending;
      for (const Msg& q : p)
        if (q.vehicle_id() == m.vehicle_id()) {
          flush();
          break;
        }
      p.push_back(m);
      return;
    }
    if (!w_->write(const_cast<Msg*>(&m))) fail();
  }
  // Sends what was gathered (sample sets; nothing otherwise).
  void flush() {
    if constexpr (has_set<Msg>::value) {
      auto& p = gather_->pending;
      for (std::size_t first = 0, part = 0; first < p.size(); first += kSampleSetMax, ++part)
        if (!gather_->send(p.data() + first, std::min(kSampleSetMax, p.size() - first),
                           static_cast<unsigned>(part)))
          fail();
      p.clear();
    }
  }
  // Leaves as a well-behaved writer does: what was gathered goes out, then every instance
  // this writer wrote is disposed and unregistered (its readers stop expecting it by their
  // deadline). For sample sets only (a per-vehicle instance may be another writer's too).
  void retire() {
    if constexpr (has_set<Msg>::value) {
      flush();
      gather_->retire();
    }
  }
  // Sends every vehicle's latest sample again if readers matched since the last call.
  void resend_to_new_readers() {
    const int matched = l_->status.matched;
    if (matched > matched_seen_ && !latest_.empty()) {
      if constexpr (has_set<Msg>::value) {
        flush();
        for (const auto& kv : latest_) gather_->pending.push_back(kv.second);
        flush();
      } else {
        for (const auto& kv : latest_) w_->write(const_cast<Msg*>(&kv.second));
      }
    }
    matched_seen_ = matched;
  }
  const EndpointStatus& status() const { return l_->status; }
  // Waits until every matched reliable reader acknowledged what was written.
  bool wait_for_acks(std::chrono::milliseconds timeout) {
    flush();
    return w_->wait_for_acknowledgments(
               eprosima::fastrtps::Duration_t(static_cast<double>(timeout.count()) * 1e-3)) == 0;
  }
  fdds::DataWriter* raw() const { return w_; }
  // What flush() needs, shared by the copies of this writer and Node::flush_sets.
  struct Gather {
    std::vector<Msg> pending;
    SetSender send;
    std::function<void()> retire;
  };
  std::shared_ptr<Gather> gather() const { return gather_; }

 private:
  [[noreturn]] void fail() const {
    throw DdsError("cannot write on '" + w_->get_topic()->get_name() +
                   "' (a reliable reader stopped acknowledging?)");
  }
  fdds::DataWriter* w_ = nullptr;
  std::shared_ptr<EndpointListener> l_;
  std::shared_ptr<Gather> gather_;
  std::map<unsigned, Msg> latest_;
  int matched_seen_ = 0;
};

template <typename Msg>
class Reader {
 public:
  Reader() = default;
  Reader(fdds::DataReader* r, std::shared_ptr<EndpointListener> l, FaultGate* faults = nullptr)
      : r_(r), l_(std::move(l)), faults_(faults), held_(std::make_shared<Held>()) {}
  // Takes every sample there is, in one batch (Fast DDS's take_next_sample walks the history
  // each call, which turns quadratic when a reader has a backlog), and calls f on each valid
  // one in order; returns how many. Loop samples first pass the process's fault injection
  // (fault_gate.h: dropped, or held until their time, then released by a later call, in
  // time order); a sample the input guard refuses (input_guard.h: bad numbers, steps or
  // vehicle) is counted and dropped, the service keeps its last good value; a sample of a
  // writer that does not own its vehicle (owner_arbiter.h) is dropped; the rest are metered
  // as the service gets them (link_meter.h).
  template <typename F>
  std::size_t take_each(F&& f) {
    std::size_t n = 0;
    using Wire = typename wire_type<Msg>::type;  // Msg, or its sample set
    fdds::LoanableSequence<Wire> data;
    fdds::SampleInfoSeq infos;
    while (r_->take(data, infos) == 0) {
      for (fdds::LoanableCollection::size_type i = 0; i < infos.length(); ++i) {
        if (!infos[i].valid_data) continue;
        const Wire& w = static_cast<const Wire&>(data[i]);
        if constexpr (has_set<Msg>::value) {
          for (const Msg& m : w.items()) n += handle(m, infos[i], f);
        } else {
          n += handle(w, infos[i], f);
        }
      }
      r_->return_loan(data, infos);
    }
    if constexpr (is_stamped<Msg>::value) {
      if (!held_->empty()) {
        const long long now = FaultGate::steady_ns();
        while (!held_->empty() && held_->begin()->first <= now) {
          const HeldSample h = held_->begin()->second;
          held_->erase(held_->begin());
          if (deliver(h.m, h.instance, h.writer, f)) ++n;
        }
        if (!held_->empty() && faults_) faults_->note_due(held_->begin()->first);
      }
    }
    return n;
  }
  const EndpointStatus& status() const { return l_->status; }
  fdds::DataReader* raw() const { return r_; }

 private:
  struct HeldSample {
    Msg m;
    LinkMeter::Handle instance, writer;
  };
  using Held = std::multimap<long long, HeldSample>;  // release time (steady ns) -> sample
  // One sample as it came (alone, or out of a set): 1 if the service got it.
  template <typename F>
  std::size_t handle(const Msg& m, const fdds::SampleInfo& info, F& f) {
    if constexpr (is_stamped<Msg>::value) {
      if (faults_ && faults_->active()) {
        const FaultDecision d = faults_->decide(l_->topic(), static_cast<int>(m.vehicle_id()));
        if (d.drop) return 0;
        if (d.delay_s > 0.0) {
          held_->emplace(FaultGate::steady_ns() + static_cast<long long>(d.delay_s * 1e9),
                         HeldSample{m, info.instance_handle, info.publication_handle});
          return 0;
        }
      }
      return deliver(m, info.instance_handle, info.publication_handle, f) ? 1 : 0;
    } else {
      f(m);
      return 1;
    }
  }
  template <typename F>
  bool deliver(const Msg& m, const LinkMeter::Handle& instance, const LinkMeter::Handle& writer,
               F& f) {
    Rejection why{};
    bool first = false;
    if (!l_->meter.admit(m.vehicle_id(), m.header().step(), content_of(m), &why, &first)) {
      if (first) log_refusal(l_->topic(), m.vehicle_id(), m.header().step(), why);
      return false;
    }
    if constexpr (has_strength<Msg>::value) {
      if (l_->owners && !l_->owners->accept(m.vehicle_id(), writer, static_cast<long>(m.strength()),
                                            FaultGate::steady_ns()))
        return false;
    }
    l_->meter.on_sample(m.vehicle_id(), static_cast<long>(m.header().step()),
                        m.header().send_time_ns(), now_ns(), instance, writer);
    f(m);
    return true;
  }
  fdds::DataReader* r_ = nullptr;
  std::shared_ptr<EndpointListener> l_;
  FaultGate* faults_ = nullptr;
  std::shared_ptr<Held> held_;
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
  Dispatcher& dispatcher() { return dispatcher_; }

  // "deadline_missed=N liveliness_lost=N incompatible_qos=N (outside the run: deadline_missed=N)",
  // summed over every endpoint: the line each process logs at exit, which tests read.
  std::string status_report() const;
  // The endpoints of `expect`'s topics that have fewer matches than it asks, as
  // "estimate 0/1, actuator 1/2" ("" when all have them); throws DdsError naming a topic this
  // process has no endpoint on (a wrong --expect).
  std::string unmatched(const std::map<std::string, int>& expect) const;
  // Deadline misses count as the run's between set_running(true) (the loop is closed and
  // stepping) and set_running(false) (this process is done); others are counted apart.
  void set_running(bool on) { running_ = on; }
  // Real time: counts this process's machine stalls (stall_watch.h) for the status line.
  void watch_stalls(double threshold_s);
  // Publishes what every reader of loop samples saw of its link, per vehicle (link_meter.h),
  // on link_report for the monitor, if `period` passed since the last time (or `now`); does
  // nothing in a process without such readers.
  void report_links(bool now = false, std::chrono::milliseconds period = std::chrono::milliseconds(200));
  // The fault injection on this process's inputs (fault_gate.h), following the launcher's
  // `faults` table once a reader of loop samples exists.
  FaultGate& faults() { return *faults_; }
  // Every endpoint created after this reports its status events to `sink`.
  void set_event_sink(EventSink sink) { events_ = std::move(sink); }

  // `deadline_s` > 0 replaces the profile's deadline period [s]: it is a number of control
  // periods, and the control period is scenario data, so it cannot live in the XML.
  template <typename Msg, typename PubSubType>
  Writer<Msg> writer(const std::string& topic, const std::string& profile,
                     double deadline_s = 0.0) {
    auto l = std::make_shared<EndpointListener>(topic, &wakeup_, &dispatcher_, &running_, &events_);
    listeners_.push_back(l);
    if constexpr (has_set<Msg>::value) {
      using Set = typename set_of<Msg>::type;
      fdds::DataWriter* w =
          make_writer(topic_for<typename set_of<Msg>::pubsub>(topic), profile, l.get(), deadline_s);
      auto set = std::make_shared<Set>();
      set->writer_id(writer_id_);
      auto parts = std::make_shared<unsigned>(0);  // parts written so far
      Writer<Msg> out(
          w, l,
          [w, set, parts](const Msg* items, std::size_t n, unsigned part) {
            set->part(part);
            set->items().assign(items, items + n);
            *parts = std::max(*parts, part + 1);
            return static_cast<bool>(w->write(set.get()));
          },
          [w, id = writer_id_, parts] {
            Set key;
            key.writer_id(id);
            for (unsigned p = 0; p < *parts; ++p) {
              key.part(p);
              w->dispose(&key, fdds::HANDLE_NIL);
              w->unregister_instance(&key, fdds::HANDLE_NIL);
            }
          });
      flushers_.push_back([out]() mutable { out.flush(); });
      return out;
    } else {
      fdds::DataWriter* w = make_writer(topic_for<PubSubType>(topic), profile, l.get(), deadline_s);
      return Writer<Msg>(w, l);
    }
  }
  // Sends what every writer of sample sets gathered (after each run of the handler: main_loop.h).
  void flush_sets() {
    for (auto& f : flushers_) f();
  }

  template <typename Msg, typename PubSubType>
  Reader<Msg> reader(const std::string& topic, const std::string& profile,
                     double deadline_s = 0.0) {
    auto l = std::make_shared<EndpointListener>(topic, &wakeup_, &dispatcher_, &running_, &events_);
    listeners_.push_back(l);
    l->metered = is_stamped<Msg>::value;
    if (is_stamped<Msg>::value && options_.input_guard)
      l->meter.guard(*options_.input_guard, options_.known_vehicles);
    fdds::Topic* t;
    if constexpr (has_set<Msg>::value)
      t = topic_for<typename set_of<Msg>::pubsub>(topic);
    else
      t = topic_for<PubSubType>(topic);
    fdds::DataReader* r = make_reader(t, profile, l.get(), deadline_s);
    if constexpr (has_strength<Msg>::value)
      l->owners = std::make_shared<OwnerArbiter<LinkMeter::Handle>>(lease_ns(r));
    if constexpr (is_stamped<Msg>::value) {
      follow_faults();
      return Reader<Msg>(r, l, faults_.get());
    }
    return Reader<Msg>(r, l);
  }

 private:
  template <typename PubSubType>
  fdds::Topic* topic_for(const std::string& name) {
    return topic(name, fdds::TypeSupport(new SafeType<PubSubType>()));
  }
  fdds::Topic* topic(const std::string& name, fdds::TypeSupport type);
  fdds::DataWriter* make_writer(fdds::Topic* t, const std::string& profile, EndpointListener* l,
                                double deadline_s);
  fdds::DataReader* make_reader(fdds::Topic* t, const std::string& profile, EndpointListener* l,
                                double deadline_s);
  static long long lease_ns(fdds::DataReader* r);  // its liveliness lease; 0: infinite

  NodeOptions options_;
  Wakeup wakeup_;
  Dispatcher dispatcher_;
  std::atomic<bool> running_{false};
  EventSink events_;
  std::shared_ptr<class StallWatch> stall_watch_;
  std::shared_ptr<class LinkReporter> link_reporter_;
  void follow_faults();  // fault_follow.cc
  std::shared_ptr<FaultGate> faults_;
  std::shared_ptr<struct LossyUdpDescriptor> lossy_;
  std::shared_ptr<fdds::DataReaderListener> faults_listener_;
  fdds::DataReader* faults_reader_ = nullptr;
  std::vector<std::shared_ptr<EndpointListener>> listeners_;
  std::vector<std::function<void()>> flushers_;  // writers of sample sets
  std::uint32_t writer_id_ = 0;                  // sets' writer_id: the participant's GUID, hashed
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
};

}  // namespace quad::dds
