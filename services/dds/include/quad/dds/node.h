// One DDS participant per process, and typed writers and readers on it, with every QoS taken
// from the named profiles of an XML file (deploy/qos/quad_qos.xml); the code names profiles,
// never QoS values. A process's state is touched only by its handler, which runs under one
// mutex: on the DDS thread that delivered the data (no hand-off to another thread, so a hop
// costs one wake-up), and once from the main loop; readers also wake the main loop.
#pragma once

#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "quad/dds/endpoint.h"
#include "quad/dds/fault_gate.h"
#include "quad/dds/reader.h"
#include "quad/dds/safe_type.h"
#include "quad/dds/sample_set.h"
#include "quad/dds/writer.h"
#include "quad/inputs/input_guard.h"

namespace quad::dds {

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
  // Loop samples checked by every reader before the service sees them (quad/inputs/input_guard.h):
  // non-finite numbers, quaternion norm, steps, and vehicles not in `known_vehicles` (the
  // scenario's; empty: any). Unset: no checks.
  std::optional<InputGuardParams> input_guard;
  std::set<unsigned> known_vehicles;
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
