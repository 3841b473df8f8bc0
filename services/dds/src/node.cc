#include "quad/dds/node.h"

#include "quad/dds/lossy_transport.h"

#include <algorithm>
#include "quad/dds/stall_watch.h"

#include <time.h>

#include <regex>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <spdlog/spdlog.h>

namespace quad::dds {

namespace {
std::atomic<long long> g_clock_offset_ns{0};  // NodeOptions::clock_offset
}  // namespace


void Wakeup::notify() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = true;
  }
  cv_.notify_one();
}

bool Wakeup::wait_for(std::chrono::microseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  const bool woke = cv_.wait_for(lock, timeout, [this] { return pending_; });
  pending_ = false;
  return woke;
}

void Dispatcher::set(std::function<bool()> handler) {
  std::lock_guard<std::mutex> lock(mutex_);
  handler_ = std::move(handler);
  has_handler_ = static_cast<bool>(handler_);
}

bool Dispatcher::run(bool wait) {
  pending_ = true;
  while (pending_ && !done_) {
    std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
    if (wait) {
      lock.lock();
    } else if (!lock.try_lock()) {
      return done_;  // the thread inside sees pending_ once it leaves
    }
    pending_ = false;
    try {
      if (handler_ && handler_()) done_ = true;
    } catch (...) {
      error_ = std::current_exception();
      done_ = true;
    }
  }
  return done_;
}

std::exception_ptr Dispatcher::error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

void log_refusal(const std::string& topic, unsigned vehicle, unsigned long long step, Rejection why) {
  spdlog::warn("{}: vehicle {}: refused a sample of step {}: {} (the last good value is kept; "
               "further refusals of this kind are counted in the link reports)",
               topic, vehicle, step, to_string(why));
}

void EndpointListener::poke() {
  if (wakeup_) wakeup_->notify();
}

void EndpointListener::on_data_available(fdds::DataReader*) {
  // With a handler the data is dealt with here; the main loop only needs to hear of the end.
  // Without one, the main loop takes it.
  if (!dispatcher_ || !dispatcher_->has_handler() || dispatcher_->run()) poke();
}

void EndpointListener::on_subscription_matched(fdds::DataReader*,
                                               const fdds::SubscriptionMatchedStatus& s) {
  status.matched = s.current_count;
  if (s.current_count_change < 0 && owners) owners->forget(s.last_publication_handle);
  spdlog::debug("{}: reader matched {} writer(s)", topic_, s.current_count);
  event("reader matched " + std::to_string(s.current_count) + " writer(s) (" +
        (s.current_count_change >= 0 ? "+" : "") + std::to_string(s.current_count_change) + ")");
  poke();
}

void EndpointListener::on_requested_deadline_missed(fdds::DataReader*,
                                                    const fdds::RequestedDeadlineMissedStatus& s) {
  ++(running_->load() ? status.deadline_missed : status.deadline_missed_outside);
  if (running_->load()) meter.on_deadline_missed(s.last_instance_handle, s.total_count_change);
  spdlog::debug("{}: deadline missed (total {})", topic_, s.total_count);
  event("requested deadline missed (total " + std::to_string(s.total_count) + ")");
  poke();
}

void EndpointListener::on_liveliness_changed(fdds::DataReader*,
                                             const fdds::LivelinessChangedStatus& s) {
  status.alive_writers = s.alive_count;
  event("liveliness changed: " + std::to_string(s.alive_count) + " writer(s) alive, " +
        std::to_string(s.not_alive_count) + " not alive");
  if (s.not_alive_count_change > 0 && running_->load()) {
    status.liveliness_lost += s.not_alive_count_change;
    meter.on_liveliness_lost(s.last_publication_handle, s.not_alive_count_change);
    spdlog::warn("{}: {} writer(s) lost liveliness ({} alive)", topic_, s.not_alive_count_change,
                 s.alive_count);
  }
  poke();
}

void EndpointListener::on_requested_incompatible_qos(fdds::DataReader*,
                                                     const fdds::RequestedIncompatibleQosStatus& s) {
  ++status.incompatible_qos;
  spdlog::error("{}: a writer offers incompatible QoS (policy id {})", topic_, s.last_policy_id);
  event("incompatible QoS offered (policy id " + std::to_string(s.last_policy_id) + ")");
}

void EndpointListener::on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& s) {
  status.samples_lost = s.total_count;
  spdlog::warn("{}: {} sample(s) lost so far", topic_, s.total_count);
  event("samples lost (total " + std::to_string(s.total_count) + ")");
  poke();
}

void EndpointListener::on_publication_matched(fdds::DataWriter*,
                                              const fdds::PublicationMatchedStatus& s) {
  status.matched = s.current_count;
  spdlog::debug("{}: writer matched {} reader(s)", topic_, s.current_count);
  event("writer matched " + std::to_string(s.current_count) + " reader(s) (" +
        (s.current_count_change >= 0 ? "+" : "") + std::to_string(s.current_count_change) + ")");
  poke();
}

void EndpointListener::on_offered_deadline_missed(fdds::DataWriter*,
                                                  const fdds::OfferedDeadlineMissedStatus& s) {
  ++(running_->load() ? status.deadline_missed : status.deadline_missed_outside);
  spdlog::debug("{}: offered deadline missed (total {})", topic_, s.total_count);
}

void EndpointListener::on_offered_incompatible_qos(fdds::DataWriter*,
                                                   const fdds::OfferedIncompatibleQosStatus& s) {
  ++status.incompatible_qos;
  spdlog::error("{}: a reader requests incompatible QoS (policy id {})", topic_, s.last_policy_id);
}

Node::Node(const NodeOptions& options)
    : options_(options),
      // Fault rules name reading roles ("observer"): the name without its group ("-0").
      faults_(std::make_shared<FaultGate>(options.name.substr(0, options.name.find('-')),
                                          [this] { wakeup_.notify(); })) {
  // Fast DDS's own log goes to stderr at warning level; ours is spdlog. With security, the
  // crypto plugin warns "No key material yet" for every sample that comes before its keys, by
  // the hundred at start-up: those are left out, every other message stays.
  fdds::Log::SetVerbosity(fdds::Log::Warning);
  if (!options.security_dir.empty()) fdds::Log::SetErrorStringFilter(std::regex("^(?!No key material yet).*"));
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (!std::filesystem::is_regular_file(options.qos_file))
    throw DdsError(options.qos_file.string() + ": QoS profile file not found");
  if (factory->load_XML_profiles_file(options.qos_file.string()) != 0)
    throw DdsError(options.qos_file.string() +
                   ": not a valid Fast DDS XML profile file (see the Fast DDS log above)");
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(options.participant_profile, qos) != 0)
    throw DdsError(options.qos_file.string() + ": no participant profile '" +
                   options.participant_profile + "'");
  qos.name(options.name);
  if (!options.security_dir.empty()) {
    // Authentication (PKI-DH), access control (signed governance and permissions), crypto.
    const auto& d = options.security_dir;
    const std::string& r = options.security_role;
    const auto file = [&](const std::string& name) {
      const auto p = std::filesystem::absolute(d / name);
      if (!std::filesystem::is_regular_file(p))
        throw DdsError(p.string() + ": missing (security: make it with deploy/security/make_security.sh)");
      return "file://" + p.string();
    };
    auto& props = qos.properties().properties();
    props.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
    props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", file("ca.cert.pem"));
    props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", file(r + ".cert.pem"));
    props.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", file(r + ".key.pem"));
    props.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", file("ca.cert.pem"));
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", file("governance.smime"));
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", file(r + "_permissions.smime"));
    props.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
    spdlog::info("security: identity and permissions of '{}' from {}", r, d.string());
  }
  if (options.clock_offset != 0.0) {
    g_clock_offset_ns = static_cast<long long>(options.clock_offset * 1e9);
    spdlog::warn("clock: this process's send and receive stamps are {:+.3f} ms off the host's clock "
                 "(--clock-offset: a host whose clock is off)", 1e3 * options.clock_offset);
  }
  if (options.transport_loss >= 0.0 || options.transport_delay > 0.0) {
    // Seeded by the process's name: the same run drops the same datagrams' share.
    std::uint64_t seed = 1469598103934665603ULL;
    for (char c : options.name) seed = (seed ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
    const double loss = std::max(0.0, options.transport_loss);
    lossy_ = std::make_shared<LossyUdpDescriptor>(loss, options.transport_delay, seed);
    qos.transport().user_transports.clear();
    qos.transport().user_transports.push_back(lossy_);
    qos.transport().use_builtin_transports = false;
    spdlog::info("transport: UDP only, {:.3g} % of received datagrams dropped, the rest delayed {:.3g} ms",
                 100.0 * loss, 1e3 * options.transport_delay);
  } else if (options.udp_only) {
    qos.transport().user_transports.clear();
    qos.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
    qos.transport().use_builtin_transports = false;
    spdlog::info("transport: UDP only (no shared memory)");
  }
  if (!options.initial_peers.empty()) {
    // A peer address without a port stands for participants 0 .. maxInitialPeersRange - 1 of
    // the domain there; Fast DDS's default of 4 is fewer than a host's processes.
    constexpr std::uint32_t kPeersPerHost = 32;
    if (qos.transport().user_transports.empty()) {
      qos.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
      qos.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
      qos.transport().use_builtin_transports = false;
    }
    for (auto& t : qos.transport().user_transports) t->maxInitialPeersRange = kPeersPerHost;
    for (const auto& a : options.initial_peers) {
      eprosima::fastrtps::rtps::Locator_t loc;
      if (!eprosima::fastrtps::rtps::IPLocator::setIPv4(loc, a))
        throw DdsError("initial peer '" + a + "': not an IPv4 address");
      loc.port = 0;
      qos.wire_protocol().builtin.initialPeersList.push_back(loc);
    }
  }
  participant_ = factory->create_participant(options.domain, qos);
  if (!participant_)
    throw DdsError("cannot create a DDS participant on domain " + std::to_string(options.domain) +
                   (options.security_dir.empty() ? std::string()
                                                 : " (security: identity, permissions or governance refused; "
                                                   "see the Fast DDS SECURITY errors above)"));
  // The writer_id of this process's sample sets: FNV-1a of the participant's GUID prefix.
  std::uint32_t h = 2166136261u;
  for (const auto b : participant_->guid().guidPrefix.value) h = (h ^ b) * 16777619u;
  writer_id_ = h;
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw DdsError("cannot create a publisher or subscriber");
}

Node::~Node() {
  if (lossy_) {
    // Nothing held back is handed to a receiver after this: the participant goes next.
    if (lossy_->delay) lossy_->delay->stop();
    spdlog::info("transport: {} of {} received datagrams dropped{}", lossy_->dropped->load(),
                 lossy_->received->load(),
                 lossy_->delay ? ", " + std::to_string(lossy_->delay->delivered()) + " handed on late" : "");
  }
  if (participant_) {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

fdds::Topic* Node::topic(const std::string& name, fdds::TypeSupport type) {
  if (auto* d = participant_->lookup_topicdescription(name)) return dynamic_cast<fdds::Topic*>(d);
  type.register_type(participant_);
  fdds::Topic* t = participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (!t) throw DdsError("cannot create topic '" + name + "'");
  return t;
}

fdds::DataWriter* Node::make_writer(fdds::Topic* t, const std::string& profile,
                                    EndpointListener* l, double deadline_s) {
  fdds::DataWriterQos qos;
  if (publisher_->get_datawriter_qos_from_profile(profile, qos) != 0)
    throw DdsError(options_.qos_file.string() + ": no data_writer profile '" + profile + "'");
  if (deadline_s > 0.0) qos.deadline().period = eprosima::fastrtps::Duration_t(deadline_s);
  fdds::DataWriter* w = publisher_->create_datawriter(t, qos, l, fdds::StatusMask::all());
  if (!w)
    throw DdsError("cannot create a writer on '" + t->get_name() + "' with profile '" + profile +
                   "' (inconsistent QoS, or not permitted by the security permissions? see the Fast DDS log above)");
  return w;
}

fdds::DataReader* Node::make_reader(fdds::Topic* t, const std::string& profile,
                                    EndpointListener* l, double deadline_s) {
  fdds::DataReaderQos qos;
  if (subscriber_->get_datareader_qos_from_profile(profile, qos) != 0)
    throw DdsError(options_.qos_file.string() + ": no data_reader profile '" + profile + "'");
  if (deadline_s > 0.0) qos.deadline().period = eprosima::fastrtps::Duration_t(deadline_s);
  fdds::DataReader* r = subscriber_->create_datareader(t, qos, l, fdds::StatusMask::all());
  if (!r)
    throw DdsError("cannot create a reader on '" + t->get_name() + "' with profile '" + profile +
                   "' (inconsistent QoS, or not permitted by the security permissions? see the Fast DDS log above)");
  return r;
}

long long Node::lease_ns(fdds::DataReader* r) {
  const eprosima::fastrtps::Duration_t d = r->get_qos().liveliness().lease_duration;
  if (d == eprosima::fastrtps::c_TimeInfinite) return 0;
  return static_cast<long long>(d.seconds) * 1000000000LL + static_cast<long long>(d.nanosec);
}

std::string Node::unmatched(const std::map<std::string, int>& expect) const {
  std::string missing;
  for (const auto& [topic, n] : expect) {
    bool found = false;
    for (const auto& l : listeners_) {
      if (l->topic() != topic) continue;
      found = true;
      const int m = l->status.matched;
      if (m < n)
        missing += (missing.empty() ? "" : ", ") + topic + " " + std::to_string(m) + "/" +
                   std::to_string(n);
    }
    if (!found) throw DdsError("--expect " + topic + ": this process has no endpoint on it");
  }
  return missing;
}

void Node::watch_stalls(double threshold_s) { stall_watch_ = std::make_shared<StallWatch>(threshold_s); }

std::string Node::status_report() const {
  long deadline = 0, outside = 0, lost = 0, incompatible = 0, samples_lost = 0;
  for (const auto& l : listeners_) {
    samples_lost += l->status.samples_lost;
    deadline += l->status.deadline_missed;
    outside += l->status.deadline_missed_outside;
    lost += l->status.liveliness_lost;
    incompatible += l->status.incompatible_qos;
  }
  return "deadline_missed=" + std::to_string(deadline) + " liveliness_lost=" +
         std::to_string(lost) + " incompatible_qos=" + std::to_string(incompatible) +
         " samples_lost=" + std::to_string(samples_lost) +
         (stall_watch_ ? " machine_stalls=" + std::to_string(stall_watch_->stalls()) : std::string()) +
         " (outside the run: deadline_missed=" + std::to_string(outside) + ")";
}

long long now_ns() {
  timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec + g_clock_offset_ns.load();
}

}  // namespace quad::dds
