#include "quad/dds/participant.h"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <mutex>
#include <regex>

#include "quad/dds/endpoint.h"
#include "quad/dds/lossy_transport.h"
#include "quad/dds/shm_first_udp.h"
#include "quad/process/process_log.h"
#include "quad/process/teardown.h"

namespace quad::dds {

std::string run_partition(const std::string& run_id) { return "quad." + run_id; }

namespace {
// The built-in transports (shared memory, UDPv4) as descriptors of our own, to set up.
void explicit_transports(fdds::DomainParticipantQos& qos) {
  if (!qos.transport().user_transports.empty()) return;
  qos.transport().user_transports.push_back(
      std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  qos.transport().user_transports.push_back(
      std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  qos.transport().use_builtin_transports = false;
}

// With shared memory beside it, UDP sends only to what shared memory does not reach
// (quad/dds/shm_first_udp.h): the UDPv4 transport chained, as configured. (A profile left on
// Fast DDS's builtin transports keeps them as they are.)
void shm_first(fdds::DomainParticipantQos& qos) {
  auto& ts = qos.transport().user_transports;
  const bool shm = std::any_of(ts.begin(), ts.end(), [](const auto& t) {
    return dynamic_cast<const eprosima::fastdds::rtps::SharedMemTransportDescriptor*>(t.get());
  });
  if (!shm) return;
  for (auto& t : ts)
    if (auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(t))
      t = std::make_shared<ShmFirstUdpDescriptor>(udp);
}
}  // namespace

// Hears the participants of the domain; one that announces another run's id is logged once
// per run and counted (its endpoints are in another partition: nothing of it is matched).
class OtherRunsListener : public fdds::DomainParticipantListener {
 public:
  OtherRunsListener(std::string run_id, int domain) : run_id_(std::move(run_id)), domain_(domain) {}
  void on_participant_discovery(
      fdds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERY_STATUS;
    if (info.status != Status::DISCOVERED_PARTICIPANT || run_id_ == "*") return;
    std::string origin, role;
    for (auto it = info.info.m_properties.begin(); it != info.info.m_properties.end(); ++it) {
      if (it->first() == "quad.origin") origin = it->second();
      if (it->first() == "quad.role") role = it->second();
    }
    for (auto it = info.info.m_properties.begin(); it != info.info.m_properties.end(); ++it) {
      if (it->first() != "quad.run_id") continue;
      if (it->second() == run_id_) {
        // A monitor (recorder, quadctl) joins a run by its id on purpose; a launcher or a
        // loop role of this id is a run of its own.
        if (role != "launcher" && role != "plant" && role != "observer" && role != "position" &&
            role != "attitude")
          continue;
        std::lock_guard<std::mutex> lock(mutex_);
        same_run_.push_back("'" + info.info.m_participantName.to_string() + "'" +
                            (origin.empty() ? std::string() : " (" + origin + ")"));
        continue;
      }
      const std::string other = it->second();
      std::lock_guard<std::mutex> lock(mutex_);
      ++participants_;
      if (std::find(runs_.begin(), runs_.end(), other) == runs_.end()) {
        runs_.push_back(other);
        spdlog::warn(
            "another run, '{}', is on domain {} (participant '{}'): its samples are in "
            "partition {} and never reach this run ({})",
            other, domain_, info.info.m_participantName.to_string(), run_partition(other),
            run_partition(run_id_));
      }
    }
  }
  std::vector<std::string> runs() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return runs_;
  }
  long participants() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return participants_;
  }
  std::vector<std::string> same_run() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return same_run_;
  }

 private:
  const std::string run_id_;
  const int domain_;
  mutable std::mutex mutex_;
  std::vector<std::string> runs_;
  long participants_ = 0;
  std::vector<std::string> same_run_;  // participants of this run id heard, as named in messages
};

std::vector<std::string> Participant::other_runs() const { return other_runs_->runs(); }
long Participant::other_run_participants() const { return other_runs_->participants(); }
std::vector<std::string> Participant::same_run_participants() const {
  return other_runs_->same_run();
}

Participant::Participant(const ParticipantOptions& options) : options_(options) {
  // Fast DDS's own log goes to stderr at warning level; ours is spdlog. With security, the
  // crypto plugin warns "No key material yet" for every sample that comes before its keys, by
  // the hundred at start-up: those are left out, every other message stays.
  fdds::Log::SetVerbosity(fdds::Log::Warning);
  if (!options.security_dir.empty())
    fdds::Log::SetErrorStringFilter(std::regex("^(?!No key material yet).*"));
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (!std::filesystem::is_regular_file(options.qos_file))
    throw DdsError(options.qos_file.string() + ": QoS profile file not found");
  if (factory->load_XML_profiles_file(options.qos_file.string()) != 0) {
    flush_fastdds_log();  // its parser's lines first (process_log.h)
    throw DdsError(options.qos_file.string() +
                   ": not a valid Fast DDS XML profile file (see the Fast DDS log above)");
  }
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(options.profile, qos) != 0)
    throw DdsError(options.qos_file.string() + ": no participant profile '" + options.profile +
                   "'");
  qos.name(options.name);
  if (!options.security_dir.empty()) {
    // Authentication (PKI-DH), access control (signed governance and permissions), crypto.
    const auto& d = options.security_dir;
    const std::string& r = options.security_role;
    const auto file = [&](const std::string& name) {
      const auto p = std::filesystem::absolute(d / name);
      if (!std::filesystem::is_regular_file(p))
        throw DdsError(p.string() +
                       ": missing (security: make it with deploy/security/make_security.sh)");
      return "file://" + p.string();
    };
    auto& props = qos.properties().properties();
    props.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
    props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", file("ca.cert.pem"));
    props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", file(r + ".cert.pem"));
    props.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", file(r + ".key.pem"));
    props.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca",
                       file("ca.cert.pem"));
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.governance",
                       file("governance.smime"));
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions",
                       file(r + "_permissions.smime"));
    props.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
    spdlog::info("security: identity and permissions of '{}' from {}", r, d.string());
  }
  if (options.shm_segment_min > 0)
    for (auto& t : qos.transport().user_transports)
      if (auto* shm = dynamic_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor*>(t.get()))
        if (shm->segment_size() < options.shm_segment_min)
          shm->segment_size(options.shm_segment_min);
  if (options.transport_loss >= 0.0 || options.transport_delay > 0.0) {
    // Seeded by the process's name: the same run drops the same datagrams' share.
    std::uint64_t seed = 1469598103934665603ULL;
    for (char c : options.name) seed = (seed ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
    const double loss = std::max(0.0, options.transport_loss);
    lossy_ = std::make_shared<LossyUdpDescriptor>(loss, options.transport_delay, seed);
    qos.transport().user_transports.clear();
    qos.transport().user_transports.push_back(lossy_);
    qos.transport().use_builtin_transports = false;
    spdlog::info(
        "transport: UDP only, {:.3g} % of received datagrams dropped, the rest delayed {:.3g} ms",
        100.0 * loss, 1e3 * options.transport_delay);
  } else if (options.udp_only) {
    qos.transport().user_transports.clear();
    qos.transport().user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
    qos.transport().use_builtin_transports = false;
    spdlog::info("transport: UDP only (no shared memory)");
  }
  if (!options.initial_peers.empty()) {
    // A peer address without a port stands for participants 0 .. maxInitialPeersRange - 1 of
    // the domain there; Fast DDS's default of 4 is fewer than a host's processes.
    constexpr std::uint32_t kPeersPerHost = 32;
    explicit_transports(qos);
    for (auto& t : qos.transport().user_transports) t->maxInitialPeersRange = kPeersPerHost;
    for (const auto& a : options.initial_peers) {
      eprosima::fastrtps::rtps::Locator_t loc;
      if (!eprosima::fastrtps::rtps::IPLocator::setIPv4(loc, a))
        throw DdsError("initial peer '" + a + "': not an IPv4 address");
      loc.port = 0;
      qos.wire_protocol().builtin.initialPeersList.push_back(loc);
    }
  }
  if (options.localhost_only) {
    // The loopback interface only: shared memory, and UDP (discovery included) on 127.0.0.1.
    explicit_transports(qos);
    for (auto& t : qos.transport().user_transports)
      if (auto* udp = dynamic_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor*>(t.get()))
        udp->interfaceWhiteList = {"127.0.0.1"};
    // The loopback interface has no multicast: without a unicast path discovery hangs on the
    // shared-memory discovery port alone, which a process SIGKILLed while holding its lock
    // leaves blocked (a restarted observer then never found the plant). So also unicast to
    // 127.0.0.1, for the first 32 participants (Fast DDS's default range is 4), besides the
    // default multicast address (the shared-memory transport's discovery port).
    if (options.initial_peers.empty()) {
      eprosima::fastrtps::rtps::Locator_t local, multicast;
      eprosima::fastrtps::rtps::IPLocator::setIPv4(local, 127, 0, 0, 1);
      local.port = 0;
      eprosima::fastrtps::rtps::IPLocator::setIPv4(multicast, 239, 255, 0, 1);
      multicast.port = 7400 + 250 * static_cast<std::uint32_t>(options.domain);
      qos.wire_protocol().builtin.initialPeersList.push_back(local);
      qos.wire_protocol().builtin.initialPeersList.push_back(multicast);
      for (auto& t : qos.transport().user_transports) t->maxInitialPeersRange = 32;
    }
  }
  shm_first(qos);
  qos.properties().properties().emplace_back("quad.run_id", options.run_id, true);
  // Who it is, for the message of a run that finds its id in use: "pid P on host H".
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  qos.properties().properties().emplace_back(
      "quad.origin", "pid " + std::to_string(::getpid()) + " on host " + host, true);
  qos.properties().properties().emplace_back("quad.role", options.security_role, true);
  other_runs_ = std::make_unique<OtherRunsListener>(options.run_id, options.domain);
  int shm_transports = qos.transport().use_builtin_transports ? 1 : 0;  // the builtin set has one
  for (const auto& t : qos.transport().user_transports)
    if (dynamic_cast<const eprosima::fastdds::rtps::SharedMemTransportDescriptor*>(t.get()))
      ++shm_transports;
  expect_shm_startup_warnings(shm_transports);
  participant_ =
      factory->create_participant(options.domain, qos, other_runs_.get(), fdds::StatusMask::none());
  if (!participant_)
    throw DdsError("cannot create a DDS participant on domain " + std::to_string(options.domain) +
                   (options.security_dir.empty()
                        ? std::string()
                        : " (security: identity, permissions or governance refused; "
                          "see the Fast DDS SECURITY errors above)"));
  // The writer_id of this process's sample sets: FNV-1a of the participant's GUID prefix.
  std::uint32_t h = 2166136261u;
  for (const auto b : participant_->guid().guidPrefix.value) h = (h ^ b) * 16777619u;
  writer_id_ = h;
  fdds::PublisherQos pq = fdds::PUBLISHER_QOS_DEFAULT;
  pq.partition().push_back(run_partition(options.run_id).c_str());
  fdds::SubscriberQos sq = fdds::SUBSCRIBER_QOS_DEFAULT;
  sq.partition().push_back(run_partition(options.run_id).c_str());
  publisher_ = participant_->create_publisher(pq);
  subscriber_ = participant_->create_subscriber(sq);
  if (!publisher_ || !subscriber_) throw DdsError("cannot create a publisher or subscriber");
}

std::optional<Participant::TransportCounts> Participant::transport_counts() const {
  if (!lossy_) return std::nullopt;
  return TransportCounts{lossy_->received->load(), lossy_->dropped->load(),
                         lossy_->delay ? lossy_->delay->delivered() : 0};
}

Participant::~Participant() {
  const TeardownWatch watch("deleting the DDS participant");  // teardown.h
  if (lossy_) {
    // Nothing held back is handed to a receiver after this: the participant goes next.
    if (lossy_->delay) lossy_->delay->stop();
    spdlog::info(
        "transport: {} of {} received datagrams dropped{}", lossy_->dropped->load(),
        lossy_->received->load(),
        lossy_->delay ? ", " + std::to_string(lossy_->delay->delivered()) + " handed on late" : "");
  }
  if (participant_) {
    participant_->set_listener(nullptr);
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

fdds::Topic* Participant::topic(const std::string& name, fdds::TypeSupport type) {
  if (auto* d = participant_->lookup_topicdescription(name)) return dynamic_cast<fdds::Topic*>(d);
  type.register_type(participant_);
  fdds::Topic* t = participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (!t) throw DdsError("cannot create topic '" + name + "'");
  return t;
}

fdds::DataWriter* Participant::writer(fdds::Topic* t, const std::string& profile,
                                      fdds::DataWriterListener* l, double deadline_s) {
  fdds::DataWriterQos qos;
  if (publisher_->get_datawriter_qos_from_profile(profile, qos) != 0)
    throw DdsError(options_.qos_file.string() + ": no data_writer profile '" + profile + "'");
  if (deadline_s > 0.0) qos.deadline().period = eprosima::fastrtps::Duration_t(deadline_s);
  fdds::DataWriter* w = publisher_->create_datawriter(t, qos, l, fdds::StatusMask::all());
  if (!w)
    throw DdsError("cannot create a writer on '" + t->get_name() + "' with profile '" + profile +
                   "' (inconsistent QoS, or not permitted by the security permissions? see the "
                   "Fast DDS log above)");
  return w;
}

fdds::DataReader* Participant::reader(fdds::Topic* t, const std::string& profile,
                                      fdds::DataReaderListener* l, double deadline_s,
                                      const fdds::StatusMask& mask) {
  fdds::DataReaderQos qos;
  if (subscriber_->get_datareader_qos_from_profile(profile, qos) != 0)
    throw DdsError(options_.qos_file.string() + ": no data_reader profile '" + profile + "'");
  if (deadline_s > 0.0) qos.deadline().period = eprosima::fastrtps::Duration_t(deadline_s);
  fdds::DataReader* r = subscriber_->create_datareader(t, qos, l, mask);
  if (!r)
    throw DdsError("cannot create a reader on '" + t->get_name() + "' with profile '" + profile +
                   "' (inconsistent QoS, or not permitted by the security permissions? see the "
                   "Fast DDS log above)");
  return r;
}

fdds::DataReader* Participant::renew_reader(fdds::DataReader* old,
                                            fdds::DataReaderListener* listener) {
  const std::string name = old->get_topicdescription()->get_name();
  fdds::TopicDescription* topic = participant_->lookup_topicdescription(name);
  const fdds::DataReaderQos qos = old->get_qos();
  const fdds::StatusMask mask = old->get_status_mask();
  if (subscriber_->delete_datareader(old) != 0)
    throw DdsError("cannot delete the reader on '" + name + "' to renew it");
  fdds::DataReader* r = subscriber_->create_datareader(topic, qos, listener, mask);
  if (!r) throw DdsError("cannot create the reader on '" + name + "' again");
  return r;
}

long long Participant::lease_ns(fdds::DataReader* r) {
  const eprosima::fastrtps::Duration_t d = r->get_qos().liveliness().lease_duration;
  if (d == eprosima::fastrtps::c_TimeInfinite) return 0;
  return static_cast<long long>(d.seconds) * 1000000000LL + static_cast<long long>(d.nanosec);
}

}  // namespace quad::dds
